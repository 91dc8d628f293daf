"""The sweep's table and summary: CSV, Markdown and PNG plots (matplotlib, no display)."""

import csv
import io
import json
import os
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

from . import common  # noqa: E402


def flatten(row, prefix=""):
    """Nested objects as dotted columns (world.friction); lists as JSON text."""
    flat = {}
    for key, value in row.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(flatten(value, name + "."))
        elif isinstance(value, list):
            flat[name] = json.dumps(value)
        else:
            flat[name] = value
    return flat


def write_csv(path, rows):
    """Every row's every field; columns in order of first appearance."""
    flat_rows = [flatten(row) for row in rows]
    columns = list(dict.fromkeys(k for row in flat_rows for k in row))
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(flat_rows)
    common.write_whole(path, text.getvalue())


def _label(row):
    parts = [row.get("track") if row["mode"] == "marathon" else row.get("name")]
    for key in ("params", "library"):
        if row.get(key):
            parts.append(os.path.basename(row[key]))
    if row.get("args"):
        parts.append(row["args"])
    return " ".join(parts)


def _groups(rows):
    groups = {}
    for row in rows:
        groups.setdefault(_label(row), []).append(row)
    return groups


def _spread(values, digits):
    if not values:
        return "-"
    fmt = f"{{:.{digits}f}}"
    return (f"{fmt.format(statistics.mean(values))} ({fmt.format(statistics.median(values))}; "
            f"{fmt.format(min(values))}-{fmt.format(max(values))})")


def _marathon_table(groups):
    lines = ["| runs | tasks failed | finished | time_s of finished: mean (median; min-max) "
             "| speed m/s | max_deviation_m: mean (median; min-max) | falls (runs with one) "
             "| left track |",
             "|---|---|---|---|---|---|---|---|"]
    heads = []
    for label, rows in groups.items():
        ok = [r for r in rows if r["status"] == "ok"]
        done = [r for r in ok if r.get("finished")]
        speeds = [r["distance_m"] / r["time_s"] for r in done if r.get("time_s")]
        falls = [r.get("falls", 0) for r in ok]
        heads.append(label)
        lines.append(
            f"| {len(rows)} | {len(rows) - len(ok)} | {len(done)} of {len(ok)} "
            f"({100.0 * len(done) / len(ok) if ok else 0:.0f} %) "
            f"| {_spread([r['time_s'] for r in done], 1)} | {_spread(speeds, 3)} "
            f"| {_spread([r['max_deviation_m'] for r in ok if 'max_deviation_m' in r], 3)} "
            f"| {sum(falls)} ({sum(1 for f in falls if f)}) "
            f"| {sum(1 for r in ok if r.get('left_track'))} |")
    return heads, lines


def _motion_table(groups):
    lines = ["| runs | tasks failed | fell | speed m/s (dx / duration_s): mean (median; min-max) "
             "| energy: mean (median; min-max) | max_torque_ratio: max |",
             "|---|---|---|---|---|---|"]
    heads = []
    for label, rows in groups.items():
        ok = [r for r in rows if r["status"] == "ok"]
        speeds = [r["dx"] / r["duration_s"] for r in ok if r.get("duration_s")]
        torque = [r["max_torque_ratio"] for r in ok if "max_torque_ratio" in r]
        heads.append(label)
        lines.append(f"| {len(rows)} | {len(rows) - len(ok)} "
                     f"| {sum(1 for r in ok if r.get('fell'))} of {len(ok)} "
                     f"| {_spread(speeds, 3)} | {_spread([r['energy'] for r in ok], 2)} "
                     f"| {max(torque) if torque else float('nan'):.2f} |")
    return heads, lines


def _with_labels(heads, lines):
    """The table with a first column naming each group."""
    out = ["| group " + lines[0], "|---" + lines[1]]
    out += [f"| {head} " + line for head, line in zip(heads, lines[2:])]
    return out


def _plot(path, groups, panels):
    """One box plot per panel (title, values of a row or None), a box per group."""
    fig, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4), squeeze=False)
    labels = list(groups)
    for ax, (title, value) in zip(axes[0], panels):
        data = [[float(v) for v in (value(r) for r in groups[g] if r["status"] == "ok")
                 if v is not None]
                for g in labels]
        ax.boxplot([d if d else [float("nan")] for d in data], labels=labels, vert=True)
        for i, d in enumerate(data, start=1):
            ax.plot([i] * len(d), d, ".", alpha=0.5)
        ax.set_title(title)
        ax.tick_params(axis="x", labelrotation=20)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_sweep_summary(out_dir, rows):
    """OUT/summary.md and OUT/summary.png (a sweep is of one mode); returns their paths."""
    md = os.path.join(out_dir, "summary.md")
    png = os.path.join(out_dir, "summary.png")
    lines = [f"# Sweep: {len(rows)} runs", "",
             "Written by stride-sweep from results.jsonl (docs/sweeps.md).", ""]
    for mode in ("marathon", "motion"):
        mode_rows = [r for r in rows if r.get("mode") == mode]
        if not mode_rows:
            continue
        groups = _groups(mode_rows)
        table = _marathon_table if mode == "marathon" else _motion_table
        lines += [f"## {mode}", ""] + _with_labels(*table(groups)) + [""]
        if mode == "marathon":
            panels = [("time_s (finished)", lambda r: r["time_s"] if r.get("finished") else None),
                      ("max_deviation_m", lambda r: r.get("max_deviation_m")),
                      ("falls", lambda r: r.get("falls"))]
        else:
            panels = [("speed m/s", lambda r: r["dx"] / r["duration_s"]
                       if r.get("duration_s") else None),
                      ("energy", lambda r: r.get("energy")),
                      ("max_torque_ratio", lambda r: r.get("max_torque_ratio"))]
        _plot(png, groups, panels)
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        lines += ["## Failed runs", ""] + [f"- `{r['run']}`: {r['error']}" for r in failed] + [""]
    common.write_whole(md, "\n".join(lines))
    return {"summary_md": md, "summary_png": png if rows else None}
