#!/usr/bin/python3
"""`wmrnav track` with default settings: every controller must reach the goal without collision.

Issue 13's acceptance: with the shipped default gains, every controller (the short names of the
registry, read from `wmrnav track --controller ?`, so a new one is checked automatically) reaches
the goal without collision on every shipped scene (maps/*.yaml) and on every query of the
benchmark configs that have start/goal queries (benchmarks/configs/*.yaml: the Bench-MR polygon
and ROS queries; MovingAI scenario lines are point robots on grid benchmarks and not tracked).
Each run is `wmrnav track SCENE [--footprint F --start S --goal G] --controller C`, nothing else:
what a user types. A run passes when the command exits 0 and its JSON says success (goal within
tolerance, no collision, not out of bounds, no time-out).

Usage: check_track_defaults.py WMRNAV DATA_DIR [--subset ci|all] [--controllers ...] [--json OUT]
`--subset ci` keeps the shipped scenes plus one query per external map (the CI entry); `all`
(default) is the whole sweep (ctest label `sweep`).
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# One query per external map for the CI subset: the hard ones (known failures of session 3 and
# the tightest slots), so the subset still exercises what broke.
CI_QUERIES = {"parking1 q2", "parking2 q2", "parking3 q1", "warehouse q2", "ros_warehouse q1",
              "ros_depot q2", "ros_tb3_sandbox q2"}


def controllers(exe):
    """The short names of the registry's controllers (qualified aliases and `ns::` plugin
    controllers left out), read from the CLI's own error for an unknown name, so a new built-in
    controller is checked automatically."""
    out = subprocess.run([exe, "track", "-", "--controller", "?"], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True).stdout
    m = re.search(r"known controllers: ([^\n]*)", out)
    if not m:
        sys.exit("FAIL: cannot read the controller list from `wmrnav track --controller ?`")
    return [n.strip() for n in m.group(1).split(",") if n.strip() and "::" not in n]


def queries(data):
    """(name, scene file, extra args) for the shipped scenes and every config query."""
    jobs = []
    for f in sorted(glob.glob(os.path.join(ROOT, "maps", "*.yaml"))):
        jobs.append((os.path.splitext(os.path.basename(f))[0], f, []))
    seen = set()
    for cfg in sorted(glob.glob(os.path.join(ROOT, "benchmarks", "configs", "*.yaml"))):
        with open(cfg) as fh:
            c = yaml.safe_load(fh)
        for sc in c.get("scenes", []):
            qs = sc.get("queries")
            if not qs:
                continue  # shipped scenes (above) or MovingAI scenario lines
            file = sc["file"].replace("${WMRNAV_DATA_DIR}", data)
            if not os.path.isabs(file):
                file = os.path.normpath(os.path.join(os.path.dirname(cfg), file))
            extra = []
            fp = sc.get("footprint")
            if isinstance(fp, str):
                extra += ["--footprint", fp.replace("${WMRNAV_DATA_DIR}", data)]
            elif isinstance(fp, dict) and "rectangle" in fp:
                extra += ["--footprint", "%gx%g" % tuple(fp["rectangle"])]
            base = sc.get("name") or os.path.splitext(os.path.basename(file))[0]
            for i, q in enumerate(qs):
                name = "%s q%d" % (base, i + 1)
                key = (file, tuple(q["start"]), tuple(q["goal"]))
                if key in seen:
                    continue
                seen.add(key)
                jobs.append((name, file, extra + ["--start", ",".join(map(str, q["start"])),
                                                  "--goal", ",".join(map(str, q["goal"]))]))
    return jobs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("wmrnav")
    ap.add_argument("data")
    ap.add_argument("--subset", choices=["ci", "all"], default="all")
    ap.add_argument("--controllers", nargs="+")
    ap.add_argument("--json", help="write the per-run results here")
    a = ap.parse_args()
    a.data = os.environ.get("WMRNAV_DATA_DIR") or a.data  # the run-time override of the tests
    if not os.path.isdir(a.data):
        print("SKIP: data dir %s not found (set WMRNAV_DATA_DIR)" % a.data)
        return 0
    ctrls = a.controllers or controllers(a.wmrnav)
    jobs = queries(a.data)
    if a.subset == "ci":
        jobs = [j for j in jobs if not j[2] or j[0] in CI_QUERIES]
    rows, fail = [], []
    with tempfile.TemporaryDirectory() as tmp:
        rep = os.path.join(tmp, "track.json")
        for name, file, extra in jobs:
            for ctrl in ctrls:
                if os.path.exists(rep):
                    os.remove(rep)
                cmd = [a.wmrnav, "track", file, "--controller", ctrl, "--json", rep] + extra
                p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                row = {"scene": name, "controller": ctrl, "exit": p.returncode,
                       "command": " ".join([a.wmrnav, "track", file, "--controller", ctrl] + extra)}
                j = {}
                if os.path.exists(rep):
                    with open(rep) as fh:
                        j = json.load(fh)
                m = (j.get("tracking") or {}).get("metrics") or {}
                row.update(status=j.get("status"), success=bool(m.get("success")),
                           collision=bool(m.get("collision")), rms_xt=m.get("rms_cross_track_error"),
                           time=m.get("time_to_goal_s"))
                ok = p.returncode == 0 and row["success"] and not row["collision"]
                why = "" if ok else ("no tracking (%s; %s)" % (row["status"], p.stderr.strip()[-200:])
                                     if not m else "collision" if row["collision"] else
                                     "goal not reached (exit %d)" % p.returncode)
                row["failure"] = why
                rows.append(row)
                print("%-22s %-13s %s" % (name, ctrl, "ok, rms %.1f cm, %.1f s" % (
                    100 * row["rms_xt"], row["time"]) if ok else "FAIL: " + why), flush=True)
                if not ok:
                    fail.append("%s / %s: %s\n  reproduce: %s" % (name, ctrl, why, row["command"]))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    for f in fail:
        print("FAIL: " + f)
    print("%d of %d runs reach the goal without collision (%d scenes/queries x %d controllers)" % (
        len(rows) - len(fail), len(rows), len(jobs), len(ctrls)))
    return 1 if fail else 0


if __name__ == "__main__":
    sys.exit(main())
