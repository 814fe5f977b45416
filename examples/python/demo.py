#!/usr/bin/python3
"""The demo picture (./tools/run-demo.sh -> out/demo.png) from Python: A* on the robot's
footprint, verified B-spline, fuzzy tracking at 50 Hz, drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/demo.py --out out/demo_py.png
(an installed package needs only PYTHONPATH=<prefix>/lib/python3/dist-packages, or none under /usr)
"""
import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

import wmrnav  # noqa: E402


def footprint_at(fp, x, y, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * px - s * py, y + s * px + c * py) for px, py in fp]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = Path(__file__).resolve().parents[2] / "maps" / "default.yaml"
    ap.add_argument("scene", nargs="?", default=str(here), help="scene file (default: %(default)s)")
    ap.add_argument("--out", default="out/demo_py.png", help="PNG to write (default: %(default)s)")
    args = ap.parse_args()

    scene = wmrnav.load_scene(args.scene)
    plan = wmrnav.plan(scene, record_expanded=True)
    if not plan.solved:
        raise SystemExit(f"demo: no path ({plan.status})")
    run = wmrnav.track(scene, plan)

    fig, ax = plt.subplots(figsize=(10, 7.5), dpi=100)
    x0, y0, x1, y1 = scene.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    for ob in scene.obstacles:
        ax.add_patch(Polygon(ob, closed=True, fc="0.35", ec="0.1", lw=0.8))
    cells = plan.expanded_cells
    if len(cells):
        ax.scatter(cells[:, 0], cells[:, 1], s=2, c="#c6dbef", marker="s", lw=0,
                   label=f"A* expanded ({len(cells)})")
    for p in plan.smoothed_path[:: max(1, len(plan.smoothed_path) // 60)]:
        ax.add_patch(Polygon(footprint_at(scene.footprint, *p), closed=True, fc="none",
                             ec="#fdae6b", lw=0.5))
    ax.plot(plan.raw_path[:, 0], plan.raw_path[:, 1], "-", c="#3182bd", lw=1.2,
            label=f"A* path {plan.metrics['raw']['length']:.2f} m")
    ax.plot(plan.smoothed_path[:, 0], plan.smoothed_path[:, 1], "-", c="#e6550d", lw=1.8,
            label=f"B-spline {plan.metrics['smoothed']['length']:.2f} m")
    ax.plot(run.x, run.y, "--", c="#31a354", lw=1.4,
            label=f"tracked ({run.controller}, rms cross-track "
                  f"{100 * run.metrics['rms_cross_track']:.1f} cm)")
    ax.plot(*scene.start[:2], "o", c="k")
    ax.plot(*scene.goal[:2], "*", c="k", ms=12)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    status = "reached" if run.metrics["success"] else run.failure
    ax.set_title(f"{scene.name}: plan {plan.timing['planning'] * 1e3:.0f} ms, goal {status} "
                 f"in {run.metrics['time_to_goal']:.1f} s")
    ax.legend(loc="upper left", fontsize=9, framealpha=0.9)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, bbox_inches="tight")
    print(f"demo: wrote {args.out}")


if __name__ == "__main__":
    main()
