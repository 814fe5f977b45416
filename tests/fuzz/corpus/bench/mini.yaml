name: mini
time_limit: 0.5
runs: 2
seed: 3
planner_configs:
  AStar: {type: wmrnav::AStar, resolution: 0.1}
  RRT: {type: geometric::RRTConnect, range: 0.5}
scenes:
  - file: ../../maps/default.yaml
    queries:
      - {start: [1.5, 1.5, 0], goal: [18.5, 1.5, 0]}
