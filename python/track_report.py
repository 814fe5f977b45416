#!/usr/bin/python3
"""Plots and a Markdown summary for `wmrnav bench-track` (every controller on the same smoothed
paths): success rate, RMS / max cross-track error and time to goal per controller, and each
path with the executed trajectories.

    /usr/bin/python3 python/track_report.py X.tracking.csv X.tracking.json OUTDIR
"""
import csv
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_report import PALETTE, draw_scene  # noqa: E402


def num(x):
    try:
        v = float(x)
    except ValueError:
        return float("nan")
    return v


def med(v):
    v = [x for x in v if not math.isnan(x)]
    return statistics.median(v) if v else float("nan")


def fmt(v):
    return "–" if math.isnan(v) else ("%.3g" % v)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    csv_path, json_path, out = argv
    os.makedirs(out, exist_ok=True)
    with open(csv_path) as fh:
        rows = list(csv.DictReader(fh))
    with open(json_path) as fh:
        traces = json.load(fh)
    ctrls = []
    for r in rows:
        if r["controller"] not in ctrls:
            ctrls.append(r["controller"])
    cmap = {c: PALETTE[i % len(PALETTE)] for i, c in enumerate(ctrls)}
    short = {c: c.replace("wmrnav::", "") for c in ctrls}
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])

    md = ["# Path tracking benchmark\n\nPaths planned once per query by `%s`; every controller "
          "tracks the same path (%d rows in `%s`). Success = goal reached within tolerance, no "
          "collision of the footprint, no time-out. Medians over successful runs except success.\n"
          % (traces.get("path_planner", "?"), len(rows), os.path.basename(csv_path)),
          "\n| scene | controller | runs | success % | median time to goal [s] | "
          "median RMS cross-track [m] | median max cross-track [m] |\n"
          "|---|---|---:|---:|---:|---:|---:|\n"]
    for s in scenes:
        for c in ctrls:
            rr = [r for r in rows if r["scene"] == s and r["controller"] == c]
            ok = [r for r in rr if r["success"] == "1"]
            if not rr:
                continue
            md.append("| %s | %s | %d | %.0f | %s | %s | %s |\n" % (
                s, short[c], len(rr), 100.0 * len(ok) / len(rr),
                fmt(med([num(r["time_to_goal"]) for r in ok])),
                fmt(med([num(r["rms_cross_track"]) for r in ok])),
                fmt(med([num(r["max_cross_track"]) for r in ok]))))

    fig, axes = plt.subplots(1, 4, figsize=(18, 4.5))
    keys = [("success", "success rate", "%"), ("rms_cross_track", "RMS cross-track error", "m"),
            ("max_cross_track", "max cross-track error", "m"),
            ("time_to_goal", "time to goal", "s")]
    width = 0.8 / max(1, len(ctrls))
    for ax, (k, title, unit) in zip(axes, keys):
        for ci, c in enumerate(ctrls):
            for si, s in enumerate(scenes):
                rr = [r for r in rows if r["scene"] == s and r["controller"] == c]
                x = si + (ci - (len(ctrls) - 1) / 2) * width
                if k == "success":
                    v = 100.0 * sum(r["success"] == "1" for r in rr) / max(1, len(rr))
                    ax.bar(x, v, width * 0.9, color=cmap[c], label=short[c] if si == 0 else None)
                else:
                    vals = [num(r[k]) for r in rr if r["success"] == "1" and not math.isnan(num(r[k]))]
                    if vals:
                        bp = ax.boxplot([vals], positions=[x], widths=width * 0.8,
                                        patch_artist=True, medianprops={"color": "black"})
                        bp["boxes"][0].set_facecolor(cmap[c])
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(scenes, rotation=25, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(scenes) - 0.4)
        ax.set_title(title, fontsize=10)
        ax.set_ylabel(unit)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylim(0, 125)
    axes[0].legend(fontsize=8, loc="upper center", ncol=len(ctrls), framealpha=0.9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tracking_metrics.png"), dpi=90)
    plt.close(fig)
    md.append("\n![tracking metrics](tracking_metrics.png)\n")

    for e in traces["experiments"]:
        scene = traces["scenes"][e["scene"]]
        fig, ax = plt.subplots(figsize=(8, 6))
        ref = {"scene": e["scene"], "query": e["query"], "start": e["start"], "goal": e["goal"],
               "planners": {"reference": {"path": e["reference"], "length": 0.0, "exact": True}}}
        draw_scene(ax, scene, ref, [], {})
        ax.plot([p[0] for p in e["reference"]], [p[1] for p in e["reference"]], color="#999999",
                lw=3.0, alpha=0.7, label="reference (%s)" % traces.get("path_planner", ""))
        for c, t in e["traces"].items():
            pts = t["trace"]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=cmap.get(c, "black"), lw=1.3,
                    label="%s%s" % (short.get(c, c), "" if t["success"] else " (failed)"))
        ax.legend(fontsize=8, loc="best")
        name = "tracking_%s_%s.png" % (e["scene"], e["query"].replace(" ", "_"))
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=90)
        plt.close(fig)
        md.append("\n![%s %s](%s)\n" % (e["scene"], e["query"], name))
    with open(os.path.join(out, "tracking.md"), "w") as fh:
        fh.write("".join(md))
    print("track_report: wrote %s" % os.path.join(out, "tracking.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
