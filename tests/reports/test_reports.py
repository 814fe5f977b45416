"""Reports fit for a paper, on a real small sweep (report.yaml): per-query tables with quartiles
and failure reasons, one figure per metric at column width, sane axes, the OMPL version in the
database, --quiet that is quiet, helpful --help texts, clear errors on empty databases, and the
self-contained HTML page rendered by headless Chromium (no errors, every image loads)."""
import html
import json
import os
import re
import shutil
import sqlite3
import struct
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PY = ROOT / "python"
CLI = os.environ.get("WMRNAV_CLI", str(ROOT / "build" / "wmrnav"))
STATS = "/usr/bin/ompl_benchmark_statistics"
sys.path.insert(0, str(PY))
import bench_report  # noqa: E402


def run(cmd, **kw):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300, **kw)


@pytest.fixture(scope="module")
def sweep():
    work = Path(os.environ.get("WMRNAV_TEST_WORK", "/tmp/wmrnav_report_test"))
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    p = run([CLI, "bench", HERE / "report.yaml", "--out", work / "out", "--report",
             work / "report", "--quiet"])
    assert p.returncode == 0, p.stdout + p.stderr
    return work, p


def png_size(path):
    data = Path(path).read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_help_texts_are_complete():
    for script in ("bench_report.py", "bench_summary.py", "track_report.py"):
        p = run(["/usr/bin/python3", PY / script, "--help"])
        assert p.returncode == 0, script + ": " + p.stderr
        assert "usage:" in p.stdout
    text = run(["/usr/bin/python3", PY / "bench_report.py", "--help"]).stdout
    description = text.split("positional arguments")[0]
    assert description.rstrip().endswith(".")  # not cut mid-sentence
    assert "time-out" in description and "quartile" in description


def test_empty_and_missing_databases_are_errors(tmp_path):
    db = tmp_path / "empty.db"
    con = sqlite3.connect(db)
    con.executescript(
        "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name TEXT, timelimit REAL);"
        "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name TEXT);"
        "CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER,"
        " time REAL, solved INTEGER);")
    con.close()
    for script in ("bench_summary.py", "bench_report.py"):
        extra = [tmp_path / "out"] if script == "bench_report.py" else []
        p = run(["/usr/bin/python3", PY / script, db] + extra)
        assert p.returncode == 2 and "holds no runs" in p.stderr, script + p.stdout + p.stderr
        p = run(["/usr/bin/python3", PY / script, tmp_path / "missing.db"] + extra)
        assert p.returncode == 2 and "no such database" in p.stderr


def test_quiet_bench_prints_no_command_lines(sweep):
    _, p = sweep
    assert "+ " not in p.stderr and "/usr/bin/python3" not in p.stderr, p.stderr
    assert "report" in p.stdout


def test_database_version_column_has_the_ompl_version(sweep):
    work, _ = sweep
    con = sqlite3.connect(work / "report" / "benchmark.db")
    versions = {v for (v,) in con.execute("SELECT version FROM experiments")}
    assert len(versions) == 1
    assert re.fullmatch(r"OMPL \d+\.\d+\.\d+", versions.pop())


def section(md, heading):
    start = md.index(heading)
    end = md.find("\n### ", start + 1)
    return md[start:end if end > 0 else len(md)]


def row(text, planner):
    return next(l for l in text.splitlines() if l.startswith("| %s |" % planner))


def test_per_query_tables_with_quartiles_and_failure_reasons(sweep):
    work, _ = sweep
    md = (work / "report" / "index.md").read_text()
    ok = section(md, "### default/q0, 0.3 s")
    quart = re.compile(r"\d[\d.e+-]* \[\d[\d.e+-]*, \d[\d.e+-]*\]")
    for planner in ("AStar", "AStarBSpline", "RRTConnect"):
        cells = [c.strip() for c in row(ok, planner).strip("|").split("|")]
        assert cells[1] == "2", cells
        assert cells[2] == "2 (100 %)" and cells[3] == "–", cells
        assert all(quart.fullmatch(c) for c in cells[4:8]), cells
    blocked = section(md, "### blocked/q0, 0.3 s")
    # RRTConnect keeps its closest approach at the time limit; A* proves the goal unreachable.
    assert "| 2 | 0 (0 %) | approximate ×2 |" in row(blocked, "RRTConnect")
    assert "| 2 | 0 (0 %) | abort (unreachable) ×2 |" in row(blocked, "AStar")
    summary = run(["/usr/bin/python3", PY / "bench_summary.py", work / "report" / "benchmark.db",
                   "--reference", "AStar"])
    assert summary.returncode == 0 and "approximate ×2" in summary.stdout, summary.stdout


def test_summary_has_min_and_median_clearance_columns(sweep):
    work, _ = sweep
    summary = run(["/usr/bin/python3", PY / "bench_summary.py", work / "report" / "benchmark.db"])
    assert summary.returncode == 0, summary.stderr
    header = next(l for l in summary.stdout.splitlines() if l.startswith("| planner |"))
    names = [c.strip() for c in header.strip("|").split("|")]
    i, j = names.index("min clearance [m]"), names.index("median clearance [m]")
    for planner in ("AStar", "AStarBSpline"):
        cells = [c.strip() for c in row(summary.stdout, planner).strip("|").split("|")]
        # The solvable scene's paths (real footprint, 500 states): a median never below the min.
        lo, mid = float(cells[i]), float(cells[j])
        assert 0.0 <= lo <= mid < 10.0, cells
    con = sqlite3.connect(work / "report" / "benchmark.db")
    cols = {r[1] for r in con.execute("PRAGMA table_info(runs)")}
    assert {"min_clearance", "median_clearance", "smoothing_clearance_margin"} <= cols, cols


def test_failure_reasons_from_ompl_status():
    base = {"success": False, "solved": 0, "approximate_solution": 0, "footprint_collision": 0,
            "time": 1.0, "timelimit": 1.0}
    reason = bench_report.failure_reason
    assert reason(dict(base, status=4)) == "time-out"
    assert reason(dict(base, status=8)) == "abort (unreachable)"  # "Unknown status" in the db
    assert reason(dict(base, status=1)) == "invalid start"
    assert reason(dict(base, status=7)) == "crash"
    assert reason(dict(base, status=5, approximate_solution=1)) == "approximate"
    assert reason(dict(base, status=6, solved=1, footprint_collision=1)) == "collision"
    assert reason(dict(base, status=None)) == "time-out"  # no status column: from the time
    assert reason(dict(base, status=None, time=0.1)) == "no solution"
    assert reason(dict(base, success=True, status=6, solved=1)) is None


def test_one_figure_per_metric_at_paper_size(sweep):
    work, _ = sweep
    rep = work / "report"
    for metric in ("success", "time", "path_length", "max_curvature", "min_clearance"):
        png = rep / ("t0.3s_%s.png" % metric)
        assert png.exists() and png.with_suffix(".pdf").exists(), metric
        w, h = png_size(png)
        # 3.5 in (column) or 7.16 in (two columns) at 200 dpi
        assert w in (700, 1432) and 400 <= h <= 800, (metric, w, h)
    paths = sorted(rep.glob("t0.3s_*_paths.png"))
    assert len(paths) == 2 and png_size(paths[0])[0] == 700


def test_axes_are_sane():
    plt = bench_report.use_matplotlib()
    fig, ax = plt.subplots()
    # Straight paths have curvature 1e-13 (rounding): linear axis from 0, not log down to 1e-13.
    bench_report.axis_scale(ax, "max_curvature", [[1e-13, 0.0], [0.5, 2.0]])
    assert ax.get_yscale() == "linear"
    fig2, ax2 = plt.subplots()
    bench_report.axis_scale(ax2, "time", [[2e-4, 3e-4], [0.2, 0.3]])
    assert ax2.get_yscale() == "log" and ax2.get_ylim() == pytest.approx((1e-4, 1.0))
    fig3, ax3 = plt.subplots()
    bench_report.axis_scale(ax3, "path_length", [[20.0, 21.0], [25.0]])
    assert ax3.get_yscale() == "linear"
    plt.close("all")
    assert bench_report.PAPER_RC["font.size"] >= 9 and bench_report.PAPER_RC["xtick.labelsize"] >= 9


CHECK = """<script>
window.addEventListener('load', () => {
  const imgs = Array.from(document.images);
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt);
  const pre = document.createElement('pre');
  pre.id = 'render-check';
  pre.textContent = JSON.stringify({images: imgs.length, broken: broken,
    errors: window.__renderErrors, tables: document.querySelectorAll('table').length});
  document.body.appendChild(pre);
});
</script>"""
TRAP = ("<script>window.__renderErrors = []; window.addEventListener('error', e => "
        "window.__renderErrors.push(String(e.message || (e.target && e.target.alt))), true);"
        "</script>")


def test_html_page_renders_in_headless_chromium(sweep, tmp_path):
    work, _ = sweep
    page = (work / "report" / "index.html").read_text()
    # Self-contained: every image inline, nothing fetched from elsewhere.
    srcs = re.findall(r'<img [^>]*src="([^"]*)"', page)
    assert srcs and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert not re.search(r'(src|href)="(https?:|file:|//)', page)
    probe = tmp_path / "probe.html"
    probe.write_text(page.replace("<head>", "<head>" + TRAP, 1).replace("</body>",
                                                                         CHECK + "</body>", 1))
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--user-data-dir=%s" % (tmp_path / "profile"),
           "--enable-logging=stderr", "--v=0", "--virtual-time-budget=10000", "--dump-dom",
           probe.as_uri()]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, HOME=str(tmp_path)))
    assert p.returncode == 0, p.stderr[-2000:]
    m = re.search(r'<pre id="render-check">(.*?)</pre>', p.stdout, re.S)
    assert m, "the check script did not run:\n" + p.stdout[-1000:] + p.stderr[-2000:]
    result = json.loads(html.unescape(m.group(1)))
    assert result["images"] == len(srcs) and result["broken"] == [], result
    assert result["errors"] == [], result
    assert result["tables"] >= 3
    console = [l for l in p.stderr.splitlines() if "CONSOLE" in l]
    assert not console, console


def test_eta_accounts_for_anytime_planners(tmp_path):
    # Without a TTY the runner prints one progress line per planner config. When RRT* starts,
    # only fast A* runs have finished; its 3 x 0.5 s still lie ahead (a pooled rate said 00:00).
    p = run([CLI, "bench", HERE / "eta.yaml", "--out", tmp_path / "out"])
    assert p.returncode == 0, p.stderr
    line = next(l for l in p.stderr.splitlines() if "| RRTstar run 1/3" in l)
    m = re.search(r"ETA (\d+):(\d+)", line)
    assert m, line
    eta = 60 * int(m.group(1)) + int(m.group(2))
    assert eta >= 1, line
