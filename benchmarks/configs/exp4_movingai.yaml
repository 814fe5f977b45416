# Experiment 4: MovingAI maps, point robot on the 2-D grid (x, y), a few scenario lines per map
# (the last buckets: the longest problems). 1 s limit only.
name: exp4_movingai
time_limit: 1.0
memory_limit: 4096
runs: 3
seed: 1
planner_configs:
  AStar:
    type: wmrnav::AStar
  AStarBSpline:
    type: wmrnav::Smoothed(wmrnav::AStar)
  RRTConnect:
    type: wmrnav::Simplified(geometric::RRTConnect)
  RRTstar:
    type: geometric::RRTstar
  # kBITstar (geometric::BITstar) left out: it segfaulted inside libompl 1.5.2 on these maps
  # (first 5 s run on parking1 and first run on 8room_000), taking the sweep down with it.
scenes:
  - file: "${WMRNAV_DATA_DIR}/movingai/8room_000.map"
    state_space: realvector
    goal_threshold: 0.01
    movingai_scenarios: {file: "${WMRNAV_DATA_DIR}/movingai/8room_000.map.scen", lines: [100, 500, 900]}
  - file: "${WMRNAV_DATA_DIR}/movingai/den312d.map"
    state_space: realvector
    goal_threshold: 0.01
    movingai_scenarios: {file: "${WMRNAV_DATA_DIR}/movingai/den312d.map.scen", lines: [100, 200, 290]}
  - file: "${WMRNAV_DATA_DIR}/movingai_street/Berlin_0_256.map"
    state_space: realvector
    goal_threshold: 0.01
    movingai_scenarios: {file: "${WMRNAV_DATA_DIR}/movingai_street/Berlin_0_256.map.scen", lines: [100, 500, 900]}
