# Issue 12 (any-angle): exp1_shipped reduced to A* + B-spline (automatic lattice, and the cell lattice
# with any_angle on) against InformedRRT* (5 s), clearance_weight 0 (the A* default before issue 12).
# docs/bench/astar.md "Issue 12: any-angle".
name: issue12_anyangle_exp1
time_limit: [5.0]
memory_limit: 4096
runs: 2
seed: 1
planner_configs:
  AStarBSpline:
    type: wmrnav::Smoothed(wmrnav::AStar)
  AStarBSplineCell:
    type: wmrnav::Smoothed(wmrnav::AStar)
    lattice: cell
    any_angle: 1
  InformedRRTstar:
    type: geometric::InformedRRTstar
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
  - file: ../../maps/narrow_passage.yaml
