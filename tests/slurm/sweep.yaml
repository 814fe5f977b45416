# Tiny sweep for the Slurm test (tests/slurm): deterministic A* and an easy RRTConnect query,
# a few seconds of planning in total, so merged and single-process databases must agree. The
# limit is generous (both planners solve in well under 0.1 s CPU) so a loaded machine cannot turn
# a solved run into a time-out in one of the two sweeps (seen at load 17 with 0.5 s).
name: slurm_test
time_limit: 5.0
memory_limit: 2048
runs: 2
seed: 3
planner_configs:
  AStar: {type: wmrnav::AStar, resolution: 0.2}
  RRTConnect: {type: geometric::RRTConnect, range: 2.0}
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
