#!/usr/bin/env python3
"""Measures how the G-buffer and the reference grow with triangles, as docs/results.md's "How do
the G-buffer and the reference grow with triangles?" quotes them: for each count, generates the
tori field (`aolab scenes --generate`), then under /usr/bin/time -v
  - loads and uploads it and renders one 64x36 frame (the load time: its wall time, which is
    load, upload and a fixed start-up; the smallest scene's figure is mostly that start-up),
  - renders alchemy.yaml at 1280x720 and 1920x1080 (3 frames after 1 warm-up): the G-buffer's median,
  - traces the reference at 1280x720, 16 rays, uncached: its BVH build and rays/s after it,
and prints a Markdown table with the peak resident memory of each. Slow on a software renderer:
the 4 M scene takes minutes.

Usage: scene-scale.py AOLAB FOLDER [TRIANGLES ...]   (default 10000 100000 1000000 4000000)
"""
import json
import pathlib
import re
import subprocess
import sys
import time

CAMERA = ["--set", "camera.eye=[0,6,9]", "--set", "camera.target=[0,0,0]"]
CONFIG = "configs/alchemy.yaml"


def timed(command):
    """Runs `command` under /usr/bin/time -v: (wall seconds, peak resident GiB, stderr)."""
    start = time.monotonic()
    result = subprocess.run(["/usr/bin/time", "-v", *command], capture_output=True, text=True)
    seconds = time.monotonic() - start
    if result.returncode != 0:
        sys.exit(f"scene-scale: {' '.join(command)} failed:\n{result.stderr}")
    peak_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", result.stderr).group(1))
    return seconds, peak_kib / 2**20, result.stderr


def gbuffer_ms(aolab, glb, size, out):
    _, peak, _ = timed([aolab, "run", CONFIG, "--scene", str(glb), *CAMERA, "--size", size, "--frames", "3",
                        "--warmup", "1", "--out", str(out)])
    timing = json.loads((out / "timings.json").read_text())
    gbuffer = next(p for p in timing["passes"] if p["name"] == "gbuffer")
    return gbuffer.get("primary_ms_median", gbuffer["wall_ms_median"]), peak


def main():
    aolab, folder = sys.argv[1], pathlib.Path(sys.argv[2])
    counts = [int(n) for n in sys.argv[3:]] or [10000, 100000, 1000000, 4000000]
    folder.mkdir(parents=True, exist_ok=True)
    print("| triangles | load + upload s | peak GiB | G-buffer 1280x720 ms | G-buffer 1920x1080 ms | peak GiB |"
          " BVH build s | M rays/s | peak GiB |")
    print("|---|---|---|---|---|---|---|---|---|")
    for count in counts:
        glb = folder / f"tori-{count}.glb"
        generated = subprocess.run([aolab, "scenes", "--generate", str(count), str(glb)], check=True,
                                   capture_output=True, text=True).stdout
        triangles = int(re.search(r": (\d+) triangles", generated).group(1))
        load_s, load_peak, _ = timed([aolab, "run", CONFIG, "--scene", str(glb), *CAMERA, "--size", "64x36",
                                      "--frames", "1", "--warmup", "0", "--out", str(folder / "load")])
        small_ms, _ = gbuffer_ms(aolab, glb, "1280x720", folder / "720p")
        large_ms, run_peak = gbuffer_ms(aolab, glb, "1920x1080", folder / "1080p")
        _, trace_peak, summary = timed([aolab, "reference", CONFIG, "--scene", str(glb), *CAMERA, "--size", "1280x720",
                                        "--rays", "16", "--no-cache", "--out", str(folder / "reference")])
        build = re.search(r"\(BVH build ([\d.]+) s\), ([\d.]+) M rays/s", summary)
        print(f"| {triangles} | {load_s:.2f} | {load_peak:.2f} | {small_ms:.1f} | {large_ms:.1f} | {run_peak:.2f} |"
              f" {build.group(1)} | {build.group(2)} | {trace_peak:.2f} |", flush=True)


if __name__ == "__main__":
    main()
