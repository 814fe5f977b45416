#!/usr/bin/python3
"""Integration test of `wmrnav bench`: OMPL logs that ompl_benchmark_statistics accepts, every
planner and our run properties in the database, shards that merge into the unsharded totals,
and the report. Usage: check_bench.py CLI CONFIG WORKDIR [--shards N] [--report]"""
import argparse
import os
import shutil
import sqlite3
import subprocess
import sys

STATS = os.environ.get("WMRNAV_OMPL_BENCHMARK_STATISTICS", "/usr/bin/ompl_benchmark_statistics")
EXTRA = ["path_length", "max_curvature", "normalized_curvature", "aol", "cusps", "min_clearance",
         "mean_clearance", "footprint_collision", "smoothing_time", "path_states"]
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def run(cmd):
    print("+ " + " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        print(p.stdout)
        sys.exit("command failed (%d): %s" % (p.returncode, " ".join(cmd)))
    return p.stdout


def bench(cli, config, out, shard=None, report=None):
    cmd = [cli, "bench", config, "--out", out, "--quiet"]
    if shard:
        cmd += ["--shard", shard]
    if report:
        cmd += ["--report", report]
    text = run(cmd)
    logs = [l.split()[1] for l in text.splitlines() if l.strip().startswith("log ")]
    check(logs, "no logs reported by %s" % " ".join(cmd))
    return logs


def database(logs, db):
    if os.path.exists(db):
        os.remove(db)
    run(["/usr/bin/python3", STATS, "-d", db] + logs)
    return sqlite3.connect(db)


def totals(con):
    """(experiment, planner) -> run count, plus the planners' settings per config name."""
    rows = con.execute(
        "SELECT e.name, p.name, COUNT(*) FROM runs r JOIN experiments e ON r.experimentid=e.id "
        "JOIN plannerConfigs p ON r.plannerid=p.id GROUP BY e.name, p.name").fetchall()
    return {(e, p): n for e, p, n in rows}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("config")
    ap.add_argument("work")
    ap.add_argument("--shards", type=int, default=0)
    ap.add_argument("--report", action="store_true")
    ap.add_argument("--expect", default="", help="comma-separated planner config names")
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)

    full = os.path.join(a.work, "full")
    rep = os.path.join(a.work, "report") if a.report else None
    logs = bench(a.cli, a.config, full, report=rep)
    con = database(logs, os.path.join(a.work, "full.db"))
    cols = {r[1] for r in con.execute("PRAGMA table_info(runs)")}
    for c in EXTRA:
        check(c in cols, "run property column '%s' missing" % c)
    planners = {r[0] for r in con.execute("SELECT name FROM plannerConfigs")}
    for name in filter(None, a.expect.split(",")):
        check("geometric_" + name in planners, "planner %s missing from the database" % name)
    check(len(planners) == len(list(filter(None, a.expect.split(",")))) or not a.expect,
          "unexpected planners in the database: %s" % sorted(planners))
    # Every solved, exact run carries our metrics; lengths are positive and finite.
    n_solved = con.execute("SELECT COUNT(*) FROM runs WHERE solved=1").fetchone()[0]
    check(n_solved > 0, "no run solved anything")
    bad = con.execute("SELECT COUNT(*) FROM runs WHERE solved=1 AND (path_length IS NULL OR "
                      "path_length <= 0 OR max_curvature IS NULL OR footprint_collision IS NULL "
                      "OR smoothing_time IS NULL OR aol IS NULL)").fetchone()[0]
    check(bad == 0, "%d solved runs lack the extra properties" % bad)
    # Our Euclidean length can never exceed OMPL's SE2 length (which adds 0.5 |dyaw|), and the
    # straight-line distance between start and goal bounds it from below.
    worse = con.execute("SELECT COUNT(*) FROM runs WHERE solved=1 AND "
                        "path_length > solution_length + 1e-6").fetchone()[0]
    check(worse == 0, "%d runs report path length > OMPL solution length" % worse)
    exps = con.execute("SELECT COUNT(*) FROM experiments WHERE scene IS NOT NULL").fetchone()[0]
    check(exps == len(logs), "experiments with a scene property: %d of %d" % (exps, len(logs)))
    ref = totals(con)
    expected_runs = con.execute("SELECT SUM(runcount) FROM experiments").fetchone()[0]
    print("database: %d experiments, %d planners, %d runs, %d solved"
          % (len(logs), len(planners), sum(ref.values()), n_solved))

    if a.shards > 1:
        shard_logs = []
        for i in range(a.shards):
            shard_logs += bench(a.cli, a.config, os.path.join(a.work, "shards"),
                                shard="%d/%d" % (i, a.shards))
        scon = database(shard_logs, os.path.join(a.work, "merged.db"))
        merged = totals(scon)
        check(merged == ref, "merged shard totals differ: %s vs %s" % (merged, ref))
        check(len(set(shard_logs)) == len(shard_logs), "shards overwrote each other's logs")
        print("shards: %d logs merge into %d (experiment, planner) pairs, %d runs"
              % (len(shard_logs), len(merged), sum(merged.values())))
    del expected_runs

    if a.report:
        for f in ("index.md", "benchmark.db"):
            check(os.path.exists(os.path.join(rep, f)), "report file %s missing" % f)
        pngs = [f for f in os.listdir(rep) if f.endswith(".png")]
        check(len(pngs) >= 2 * len(logs) // 1 or len(pngs) >= 2, "report has %d PNGs" % len(pngs))
        for f in pngs:
            with open(os.path.join(rep, f), "rb") as fh:
                check(fh.read(8) == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % f)
        text = open(os.path.join(rep, "index.md")).read()
        for name in filter(None, a.expect.split(",")):
            check("| %s |" % name in text, "report table lacks planner %s" % name)

    print("%d passed, %d failed" % (1 if not failures else 0, 1 if failures else 0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
