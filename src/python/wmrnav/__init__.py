"""wmrnav: motion planning for wheeled mobile robots (A* -> B-spline -> GA-tuned fuzzy tracking).

The C++ library (libwmrnav, on OMPL and FCL) does the work; this package is a thin layer over
its entry points. Arrays are numpy copies; the GIL is released while planning, tracking and
tuning, so several Python threads can plan at once. See docs/python.md.

    import wmrnav
    scene = wmrnav.load_scene("maps/default.yaml")
    result = wmrnav.plan(scene)                       # A* + verified B-spline
    run = wmrnav.track(scene, result)                 # fuzzy tracker, 50 Hz
    print(result.metrics["smoothed"]["length"], run.metrics["success"])
"""

from types import SimpleNamespace as _Namespace

from . import _wmrnav
from ._wmrnav import (Error, GeometryError, InvalidArgument, ParseError, Scene,  # noqa: F401
                      set_ompl_log_level, share_dir)

__all__ = ["Error", "GeometryError", "InvalidArgument", "ParseError", "Scene", "PlanResult",
           "TrackResult", "load_scene", "plan", "track", "tune", "planners", "controllers",
           "share_dir", "set_ompl_log_level", "__version__"]
__version__ = "@PROJECT_VERSION@"


class PlanResult(_Namespace):
    """Outcome of plan(): status (OMPL's PlannerStatus text), solved, planner, raw_path and
    smoothed_path (N x 3 numpy arrays of x, y, yaw; smoothed_path is None without smoothing),
    metrics ({"raw": {...}, "smoothed": {...}}, Bench-MR path metrics), timing ({"planning": s,
    "smoothing": s}), smoothing (validity, curvature, margin), safety_margin, expansions."""

    def __repr__(self):
        n = len(self.raw_path)
        return f"<wmrnav.PlanResult {self.status!r} planner={self.planner!r} raw={n} poses>"

    @property
    def path(self):
        """The path a tracker should follow: the smoothed one if it was verified, else the raw."""
        if self.smoothed_path is not None and self.smoothing and self.smoothing["valid"]:
            return self.smoothed_path
        return self.raw_path


class TrackResult(_Namespace):
    """Outcome of track(): time series (numpy, one value per control step) t, x, y, yaw,
    u_right / u_left (applied wheel speeds), u_*_cmd (controller output), u_*_ideal,
    cross_track, heading_error, s; reference (N x 3); final_pose; metrics (dict); failure
    ("" on success, else "collision", "left bounds", "time-out" or "final error"); controller."""

    def __repr__(self):
        ok = "success" if self.metrics["success"] else self.failure
        return f"<wmrnav.TrackResult {self.controller} {ok} steps={self.metrics['steps']}>"


def load_scene(path, **overrides):
    """Loads any supported map (native YAML scene, ROS map YAML, MovingAI .map, Bench-MR SVG, PNG).

    overrides: start=(x, y, yaw), goal=(x, y, yaw), footprint=<file> | [[x, y], ...] | [(l, w)],
    wheel_radius, half_axle, max_wheel_speed, and for image maps resolution, threshold,
    unknown_free. Raises ParseError (file:line: problem) or InvalidArgument."""
    return _wmrnav.load_scene(str(path), **overrides)


def plan(scene, planner="wmrnav::AStar", smooth="bspline", time=10.0, start=None, goal=None,
         params=None, margin=0.15, order=3, record_expanded=False):
    """Plans from the scene's start to its goal (or start=/goal=) with any registered planner
    (planners()), then smooths with the footprint-verified B-spline unless smooth=None.

    params: the planner's OMPL ParamSet, e.g. {"resolution": 0.1} or {"range": 0.5}; unknown
    names raise InvalidArgument listing the planner's parameters. margin: footprint safety
    margin [m], relaxed down to 0 when no path exists with it. Returns a PlanResult."""
    return PlanResult(**_wmrnav.plan(scene, planner, smooth, float(time), start, goal,
                                     dict(params or {}), float(margin), int(order),
                                     bool(record_expanded)))


def track(scene, path, controller="fuzzy", gains=None, disturbances=None, rate=50.0, timeout=None,
          start=None):
    """Simulates a controller (controllers()) following a path on the differential-drive model,
    with FCL footprint checks against the scene.

    path: a PlanResult (its .path) or an N x 3 array. gains: fuzzy scaling factors, a dict
    {"K_d", "K_theta", "K_vartheta", "K_v", "K_omega"} or a gains YAML file. disturbances: dict
    with seed, wheel_speed_noise [rad/s], slip [0, 1), initial_offset (x, y, yaw),
    initial_position_std [m], initial_yaw_std [rad]. Returns a TrackResult."""
    if isinstance(path, PlanResult):
        if not path.solved:
            raise InvalidArgument(f"track: the plan has no path ({path.status})")
        path = path.path
    return TrackResult(**_wmrnav.track(scene, path, controller, gains, disturbances, float(rate),
                                       timeout, start))


def tune(config=None, generations=None, population=None, seed=None, threads=None,
         on_generation=None):
    """Binary GA over the fuzzy tracker's scaling factors (paper eq. 27), minimising the tracking
    cost of the tuning config (default: share/wmrnav/config/tuning/default.yaml).

    on_generation(stats) is called after every generation with a dict (generation, best_cost,
    best_fitness, average_fitness, best_genes, ...); raising in it stops the run. Returns a dict
    with best_gains, best_cost, best_generation, evaluations and history."""
    return _wmrnav.tune(None if config is None else str(config), generations, population, seed,
                        threads, on_generation)


def planners():
    """Names accepted by plan(planner=...): OMPL's geometric planners and wmrnav's plugins."""
    return _wmrnav.planners()


def controllers():
    """Names accepted by track(controller=...)."""
    return _wmrnav.controllers()
