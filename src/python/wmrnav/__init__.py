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

import math as _math
import numbers as _numbers
import os as _os
from types import SimpleNamespace as _Namespace

from . import _wmrnav
from ._wmrnav import (Error, GeometryError, InvalidArgument, ParseError, Scene,  # noqa: F401
                      set_ompl_log_level, share_dir)

__all__ = ["Error", "GeometryError", "InvalidArgument", "ParseError", "Scene", "PlanResult",
           "TrackResult", "load_scene", "plan", "track", "tune", "planners", "controllers",
           "share_dir", "set_ompl_log_level", "__version__"]
__version__ = "@PROJECT_VERSION@"


# ---- argument validation (issue 15): one line, naming the function and the argument ----------
# A wrong type raises TypeError, a non-finite or out-of-range value ValueError, before any C++
# runs; the ranges are the CLI's (docs/hardening.md, include/wmrnav/core/Limits.h).
_MAX_TIME = 1e6  # s, limits::kMaxTimeLimit
_MAX_MARGIN = 1e3  # m, limits::kMaxMargin
_MAX_THREADS = 1024  # limits::kMaxThreads


def _show(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _number(fn, name, value, lo, hi, unit="", lo_open=False):
    """A finite real number in [lo, hi] ((lo, hi] when lo_open), as float."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{fn}: {name}: expected a number, got {type(value).__name__} "
                        f"{_show(value)}")
    v = float(value)
    if not _math.isfinite(v) or v > hi or v < lo or (lo_open and v == lo):
        interval = f"({lo:g}, {hi:g}]" if lo_open else f"[{lo:g}, {hi:g}]"
        raise ValueError(f"{fn}: {name}: expected a finite number in {interval}"
                         f"{' ' + unit if unit else ''}, got {_show(value)}")
    return v


def _integer(fn, name, value, lo, hi):
    """An integer (not a bool, not a float such as 2.0) in [lo, hi], as int."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
        raise TypeError(f"{fn}: {name}: expected an integer, got {type(value).__name__} "
                        f"{_show(value)}")
    v = int(value)
    if v < lo or v > hi:
        raise ValueError(f"{fn}: {name}: expected an integer in [{lo}, {hi}], got {v}")
    return v


def _flag(fn, name, value):
    if not isinstance(value, bool):
        raise TypeError(f"{fn}: {name}: expected True or False, got {type(value).__name__} "
                        f"{_show(value)}")
    return value


def _text(fn, name, value):
    if not isinstance(value, str):
        raise TypeError(f"{fn}: {name}: expected a string, got {type(value).__name__} "
                        f"{_show(value)}")
    return value


def _path(fn, name, value):
    if not isinstance(value, (str, _os.PathLike)):
        raise TypeError(f"{fn}: {name}: expected a file path, got {type(value).__name__} "
                        f"{_show(value)}")
    return _os.fspath(value)


def _pose(fn, name, value):
    """None, or (x, y, yaw): three finite numbers within the coordinate limit, as a tuple."""
    if value is None:
        return None
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise TypeError(f"{fn}: {name}: expected (x, y, yaw), got {type(value).__name__} "
                        f"{_show(value)}")
    items = list(value)
    if len(items) != 3:
        raise ValueError(f"{fn}: {name}: expected (x, y, yaw), got {len(items)} values")
    return tuple(_number(fn, f"{name}[{i}]", v, -1e6, 1e6, "m" if i < 2 else "rad")
                 for i, v in enumerate(items))


def _mapping(fn, name, value):
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise TypeError(f"{fn}: {name}: expected a dict, got {type(value).__name__} "
                        f"{_show(value)}")
    for k in value:
        _text(fn, f"{name} key", k)
    return value


def _gains(fn, value):
    if value is None or isinstance(value, (str, _os.PathLike)):
        return None if value is None else _os.fspath(value)
    g = _mapping(fn, "gains", value)
    return {k: _number(fn, f"gains[{k!r}]", v, 0.0, 1e6, lo_open=True)
            for k, v in g.items()}


_DISTURBANCE_RANGES = {"wheel_speed_noise": (0.0, 1e3, "rad/s"), "slip": (0.0, 0.999999, ""),
                       "initial_position_std": (0.0, 1e3, "m"),
                       "initial_yaw_std": (0.0, 1e3, "rad")}


def _disturbances(fn, value):
    if value is None:
        return None
    d = dict(_mapping(fn, "disturbances", value))
    for k, v in d.items():
        if k == "seed":
            d[k] = _integer(fn, "disturbances['seed']", v, 0, 2**64 - 1)
        elif k == "initial_offset":
            d[k] = _pose(fn, "disturbances['initial_offset']", v)
        elif k in _DISTURBANCE_RANGES:
            lo, hi, unit = _DISTURBANCE_RANGES[k]
            d[k] = _number(fn, f"disturbances[{k!r}]", v, lo, hi, unit)
    return d  # unknown names: the library's InvalidArgument lists the known ones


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
    fn = "load_scene"
    path = _path(fn, "path", path)
    o = dict(overrides)
    for k in ("start", "goal"):
        if k in o:
            if o[k] is None:
                raise TypeError(f"{fn}: {k}: expected (x, y, yaw), got None")
            o[k] = _pose(fn, k, o[k])
    for k in ("wheel_radius", "half_axle", "max_wheel_speed"):
        if k in o:
            o[k] = _number(fn, k, o[k], 0.0, 1e6, lo_open=True)
    if "resolution" in o:
        o["resolution"] = _number(fn, "resolution", o["resolution"], 1e-4, 1e3, "m")
    if "threshold" in o:
        o["threshold"] = _number(fn, "threshold", o["threshold"], 0.0, 1.0)
    if "unknown_free" in o:
        o["unknown_free"] = _flag(fn, "unknown_free", o["unknown_free"])
    if "footprint" in o and isinstance(o["footprint"], _os.PathLike):
        o["footprint"] = _os.fspath(o["footprint"])
    return _wmrnav.load_scene(path, **o)


def plan(scene, planner="wmrnav::AStar", smooth="bspline", time=10.0, start=None, goal=None,
         params=None, margin=0.15, order=3, record_expanded=False):
    """Plans from the scene's start to its goal (or start=/goal=) with any registered planner
    (planners()), then smooths with the footprint-verified B-spline unless smooth=None.

    params: the planner's OMPL ParamSet, e.g. {"resolution": 0.1} or {"range": 0.5}; unknown
    names raise InvalidArgument listing the planner's parameters. margin: footprint safety
    margin [m], relaxed down to 0 when no path exists with it. Returns a PlanResult."""
    fn = "plan"
    if not isinstance(scene, Scene):
        raise TypeError(f"{fn}: scene: expected a wmrnav.Scene (load_scene), got "
                        f"{type(scene).__name__}")
    if smooth is not None and smooth is not False and smooth not in ("bspline", "none"):
        raise (ValueError if isinstance(smooth, str) else TypeError)(
            f"{fn}: smooth: expected \"bspline\", \"none\" or None, got {_show(smooth)}")
    return PlanResult(**_wmrnav.plan(
        scene, _text(fn, "planner", planner), smooth,
        _number(fn, "time", time, 1e-6, _MAX_TIME, "s"), _pose(fn, "start", start),
        _pose(fn, "goal", goal), dict(_mapping(fn, "params", params)),
        _number(fn, "margin", margin, 0.0, _MAX_MARGIN, "m"), _integer(fn, "order", order, 3, 8),
        _flag(fn, "record_expanded", record_expanded)))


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
    fn = "track"
    if not isinstance(scene, Scene):
        raise TypeError(f"{fn}: scene: expected a wmrnav.Scene (load_scene), got "
                        f"{type(scene).__name__}")
    timeout = None if timeout is None else _number(fn, "timeout", timeout, 1e-3, 1e6, "s")
    return TrackResult(**_wmrnav.track(
        scene, path, _text(fn, "controller", controller), _gains(fn, gains),
        _disturbances(fn, disturbances), _number(fn, "rate", rate, 0.1, 1e5, "Hz"), timeout,
        _pose(fn, "start", start)))


def tune(config=None, generations=None, population=None, seed=None, threads=None,
         on_generation=None):
    """Binary GA over the fuzzy tracker's scaling factors (paper eq. 27), minimising the tracking
    cost of the tuning config (default: share/wmrnav/config/tuning/default.yaml).

    on_generation(stats) is called after every generation with a dict (generation, best_cost,
    best_fitness, average_fitness, best_genes, ...); raising in it stops the run. Returns a dict
    with best_gains, best_cost, best_generation, evaluations and history."""
    fn = "tune"
    config = None if config is None else _path(fn, "config", config)
    generations = None if generations is None else _integer(fn, "generations", generations, 1,
                                                            1000000)
    population = None if population is None else _integer(fn, "population", population, 2,
                                                          1000000)
    seed = None if seed is None else _integer(fn, "seed", seed, 0, 2**63 - 1)
    threads = None if threads is None else _integer(fn, "threads", threads, 0, _MAX_THREADS)
    if on_generation is not None and not callable(on_generation):
        raise TypeError(f"{fn}: on_generation: expected a callable, got "
                        f"{type(on_generation).__name__}")
    return _wmrnav.tune(config, generations, population, seed, threads, on_generation)


def planners():
    """Names accepted by plan(planner=...): OMPL's geometric planners and wmrnav's plugins."""
    return _wmrnav.planners()


def controllers():
    """Names accepted by track(controller=...)."""
    return _wmrnav.controllers()
