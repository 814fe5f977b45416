# Static part of parking_lot.yaml: two rows of parked cars (4.5 m x 2 m) either side of a 7 m lane.
name: parking
bounds: [0.0, 0.0, 20.0, 13.0]
obstacles:
  - {rectangle: {center: [10.0, -0.25], size: [21.0, 0.5]}}
  - {rectangle: {center: [10.0, 13.25], size: [21.0, 0.5]}}
  - {rectangle: {center: [-0.25, 6.5], size: [0.5, 14.0]}}
  - {rectangle: {center: [20.25, 6.5], size: [0.5, 14.0]}}
  - {rectangle: {center: [4.0, 1.75], size: [2.0, 3.5]}}
  - {rectangle: {center: [7.0, 1.75], size: [2.0, 3.5]}}
  - {rectangle: {center: [13.0, 1.75], size: [2.0, 3.5]}}
  - {rectangle: {center: [16.0, 1.75], size: [2.0, 3.5]}}
  - {rectangle: {center: [5.5, 11.25], size: [2.0, 3.5]}}
  - {rectangle: {center: [8.5, 11.25], size: [2.0, 3.5]}}
  - {rectangle: {center: [11.5, 11.25], size: [2.0, 3.5]}}
  - {rectangle: {center: [14.5, 11.25], size: [2.0, 3.5]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [1.0, 7.0, 0.0]
goal: [19.0, 7.0, 0.0]
