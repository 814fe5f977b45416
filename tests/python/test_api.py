"""The Python API (src/python, docs/python.md) against the real library: scenes, planning,
tracking, tuning, registries, exception mapping and GIL release. Run from the build tree
(PYTHONPATH=<build>/python) by ctest entry python_api."""
import os
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import wmrnav  # noqa: E402  (PYTHONPATH=<build>/python)

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = ROOT / "maps" / "default.yaml"
CLI = os.environ.get("WMRNAV_CLI")


@pytest.fixture(scope="module")
def scene():
    return wmrnav.load_scene(DEFAULT)


@pytest.fixture(scope="module")
def planned(scene):
    return wmrnav.plan(scene, time=5.0)


def test_registries_list_planners_and_controllers():
    planners = wmrnav.planners()
    assert "wmrnav::AStar" in planners  # built into the registry
    assert "geometric::RRTConnect" in planners
    controllers = wmrnav.controllers()
    assert {"fuzzy", "pure_pursuit", "kanayama"} <= set(controllers)


def test_scene_geometry_as_numpy(scene):
    assert scene.name == "default"
    assert scene.bounds == (0.0, 0.0, 20.0, 15.0)
    assert len(scene.obstacles) == 9
    wall = scene.obstacles[0]
    assert wall.shape == (4, 2)
    assert wall[:, 0].min() == pytest.approx(5.5) and wall[:, 0].max() == pytest.approx(6.5)
    assert scene.start == (1.5, 1.5, 0.0) and scene.goal == (18.5, 1.5, 0.0)
    assert scene.footprint.shape == (4, 2)
    assert np.ptp(scene.footprint[:, 0]) == pytest.approx(0.5)
    assert scene.grid is None
    assert scene.robot["wheel_radius"] == pytest.approx(0.05)


def test_grid_scene_and_overrides(tmp_path):
    m = tmp_path / "tiny.map"
    m.write_text("type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n")
    s = wmrnav.load_scene(m, start=(0.5, 0.5, 0.0), goal=(3.5, 2.5, 0.0))
    assert s.grid.shape == (3, 4) and s.grid.dtype == np.uint8
    assert int((s.grid != 0).sum()) == 2  # the two '@' cells are the only non-free cells
    assert s.grid_resolution == 1.0
    assert s.start == (0.5, 0.5, 0.0)
    r = wmrnav.plan(s, smooth=None, time=2.0)
    assert r.solved and r.smoothed_path is None
    assert r.raw_path[0, :2] == pytest.approx([0.5, 0.5])
    assert r.raw_path[-1, :2] == pytest.approx([3.5, 2.5])


def test_plan_returns_paths_metrics_and_timing(scene, planned):
    r = planned
    assert r.solved and r.status == "Exact solution"
    assert r.raw_path.ndim == 2 and r.raw_path.shape[1] == 3
    assert r.smoothed_path.shape[1] == 3 and len(r.smoothed_path) > 10
    for path in (r.raw_path, r.smoothed_path):
        assert path[0] == pytest.approx(scene.start, abs=1e-6)
        assert path[-1, :2] == pytest.approx(scene.goal[:2], abs=1e-6)
    # README: the shortest path is 25.4 m for a point, 26.5-27.3 m with clearance.
    assert 25.0 < r.metrics["raw"]["length"] < 30.0
    assert r.metrics["smoothed"]["collides"] is False
    assert r.smoothing["valid"]
    assert r.timing["planning"] > 0 and r.timing["smoothing"] > 0
    assert r.expansions > 0
    assert r.path is r.smoothed_path


def test_plan_params_start_goal_and_other_planners(scene):
    r = wmrnav.plan(scene, params={"resolution": 0.25}, smooth=None, goal=(18.5, 13.5, 0.0),
                    time=5.0)
    assert r.solved and r.raw_path[-1, :2] == pytest.approx([18.5, 13.5])
    rrt = wmrnav.plan(scene, planner="geometric::RRTConnect", params={"range": 2.0}, time=5.0)
    assert rrt.planner == "RRTConnect"
    assert rrt.solved and rrt.metrics["raw"]["collides"] is False


def test_invalid_start_is_a_status_not_an_exception(scene):
    r = wmrnav.plan(scene, start=(6.0, 4.0, 0.0), time=1.0)  # inside wall W1
    assert not r.solved and r.status == "Invalid start"
    assert r.raw_path.shape == (0, 3)


def test_errors_map_to_python_exceptions_with_the_library_message(scene, tmp_path):
    with pytest.raises(wmrnav.InvalidArgument, match="unknown override 'speed'"):
        wmrnav.load_scene(DEFAULT, speed=1.0)
    with pytest.raises(wmrnav.InvalidArgument, match="resolution"):
        wmrnav.plan(scene, params={"no_such_param": 1})
    with pytest.raises(wmrnav.InvalidArgument, match="geometric::RRTConnect"):
        wmrnav.plan(scene, planner="geometric::NoSuchPlanner")  # message lists known planners
    bad = tmp_path / "bad.yaml"
    bad.write_text("bounds: [0, 0, 1]\n")
    with pytest.raises(wmrnav.ParseError) as err:
        wmrnav.load_scene(bad)
    assert str(bad) in str(err.value)
    assert isinstance(err.value, wmrnav.Error) and isinstance(err.value, RuntimeError)
    if CLI:  # the CLI prints the same library message, prefixed
        cli = subprocess.run([CLI, "info", str(bad)], capture_output=True, text=True)
        assert cli.returncode == 2
        assert cli.stderr.strip() == "wmrnav: error: " + str(err.value)


def test_track_returns_time_series_and_metrics(scene, planned):
    run = wmrnav.track(scene, planned)
    assert run.controller and run.failure == ""
    m = run.metrics
    assert m["success"] and m["final_position_error"] < 0.1 and not m["collided"]
    n = m["steps"]
    for key in ("t", "x", "y", "yaw", "u_right", "u_left", "u_right_ideal", "cross_track"):
        assert getattr(run, key).shape == (n,), key
    assert np.all(np.diff(run.t) > 0) and run.t[1] - run.t[0] == pytest.approx(1 / 50)
    assert abs(run.x[-1] - scene.goal[0]) < 0.1 and abs(run.y[-1] - scene.goal[1]) < 0.1
    assert m["rms_cross_track"] < 0.1


def test_track_gains_disturbances_and_controllers(scene, planned):
    path = planned.smoothed_path
    slow = wmrnav.track(scene, path, gains={"K_v": 0.5})  # default 0.7 m/s
    normal = wmrnav.track(scene, path)
    assert slow.metrics["success"] and normal.metrics["success"]
    assert slow.metrics["time_to_goal"] > 1.15 * normal.metrics["time_to_goal"]
    alias = wmrnav.track(scene, path, gains={"Kv": 0.5})  # each gain also without the "_"
    assert np.array_equal(alias.x, slow.x)
    with pytest.raises(wmrnav.InvalidArgument, match=r"unknown name 'K_x' \(known: K_d, K_theta"):
        wmrnav.track(scene, path, gains={"K_x": 1.0})
    coarse = wmrnav.track(scene, path, rate=25.0)
    assert coarse.t[1] == pytest.approx(1 / 25)
    from_file = wmrnav.track(scene, path, gains=str(ROOT / "config" / "gains" / "default.yaml"))
    assert np.array_equal(from_file.x, normal.x)  # the file holds the defaults
    noisy = wmrnav.track(scene, path, disturbances={"wheel_speed_noise": 1.0, "seed": 3})
    again = wmrnav.track(scene, path, disturbances={"wheel_speed_noise": 1.0, "seed": 3})
    assert np.array_equal(noisy.x, again.x)  # seeded
    assert not np.array_equal(noisy.x, normal.x[: len(noisy.x)]) or len(noisy.x) != len(normal.x)
    pp = wmrnav.track(scene, path, controller="pure_pursuit")
    assert pp.metrics["success"]
    with pytest.raises(wmrnav.InvalidArgument, match="fuzzy controller only"):
        wmrnav.track(scene, path, controller="pure_pursuit", gains={"K_v": 0.5})
    with pytest.raises(wmrnav.InvalidArgument, match="unknown name 'wind'"):
        wmrnav.track(scene, path, disturbances={"wind": 1.0})
    with pytest.raises(wmrnav.InvalidArgument, match="N x 3"):
        wmrnav.track(scene, np.zeros((4, 2)))


def test_track_failure_reason(scene, planned):
    short = wmrnav.track(scene, planned.smoothed_path, timeout=5.0)
    assert not short.metrics["success"] and short.metrics["timed_out"]
    assert short.failure == "time-out"
    assert short.t[-1] <= 5.0 + 1e-9


def test_tune_with_callback(tmp_path):
    seen = []
    res = wmrnav.tune(generations=2, population=4, seed=5, threads=1,
                      on_generation=lambda g: seen.append(g))
    assert [g["generation"] for g in seen] == [1, 2]
    assert len(res["history"]) == 2
    assert res["best_cost"] == pytest.approx(min(g["best_cost"] for g in seen))
    assert set(res["best_gains"]) == {"K_d", "K_theta", "K_vartheta", "K_v", "K_omega"}
    again = wmrnav.tune(generations=2, population=4, seed=5, threads=2)
    assert again["best_gains"] == res["best_gains"]  # threads do not change the result

    def stop(g):
        raise KeyboardInterrupt("stop here")

    with pytest.raises(KeyboardInterrupt, match="stop here"):
        wmrnav.tune(generations=3, population=4, threads=1, on_generation=stop)


def test_gil_is_released_while_planning(scene):
    # RRT* uses its whole time budget; with the GIL held the main thread could not run at all.
    done = threading.Event()
    out = {}

    def work():
        out["r"] = wmrnav.plan(scene, planner="geometric::RRTstar", smooth=None, time=0.5)
        done.set()

    t = threading.Thread(target=work)
    iterations = 0
    t.start()
    while not done.is_set():
        iterations += 1
    t.join()
    assert out["r"].solved or out["r"].status
    assert iterations > 10000


def test_demo_example_writes_the_picture(tmp_path):
    out = tmp_path / "demo.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    subprocess.run(["/usr/bin/python3", str(ROOT / "examples" / "python" / "demo.py"),
                    "--out", str(out)], check=True, env=env, timeout=300)
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width >= 800 and height >= 500
