#!/usr/bin/env python3
"""Fills the measured blocks of docs/noise.md from `noisefarm analyze`.

A block is

    <!-- analyze NAME: ARGUMENTS -->
    (what this script writes: the figure docs/images/analysis/NAME.png and its numbers)
    <!-- /analyze -->

and ARGUMENTS are those of `noisefarm analyze`, after the defaults below. With --check the
figures go to a temporary folder and the script only compares: exit 1, with a diff, when the
numbers in the document are not what noisefarm measures now (a CTest test runs that).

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
DOCUMENT = ROOT / "docs" / "noise.md"
FIGURES = ROOT / "docs" / "images" / "analysis"
# Every block's frames: small enough for the check to be quick, large enough for the spectrum.
DEFAULTS = ["--set", "output.width=256", "--set", "output.height=256"]
BLOCK = re.compile(r"(<!-- analyze ([\w.-]+): (.*?) -->\n)(.*?)(<!-- /analyze -->)", re.S)


def measure(noisefarm, name, arguments, figures):
    figure = figures / f"{name}.png"
    command = [noisefarm, "--quiet", "analyze", *DEFAULTS, *shlex.split(arguments),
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
    text = DOCUMENT.read_text()
    with tempfile.TemporaryDirectory() as temporary:
        figures = pathlib.Path(temporary) if check else FIGURES
        figures.mkdir(parents=True, exist_ok=True)
        updated = BLOCK.sub(
            lambda m: m.group(1) + measure(noisefarm, m.group(2), m.group(3), figures) +
            m.group(5), text)
    if not check:
        DOCUMENT.write_text(updated)
        return 0
    if updated != text:
        sys.stdout.writelines(difflib.unified_diff(
            text.splitlines(True), updated.splitlines(True), "docs/noise.md", "measured now"))
        print("docs/noise.md is not what noisefarm analyze measures: run docs/update_analysis.py")
        return 1
    print(f"{len(BLOCK.findall(text))} measured blocks of docs/noise.md are current")
    return 0


if __name__ == "__main__":
    sys.exit(main())
