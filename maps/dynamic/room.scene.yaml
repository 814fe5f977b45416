# Static part of unknown_box.yaml: an empty 14 m x 8 m room.
name: room
bounds: [0.0, 0.0, 14.0, 8.0]
obstacles:
  - {rectangle: {center: [7.0, -0.25], size: [15.0, 0.5]}}
  - {rectangle: {center: [7.0, 8.25], size: [15.0, 0.5]}}
  - {rectangle: {center: [-0.25, 4.0], size: [0.5, 9.0]}}
  - {rectangle: {center: [14.25, 4.0], size: [0.5, 9.0]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [1.0, 4.0, 0.0]
goal: [13.0, 4.0, 0.0]
