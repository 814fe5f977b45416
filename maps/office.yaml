# Office / warehouse floor, 25 m x 20 m: a central corridor (y 9..11) with three rooms on
# each side; walls are 0.2 m thick (running 0.5 m past the bounds so that nothing slips
# along the edge) and every doorway is 1.2 m wide. The lower middle room is a
# small store with shelf rows (aisles 1.4 m wide). Start in the lower-left room, goal in the
# upper-right room.
# Format: docs/scene-format.md (metres, radians; world x right, y up, yaw CCW from +x).
name: office
description: rooms, doorways and shelves around a central corridor
bounds: [0.0, 0.0, 25.0, 20.0]
obstacles:
  # South corridor wall (y 8.8..9.0), doorways at x 3.0..4.2, 11.0..12.2, 19.0..20.2.
  - {rectangle: {center: [1.25, 8.9], size: [3.5, 0.2]}}
  - {rectangle: {center: [7.6, 8.9], size: [6.8, 0.2]}}
  - {rectangle: {center: [15.6, 8.9], size: [6.8, 0.2]}}
  - {rectangle: {center: [22.85, 8.9], size: [5.3, 0.2]}}
  # North corridor wall (y 11.0..11.2), doorways at x 6.0..7.2, 15.0..16.2, 21.0..22.2.
  - {rectangle: {center: [2.75, 11.1], size: [6.5, 0.2]}}
  - {rectangle: {center: [11.1, 11.1], size: [7.8, 0.2]}}
  - {rectangle: {center: [18.6, 11.1], size: [4.8, 0.2]}}
  - {rectangle: {center: [23.85, 11.1], size: [3.3, 0.2]}}
  # Room dividers south (x 8.0..8.2 and 16.0..16.2) and north (x 10.0..10.2 and 18.0..18.2).
  - {rectangle: {center: [8.1, 4.15], size: [0.2, 9.3]}}
  - {rectangle: {center: [16.1, 4.15], size: [0.2, 9.3]}}
  - {rectangle: {center: [10.1, 15.85], size: [0.2, 9.3]}}
  - {rectangle: {center: [18.1, 15.85], size: [0.2, 9.3]}}
  # Store room shelves (0.6 m x 5 m).
  - {rectangle: {center: [9.6, 3.5], size: [0.6, 5.0]}}
  - {rectangle: {center: [11.6, 3.5], size: [0.6, 5.0]}}
  - {rectangle: {center: [13.6, 3.5], size: [0.6, 5.0]}}
  # Desks and cabinets.
  - {rectangle: {center: [2.0, 5.0], size: [1.6, 0.8]}}
  - {rectangle: {center: [5.5, 2.0], size: [0.8, 1.6]}}
  - {rectangle: {center: [3.0, 16.0], size: [2.0, 1.0]}}
  - {rectangle: {center: [7.0, 18.5], size: [1.6, 0.8]}}
  - {rectangle: {center: [14.0, 15.5], size: [3.0, 1.5]}}
  - {rectangle: {center: [20.5, 4.5], size: [1.2, 1.2], yaw: 0.785398}}
  - {rectangle: {center: [21.0, 15.0], size: [1.6, 0.8]}}
  - {rectangle: {center: [24.2, 18.0], size: [1.2, 2.0]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [2.0, 2.0, 0.0]
goal: [23.0, 17.0, 1.570796]
