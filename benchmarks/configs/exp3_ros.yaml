# Experiment 3: ROS map_server maps with a TurtleBot3-Waffle-sized footprint (0.30 m x 0.30 m)
# and hand-picked queries (checked valid on load). Unknown cells are blocked.
name: exp3_ros
time_limit: [1.0, 5.0]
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
  RRTConnectBSpline:
    type: wmrnav::Smoothed(geometric::RRTConnect)
    simplify: 1
  RRTstar:
    type: geometric::RRTstar
  InformedRRTstar:
    type: geometric::InformedRRTstar
  # kBITstar (geometric::BITstar) left out: it segfaulted inside libompl 1.5.2 on
  # ros_warehouse (query 1, first 1 s run), taking the sweep down with it.
  PRMstar:
    type: geometric::PRMstar
  LazyPRMstar:
    type: geometric::LazyPRMstar
  KPIECE1:
    type: geometric::KPIECE1
scenes:
  - file: ${WMRNAV_DATA_DIR}/ros/warehouse.yaml
    name: ros_warehouse
    footprint: {rectangle: [0.30, 0.30]}
    queries:
      - {start: [-12.0, -20.0, 1.5708], goal: [12.0, 15.0, 0.0]}
      - {start: [-5.5, -10.0, 1.5708], goal: [2.0, -10.0, -1.5708]}
  - file: ${WMRNAV_DATA_DIR}/ros/depot.yaml
    name: ros_depot
    footprint: {rectangle: [0.30, 0.30]}
    queries:
      - {start: [2.0, 2.0, 0.0], goal: [28.0, 13.0, 0.0]}
      - {start: [17.0, 3.2, 1.5708], goal: [5.0, 12.0, 3.14159]}
  - file: ${WMRNAV_DATA_DIR}/ros/tb3_sandbox.yaml
    name: ros_tb3_sandbox
    footprint: {rectangle: [0.30, 0.30]}
    queries:
      - {start: [-2.0, 0.0, 0.0], goal: [2.0, 0.0, 0.0]}
      - {start: [-0.55, -2.0, 1.5708], goal: [0.55, 2.0, 1.5708]}
