"""Argument validation of the Python API (issue 15 item 1): a wrong type raises TypeError, a
non-finite or out-of-range value ValueError; the message is one line naming the function and the
argument, and nothing runs in C++ first. Ranges are the CLI's (docs/hardening.md). Run from the
build tree (PYTHONPATH=<build>/python) by ctest entry python_args."""
import math
from pathlib import Path

import numpy as np
import pytest

import wmrnav  # noqa: E402  (PYTHONPATH=<build>/python)

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = ROOT / "maps" / "default.yaml"
TUNING = ROOT / "config" / "tuning" / "default.yaml"


@pytest.fixture(scope="module")
def scene():
    return wmrnav.load_scene(DEFAULT)


@pytest.fixture(scope="module")
def path(scene):
    r = wmrnav.plan(scene, smooth=None, time=5.0)
    assert r.solved
    return r.raw_path


def one_line(excinfo, *fragments):
    text = str(excinfo.value)
    assert "\n" not in text, text
    for f in fragments:
        assert f in text, text


NAN, INF = math.nan, math.inf


@pytest.mark.parametrize("kwargs, exc, fragments", [
    ({"time": NAN}, ValueError, ["plan: time:", "[1e-06, 1e+06] s", "nan"]),
    ({"time": 0}, ValueError, ["plan: time:"]),
    ({"time": 1e300}, ValueError, ["plan: time:"]),
    ({"time": "5"}, TypeError, ["plan: time: expected a number, got str '5'"]),
    ({"time": None}, TypeError, ["plan: time:"]),
    ({"time": True}, TypeError, ["plan: time:"]),
    ({"margin": -1}, ValueError, ["plan: margin:", "[0, 1000] m"]),
    ({"margin": INF}, ValueError, ["plan: margin:"]),
    ({"margin": [0.1]}, TypeError, ["plan: margin: expected a number, got list"]),
    ({"order": 2}, ValueError, ["plan: order: expected an integer in [3, 8], got 2"]),
    ({"order": 3.5}, TypeError, ["plan: order: expected an integer, got float"]),
    ({"start": (NAN, 1, 0)}, ValueError, ["plan: start[0]:", "nan"]),
    ({"goal": (1, 2)}, ValueError, ["plan: goal: expected (x, y, yaw), got 2 values"]),
    ({"goal": "1,2,0"}, TypeError, ["plan: goal: expected (x, y, yaw), got str"]),
    ({"goal": (1e300, 1, 0)}, ValueError, ["plan: goal[0]:", "[-1e+06, 1e+06] m"]),
    ({"planner": 3}, TypeError, ["plan: planner: expected a string, got int"]),
    ({"params": [("range", 1)]}, TypeError, ["plan: params: expected a dict, got list"]),
    ({"smooth": "cubic"}, ValueError, ["plan: smooth:", "'cubic'"]),
    ({"smooth": 1}, TypeError, ["plan: smooth:"]),
    ({"record_expanded": "yes"}, TypeError, ["plan: record_expanded: expected True or False"]),
])
def test_plan_arguments(scene, kwargs, exc, fragments):
    with pytest.raises(exc) as e:
        wmrnav.plan(scene, **kwargs)
    one_line(e, *fragments)


def test_plan_scene_must_be_a_scene():
    with pytest.raises(TypeError) as e:
        wmrnav.plan(str(DEFAULT))
    one_line(e, "plan: scene: expected a wmrnav.Scene")


def test_numpy_numbers_are_numbers(scene):
    r = wmrnav.plan(scene, smooth=None, time=np.float64(5.0), margin=np.float32(0.0),
                    order=np.int64(3), start=np.array([1.5, 1.5, 0.0]))
    assert r.solved


@pytest.mark.parametrize("kwargs, exc, fragments", [
    ({"rate": NAN}, ValueError, ["track: rate:", "[0.1, 100000] Hz"]),
    ({"rate": 1e9}, ValueError, ["track: rate:"]),
    ({"rate": "50"}, TypeError, ["track: rate: expected a number, got str"]),
    ({"timeout": -1}, ValueError, ["track: timeout:", "s, got -1"]),
    ({"timeout": INF}, ValueError, ["track: timeout:"]),
    ({"start": (0, 0, NAN)}, ValueError, ["track: start[2]:", "rad"]),
    ({"controller": None}, TypeError, ["track: controller: expected a string"]),
    ({"gains": {"K_d": NAN}}, ValueError, ["track: gains['K_d']:", "(0, 1e+06]"]),
    ({"gains": {"K_d": 0}}, ValueError, ["track: gains['K_d']:"]),
    ({"gains": {"K_d": "1"}}, TypeError, ["track: gains['K_d']: expected a number"]),
    ({"gains": [1, 2]}, TypeError, ["track: gains: expected a dict"]),
    ({"disturbances": {"seed": -1}}, ValueError, ["track: disturbances['seed']:"]),
    ({"disturbances": {"seed": 1.5}}, TypeError, ["track: disturbances['seed']: expected an int"]),
    ({"disturbances": {"slip": 1.0}}, ValueError, ["track: disturbances['slip']:"]),
    ({"disturbances": {"wheel_speed_noise": NAN}}, ValueError,
     ["track: disturbances['wheel_speed_noise']:"]),
    ({"disturbances": {"initial_offset": (0, INF, 0)}}, ValueError,
     ["track: disturbances['initial_offset'][1]:"]),
    ({"disturbances": "realistic"}, TypeError, ["track: disturbances: expected a dict"]),
])
def test_track_arguments(scene, path, kwargs, exc, fragments):
    with pytest.raises(exc) as e:
        wmrnav.track(scene, path, **kwargs)
    one_line(e, *fragments)


@pytest.mark.parametrize("kwargs, exc, fragments", [
    ({"generations": 0}, ValueError, ["tune: generations: expected an integer in [1, 1000000]"]),
    ({"generations": 2.0}, TypeError, ["tune: generations: expected an integer, got float"]),
    ({"population": 1}, ValueError, ["tune: population:", "[2, 1000000]"]),
    ({"population": -5}, ValueError, ["tune: population:"]),
    ({"seed": -1}, ValueError, ["tune: seed:"]),
    ({"threads": 100000}, ValueError, ["tune: threads: expected an integer in [0, 1024]"]),
    ({"threads": "4"}, TypeError, ["tune: threads: expected an integer, got str"]),
    ({"config": 7}, TypeError, ["tune: config: expected a file path, got int"]),
    ({"on_generation": 3}, TypeError, ["tune: on_generation: expected a callable"]),
])
def test_tune_arguments(kwargs, exc, fragments):
    with pytest.raises(exc) as e:
        wmrnav.tune(config=kwargs.pop("config", TUNING), **kwargs)
    one_line(e, *fragments)


@pytest.mark.parametrize("kwargs, exc, fragments", [
    ({"start": (1, NAN, 0)}, ValueError, ["load_scene: start[1]:"]),
    ({"goal": None}, TypeError, ["load_scene: goal:"]),
    ({"wheel_radius": 0}, ValueError, ["load_scene: wheel_radius:", "(0, 1e+06]"]),
    ({"half_axle": INF}, ValueError, ["load_scene: half_axle:"]),
    ({"max_wheel_speed": "fast"}, TypeError, ["load_scene: max_wheel_speed: expected a number"]),
    ({"resolution": 0}, ValueError, ["load_scene: resolution:", "[0.0001, 1000] m"]),
    ({"threshold": 1.5}, ValueError, ["load_scene: threshold:", "[0, 1]"]),
    ({"unknown_free": 1}, TypeError, ["load_scene: unknown_free: expected True or False"]),
])
def test_load_scene_arguments(kwargs, exc, fragments):
    with pytest.raises(exc) as e:
        wmrnav.load_scene(DEFAULT, **kwargs)
    one_line(e, *fragments)


def test_load_scene_path_type():
    with pytest.raises(TypeError) as e:
        wmrnav.load_scene(42)
    one_line(e, "load_scene: path: expected a file path, got int")
    assert wmrnav.load_scene(Path(DEFAULT)).name == "default"  # a PathLike is a path
