#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Fills the measured blocks of docs/noise.md and docs/patterns.md from `noisefarm analyze`.

A block is

    <!-- analyze NAME: ARGUMENTS -->
    (what this script writes: the figure docs/images/analysis/NAME.png and its numbers)
    <!-- /analyze -->

and ARGUMENTS are those of `noisefarm analyze`, given before the defaults below (which set the
size, so every block measures 256x256 frames). With --check the figures go to a temporary
folder and the script only compares: exit 1, with a diff, when the numbers in a document are
not what noisefarm measures now (a CTest test runs that).

Usage: docs/update_analysis.py [--check] [path/to/noisefarm]   (default: build/release/bin/noisefarm)
"""
import difflib
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCUMENTS = [ROOT / "docs" / "noise.md", ROOT / "docs" / "patterns.md"]
FIGURES = ROOT / "docs" / "images" / "analysis"
# Every block's frames: small enough for the check to be quick, large enough for the spectrum.
DEFAULTS = ["--set", "output.width=256", "--set", "output.height=256"]
BLOCK = re.compile(r"(<!-- analyze ([\w.-]+): (.*?) -->\n)(.*?)(<!-- /analyze -->)", re.S)


def measure(noisefarm, name, arguments, figures):
    figure = figures / f"{name}.png"
    command = [noisefarm, "--quiet", "analyze", *shlex.split(arguments), *DEFAULTS,
               "--markdown", "--figure", str(figure)]
    result = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    if result.returncode != 0:
        sys.exit(f"{shlex.join(command)} failed ({result.returncode}):\n{result.stderr}")
    return f"![{name}: measured](images/analysis/{name}.png)\n\n{result.stdout}"


def main():
    arguments = sys.argv[1:]
    check = "--check" in arguments
    arguments = [a for a in arguments if a != "--check"]
    noisefarm = arguments[0] if arguments else str(ROOT / "build/release/bin/noisefarm")
    stale = 0
    with tempfile.TemporaryDirectory() as temporary:
        figures = pathlib.Path(temporary) if check else FIGURES
        figures.mkdir(parents=True, exist_ok=True)
        for document in DOCUMENTS:
            text = document.read_text()
            updated = BLOCK.sub(
                lambda m: m.group(1) + measure(noisefarm, m.group(2), m.group(3), figures) +
                m.group(5), text)
            name = document.relative_to(ROOT)
            if not check:
                document.write_text(updated)
            elif updated != text:
                sys.stdout.writelines(difflib.unified_diff(
                    text.splitlines(True), updated.splitlines(True), str(name), "measured now"))
                print(f"{name} is not what noisefarm analyze measures: run docs/update_analysis.py")
                stale += 1
            else:
                print(f"{len(BLOCK.findall(text))} measured blocks of {name} are current")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
