# Smoke sweep run by the test suite (tests/bench): two shipped scenes, A*, A* + B-spline and
# three stock planners, a few short runs. Must finish well under two minutes on 2 cores.
name: smoke
time_limit: 1.0
memory_limit: 2048
runs: 2
seed: 7
planner_configs:
  AStar:
    type: wmrnav::AStar
  AStarBSpline:
    type: wmrnav::Smoothed(wmrnav::AStar)
  RRTConnect:
    type: wmrnav::Simplified(geometric::RRTConnect)
  RRTstar:
    type: geometric::RRTstar
    range: 1.0
  # Not BIT*: Debian's libompl 1.5.2 BIT* segfaulted in longer sweeps (docs/bench/planners.md);
  # a crash here would make CI flaky.
  InformedRRTstar:
    type: geometric::InformedRRTstar
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
