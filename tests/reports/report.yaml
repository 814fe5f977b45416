# Small sweep for the report tests (tests/reports): one solvable scene, one where a wall blocks
# the goal (A* proves it unreachable, RRTConnect keeps an
# approximate path), a few seconds in total.
name: report_test
time_limit: 0.3
memory_limit: 2048
runs: 2
seed: 11
planner_configs:
  AStar: {type: wmrnav::AStar, resolution: 0.2}
  AStarBSpline: {type: wmrnav::Smoothed(wmrnav::AStar), resolution: 0.2}
  RRTConnect: {type: geometric::RRTConnect, range: 2.0}
scenes:
  - file: ../../maps/default.yaml
  - file: blocked.yaml
