"""Charts of `aolab stability` (DIR/stability.json) and the flicker axis of a bench's rows.

report.py calls these: stability_report(DIR) when DIR holds stability.json, flicker_time_chart for
bench rows that carry stability columns.
"""
import json

import matplotlib.pyplot as plt

from report import ao_ms, finish, number, slug, technique_colours

SEQUENCES = ("jitter", "orbit")


def value(numbers, key):
    found = numbers.get(key)
    return found if isinstance(found, (int, float)) else float("nan")


def flicker_chart(techniques, out):
    names = [t["plugin"] for t in techniques]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.4
    for ax, key, ylabel in ((axes[0], "ratio", "flicker / reference flicker (1 = as steady as the truth)"),
                            (axes[1], "calm_flicker", "flicker where the reference is steady")):
        for i, sequence in enumerate(SEQUENCES):
            ax.bar([x + i * width for x in range(len(names))], [value(t[sequence], key) for t in techniques], width,
                   label=sequence)
        ax.set_xticks([x + width / 2 for x in range(len(names))])
        ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=8)
    axes[0].axhline(1, color="black", lw=0.8)
    finish(fig, out, "Flicker under sub-pixel jitter and a small orbit")


def radius_chart(techniques, metrics, out):
    """The radius case's errors, each labelled by its metric's declared meaning."""
    shown = [metrics["bias"], metrics["rmse"]]
    fig, axes = plt.subplots(1, len(shown), figsize=(12, 4.5))
    for technique in techniques:
        runs = technique["cases"].get("radius", {})
        radii = sorted(runs, key=float)
        for ax, metric in zip(axes, shown):
            ax.plot([float(r) for r in radii], [value(runs[r], metric["id"]) for r in radii], marker="o",
                    label=technique["plugin"])
    for ax, metric in zip(axes, shown):
        ax.set_xscale("log")
        ax.set_xlabel("AO radius and reference radius, m")
        ax.set_ylabel(f"{metric['id']}: {metric['meaning']}", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].axhline(0, color="black", lw=0.8)
    finish(fig, out, "Error against radius, forge/front")


def worst_frames_chart(folder, techniques, name, out):
    """A row per technique: its AO (the worst frame) beside the reference."""
    fig, axes = plt.subplots(len(techniques), 2, figsize=(6.4, 1.9 * len(techniques)), squeeze=False,
                             facecolor="#c8d4e0")  # white AO stays visible; the reference's sky is black
    for line, technique in enumerate(techniques):
        stem = technique["config"].rsplit("/", 1)[-1].rsplit(".", 1)[0]
        for column, suffix in enumerate((".png", ".reference.png")):
            ax = axes[line][column]
            ax.axis("off")
            file = folder / "images" / stem / f"{name}{suffix}"
            if file.exists():
                ax.imshow(plt.imread(file), cmap="gray", vmin=0, vmax=1)
            ax.set_title(f"{technique['plugin']}" if column == 0 else "reference", fontsize=8)
    finish(fig, out, name, dpi=80)


def image_names(technique):
    names = list(SEQUENCES)
    for case, runs in technique["cases"].items():
        names += [f"{case}-{run}" for run in runs]
    return names


def stability_report(folder, metrics):
    techniques = json.loads((folder / "stability.json").read_text())["techniques"]
    charts = folder / "charts"
    charts.mkdir(exist_ok=True)
    flicker_chart(techniques, charts / "stability-flicker.png")
    radius_chart(techniques, metrics, charts / "stability-radius.png")
    for name in image_names(techniques[0]) if techniques else []:
        worst_frames_chart(folder, techniques, name, charts / f"stability-{slug(name)}.png")


def flicker_time_chart(rows, out):
    """The bench's stability axis: AO time against the jitter and orbit flicker ratios."""
    measured = [r for r in rows if ao_ms(r) is not None and any(
        number(r, f"stability.{s}.ratio") is not None for s in SEQUENCES)]
    if not measured:
        return False
    colours = technique_colours(measured)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, sequence in zip(axes, SEQUENCES):
        for row in measured:
            ratio = number(row, f"stability.{sequence}.ratio")
            if ratio is not None:
                ax.scatter(ao_ms(row), ratio, color=colours[row["technique"]], s=28)
                ax.annotate(row["technique"], (ao_ms(row), ratio), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.axhline(1, color="black", lw=0.8)
        ax.set_xlabel("AO pass, median wall ms")
        ax.set_ylabel(f"{sequence} flicker / reference flicker (lower is steadier)")
        ax.grid(alpha=0.3)
    finish(fig, out, "Flicker against time")
    return True
