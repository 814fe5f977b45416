#!/usr/bin/python3
"""Report for a wmrnav OMPL benchmark: PNG plots and a Markdown page from the SQLite database that
ompl_benchmark_statistics builds from `wmrnav bench` logs, plus the runner's JSON path sidecars.

    /usr/bin/python3 python/bench_report.py benchmark.db OUTDIR [--paths a.paths.json ...]

Per scene and time limit: success rate, planning time (box plot, log scale), path length, max
curvature and min clearance per planner, and the scene drawn with each planner's best path.
A run succeeds when OMPL reports an exact solution and the dense footprint check finds no
collision ("footprint collision" run property). Without --paths, every *.paths.json next to the
database is used.
"""
import argparse
import glob
import json
import math
import os
import sqlite3
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Okabe-Ito plus greys: readable for colour-blind readers, distinct on white.
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442",
           "#000000", "#999999", "#8C564B", "#17BECF", "#7F7F00"]


def planner_label(name):
    for p in ("geometric_", "control_"):
        if name.startswith(p):
            return name[len(p):]
    return name


def columns(cur, table):
    return {r[1] for r in cur.execute("PRAGMA table_info(%s)" % table)}


def load_runs(db):
    con = sqlite3.connect(db)
    cur = con.cursor()
    ecols = columns(cur, "experiments")
    rcols = columns(cur, "runs")
    scene_expr = "e.scene" if "scene" in ecols else "e.name"
    want = ["time", "solved", "approximate_solution", "footprint_collision", "path_length",
            "max_curvature", "min_clearance", "aol", "smoothing_time"]
    sel = ", ".join("r.%s" % c if c in rcols else "NULL" for c in want)
    rows = cur.execute(
        "SELECT e.id, e.name, %s, e.timelimit, p.name, %s FROM runs r "
        "JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.id, r.id" % (scene_expr, sel)
    ).fetchall()
    runs = []
    for row in rows:
        d = dict(zip(["exp_id", "experiment", "scene", "timelimit", "planner"] + want, row))
        d["planner"] = planner_label(d["planner"])
        d["success"] = bool(d["solved"]) and not d["approximate_solution"] and \
            not d["footprint_collision"]
        runs.append(d)
    con.close()
    return runs


def median(v):
    return statistics.median(v) if v else float("nan")


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if abs(v) >= 100:
        return "%.0f" % v
    return ("%." + str(digits) + "g") % v


def planner_order(runs):
    seen = []
    for r in runs:
        if r["planner"] not in seen:
            seen.append(r["planner"])
    return seen


def colours(planners):
    return {p: PALETTE[i % len(PALETTE)] for i, p in enumerate(planners)}


def boxplot(ax, data, planners, cmap, title, ylabel, log=False):
    vals = [data.get(p, []) for p in planners]
    pos = [i for i, v in enumerate(vals) if v]
    if pos:
        bp = ax.boxplot([vals[i] for i in pos], positions=pos, widths=0.6, patch_artist=True,
                        showfliers=True, medianprops={"color": "black"})
        for patch, i in zip(bp["boxes"], pos):
            patch.set_facecolor(cmap[planners[i]])
            patch.set_alpha(0.75)
    for i, v in enumerate(vals):
        if not v:
            ax.text(i, 0.5, "no data", rotation=90, ha="center", va="center", fontsize=8,
                    color="grey", transform=ax.get_xaxis_transform())
    if log and pos and min(min(vals[i]) for i in pos) > 0:
        ax.set_yscale("log")
    ax.set_xticks(range(len(planners)))
    ax.set_xticklabels(planners, rotation=35, ha="right", fontsize=8)
    ax.set_xlim(-0.6, len(planners) - 0.4)
    ax.set_title(title, fontsize=10)
    ax.set_ylabel(ylabel, fontsize=9)
    ax.grid(axis="y", alpha=0.3, which="both")


def metrics_figure(group_runs, planners, cmap, title, path):
    fig, axes = plt.subplots(1, 5, figsize=(22, 4.8))
    by = {p: [r for r in group_runs if r["planner"] == p] for p in planners}
    rate = [100.0 * sum(r["success"] for r in by[p]) / len(by[p]) if by[p] else 0 for p in planners]
    ax = axes[0]
    ax.bar(range(len(planners)), rate, color=[cmap[p] for p in planners], alpha=0.85)
    for i, v in enumerate(rate):
        ax.text(i, v + 1, "%.0f" % v, ha="center", fontsize=8)
    ax.set_ylim(0, 110)
    ax.set_xticks(range(len(planners)))
    ax.set_xticklabels(planners, rotation=35, ha="right", fontsize=8)
    ax.set_title("success rate (exact, collision-free)", fontsize=10)
    ax.set_ylabel("%", fontsize=9)
    ax.grid(axis="y", alpha=0.3)

    def ok(p, key):
        return [r[key] for r in by[p] if r["success"] and r[key] is not None]

    boxplot(axes[1], {p: [r["time"] for r in by[p] if r["time"]] for p in planners}, planners,
            cmap, "planning time (all runs)", "s (log)", log=True)
    boxplot(axes[2], {p: ok(p, "path_length") for p in planners}, planners, cmap,
            "path length", "m")
    boxplot(axes[3], {p: ok(p, "max_curvature") for p in planners}, planners, cmap,
            "max curvature", "1/m (log)", log=True)
    boxplot(axes[4], {p: ok(p, "min_clearance") for p in planners}, planners, cmap,
            "min clearance (footprint)", "m")
    fig.suptitle(title, fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(path, dpi=90)
    plt.close(fig)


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
        h, = ax.plot([q[0] for q in pts], [q[1] for q in pts], color=cmap[p], lw=1.6,
                     alpha=0.9, label=lab)
        handles.append(h)
    st, gl = exp["start"], exp["goal"]
    footprint(st, "#009E73")
    footprint(gl, "#D55E00")
    ax.plot(st[0], st[1], "o", color="#009E73", ms=7, mec="white", zorder=5)
    ax.plot(gl[0], gl[1], "*", color="#D55E00", ms=12, mec="white", zorder=5)
    ax.set_xlim(b[0] - 0.02 * span, b[2] + 0.02 * span)
    ax.set_ylim(b[1] - 0.02 * span, b[3] + 0.02 * span)
    ax.set_aspect("equal")
    ax.set_title("%s — %s" % (exp["scene"], exp["query"]), fontsize=10)
    ax.tick_params(labelsize=8)
    return handles


def paths_figure(scene, exps, planners, cmap, title, path):
    n = len(exps)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    b = scene["bounds"]
    aspect = (b[3] - b[1]) / max(b[2] - b[0], 1e-9)
    w = 7.0 if n > 1 else 9.5
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols, max(3.5, w * aspect) * rows + 0.8),
                             squeeze=False)
    handles = {}
    for ax, e in zip(axes.flat, exps):
        for h in draw_scene(ax, scene, e, planners, cmap):
            handles[h.get_label()] = h
        ax.legend(fontsize=7, loc="best", framealpha=0.85)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(title + "   (best path per planner; * = approximate or colliding)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=90)
    plt.close(fig)


def summary_rows(runs, planners):
    out = []
    for p in planners:
        rr = [r for r in runs if r["planner"] == p]
        if not rr:
            continue
        ok = [r for r in rr if r["success"]]
        out.append({
            "planner": p,
            "runs": len(rr),
            "success": 100.0 * len(ok) / len(rr),
            "time": median([r["time"] for r in rr if r["time"] is not None]),
            "length": median([r["path_length"] for r in ok if r["path_length"] is not None]),
            "curv": median([r["max_curvature"] for r in ok if r["max_curvature"] is not None]),
            "clear": median([r["min_clearance"] for r in ok if r["min_clearance"] is not None]),
            "smooth": median([r["smoothing_time"] for r in ok if r["smoothing_time"]]),
            "collide": sum(1 for r in rr if r["footprint_collision"]),
        })
    return out


def table(rows):
    head = ("| planner | runs | success % | median time [s] | median length [m] | "
            "median max curvature [1/m] | median min clearance [m] | median smoothing [s] | "
            "colliding paths |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    return head + "".join(
        "| %s | %d | %.0f | %s | %s | %s | %s | %s | %d |\n" % (
            r["planner"], r["runs"], r["success"], fmt(r["time"]), fmt(r["length"]),
            fmt(r["curv"]), fmt(r["clear"]), fmt(r["smooth"]), r["collide"]) for r in rows)


def load_paths(files):
    scenes, exps = {}, {}
    for f in files:
        with open(f) as fh:
            d = json.load(fh)
        scenes.update(d.get("scenes", {}))
        for e in d.get("experiments", []):
            key = (e["name"])
            if key in exps:  # shards: same experiment, different planners
                exps[key]["planners"].update(e["planners"])
            else:
                exps[key] = e
    return scenes, exps


def slug(s):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in s)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("db")
    ap.add_argument("outdir")
    ap.add_argument("--paths", nargs="*", default=None, help="JSON sidecars of `wmrnav bench`")
    ap.add_argument("--title", default="wmrnav planner benchmark")
    a = ap.parse_args(argv)
    if not os.path.exists(a.db):
        print("bench_report: no such database: %s" % a.db, file=sys.stderr)
        return 2
    os.makedirs(a.outdir, exist_ok=True)
    runs = load_runs(a.db)
    if not runs:
        print("bench_report: the database holds no runs", file=sys.stderr)
        return 2
    pfiles = a.paths if a.paths is not None else sorted(
        glob.glob(os.path.join(os.path.dirname(os.path.abspath(a.db)), "*.paths.json")))
    scenes, exps = load_paths(pfiles)
    planners = planner_order(runs)
    cmap = colours(planners)

    groups = []  # (scene, timelimit) in first-seen order
    for r in runs:
        k = (r["scene"], r["timelimit"])
        if k not in groups:
            groups.append(k)

    md = ["# %s\n" % a.title,
          "Database `%s`; %d runs, %d planners, %d scene/time-limit groups. Success = exact "
          "solution and no footprint collision (dense swept check). Medians of length, curvature "
          "and clearance are over successful runs; time over all runs.\n"
          % (os.path.basename(a.db), len(runs), len(planners), len(groups))]
    for tl in sorted({g[1] for g in groups}):
        md.append("\n## Summary, time limit %g s (all scenes)\n\n" % tl)
        md.append(table(summary_rows([r for r in runs if r["timelimit"] == tl], planners)))
    for scene, tl in groups:
        gr = [r for r in runs if r["scene"] == scene and r["timelimit"] == tl]
        gp = [p for p in planners if any(r["planner"] == p for r in gr)]
        base = slug("%s_%gs" % (scene, tl))
        md.append("\n## %s, time limit %g s\n\n" % (scene, tl))
        md.append(table(summary_rows(gr, gp)))
        mpng = base + "_metrics.png"
        metrics_figure(gr, gp, cmap, "%s — %g s per run (%d runs)" % (scene, tl, len(gr)),
                       os.path.join(a.outdir, mpng))
        md.append("\n![%s metrics](%s)\n" % (scene, mpng))
        ge = [e for e in exps.values() if e["scene"] == scene and
              abs(e["time_limit"] - tl) < 1e-9]
        ge.sort(key=lambda e: e.get("query_index", 0))
        if ge and scene in scenes:
            ppng = base + "_paths.png"
            paths_figure(scenes[scene], ge, gp, cmap, "%s — %g s" % (scene, tl),
                         os.path.join(a.outdir, ppng))
            md.append("\n![%s paths](%s)\n" % (scene, ppng))
    with open(os.path.join(a.outdir, "index.md"), "w") as fh:
        fh.write("".join(md))
    print("bench_report: wrote %s" % os.path.join(a.outdir, "index.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
