#!/usr/bin/env python3
"""The chart of an `aolab tune` search, in the manner of report.py.

Usage: tune_chart.py DIR, run by aolab, which passes the declared metrics in AOLAB_METRICS (report.py).
Reads DIR/evaluations.csv, writes DIR/search.png: the error of every evaluation in order with the
best so far, and the error against the AO time of every evaluated point with their Pareto front.
"""
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from report import declared_metrics, finish, number, pareto_front, plt  # noqa: E402  (beside this script)

# The error column is the metric as an error to minimise (metric_error in aolab).
ERROR_OF = {"lower": "{id}", "higher": "{max:g} - {id}", "near_zero": "|{id}|"}


def main():
    folder = pathlib.Path(sys.argv[1])
    with open(folder / "evaluations.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if number(r, "error") is not None and number(r, "ao_ms") is not None]
    if not rows:
        return
    metric = declared_metrics()[rows[0]["metric"]]
    error_name = ERROR_OF[metric["better"]].format(**metric)
    errors = [number(r, "error") for r in rows]
    best = [min(errors[: i + 1]) for i in range(len(errors))]
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    axes[0].scatter(range(1, len(errors) + 1), errors, s=12, color="tab:blue", label="evaluation")
    axes[0].plot(range(1, len(best) + 1), best, color="black", lw=1, label="best so far")
    axes[0].set_xlabel("evaluation")
    axes[0].set_ylabel(f"{error_name}, mean over the views (lower is better)")
    points = [(number(r, "ao_ms"), number(r, "error"), r) for r in rows]
    axes[1].scatter([p[0] for p in points], [p[1] for p in points], s=12, color="tab:blue", label="evaluation")
    front = pareto_front(points)
    axes[1].step([p[0] for p in front], [p[1] for p in front], where="post", color="black", lw=1, label="Pareto front")
    axes[1].set_xlabel("AO passes, median wall ms")
    axes[1].set_ylabel(f"{error_name} (lower is better)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    finish(fig, folder / "search.png", f"aolab tune: {rows[0]['technique']} over {rows[0]['views']}, "
           f"reference R {rows[0]['radius']} m, {rows[0]['width']}x{rows[0]['height']}")


if __name__ == "__main__":
    main()
