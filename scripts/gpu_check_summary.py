#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The device check's figures as Markdown, from the results folder scripts/gpu-check.sh fills:
the machine, its devices, which steps passed, noise throughput per device, and each render's
frames per second with every device's share of the frames."""
import json
import pathlib
import sys


def read(path):
    return path.read_text(errors="replace") if path.exists() else ""


def last_line(text):
    lines = [line for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else "(no output)"


def main(results):
    out = ["# noisefarm device check", "", "```", read(results / "machine.txt").rstrip(), "```",
           "", "## Devices", "", "```", read(results / "devices.txt").rstrip(), "```", "",
           "## Steps", "", "| step | exit | seconds | last line |", "|---|---|---|---|"]
    for line in read(results / "steps.txt").splitlines():
        name, status, seconds = line.split()
        tail = last_line(read(results / f"{name}.log")).replace("|", "\\|")[:160]
        out.append(f"| {name} | {status} | {seconds} | {tail} |")

    out += ["", "## Noise throughput (noisefarm bench; Msamples/s, device time)", ""]
    for bench in sorted(results.glob("bench-*.json")):
        try:
            report = json.loads(read(bench))
        except json.JSONDecodeError:
            out.append(f"{bench.name}: not JSON (the step failed)")
            continue
        for device in report["devices"]:
            out += [f"**{device['id']}** {device['name']}", "",
                    "| pattern | Msamples/s | ms a frame | first frame s | timed |",
                    "|---|---|---|---|---|"]
            out += [f"| {p['name']} | {p['msamples_per_second']:.0f} | {p['ms_per_frame']:.3f} "
                    f"| {p['first_frame_seconds']:.3f} | {p['timed']} |"
                    for p in device["patterns"]]
            out.append("")

    out += ["## Renders (--stats)", "",
            "| render | frames | wall s | frames/s | write s | each device: frames, busy s |",
            "|---|---|---|---|---|---|"]
    for stats_file in sorted(results.glob("*.stats.json")):
        stats = json.loads(read(stats_file))
        frames = sum(device["frames"] for device in stats["devices"])
        shares = ", ".join(f"{d['id']}: {d['frames']}, {d['busy_seconds']:.2f}"
                           for d in stats["devices"])
        wall = stats["wall_seconds"]
        out.append(f"| {stats_file.name.removesuffix('.stats.json')} | {frames} | {wall:.2f} "
                   f"| {frames / wall:.2f} | {stats['write_seconds']:.2f} | {shares} |")
    print("\n".join(out))


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]))
