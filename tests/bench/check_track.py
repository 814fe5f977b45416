#!/usr/bin/python3
"""`wmrnav bench-track` end to end: one CSV row per (planned path, controller, run), a trace per
controller and path, and the report. Usage: check_track.py CLI CONFIG WORKDIR CONTROLLERS RUNS"""
import csv
import json
import os
import shutil
import subprocess
import sys

cli, config, work, ncontrollers, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
shutil.rmtree(work, ignore_errors=True)
p = subprocess.run([cli, "bench-track", config, "--out", work, "--report", os.path.join(work, "report"),
                    "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(p.stdout)
fail = []
if p.returncode != 0:
    fail.append("bench-track exited %d" % p.returncode)
else:
    name = [l.split()[1] for l in p.stdout.splitlines() if l.strip().startswith("csv ")][0]
    rows = list(csv.DictReader(open(name)))
    traces = json.load(open(name.replace(".csv", ".json")))
    paths = len(traces["experiments"])
    if paths == 0:
        fail.append("no path was planned")
    if len(rows) != paths * ncontrollers * runs:
        fail.append("%d rows, expected %d" % (len(rows), paths * ncontrollers * runs))
    for e in traces["experiments"]:
        if len(e["traces"]) != ncontrollers:
            fail.append("%s: %d traces" % (e["scene"], len(e["traces"])))
    for r in rows:
        if r["success"] == "1" and not float(r["rms_cross_track"]) <= float(r["max_cross_track"]):
            fail.append("rms > max cross-track in %s" % r)
    if not any(r["success"] == "1" for r in rows):
        fail.append("no controller succeeded anywhere")
    for r in rows:  # every failed run says why (python/track_report.py lists the reasons)
        if (r["success"] == "1") != (r["failure"] == "") or r["failure"] not in (
                "", "collision", "left bounds", "time-out", "final error"):
            fail.append("failure column '%s' for success=%s" % (r["failure"], r["success"]))
    for f in ("tracking_success.png", "tracking_rms_cross_track.png", "tracking.md",
              "tracking.html"):
        if not os.path.exists(os.path.join(work, "report", f)):
            fail.append("report file %s missing" % f)
for f in fail:
    print("FAIL: " + f)
print("%d passed, %d failed" % (0 if fail else 1, 1 if fail else 0))
sys.exit(1 if fail else 0)
