#!/usr/bin/env python3
"""Charts and an HTML report from the results folder of `aolab bench`.

Usage: report.py DIR, run by aolab (`aolab report DIR`), which passes the declared metrics (their
ids, meanings and which way each is better) as JSON in AOLAB_METRICS.
Reads DIR/results.csv (and DIR/sweep.json), writes DIR/charts/*.png and DIR/report.html, which
opens from disk with no server. A folder of `aolab stability` (DIR/stability.json, no results.csv)
gets its charts, DIR/charts/stability-*.png, from stability_charts.py. Needs python3-matplotlib (Debian's; `aolab` runs /usr/bin/python3).
"""
import collections
import csv
import html
import json
import math
import os
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

SHORT_NAMES = {"samples": "s", "radius": "r", "levels": "L"}
SPEED_ACCURACY_METRICS = ("rmse", "ssim")  # a chart each
TABLE_ERRORS = (("rmse", "ao"), ("rmse", "final"), ("ssim", "ao"), ("ssim", "final"), ("bias", "final"))
BUDGET_METRIC = "rmse"  # as `aolab recommend` ranks by default
LEVEL_COLUMN = re.compile(r"^(?P<pass>[^.]+)\.level_(?P<level>\d+)\.wall_ms\.median$")


def declared_metrics():
    """The metrics by id as aolab declares them (core/metrics/metric.hpp): id, meaning, better
    ("lower", "higher", "near_zero" or "neither"), min and max."""
    text = os.environ.get("AOLAB_METRICS")
    if not text:
        sys.exit(f"{sys.argv[0]}: AOLAB_METRICS is not set: aolab sets it when it runs this script")
    return {metric["id"]: metric for metric in json.loads(text)}


def as_error(metric, value):
    """The value as an error to minimise, the way the metric is better (metric_error in aolab)."""
    return {"lower": value, "higher": -value, "near_zero": abs(value)}[metric["better"]]


def number(row, column):
    try:
        value = float(row.get(column, ""))
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def pass_ms(row, name, stat="median"):
    """A pass's first figure (GPU time on a hardware renderer, see the clock column); rows from
    before the clock was chosen have wall time only."""
    column = f"{name}.primary_ms.{stat}"
    return number(row, column if column in row else f"{name}.wall_ms.{stat}")


def clock_text(row):
    if row.get("clock") == "gpu":
        return "GPU time, GL_TIME_ELAPSED"
    return "wall clock around glFinish"


def ao_ms(row):
    return pass_ms(row, row["ao_pass"])


def error(row, stat, image="final"):
    image_pass = row.get("final_ao", "") if image == "final" else row["ao_pass"]
    return number(row, f"err.{image_pass}.{stat}")


def size(row):
    return f"{row['width']}x{row['height']}"


def setting(row):
    view = f"/{row['view']}" if row["view"] else ""
    return f"{row['scene']}{view} {size(row)}"


def label(row):
    parts = []
    for change in filter(None, row["params"].split(",")):
        key, value = change.split("=", 1)
        name = key.split(".")[-1]
        parts.append(f"{SHORT_NAMES.get(name, name + '=')}{value}")
    return " ".join([row["technique"]] + parts)


def slug(text):
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-")


def finish(fig, out, title, dpi=90):
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)


def technique_colours(rows):
    techniques = list(dict.fromkeys(row["technique"] for row in rows))
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {t: cycle[i % len(cycle)] for i, t in enumerate(techniques)}


def pareto_front(points, error_of=lambda value: value):
    """Points (ms, value, row) that no other point beats in both time and error_of(value)."""
    front, best = [], None
    for ms, value, row in sorted(points, key=lambda p: (p[0], error_of(p[1]))):
        if best is None or error_of(value) < best:
            front.append((ms, value, row))
            best = error_of(value)
    return front


def better_text(metric):
    return {"lower": "lower is better", "higher": "higher is better", "near_zero": "nearer 0 is better"}[metric["better"]]


def speed_accuracy_chart(rows, colours, metrics, out, title):
    fig, axes = plt.subplots(1, len(SPEED_ACCURACY_METRICS), figsize=(13, 5.5))
    fronts = {}
    for ax, stat in zip(axes, SPEED_ACCURACY_METRICS):
        metric = metrics[stat]
        points = [(ao_ms(r), error(r, stat), r) for r in rows if ao_ms(r) is not None and error(r, stat) is not None]
        for technique, colour in colours.items():
            mine = [p for p in points if p[2]["technique"] == technique]
            if mine:
                ax.scatter([p[0] for p in mine], [p[1] for p in mine], color=colour, label=technique, s=28, zorder=3)
        front = pareto_front(points, lambda value: as_error(metric, value))
        fronts[stat] = front
        if front:
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="black", lw=1, zorder=2,
                    label="Pareto front")
            for ms, value, row in front:
                ax.annotate(label(row), (ms, value), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set_xlabel("AO pass, median ms")
        ax.set_ylabel(f"{stat} of the final AO against the reference ({better_text(metric)})")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    finish(fig, out, f"Speed against accuracy: {title}")
    return fronts


def parameter_chart(rows, colours, x_param, line_param, out):
    """AO ms against one parameter, a line per value of another, a panel per technique."""
    by_technique = collections.defaultdict(list)
    for row in rows:
        if number(row, x_param) is not None and ao_ms(row) is not None:
            by_technique[row["technique"]].append(row)
    panels = {t: rs for t, rs in by_technique.items() if len({number(r, x_param) for r in rs}) > 1}
    if not panels:
        return False
    fig, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4), squeeze=False)
    for ax, (technique, mine) in zip(axes[0], panels.items()):
        lines = collections.defaultdict(list)
        for row in mine:
            lines[number(row, line_param)].append((number(row, x_param), ao_ms(row)))
        for value, points in sorted(lines.items(), key=lambda item: (item[0] is None, item[0] or 0)):
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                    label=f"{line_param} {value:g}" if value is not None else None)
        ax.set_title(technique, color=colours[technique])
        ax.set_xlabel(x_param)
        ax.set_ylabel("AO pass, median ms")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    finish(fig, out, f"Time against {x_param}: {setting(rows[0])}")
    return True


def resolution_chart(rows, colours, out):
    series = collections.defaultdict(list)
    for row in rows:
        if ao_ms(row) is not None:
            series[(row["technique"], row["scene"], row["view"], row["params"])].append(row)
    series = {k: v for k, v in series.items() if len({size(r) for r in v}) > 1}
    if not series:
        return False
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (technique, scene, view, _), mine in series.items():
        mine.sort(key=lambda r: int(r["width"]) * int(r["height"]))
        pixels = [int(r["width"]) * int(r["height"]) / 1e6 for r in mine]
        ax.plot(pixels, [ao_ms(r) for r in mine], marker="o", color=colours[technique],
                label=f"{label(mine[0])} ({scene}/{view})")
        for x, r in zip(pixels, mine):
            ax.annotate(size(r), (x, ao_ms(r)), textcoords="offset points", xytext=(3, -10), fontsize=6)
    ax.set_xlabel("megapixels")
    ax.set_ylabel("AO pass, median ms")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    finish(fig, out, "Time against resolution")
    return True


def level_times(row):
    levels = {}
    for column in row:
        match = LEVEL_COLUMN.match(column)
        if match and match["pass"] == row["ao_pass"] and number(row, column) is not None:
            levels[int(match["level"])] = number(row, column)
    return [levels[k] for k in sorted(levels)]


def level_chart(rows, out):
    measured = [r for r in rows if level_times(r)]
    if not measured:
        return False
    measured.sort(key=lambda r: (r["params"] != "", int(r["width"]) * int(r["height"])))
    shown = measured[:6]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    width = 0.8 / len(shown)
    for i, row in enumerate(shown):
        times = level_times(row)
        ax.bar([level + i * width for level in range(len(times))], times, width, label=f"{label(row)}, {setting(row)}")
    levels = range(max(len(level_times(r)) for r in shown))
    ax.set_xticks([level + 0.4 - width / 2 for level in levels])
    ax.set_xticklabels([f"level {level}" for level in levels])
    ax.set_yscale("log")
    ax.set_ylabel("median wall ms (log)")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    finish(fig, out, "MSSAO time per level (level 0 is full resolution)")
    return True


def image_grid(folder, rows, out):
    """Per technique: the reference at its radius, the raw AO, the final AO and its error."""
    rows = sorted(rows, key=lambda r: r["technique"])
    fig, axes = plt.subplots(4, len(rows), figsize=(3.2 * len(rows), 8.4), squeeze=False)
    titles = ("reference", "AO pass", "final AO", "final - reference")
    for column, row in enumerate(rows):
        files = (row["ref.image"], f"{row['images']}.{row['ao_pass']}.png", f"{row['images']}.{row['final_ao']}.png",
                 f"{row['images']}.{row['final_ao']}.error.png")
        for line, (file, title) in enumerate(zip(files, titles)):
            ax = axes[line][column]
            ax.axis("off")
            if not (folder / file).exists():
                continue
            image = plt.imread(folder / file)
            if line == 3:
                shown = ax.imshow((image - 0.5) * 2, cmap="coolwarm", vmin=-0.5, vmax=0.5)
            else:
                shown = ax.imshow(image, cmap="gray", vmin=0, vmax=1)
            ax.set_title(f"{label(row)}\n{title}" if line == 0 else title, fontsize=8)
        if column == len(rows) - 1:
            fig.colorbar(shown, ax=axes[3][column], fraction=0.046, label="estimate - reference")
    finish(fig, out, setting(rows[0]), dpi=80)


def cell(value, digits=3):
    if value is None:
        return '<td data-v="">&ndash;</td>'
    return f'<td data-v="{value}">{value:.{digits}f}</td>'


TABLE_COLUMNS = (("technique", "params", "scene", "view", "size", "AO ms", "p10", "p90", "blur ms", "frame ms")
                 + tuple(f"{stat} ({image})" for stat, image in TABLE_ERRORS)
                 + ("% pixels AO changes", "% pixels off the reference's"))


BUDGETS_MS = (25, 50, 100, 200)


def ao_blur_ms(row):
    """The AO pass and its blur: the time `aolab recommend` and `aolab tune` hold to a budget."""
    final = row.get("final_ao", "")
    blur = number(row, final + ".wall_ms.median") if final and final != row["ao_pass"] else 0
    ao = ao_ms(row)
    return None if ao is None or blur is None else ao + blur


def budget_tables(rows, metric):
    """Per size and reference radius: the most accurate setting (by the mean final `metric` over its
    views) whose AO and blur fit each budget, as `aolab recommend` answers it."""
    stat = metric["id"]
    groups = collections.defaultdict(lambda: collections.defaultdict(list))
    for row in rows:
        ms, value = ao_blur_ms(row), error(row, stat)
        if ms is not None and value is not None:
            groups[(size(row), row["radius"])][(row["technique"], row["params"])].append((ms, value))
    sections = []
    for (size_text, radius), settings in sorted(groups.items()):
        means = [(sum(v[0] for v in views) / len(views), sum(v[1] for v in views) / len(views), technique, params)
                 for (technique, params), views in settings.items()]
        lines = []
        for budget in BUDGETS_MS:
            fitting = [m for m in means if m[0] <= budget]
            if not fitting:
                lines.append(f"<tr><td>{budget}</td><td colspan='4'>nothing fits</td></tr>")
                continue
            ms, value, technique, params = min(fitting, key=lambda m: as_error(metric, m[1]))
            lines.append(f"<tr><td>{budget}</td><td>{html.escape(technique)}</td>"
                         f"<td>{html.escape(params or 'defaults')}</td><td>{value:.4f}</td><td>{ms:.2f}</td></tr>")
        sections.append(f"<h3>{size_text}, reference R {html.escape(radius)} m</h3><table><tr><th>budget ms</th>"
                        f"<th>technique</th><th>params</th><th>final {stat}</th><th>AO + blur ms</th></tr>"
                        f"{''.join(lines)}</table>")
    return "<h2>Most accurate technique per budget</h2>" + "".join(sections)


def rows_table(rows):
    head = "".join(f"<th>{html.escape(c)}</th>" for c in TABLE_COLUMNS)
    body = []
    for row in rows:
        ao = row["ao_pass"]
        final = row.get("final_ao", "")
        texts = (row["technique"], row["params"] or "defaults", row["scene"], row["view"], size(row))
        cells = "".join(f'<td data-v="{html.escape(t)}">{html.escape(t)}</td>' for t in texts)
        cells += cell(ao_ms(row), 2) + cell(pass_ms(row, ao, "p10"), 2) + cell(pass_ms(row, ao, "p90"), 2)
        cells += cell(pass_ms(row, final) if final != ao else None, 2)
        cells += cell(number(row, "frame.wall_ms.median"), 2)
        cells += "".join(cell(error(row, stat, image), 4) for stat, image in TABLE_ERRORS)
        cells += cell(number(row, "diff.final_vs_no_ao.ignore_less_percent"), 2)
        cells += cell(number(row, "diff.final_vs_reference.ignore_less_percent"), 2)
        body.append(f"<tr>{cells}</tr>")
    return f'<table class="sortable"><thead><tr>{head}</tr></thead><tbody>{"".join(body)}</tbody></table>'


SORT_SCRIPT = """
for (const table of document.querySelectorAll('table.sortable')) {
  table.querySelectorAll('th').forEach((th, column) => th.addEventListener('click', () => {
    const body = table.tBodies[0], up = th.dataset.up !== '1';
    const key = row => row.cells[column].dataset.v, asNumber = v => v === '' ? Infinity : Number(v);
    const rows = [...body.rows].sort((a, b) => {
      const x = key(a), y = key(b);
      const order = isNaN(asNumber(x)) || isNaN(asNumber(y)) ? x.localeCompare(y) : asNumber(x) - asNumber(y);
      return up ? order : -order;
    });
    th.dataset.up = up ? '1' : '0';
    rows.forEach(row => body.appendChild(row));
  }));
}
"""

STYLE = """
body { font-family: sans-serif; margin: 2em; max-width: 1400px; }
table { border-collapse: collapse; font-size: 12px; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
th { background: #eee; cursor: pointer; position: sticky; top: 0; }
td:nth-child(-n+5) { text-align: left; }
img { max-width: 100%; border: 1px solid #ddd; margin: 0.5em 0; }
"""


def front_list(fronts):
    items = []
    for name, front in fronts.items():
        members = ", ".join(f"{html.escape(label(r))} ({ms:.2f} ms, {value:.4f})" for ms, value, r in front)
        items.append(f"<li>Pareto front by {name}: {members}</li>")
    return "<ul>" + "".join(items) + "</ul>"


def main():
    folder = pathlib.Path(sys.argv[1])
    metrics = declared_metrics()
    if (folder / "stability.json").exists() and not (folder / "results.csv").exists():
        import stability_charts
        stability_charts.stability_report(folder, metrics)
        return
    with open(folder / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    sweep = json.loads((folder / "sweep.json").read_text()) if (folder / "sweep.json").exists() else {}
    charts = folder / "charts"
    charts.mkdir(exist_ok=True)
    colours = technique_colours(rows)
    by_setting = collections.defaultdict(list)
    for row in rows:
        by_setting[setting(row)].append(row)
    settings = sorted(by_setting, key=lambda s: -len(by_setting[s]))
    # Errors are comparable only against one reference: a front per setting and reference radius.
    by_reference = collections.defaultdict(list)
    for row in rows:
        by_reference[f"{setting(row)}, reference R {row['radius']} m"].append(row)

    sections = []
    for name in sorted(by_reference, key=lambda s: -len(by_reference[s])):
        if len(by_reference[name]) < 2:
            continue
        chart = f"charts/speed-accuracy-{slug(name)}.png"
        fronts = speed_accuracy_chart(by_reference[name], colours, metrics, folder / chart, name)
        sections.append(f"<h3>{html.escape(name)}</h3><img src='{chart}'>{front_list(fronts)}")
    speed = "<h2>Speed against accuracy</h2>" + "".join(sections)

    busiest = by_setting[settings[0]] if settings else []
    parameters = []
    for x_param, line_param in (("samples", "radius"), ("radius", "samples")):
        chart = f"charts/time-vs-{x_param}.png"
        if busiest and parameter_chart(busiest, colours, x_param, line_param, folder / chart):
            parameters.append(f"<img src='{chart}'>")
    if resolution_chart(rows, colours, folder / "charts/time-vs-resolution.png"):
        parameters.append("<img src='charts/time-vs-resolution.png'>")
    if level_chart(rows, folder / "charts/mssao-levels.png"):
        parameters.append("<img src='charts/mssao-levels.png'>")
    import stability_charts
    if stability_charts.flicker_time_chart(rows, folder / "charts/flicker-vs-time.png"):
        parameters.append("<img src='charts/flicker-vs-time.png'>")
    timing = "<h2>Time against parameters</h2>" + "".join(parameters)

    image_sets = collections.defaultdict(list)
    for row in rows:
        if row.get("images"):
            image_sets[row["images"].rsplit("/", 1)[0]].append(row)
    grids = []
    for image_set, members in sorted(image_sets.items()):
        chart = f"charts/images-{slug(image_set.split('/')[-1])}.png"
        image_grid(folder, members, folder / chart)
        grids.append(f"<img src='{chart}'>")
    images = "<h2>Images</h2>" + "".join(grids)

    first = rows[0] if rows else {}
    meta = (f"<p>{len(rows)} rows of {sweep.get('combinations', '?')} combinations (shard {sweep.get('shard', '?')}), "
            f"sweep hash {html.escape(sweep.get('hash', '?'))}.<br>Renderer {html.escape(first.get('renderer', '?'))}; "
            f"{html.escape(first.get('cpu', '?'))}, {first.get('cores', '?')} cores, host "
            f"{html.escape(first.get('host', '?'))}; git {html.escape(first.get('git', '?'))}.<br>"
            f"Times are medians of the measured frames ({html.escape(clock_text(first))}); accuracy compares the "
            "technique's raw output (AO) and the blurred output (final) with ray-traced AO at the same radius, "
            "over geometry pixels. The percent of pixels different (ignoring less, as the study's Resemble.js) "
            "compares the final image with the image without AO, and with the image darkened by the reference. "
            "Click a column to sort.</p>")
    title = html.escape(sweep.get("name", folder.name))
    page = (f"<!doctype html><html><head><meta charset='utf-8'><title>aolab bench: {title}</title>"
            f"<style>{STYLE}</style></head><body><h1>aolab bench: {title}</h1>{meta}{budget_tables(rows, metrics[BUDGET_METRIC])}{speed}"
            f"{timing}{images}"
            f"<h2>Every row</h2>{rows_table(rows)}<script>{SORT_SCRIPT}</script></body></html>")
    (folder / "report.html").write_text(page)


if __name__ == "__main__":
    main()
