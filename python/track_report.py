#!/usr/bin/python3
"""Plots, a Markdown summary and a self-contained HTML page for `wmrnav bench-track` (every
controller on the same smoothed paths): per scene and controller the runs, successes, the reason
of every failure, and median [first quartile, third quartile] of time to goal, RMS and max
cross-track error and final position error; box plots per scene (9 pt, column width); each path
with the executed trajectories.

    /usr/bin/python3 python/track_report.py X.tracking.csv X.tracking.json OUTDIR

A run succeeds when the goal is reached within tolerance, without collision and before the
time-out. Failure reasons (CSV column `failure`): collision, left bounds, time-out, final error
(the controller stopped off the goal by more than the tolerance: see final_position_error).
Writes OUTDIR/tracking.md, OUTDIR/tracking.html and the PNGs.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_report import (PALETTE, PAPER_RC, COLUMN_IN, WIDE_IN, Page, draw_scene,  # noqa: E402
                          fmt_q, use_matplotlib)


def failure(r):
    """The CSV's failure column; derived from the flags for CSVs written before it existed."""
    if "failure" in r and r["failure"] is not None:
        return r["failure"]
    if r["success"] == "1":
        return ""
    if r.get("collided") == "1":
        return "collision"
    if r.get("timed_out") == "1":
        return "time-out"
    return "final error"


def reasons(rr):
    counts = {}
    for r in rr:
        f = failure(r)
        if f:
            counts[f] = counts.get(f, 0) + 1
    return ", ".join("%s ×%d" % (k, counts[k]) for k in sorted(counts)) or "–"


def num(x):
    try:
        v = float(x)
    except ValueError:
        return float("nan")
    return v


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="X.tracking.csv of `wmrnav bench-track`")
    ap.add_argument("traces", help="X.tracking.json of `wmrnav bench-track`")
    ap.add_argument("outdir", help="folder for tracking.md, tracking.html and the PNGs")
    a = ap.parse_args(argv)
    out = a.outdir
    os.makedirs(out, exist_ok=True)
    with open(a.csv) as fh:
        rows = list(csv.DictReader(fh))
    with open(a.traces) as fh:
        traces = json.load(fh)
    if not rows:
        print("track_report: %s holds no runs" % a.csv, file=sys.stderr)
        return 2
    plt = use_matplotlib()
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

    page = Page(out, "Path tracking benchmark")
    page.para("Paths planned once per query by %s; every controller tracks the same path (%d "
              "runs in %s). Success = goal reached within tolerance, no footprint collision, no "
              "time-out. Cells read median [first quartile, third quartile] over successful "
              "runs; final position error over all runs."
              % (traces.get("path_planner", "?"), len(rows), os.path.basename(a.csv)))
    head = ["scene", "controller", "runs", "success", "failures (reason ×count)",
            "time to goal [s]", "RMS cross-track [m]", "max cross-track [m]",
            "final position error [m]"]
    table = []
    for s in scenes:
        for c in ctrls:
            rr = [r for r in rows if r["scene"] == s and r["controller"] == c]
            ok = [r for r in rr if r["success"] == "1"]
            if not rr:
                continue

            def vals(key, pool):
                return [v for v in (num(r[key]) for r in pool) if not math.isnan(v)]

            table.append([s, short[c], str(len(rr)),
                          "%d (%.0f %%)" % (len(ok), 100.0 * len(ok) / len(rr)), reasons(rr),
                          fmt_q(vals("time_to_goal", ok)), fmt_q(vals("rms_cross_track", ok)),
                          fmt_q(vals("max_cross_track", ok)),
                          fmt_q(vals("final_position_error", rr))])
    page.table(head, table)

    keys = [("success", "success rate", "%"), ("rms_cross_track", "RMS cross-track error", "m"),
            ("max_cross_track", "max cross-track error", "m"),
            ("time_to_goal", "time to goal", "s")]
    width = 0.8 / max(1, len(ctrls))
    for k, title, unit in keys:
        with plt.rc_context(PAPER_RC):
            fig, ax = plt.subplots(figsize=(COLUMN_IN if len(scenes) * len(ctrls) <= 10
                                            else WIDE_IN, 2.6))
            for ci, c in enumerate(ctrls):
                for si, s in enumerate(scenes):
                    rr = [r for r in rows if r["scene"] == s and r["controller"] == c]
                    x = si + (ci - (len(ctrls) - 1) / 2) * width
                    if k == "success":
                        v = 100.0 * sum(r["success"] == "1" for r in rr) / max(1, len(rr))
                        ax.bar(x, v, width * 0.9, color=cmap[c],
                               label=short[c] if si == 0 else None)
                    else:
                        v = [num(r[k]) for r in rr
                             if r["success"] == "1" and not math.isnan(num(r[k]))]
                        if v:
                            bp = ax.boxplot([v], positions=[x], widths=width * 0.8,
                                            patch_artist=True, manage_ticks=False,
                                            medianprops={"color": "black"},
                                            flierprops={"markersize": 3})
                            bp["boxes"][0].set_facecolor(cmap[c])
                        if si == 0:
                            ax.bar(0, 0, 0, color=cmap[c], label=short[c])
            ax.set_xticks(range(len(scenes)))
            ax.set_xticklabels(scenes, rotation=0 if len(scenes) <= 3 else 30,
                               ha="center" if len(scenes) <= 3 else "right")
            ax.set_xlim(-0.6, len(scenes) - 0.4)
            if k == "success":
                ax.set_ylim(0, 105)
            ax.set_ylabel("%s [%s]" % (title, unit))
            ax.grid(axis="y", alpha=0.3)
            ax.legend(loc="lower left", bbox_to_anchor=(0, 1.02, 1, 0.2), mode="expand",
                      ncol=min(3, len(ctrls)), frameon=False, handlelength=1.0, borderaxespad=0)
            fig.tight_layout(pad=0.3)
            name = "tracking_%s" % k
            fig.savefig(os.path.join(out, name + ".png"))
            fig.savefig(os.path.join(out, name + ".pdf"))
            plt.close(fig)
        page.figure(name + ".png", "%s per scene and controller" % title)

    for e in traces["experiments"]:
        scene = traces["scenes"][e["scene"]]
        with plt.rc_context(PAPER_RC):
            fig, ax = plt.subplots(figsize=(COLUMN_IN, COLUMN_IN))
            ref = {"scene": e["scene"], "query": e["query"], "start": e["start"],
                   "goal": e["goal"],
                   "planners": {"reference": {"path": e["reference"], "length": 0.0,
                                              "exact": True}}}
            draw_scene(ax, scene, ref, [], {})
            ax.plot([p[0] for p in e["reference"]], [p[1] for p in e["reference"]],
                    color="#999999", lw=3.0, alpha=0.7,
                    label="reference (%s)" % traces.get("path_planner", ""))
            for c, t in e["traces"].items():
                pts = t["trace"]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=cmap.get(c, "black"),
                        lw=1.2, label="%s%s" % (short.get(c, c), "" if t["success"] else
                                                " (failed)"))
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), frameon=False)
            name = "tracking_%s_%s.png" % (e["scene"], e["query"].replace(" ", "_"))
            fig.tight_layout(pad=0.3)
            fig.savefig(os.path.join(out, name))
            plt.close(fig)
        page.figure(name, "%s %s: executed trajectories (first run)" % (e["scene"], e["query"]))
    page.md[0] = "# Path tracking benchmark\n\n"
    with open(os.path.join(out, "tracking.md"), "w") as fh:
        fh.write("".join(page.md))
    with open(os.path.join(out, "tracking.html"), "w") as fh:
        fh.write("".join(page.html) + "</body></html>\n")
    print("track_report: wrote %s" % os.path.join(out, "tracking.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
