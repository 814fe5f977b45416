# Narrow passage: a 1.0 m thick wall splits the 20 m x 10 m area from edge to edge, with one
# slot 0.42 m wide (y 4.79..5.21) and 1.0 m long (x 9.5..10.5). The 0.6 m x 0.3 m robot fits
# only heading along the slot (within about +-12 deg): its 0.3 m width fits, its 0.6 m length
# and its 0.67 m circumscribed diameter do not. There is no other way around.
# Format: docs/scene-format.md (metres, radians; world x right, y up, yaw CCW from +x).
name: narrow_passage
description: wall with a single slot that the robot passes only heading along it
bounds: [0.0, 0.0, 20.0, 10.0]
obstacles:
  - [[9.5, -0.5], [10.5, -0.5], [10.5, 4.79], [9.5, 4.79]]  # past the bounds: no gap at the edge
  - [[9.5, 5.21], [10.5, 5.21], [10.5, 10.5], [9.5, 10.5]]
robot:
  footprint: {rectangle: [0.6, 0.3]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [3.0, 2.0, 0.0]
goal: [17.0, 8.0, 0.0]
