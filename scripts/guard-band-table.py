#!/usr/bin/env python3
"""Cost and benefit of the guard band, as docs/guard-band.md quotes them: for each technique's
config on a scene view, the final AO's error against the ray-traced reference (all geometry and
the border band) and the frame time, at each guard band. Prints a Markdown table.

Usage: guard-band-table.py AOLAB OUT [--size WxH] [--scene S] [--view V] [--bands 0,0.05,0.1,0.2]
                           [--frames N] [--rounds N] [--set KEY=VALUE]... TECHNIQUE...
e.g.   guard-band-table.py build/aolab out/guard-band alchemy sao ue4 mssao gtao hbao ssao
       guard-band-table.py build/aolab out/guard-band configs/bench/study/sao.yaml

A TECHNIQUE is a name (configs/NAME.yaml) or a config file (named by its stem); --set applies to
every run and to the reference.

The reference (once per technique, for its radius; cached) and the error runs are niced. The timed
runs hold /tmp/aolab-measure.lock, one technique at a time, and alternate the bands in rounds so
that a slow spell of the machine falls on every band alike; a band's time is the median of its
rounds' frame medians.
"""
import argparse
import fcntl
import json
import pathlib
import statistics
import subprocess

LOCK = "/tmp/aolab-measure.lock"


def aolab(args, command, *extra, niced=True):
    prefix = ["nice", "-n", "19"] if niced else []
    overrides = [word for change in args.set for word in ("--set", change)]
    subprocess.run([*prefix, args.aolab, *command, "--size", args.size, "--scene", args.scene, "--view", args.view,
                    *overrides, *extra], check=True, capture_output=True, text=True)


def config(technique):
    if technique.endswith(".yaml"):
        return technique
    return str(pathlib.Path(__file__).resolve().parent.parent / "configs" / f"{technique}.yaml")


def name(technique):
    return pathlib.Path(technique).stem


def band_error(args, technique, band, reference):
    out = args.out / name(technique) / f"band-{band}"
    aolab(args, ["run", config(technique)], "--frames", "1", "--warmup", "0", "--dump",
          "--set", f"output.guard_band={band}", "--out", str(out))
    compared = subprocess.run([args.aolab, "compare", str(reference), str(out / "blur.ao.pfm"), "--json"],
                              check=True, capture_output=True, text=True)
    errors = json.loads(compared.stdout)["ao"]
    return errors["all"]["rmse"], errors["border"]["rmse"], errors["border"]["bias"], errors["border"]["fitted_rmse"]


def frame_times(args, technique):
    """{band: (median frame ms, rendered size)}, timed under the measurement lock."""
    samples = {band: [] for band in args.bands}
    sizes = {}
    with open(LOCK, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        for _ in range(args.rounds):
            for band in args.bands:
                out = args.out / name(technique) / f"time-{band}"
                aolab(args, ["run", config(technique)], "--frames", str(args.frames), "--warmup", "2",
                      "--set", f"output.guard_band={band}", "--out", str(out), niced=False)
                timings = json.loads((out / "timings.json").read_text())
                samples[band].append(timings["frame_wall_ms_median"])
                sizes[band] = f"{timings['rendered_width']}x{timings['rendered_height']}"
                args.renderer = timings["renderer"]
    return {band: (statistics.median(samples[band]), sizes[band]) for band in args.bands}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("aolab")
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("techniques", nargs="+")
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--scene", default="forge")
    parser.add_argument("--view", default="front")
    parser.add_argument("--bands", default="0,0.05,0.1,0.2", type=lambda text: text.split(","))
    parser.add_argument("--frames", default=5, type=int)
    parser.add_argument("--rounds", default=2, type=int)
    parser.add_argument("--set", default=[], action="append", metavar="KEY=VALUE")
    args = parser.parse_args()
    args.renderer = ""
    rows = []
    for technique in args.techniques:
        reference_dir = args.out / name(technique) / "reference"
        aolab(args, ["reference", config(technique)], "--out", str(reference_dir))
        errors = {band: band_error(args, technique, band, reference_dir / "reference.pfm") for band in args.bands}
        times = frame_times(args, technique)
        border_0, frame_0 = errors[args.bands[0]][1], times[args.bands[0]][0]
        for band in args.bands:
            (rmse, border, bias, fitted), (frame, size) = errors[band], times[band]
            rows.append(f"| {name(technique)} | {band} | {size} | {rmse:.3f} | {border:.3f} | "
                        f"{100 * (border / border_0 - 1):+.1f} % | {bias:+.3f} | {fitted:.3f} | {frame:.1f} | "
                        f"{frame / frame_0:.2f} |")
    print(f"{args.scene}/{args.view} at {args.size}, renderer: {args.renderer}\n")
    print("| technique | guard band | rendered | RMSE all | RMSE border | border vs 0 | border bias | border fitted RMSE "
          "| frame ms | frame vs 0 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
