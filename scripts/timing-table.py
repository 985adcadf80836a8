#!/usr/bin/env python3
"""Runs `aolab run` for each (label, config, extra arguments) and prints a Markdown table of the
per-pass median milliseconds, as docs/results.md quotes them: GL_TIME_ELAPSED on a hardware
renderer, wall clock on a software one (the clock line says which).

Usage: timing-table.py AOLAB LABEL=CONFIG[@ARG,ARG...] ...
e.g.   timing-table.py build/aolab "alchemy 1080p=configs/alchemy.yaml@--size,1920x1080"
"""
import json
import pathlib
import subprocess
import sys
import tempfile


def measure(aolab, config, extra):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([aolab, "run", config, "--out", out, *extra], check=True, capture_output=True, text=True)
        return json.loads((pathlib.Path(out) / "timings.json").read_text())


def pass_ms(timing):
    """The pass's first figure; files from before the clock was chosen have wall time only."""
    value = timing.get("primary_ms_median", timing["wall_ms_median"])
    return float("nan") if value is None else value


def main():
    aolab, runs = sys.argv[1], sys.argv[2:]
    rows, renderer, clocks = [], "", set()
    for run in runs:
        label, spec = run.split("=", 1)
        config, _, extra = spec.partition("@")
        timings = measure(aolab, config, [a for a in extra.split(",") if a])
        renderer = timings["renderer"]
        clocks.add(timings.get("clock", "wall"))
        passes = " / ".join(f"{p['name']} {pass_ms(p):.1f}" for p in timings["passes"])
        rows.append(f"| {label} | {timings['width']}x{timings['height']} | {passes} | {timings['frame_wall_ms_median']:.1f} |")
        print(f"measured {label}", file=sys.stderr)
    clock = " and ".join(sorted(clocks))
    print(f"Renderer: {renderer}\nClock: {clock} (gpu: GL_TIME_ELAPSED; wall: around glFinish)\n")
    print(f"| run | size | per-pass median {clock} ms | frame wall ms |\n|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
