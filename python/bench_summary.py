#!/usr/bin/python3
"""Compact per-planner summary of a `wmrnav bench` database, for docs/bench/*.md.

    /usr/bin/python3 python/bench_summary.py benchmark.db [--reference AStarBSpline]

Per time limit: success % (exact, no footprint collision), median planning time over all runs,
median path length relative to the reference planner on the same query (per-query medians, so
scenes of different size do not mix), median path length and median max curvature over
successful runs, the median over successful runs of each path's minimum and of its median
footprint clearance (the runner's "min clearance" / "median clearance": CollisionWorld::clearance
of the real footprint at the 500 interpolated states; "–" for databases without the median
column), the number of queries where the planner's median length beats the reference's, and the
failures by reason (python/bench_report.py defines them).
Exit status: 0, or 2 for a missing or empty database.
"""
import argparse
import statistics
import sys

sys.path.insert(0, __import__("os").path.dirname(__import__("os").path.abspath(__file__)))
from bench_report import load_runs, reasons_text  # noqa: E402


def med(v):
    return statistics.median(v) if v else float("nan")


def f(v, d=3):
    return "–" if v != v else ("%.*g" % (d, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db", help="SQLite database of ompl_benchmark_statistics")
    ap.add_argument("--reference", default="AStarBSpline",
                    help="planner config the lengths are compared with (default: %(default)s)")
    a = ap.parse_args()
    if not __import__("os").path.exists(a.db):
        print("bench_summary: no such database: %s" % a.db, file=sys.stderr)
        return 2
    runs = load_runs(a.db)
    if not runs:
        print("bench_summary: the database %s holds no runs" % a.db, file=sys.stderr)
        return 2
    planners = []
    for r in runs:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    for tl in sorted({r["timelimit"] for r in runs}):
        rr = [r for r in runs if r["timelimit"] == tl]
        exps = sorted({r["experiment"] for r in rr})
        ref = {}
        for e in exps:
            v = [r["path_length"] for r in rr if r["experiment"] == e and
                 r["planner"] == a.reference and r["success"]]
            if v:
                ref[e] = med(v)
        print("\n**%g s per run** (%d queries)\n" % (tl, len(exps)))
        print("| planner | success %% | median time [s] | length / %s | median length [m] | "
              "median max curvature [1/m] | min clearance [m] | median clearance [m] | "
              "shorter than %s | failures |" % (a.reference, a.reference))
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        for p in planners:
            pr = [r for r in rr if r["planner"] == p]
            if not pr:
                continue
            ok = [r for r in pr if r["success"]]
            ratios, wins, both = [], 0, 0
            for e in exps:
                v = [r["path_length"] for r in ok if r["experiment"] == e]
                if v and e in ref:
                    ratios.append(med(v) / ref[e])
                    both += 1
                    wins += med(v) < ref[e] - 1e-9
            print("| %s | %.0f | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                p, 100.0 * len(ok) / len(pr), f(med([r["time"] for r in pr if r["time"] is not None])),
                f(med(ratios)), f(med([r["path_length"] for r in ok])),
                f(med([r["max_curvature"] for r in ok if r["max_curvature"] is not None])),
                f(med([r["min_clearance"] for r in ok if r["min_clearance"] is not None])),
                f(med([r["median_clearance"] for r in ok if r["median_clearance"] is not None])),
                "%d / %d" % (wins, both) if p != a.reference else "–", reasons_text(pr)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
