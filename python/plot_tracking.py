#!/usr/bin/python3
"""Plot wheel speeds against the ideal ones, and the cross-track error, from `wmrnav track --json`.

The paper's Fig. 15 a/c: applied wheel speeds u_R, u_L (solid) over time against the ideal ones
v (1 +- kappa L) / r at the robot's projection on the path (dashed), plus a cross-track error
panel. A second report (`--compare`) is overlaid in another colour, e.g. tuned vs untuned gains.

  python/plot_tracking.py run.json --out wheels.png
  python/plot_tracking.py tuned.json --compare default.json --labels tuned,default --out cmp.png

The PNG is exactly (width x dpi) by (height x dpi) pixels (no tight bounding box), so sizes are
predictable for documents and tests.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NEEDED = ("t", "u_R", "u_L", "ideal_u_R", "ideal_u_L", "cross_track_error")
# One colour pair per run: right wheel, left wheel.
COLOURS = (("tab:blue", "tab:red"), ("tab:green", "tab:purple"))


def load_run(path):
    """Returns (columns dict of numpy arrays, metrics dict, controller name) of one report."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"{path}: cannot read report: {e}")
    tracking = doc.get("tracking")
    if not isinstance(tracking, dict) or "trace" not in tracking:
        sys.exit(f"{path}: no tracking trace (did planning fail? status: {doc.get('status')})")
    trace = tracking["trace"]
    cols = trace.get("columns", [])
    missing = [c for c in NEEDED if c not in cols]
    if missing:
        sys.exit(f"{path}: trace lacks columns {missing}")
    rows = np.asarray(trace.get("rows", []), dtype=float)
    if rows.ndim != 2 or rows.shape[0] == 0:
        sys.exit(f"{path}: empty trace")
    if rows.shape[1] != len(cols):
        sys.exit(f"{path}: trace rows have {rows.shape[1]} values, columns {len(cols)}")
    data = {c: rows[:, i] for i, c in enumerate(cols)}
    return data, tracking.get("metrics", {}), tracking.get("controller", "?")


def summary(label, metrics):
    """One legend-friendly line of the headline metrics (missing ones left out)."""
    parts = [label]
    if "success" in metrics:
        parts.append("success" if metrics["success"] else "FAILED")
    t = metrics.get("time_to_goal_s")
    if isinstance(t, (int, float)):
        parts.append(f"t = {t:.1f} s")
    e = metrics.get("rms_cross_track_error")
    if isinstance(e, (int, float)):
        parts.append(f"rms e = {100 * e:.1f} cm")
    return ", ".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("json", help="report from `wmrnav track --json`")
    ap.add_argument("--compare", help="second report, overlaid")
    ap.add_argument("--labels", help="comma-separated labels for the runs (default: controller "
                    "names, or file names when comparing)")
    ap.add_argument("--out", "-o", required=True, help="PNG file")
    ap.add_argument("--title", default=None)
    ap.add_argument("--width", type=float, default=10.0, help="figure width [in]")
    ap.add_argument("--height", type=float, default=8.0, help="figure height [in]")
    ap.add_argument("--dpi", type=int, default=100)
    a = ap.parse_args(argv)
    if a.width <= 0 or a.height <= 0 or a.dpi <= 0:
        ap.error("--width, --height and --dpi must be positive")

    paths = [a.json] + ([a.compare] if a.compare else [])
    runs = [load_run(p) for p in paths]
    if a.labels:
        labels = [s.strip() for s in a.labels.split(",")]
        if len(labels) != len(runs):
            ap.error(f"--labels needs {len(runs)} comma-separated names, got {len(labels)}")
    elif len(runs) == 1:
        labels = [runs[0][2]]
    else:
        labels = [p.rsplit("/", 1)[-1] for p in paths]

    fig, axes = plt.subplots(3, 1, figsize=(a.width, a.height), dpi=a.dpi, sharex=True,
                             gridspec_kw={"height_ratios": [2, 2, 1.3]}, layout="constrained")
    ax_r, ax_l, ax_e = axes
    for k, ((data, metrics, _), label) in enumerate(zip(runs, labels)):
        cr, cl = COLOURS[k % len(COLOURS)]
        t = data["t"]
        # Ideal speeds are drawn once per run under the actual ones so the tracking gap shows.
        ax_r.plot(t, data["ideal_u_R"], color=cr, ls="--", lw=1.0, alpha=0.8,
                  label=f"ideal u_R ({label})")
        ax_r.plot(t, data["u_R"], color=cr, lw=1.3, label=f"u_R ({label})")
        ax_l.plot(t, data["ideal_u_L"], color=cl, ls="--", lw=1.0, alpha=0.8,
                  label=f"ideal u_L ({label})")
        ax_l.plot(t, data["u_L"], color=cl, lw=1.3, label=f"u_L ({label})")
        ax_e.plot(t, 100.0 * data["cross_track_error"], color=cr, lw=1.2,
                  label=summary(label, metrics))

    ax_r.set_ylabel("right wheel u_R [rad/s]")
    ax_l.set_ylabel("left wheel u_L [rad/s]")
    ax_e.set_ylabel("cross-track error [cm]")
    ax_e.set_xlabel("time [s]")
    ax_e.axhline(0.0, color="0.5", lw=0.6)
    for ax in axes:
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.legend(loc="best", fontsize="small", ncol=2 if len(runs) > 1 else 1)
    if a.title:
        fig.suptitle(a.title)
    try:
        fig.savefig(a.out, dpi=a.dpi)
    except OSError as e:
        sys.exit(f"cannot write {a.out}: {e}")
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
