# Tracking benchmark (`wmrnav bench-track`): every controller tracks the same A* + B-spline path
# per scene, 5 runs each with seeded wheel-speed noise and a 5 cm / 0.05 rad start offset.
# Paths are planned with the footprint grown by 0.15 m (radially) and tracked with the real one.
name: tracking
seed: 1
planner_configs:
  AStarBSpline:
    type: wmrnav::Smoothed(wmrnav::AStar)
tracking:
  path_planner: AStarBSpline
  plan_time: 5.0
  controllers: [wmrnav::FuzzyController, wmrnav::PurePursuit, wmrnav::KanayamaController]
  runs: 5
  wheel_speed_noise: 0.5
  initial_offset: [0.0, 0.05, 0.05]
  plan_inflation: 0.15
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
  - file: ../../maps/narrow_passage.yaml
