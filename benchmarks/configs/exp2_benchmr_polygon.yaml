# Experiment 2: Bench-MR polygon maps with Bench-MR's footprints (car.svg for parking,
# warehouse_robot.svg for the warehouse) and start/goal poses of BENCHMR.md section 3.6 (two
# per map, to fit the compute budget). A* with its defaults (lattice, headings, resolution automatic).
name: exp2_benchmr_polygon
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
  # kBITstar (geometric::BITstar) left out: it segfaulted inside libompl 1.5.2 on these maps
  # (first 5 s run on parking1 and first run on 8room_000), taking the sweep down with it.
  PRMstar:
    type: geometric::PRMstar
  LazyPRMstar:
    type: geometric::LazyPRMstar
  KPIECE1:
    type: geometric::KPIECE1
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
