# ETA test (tests/reports): A* finishes in milliseconds, RRT* (anytime) uses its whole limit.
name: eta_test
time_limit: 0.5
memory_limit: 2048
runs: 3
seed: 5
planner_configs:
  AStar: {type: wmrnav::AStar, resolution: 0.2}
  RRTstar: {type: geometric::RRTstar, range: 2.0}
scenes:
  - file: ../../maps/default.yaml
