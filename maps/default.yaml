# wmrnav default scene, in the spirit of the paper's Fig. 11/12: a 20 m x 15 m floor with
# rectangular obstacles. The only way from start to goal climbs over wall W1, runs through the
# 2 m wide, 4 m long corridor between blocks B1 and B2 and passes under wall W2; the shortest
# collision-free path is 25.4 m for a point and 26.5-27.3 m with 0.2-0.32 m clearance (about
# 55-60 s of tracking at 0.5 m/s). Walls run 0.5 m past the bounds so nothing slips along the edge.
# Format: docs/scene-format.md (metres, radians; world x right, y up, yaw CCW from +x).
name: default
description: paper-style scene with walls, scattered boxes and a corridor
bounds: [0.0, 0.0, 20.0, 15.0]
obstacles:
  - {rectangle: {center: [6.0, 4.75], size: [1.0, 10.5]}}     # W1: wall up from below the floor edge
  - {rectangle: {center: [10.0, 12.0], size: [4.0, 7.0]}}     # B1: block above the corridor
  - {rectangle: {center: [10.0, 3.0], size: [4.0, 7.0]}}      # B2: block below the corridor
  - {rectangle: {center: [14.0, 10.0], size: [1.0, 11.0]}}    # W2: wall down past the top edge
  - {rectangle: {center: [3.0, 6.0], size: [1.5, 1.5]}}       # box on the way up
  - {rectangle: {center: [2.5, 12.0], size: [2.0, 1.0]}}
  - {rectangle: {center: [17.0, 8.5], size: [1.2, 1.2], yaw: 0.6}}
  - {rectangle: {center: [17.5, 12.5], size: [2.0, 1.0]}}
  - [[16.0, 3.5], [17.0, 3.2], [17.4, 4.4], [16.3, 4.8]]      # irregular crate
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [1.5, 1.5, 0.0]
goal: [18.5, 1.5, 0.0]
