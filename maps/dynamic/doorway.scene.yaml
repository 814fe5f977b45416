# Static part of doorway_crossing.yaml: two rooms joined by a 1.8 m doorway in the wall x = 7.5..8.
name: doorway
bounds: [0.0, 0.0, 16.0, 10.0]
obstacles:
  - {rectangle: {center: [8.0, -0.25], size: [17.0, 0.5]}}
  - {rectangle: {center: [8.0, 10.25], size: [17.0, 0.5]}}
  - {rectangle: {center: [-0.25, 5.0], size: [0.5, 11.0]}}
  - {rectangle: {center: [16.25, 5.0], size: [0.5, 11.0]}}
  - {rectangle: {center: [7.75, 2.05], size: [0.5, 4.1]}}
  - {rectangle: {center: [7.75, 7.95], size: [0.5, 4.1]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [2.0, 5.0, 0.0]
goal: [14.0, 5.0, 0.0]
