# Experiment 1: the shipped scenes (maps/*.yaml) with their own robots, start and goal.
# RRTConnect = RRTConnect + OMPL simplifyMax; RRTConnectBSpline = that + wmrnav B-spline.
# A* uses its defaults (lattice, headings and resolution automatic: docs/plugins.md).
name: exp1_shipped
time_limit: [1.0, 5.0]
memory_limit: 4096
runs: 5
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
  kBITstar:
    type: geometric::BITstar
  PRMstar:
    type: geometric::PRMstar
  LazyPRMstar:
    type: geometric::LazyPRMstar
  KPIECE1:
    type: geometric::KPIECE1
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
  - file: ../../maps/narrow_passage.yaml
