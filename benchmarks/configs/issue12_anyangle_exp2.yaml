# Issue 12 (any-angle): exp2_benchmr_polygon reduced to A* + B-spline (automatic lattice, and the cell lattice
# with any_angle on) against InformedRRT* (5 s), clearance_weight 0, clearance_floor 0 (no clearance cost).
# docs/bench/astar.md "Issue 12: any-angle".
name: issue12_anyangle_exp2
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
  - file: ${WMRNAV_DATA_DIR}/polygon/parking1.svg
    footprint: ${WMRNAV_DATA_DIR}/polygon/car.svg
    goal_threshold: 0.01
    queries:
      - {start: [1.34, -7.01, 0], goal: [9.06, -12.46, -1.58]}
      - {start: [9.06, -12.46, -1.58], goal: [16.34, -7.01, 0]}
  - file: ${WMRNAV_DATA_DIR}/polygon/parking2.svg
    footprint: ${WMRNAV_DATA_DIR}/polygon/car.svg
    goal_threshold: 0.01
    queries:
      - {start: [1.32, -6.99, 0], goal: [12.23, -1.99, 1.57]}
      - {start: [1.32, -6.99, 0], goal: [14.82, -11.72, 1.57]}
  - file: ${WMRNAV_DATA_DIR}/polygon/parking3.svg
    footprint: ${WMRNAV_DATA_DIR}/polygon/car.svg
    goal_threshold: 0.01
    queries:
      - {start: [24.47, -11.72, 0], goal: [12.42, -9.11, 0]}
      - {start: [14.02, -11.72, 0], goal: [28.52, -15.45, 0]}
  - file: ${WMRNAV_DATA_DIR}/polygon/warehouse.svg
    footprint: ${WMRNAV_DATA_DIR}/polygon/warehouse_robot.svg
    goal_threshold: 0.01
    queries:
      - {start: [8.63, -7.62, -1.58], goal: [76.13, -9.67, -1.58]}
      - {start: [25.63, -40.17, 1.58], goal: [59.13, -40.17, 1.58]}
