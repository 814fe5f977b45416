# Static part of corridor_oncoming.yaml: a 16 m x 4.4 m corridor (walls just outside the bounds).
name: corridor
bounds: [0.0, 0.0, 16.0, 4.4]
obstacles:
  - {rectangle: {center: [8.0, -0.25], size: [17.0, 0.5]}}
  - {rectangle: {center: [8.0, 4.65], size: [17.0, 0.5]}}
  - {rectangle: {center: [-0.25, 2.2], size: [0.5, 5.4]}}
  - {rectangle: {center: [16.25, 2.2], size: [0.5, 5.4]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [1.0, 2.2, 0.0]
goal: [15.0, 2.2, 0.0]
