# Issue 12 (any-angle): exp1_shipped reduced to A* + B-spline (automatic lattice, and the cell lattice
# with any_angle on) against InformedRRT* (5 s), clearance_weight 0, clearance_floor 0 (no clearance cost).
# docs/bench/astar.md "Issue 12: any-angle".
name: issue12_anyangle_exp1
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
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
  - file: ../../maps/narrow_passage.yaml
