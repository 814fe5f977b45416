"""Runs python/plot_tracking.py on small synthetic `wmrnav track --json` reports."""
import json
import math
import struct
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "python" / "plot_tracking.py"
COLUMNS = ["t", "x", "y", "yaw", "u_R", "u_L", "ideal_u_R", "ideal_u_L",
           "cross_track_error", "heading_error"]


def report(path, phase=0.0, rows=None, columns=COLUMNS):
    """A report shaped like src/cli/Report.cpp writes it: 4 s at 50 Hz on an arc."""
    if rows is None:
        rows = []
        for i in range(200):
            t = i / 50.0
            ideal_r, ideal_l = 11.0, 9.0
            rows.append([t, 0.5 * t, 0.0, 0.0,
                         ideal_r + math.sin(3 * t + phase), ideal_l - math.sin(3 * t + phase),
                         ideal_r, ideal_l, 0.02 * math.sin(2 * t + phase), 0.0])
    doc = {"scene": "synthetic", "status": "Exact solution",
           "tracking": {"controller": "fuzzy",
                        "metrics": {"success": True, "time_to_goal_s": 4.0,
                                    "rms_cross_track_error": 0.014},
                        "trace": {"columns": columns, "rows": rows}}}
    path.write_text(json.dumps(doc))
    return path


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def test_single_run_default_size(tmp_path):
    out = tmp_path / "wheels.png"
    r = run(report(tmp_path / "a.json"), "--out", out)
    assert r.returncode == 0, r.stderr
    assert png_size(out) == (1000, 800)


def test_compare_with_labels_and_custom_size(tmp_path):
    out = tmp_path / "cmp.png"
    r = run(report(tmp_path / "a.json"), "--compare", report(tmp_path / "b.json", phase=1.0),
            "--labels", "tuned,default", "--width", "6", "--height", "4.5", "--dpi", "80",
            "--title", "tuned vs default", "--out", out)
    assert r.returncode == 0, r.stderr
    assert png_size(out) == (480, 360)


def test_label_count_must_match(tmp_path):
    out = tmp_path / "x.png"
    r = run(report(tmp_path / "a.json"), "--compare", report(tmp_path / "b.json"),
            "--labels", "only_one", "--out", out)
    assert r.returncode != 0
    assert "--labels" in r.stderr
    assert not out.exists()


def test_missing_column_is_an_error(tmp_path):
    cols = [c for c in COLUMNS if c != "ideal_u_L"]
    bad = report(tmp_path / "bad.json", rows=[[0.0] * len(cols)], columns=cols)
    out = tmp_path / "x.png"
    r = run(bad, "--out", out)
    assert r.returncode != 0
    assert "ideal_u_L" in r.stderr
    assert not out.exists()


def test_report_without_tracking_is_an_error(tmp_path):
    p = tmp_path / "plan_only.json"
    p.write_text(json.dumps({"scene": "s", "status": "Timeout"}))
    out = tmp_path / "x.png"
    r = run(p, "--out", out)
    assert r.returncode != 0
    assert "no tracking trace" in r.stderr
    assert not out.exists()
