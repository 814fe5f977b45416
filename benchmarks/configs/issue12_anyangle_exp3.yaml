# Issue 12 (any-angle): exp3_ros reduced to A* + B-spline (automatic lattice, and the cell lattice
# with any_angle on) against InformedRRT* (5 s), clearance_weight 0, clearance_floor 0 (no clearance cost).
# docs/bench/astar.md "Issue 12: any-angle".
name: issue12_anyangle_exp3
time_limit: [5.0]
memory_limit: 4096
runs: 2
seed: 1
planner_configs:
  AStarBSpline:
    type: wmrnav::Smoothed(wmrnav::AStar)
    clearance_weight: 0
    clearance_floor: "0"
  AStarBSplineCell:
    type: wmrnav::Smoothed(wmrnav::AStar)
    lattice: cell
    any_angle: 1
    clearance_weight: 0
    clearance_floor: "0"
  InformedRRTstar:
    type: geometric::InformedRRTstar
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
