# Small sweep for the sharding test: 2 scenes x (1 + 2 queries) x 2 time limits x 3 planners.
name: shardtest
time_limit: [0.2, 0.3]
runs: 2
seed: 3
planner_configs:
  RRTConnect: {type: geometric::RRTConnect}
  RRT: {type: geometric::RRT, range: 2.0}
  Simplified: {type: wmrnav::Simplified(geometric::RRTConnect)}
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
    queries:
      - {start: [2.0, 2.0, 0.0], goal: [23.0, 17.0, 1.5708]}
      - {start: [2.0, 10.0, 0.0], goal: [23.0, 10.0, 0.0]}
