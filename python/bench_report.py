#!/usr/bin/python3
"""Report for a wmrnav OMPL benchmark, from the SQLite database that ompl_benchmark_statistics
builds out of `wmrnav bench` logs, plus the runner's JSON path sidecars (*.paths.json).

    /usr/bin/python3 python/bench_report.py benchmark.db OUTDIR [--paths a.paths.json ...]

Writes OUTDIR/index.md and OUTDIR/index.html (one static, self-contained page: tables, plots and
path pictures embedded), and per time limit one figure per metric (PNG + PDF, sized for a paper
column, 9 pt text): success rate, planning time, path length, max curvature and min clearance,
as box plots per query and planner. Tables are per query: runs, successes, the reason of every
failure, and median [first quartile, third quartile] of each metric.

A run succeeds when OMPL reports an exact solution and the dense footprint check finds no
collision (run property "footprint collision"). A failed run has one reason: time-out (no
solution within the time limit), approximate (OMPL's approximate solution), collision (the
path's swept footprint hits an obstacle), or OMPL's status for the rest (invalid start, invalid
goal, abort (wmrnav::AStar: goal unreachable), crash). Without --paths, every *.paths.json next to the database is used.
Format and definitions: docs/bench-format.md, docs/reports.md.
"""
import argparse
import base64
import glob
import html
import json
import math
import os
import sqlite3
import statistics
import sys

import numpy as np

# matplotlib is imported on first use (use_matplotlib): --help and input errors stay instant.
plt = None


def use_matplotlib():
    global plt
    if plt is None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
        plt = pyplot
    return plt

# Okabe-Ito plus greys: readable for colour-blind readers, distinct on white.
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442",
           "#000000", "#999999", "#8C564B", "#17BECF", "#7F7F00"]
# Column (3.5 in) and two-column (7.16 in) widths of IEEE / Elsevier layouts; text at 9 pt.
COLUMN_IN, WIDE_IN, FONT_PT = 3.5, 7.16, 9
PAPER_RC = {"font.size": FONT_PT, "axes.titlesize": FONT_PT, "axes.labelsize": FONT_PT,
            "xtick.labelsize": FONT_PT, "ytick.labelsize": FONT_PT, "legend.fontsize": FONT_PT,
            "figure.titlesize": FONT_PT, "pdf.fonttype": 42, "savefig.dpi": 200}
# Below this a curvature is a straight segment's rounding noise (1e-13 1/m), not a bend.
CURVATURE_ZERO = 1e-6
# OMPL's PlannerStatus values -> failure reasons. By value, not by the database's enums table:
# OMPL 1.5's PlannerStatus::asString() has no text for ABORT and writes "Unknown status".
# wmrnav::AStar returns ABORT when its open list is exhausted (the goal is unreachable).
STATUS_REASON = {0: "unknown", 1: "invalid start", 2: "invalid goal", 3: "unrecognized goal",
                 4: "time-out", 5: "approximate", 7: "crash", 8: "abort (unreachable)",
                 9: "infeasible"}
REASON_ORDER = ["time-out", "approximate", "collision", "invalid start", "invalid goal",
                "abort (unreachable)", "infeasible", "crash", "unrecognized goal", "unknown",
                "no solution"]
METRICS = [  # key, title, unit, which runs
    ("time", "planning time", "s", "all"),
    ("path_length", "path length", "m", "ok"),
    ("max_curvature", "max curvature", "1/m", "ok"),
    ("min_clearance", "min clearance (footprint)", "m", "ok"),
]


def planner_label(name):
    for p in ("geometric_", "control_"):
        if name.startswith(p):
            return name[len(p):]
    return name


def columns(cur, table):
    return {r[1] for r in cur.execute("PRAGMA table_info(%s)" % table)}


def failure_reason(r):
    """None for a successful run, else one reason (module docstring)."""
    if r["success"]:
        return None
    if r["solved"] and not r["approximate_solution"] and r["footprint_collision"]:
        return "collision"
    if r["approximate_solution"]:
        return "approximate"
    if r.get("status") is not None:
        return STATUS_REASON.get(int(r["status"]), "status %s" % r["status"])
    tl = r.get("timelimit")
    if r["time"] is not None and tl and r["time"] >= 0.99 * tl:
        return "time-out"
    return "no solution"


def load_runs(db):
    """Every run of the database as a dict: experiment, scene, query, timelimit, planner, the
    run properties, success and failure (reason or None)."""
    con = sqlite3.connect(db)
    cur = con.cursor()
    ecols = columns(cur, "experiments")
    rcols = columns(cur, "runs")
    scene_expr = "e.scene" if "scene" in ecols else "e.name"
    query_expr = "e.query" if "query" in ecols else "e.name"
    qidx_expr = "e.query_index" if "query_index" in ecols else "0"
    want = ["time", "solved", "approximate_solution", "footprint_collision", "path_length",
            "max_curvature", "min_clearance", "median_clearance", "aol", "smoothing_time",
            "status"]
    sel = ", ".join("r.%s" % c if c in rcols else "NULL" for c in want)
    rows = cur.execute(
        "SELECT e.id, e.name, %s, %s, %s, e.timelimit, p.name, %s FROM runs r "
        "JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.id, r.id"
        % (scene_expr, query_expr, qidx_expr, sel)).fetchall()
    runs = []
    for row in rows:
        d = dict(zip(["exp_id", "experiment", "scene", "query", "query_index", "timelimit",
                      "planner"] + want, row))
        d["planner"] = planner_label(d["planner"])
        d["success"] = bool(d["solved"]) and not d["approximate_solution"] and \
            not d["footprint_collision"]
        d["failure"] = failure_reason(d)
        runs.append(d)
    con.close()
    return runs


def median(v):
    return statistics.median(v) if v else float("nan")


def quartiles(v):
    """(Q1, median, Q3) with linear interpolation (numpy's default); NaNs for no data."""
    if not v:
        return (float("nan"),) * 3
    q = np.percentile(np.asarray(v, dtype=float), [25, 50, 75])
    return float(q[0]), float(q[1]), float(q[2])


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if abs(v) >= 100:
        return "%.0f" % v
    return ("%." + str(digits) + "g") % v


def fmt_q(v):
    q1, m, q3 = quartiles(v)
    if math.isnan(m):
        return "–"
    return "%s [%s, %s]" % (fmt(m), fmt(q1), fmt(q3))


def reasons_text(rr):
    counts = {}
    for r in rr:
        if r["failure"]:
            counts[r["failure"]] = counts.get(r["failure"], 0) + 1
    order = sorted(counts, key=lambda k: (REASON_ORDER.index(k) if k in REASON_ORDER else 99, k))
    return ", ".join("%s ×%d" % (k, counts[k]) for k in order) or "–"


def planner_order(runs):
    seen = []
    for r in runs:
        if r["planner"] not in seen:
            seen.append(r["planner"])
    return seen


def colours(planners):
    return {p: PALETTE[i % len(PALETTE)] for i, p in enumerate(planners)}


def metric_values(rr, key, which):
    pool = rr if which == "all" else [r for r in rr if r["success"]]
    return [r[key] for r in pool if r[key] is not None]


# ---- tables ---------------------------------------------------------------------------------

TABLE_HEAD = ["planner", "runs", "success", "failures (reason ×count)",
              "time [s]", "length [m]", "max curvature [1/m]", "min clearance [m]"]


def table_rows(rr_all, planners):
    out = []
    for p in planners:
        rr = [r for r in rr_all if r["planner"] == p]
        if not rr:
            continue
        ok = sum(r["success"] for r in rr)
        out.append([p, str(len(rr)), "%d (%.0f %%)" % (ok, 100.0 * ok / len(rr)), reasons_text(rr)]
                   + [fmt_q(metric_values(rr, k, w)) for k, _, _, w in METRICS])
    return out


def summary_rows(rr_all, planners):
    """Pooled over queries: counts only (medians of different queries do not mix)."""
    out = []
    for p in planners:
        rr = [r for r in rr_all if r["planner"] == p]
        if not rr:
            continue
        ok = sum(r["success"] for r in rr)
        qs = sorted({r["experiment"] for r in rr})
        solved_q = sum(1 for q in qs if any(r["success"] for r in rr if r["experiment"] == q))
        out.append([p, str(len(rr)), "%d (%.0f %%)" % (ok, 100.0 * ok / len(rr)),
                    "%d / %d" % (solved_q, len(qs)), reasons_text(rr)])
    return out


SUMMARY_HEAD = ["planner", "runs", "success", "queries solved", "failures (reason ×count)"]


def md_table(head, rows):
    out = "| " + " | ".join(head) + " |\n|" + "|".join(
        "---:" if numeric_column(h) else "---" for h in head) + "|\n"
    return out + "".join("| " + " | ".join(r) + " |\n" for r in rows)


def numeric_column(h):
    return h in ("runs", "success", "queries solved") or "[" in h


def html_table(head, rows):
    cls = [' class="n"' if numeric_column(h) else "" for h in head]
    th = "".join("<th%s>%s</th>" % (c, html.escape(h)) for c, h in zip(cls, head))
    body = "".join("<tr>%s</tr>" % "".join("<td%s>%s</td>" % (c, html.escape(v))
                                             for c, v in zip(cls, r)) for r in rows)
    return "<table><thead><tr>%s</tr></thead><tbody>%s</tbody></table>\n" % (th, body)


# ---- figures --------------------------------------------------------------------------------

def query_label(q):
    return "%s/%s" % (q[0], q[1]) if q[1] and q[1] != q[0] else str(q[0])


def figure_size(nq, npl):
    boxes = nq * npl
    w = COLUMN_IN if boxes <= 10 else WIDE_IN
    return w, 2.5 + 0.12 * max(0, npl - 4)


def legend_above(fig, ax, planners, cmap):
    from matplotlib.patches import Patch
    handles = [Patch(facecolor=cmap[p], alpha=0.8, label=p) for p in planners]
    ncol = min(len(planners), 3 if fig.get_figwidth() < 5 else 5)
    ax.legend(handles=handles, loc="lower left", bbox_to_anchor=(0, 1.02, 1, 0.2), mode="expand",
              ncol=ncol, frameon=False, handlelength=1.0, borderaxespad=0)


def axis_scale(ax, key, vals):
    """Linear axes unless the data spans decades; never down to rounding noise."""
    flat = [v for vs in vals for v in vs]
    pos = [v for v in flat if v > (CURVATURE_ZERO if key == "max_curvature" else 0)]
    if not pos or len(pos) < len(flat):
        return  # zeros (straight paths, touching clearance) need a linear axis
    lo, hi = min(pos), max(pos)
    if hi / lo > 100:
        ax.set_yscale("log")
        ax.set_ylim(10 ** math.floor(math.log10(lo)), 10 ** math.ceil(math.log10(hi)))


def metric_figure(rr_all, queries, planners, cmap, key, title, unit, which, base):
    """Grouped box plots: one group per query, one box per planner; PNG + PDF."""
    with plt.rc_context(PAPER_RC):
        fig, ax = plt.subplots(figsize=figure_size(len(queries), len(planners)))
        width = 0.8 / max(1, len(planners))
        all_vals = []
        for qi, q in enumerate(queries):
            for pi, p in enumerate(planners):
                rr = [r for r in rr_all if (r["scene"], r["query"]) == q and r["planner"] == p]
                x = qi + (pi - (len(planners) - 1) / 2) * width
                if key == "success":
                    if rr:
                        rate = 100.0 * sum(r["success"] for r in rr) / len(rr)
                        ax.bar(x, rate, width * 0.9, color=cmap[p], alpha=0.85)
                        if rate == 0:  # an empty bar is invisible: say it
                            ax.text(x, 1, "0", ha="center", va="bottom", color=cmap[p])
                    continue
                v = metric_values(rr, key, which)
                if key == "max_curvature":
                    v = [0.0 if x_ < CURVATURE_ZERO else x_ for x_ in v]
                if v:
                    all_vals.append(v)
                    bp = ax.boxplot([v], positions=[x], widths=width * 0.8, patch_artist=True,
                                    showfliers=True, medianprops={"color": "black", "lw": 1},
                                    flierprops={"markersize": 3}, manage_ticks=False)
                    bp["boxes"][0].set_facecolor(cmap[p])
                    bp["boxes"][0].set_alpha(0.8)
                    if len(v) <= 30:  # few runs: show them (a zero-width box has no colour)
                        ax.plot([x] * len(v), v, "o", color=cmap[p], ms=3, mec="black",
                                mew=0.4, zorder=3)
                elif rr:
                    ax.plot(x, 0, "x", color=cmap[p], ms=4, transform=ax.get_xaxis_transform(),
                            clip_on=False)
        if key == "success":
            ax.set_ylim(0, 105)
        else:
            axis_scale(ax, key, all_vals)
        ax.set_xticks(range(len(queries)))
        ax.set_xticklabels([query_label(q) for q in queries],
                           rotation=0 if len(queries) <= 3 else 30,
                           ha="center" if len(queries) <= 3 else "right")
        ax.set_xlim(-0.6, len(queries) - 0.4)
        ax.set_ylabel("%s [%s]" % (title, unit))
        ax.grid(axis="y", alpha=0.3, which="major")
        legend_above(fig, ax, planners, cmap)
        fig.tight_layout(pad=0.3)
        fig.savefig(base + ".png")
        fig.savefig(base + ".pdf")
        plt.close(fig)
    return os.path.basename(base + ".png")


def grid_image(g):
    runs = g["runs"]
    vals = np.zeros(sum(runs), dtype=np.uint8)
    pos, cur = 0, 0
    for n in runs:
        vals[pos:pos + n] = cur
        pos += n
        cur = 1 - cur
    return vals.reshape(g["height"], g["width"])


def draw_scene(ax, scene, exp, planners, cmap):
    b = scene["bounds"]
    if "grid" in scene:
        g = scene["grid"]
        img = grid_image(g)
        ox, oy = g["origin"]
        res = g["resolution"]
        ax.imshow(1 - img, cmap="gray", vmin=-0.25, vmax=1.0, origin="lower",
                  extent=(ox, ox + res * g["width"], oy, oy + res * g["height"]),
                  interpolation="nearest")
    for poly in scene["obstacles"]:
        ax.fill([p[0] for p in poly], [p[1] for p in poly], color="#404040", lw=0)
    ax.plot([b[0], b[2], b[2], b[0], b[0]], [b[1], b[1], b[3], b[3], b[1]], color="black", lw=1)
    fp = scene.get("footprint") or []
    span = max(b[2] - b[0], b[3] - b[1])

    def footprint(pose, colour):
        if len(fp) < 3:
            return
        c, s = math.cos(pose[2]), math.sin(pose[2])
        xs = [pose[0] + c * x - s * y for x, y in fp] + [pose[0] + c * fp[0][0] - s * fp[0][1]]
        ys = [pose[1] + s * x + c * y for x, y in fp] + [pose[1] + s * fp[0][0] + c * fp[0][1]]
        ax.plot(xs, ys, color=colour, lw=1.2)

    handles = []
    for p in planners:
        info = exp["planners"].get(p)
        if not info or "path" not in info:
            continue
        pts = info["path"]
        lab = "%s (%.1f m)%s" % (p, info["length"], "" if info.get("exact") and
                                 not info.get("collides") else " *")
        h, = ax.plot([q[0] for q in pts], [q[1] for q in pts], color=cmap[p], lw=1.4,
                     alpha=0.9, label=lab)
        handles.append(h)
    st, gl = exp["start"], exp["goal"]
    footprint(st, "#009E73")
    footprint(gl, "#D55E00")
    ax.plot(st[0], st[1], "o", color="#009E73", ms=6, mec="white", zorder=5)
    ax.plot(gl[0], gl[1], "*", color="#D55E00", ms=10, mec="white", zorder=5)
    ax.set_xlim(b[0] - 0.02 * span, b[2] + 0.02 * span)
    ax.set_ylim(b[1] - 0.02 * span, b[3] + 0.02 * span)
    ax.set_aspect("equal")
    ax.set_title("%s — %s" % (exp["scene"], exp["query"]))
    return handles


def paths_figure(scene, exp, planners, cmap, base):
    """One query: the scene with each planner's best path (column width); PNG + PDF."""
    b = scene["bounds"]
    aspect = (b[3] - b[1]) / max(b[2] - b[0], 1e-9)
    with plt.rc_context(PAPER_RC):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, min(6.0, COLUMN_IN * aspect + 1.3)))
        draw_scene(ax, scene, exp, planners, cmap)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=1, frameon=False)
        fig.tight_layout(pad=0.3)
        fig.savefig(base + ".png")
        fig.savefig(base + ".pdf")
        plt.close(fig)
    return os.path.basename(base + ".png")


def load_paths(files):
    scenes, exps = {}, {}
    for f in files:
        with open(f) as fh:
            d = json.load(fh)
        scenes.update(d.get("scenes", {}))
        for e in d.get("experiments", []):
            key = e["name"]
            if key in exps:  # shards: same experiment, different planners
                exps[key]["planners"].update(e["planners"])
            else:
                exps[key] = e
    return scenes, exps


def slug(s):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in s)


# ---- page -----------------------------------------------------------------------------------

CSS = """body{font-family:sans-serif;margin:2em auto;max-width:80em;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:.5em 0 1.5em;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .5em;text-align:left}
.n{text-align:right}
thead{background:#f2f2f2}figure{display:inline-block;margin:.5em 1em .5em 0;vertical-align:top}
img{max-width:100%;height:auto}figcaption{font-size:.85em;color:#555}
"""


class Page:
    """The same report as Markdown (image links) and as one self-contained HTML file."""

    def __init__(self, outdir, title):
        self.outdir = outdir
        self.md = ["# %s\n\n" % title]
        self.html = ["<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                     "<title>%s</title><style>%s</style></head><body>\n<h1>%s</h1>\n"
                     % (html.escape(title), CSS, html.escape(title))]

    def heading(self, level, text):
        self.md.append("\n%s %s\n\n" % ("#" * level, text))
        self.html.append("<h%d>%s</h%d>\n" % (level, html.escape(text), level))

    def para(self, text):
        self.md.append(text + "\n\n")
        self.html.append("<p>%s</p>\n" % html.escape(text))

    def table(self, head, rows):
        self.md.append(md_table(head, rows))
        self.html.append(html_table(head, rows))

    def figure(self, png, caption):
        self.md.append("\n![%s](%s)\n" % (caption, png))
        with open(os.path.join(self.outdir, png), "rb") as fh:
            raw = fh.read()
        data = base64.b64encode(raw).decode("ascii")
        # Shown at about print size (200 dpi figures at ~110 CSS px per inch), not pixel size.
        width = int(int.from_bytes(raw[16:20], "big") * 0.55)
        self.html.append("<figure style=\"width:%dpx\"><img alt=\"%s\" width=\"%d\" "
                         "src=\"data:image/png;base64,%s\"><figcaption>%s</figcaption></figure>\n"
                         % (width, html.escape(caption), width, data, html.escape(caption)))

    def write(self):
        with open(os.path.join(self.outdir, "index.md"), "w") as fh:
            fh.write("".join(self.md))
        with open(os.path.join(self.outdir, "index.html"), "w") as fh:
            fh.write("".join(self.html) + "</body></html>\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db", help="SQLite database of ompl_benchmark_statistics")
    ap.add_argument("outdir", help="folder for index.md, index.html and the figures")
    ap.add_argument("--paths", nargs="*", default=None, help="JSON sidecars of `wmrnav bench`")
    ap.add_argument("--title", default="wmrnav planner benchmark")
    a = ap.parse_args(argv)
    if not os.path.exists(a.db):
        print("bench_report: no such database: %s" % a.db, file=sys.stderr)
        return 2
    os.makedirs(a.outdir, exist_ok=True)
    runs = load_runs(a.db)
    if not runs:
        print("bench_report: the database %s holds no runs" % a.db, file=sys.stderr)
        return 2
    use_matplotlib()
    pfiles = a.paths if a.paths is not None else sorted(
        glob.glob(os.path.join(os.path.dirname(os.path.abspath(a.db)), "*.paths.json")))
    scenes, exps = load_paths(pfiles)
    planners = planner_order(runs)
    cmap = colours(planners)

    page = Page(a.outdir, a.title)
    page.para("Database %s: %d runs, %d planners, %d experiments (scene × query × time limit). "
              "Success = exact solution and no footprint collision (dense swept check). Cells "
              "read median [first quartile, third quartile]; time over all runs, the other "
              "metrics over successful runs. Failure reasons: time-out (no solution within the "
              "limit), approximate (OMPL's approximate solution), collision (swept footprint "
              "hits an obstacle), else OMPL's status."
              % (os.path.basename(a.db), len(runs), len(planners),
                 len({r["experiment"] for r in runs})))
    for tl in sorted({r["timelimit"] for r in runs}):
        rt = [r for r in runs if r["timelimit"] == tl]
        tp = [p for p in planners if any(r["planner"] == p for r in rt)]
        queries = []
        for r in sorted(rt, key=lambda r: (r["exp_id"])):
            q = (r["scene"], r["query"])
            if q not in queries:
                queries.append(q)
        page.heading(2, "Time limit %g s: all queries" % tl)
        page.table(SUMMARY_HEAD, summary_rows(rt, tp))
        tag = slug("t%gs" % tl)
        page.figure(metric_figure(rt, queries, tp, cmap, "success", "success", "%", "all",
                                  os.path.join(a.outdir, tag + "_success")),
                    "success rate per query, %g s" % tl)
        for key, title, unit, which in METRICS:
            png = metric_figure(rt, queries, tp, cmap, key, title, unit, which,
                                os.path.join(a.outdir, "%s_%s" % (tag, key)))
            page.figure(png, "%s per query, %g s (%s runs; × = no successful run)"
                        % (title, tl, "all" if which == "all" else "successful"))
        for q in queries:
            rq = [r for r in rt if (r["scene"], r["query"]) == q]
            page.heading(3, "%s, %g s" % (query_label(q), tl))
            page.table(TABLE_HEAD, table_rows(rq, tp))
            exp = exps.get(rq[0]["experiment"])
            if exp and exp["scene"] in scenes:
                png = paths_figure(scenes[exp["scene"]], exp, tp, cmap,
                                   os.path.join(a.outdir, slug("%s_%s_paths" % (
                                       tag, query_label(q)))))
                page.figure(png, "%s: best path per planner (* = approximate or colliding)"
                            % query_label(q))
    page.write()
    print("bench_report: wrote %s and %s" % (os.path.join(a.outdir, "index.md"),
                                             os.path.join(a.outdir, "index.html")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
