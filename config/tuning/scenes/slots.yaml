# Synthetic TRAINING scene for the GA (config/tuning/default.yaml): two walls, each with one slot
# barely wider than the robot, so that the GA's objective sees gaps where a few centimetres of
# cross-track or heading error collide. The default training scene has no gap under 1 m, and the
# gains tuned on it cut corners into the held-out 0.42 m slot (docs/RESULTS.md). This is NOT the
# held-out maps/narrow_passage.yaml: different slot widths (0.40 m and 0.45 m), slot depths
# (0.8 m), directions (along x and along y) and approach bends.
# Format: docs/scene-format.md (metres, radians; world x right, y up, yaw CCW from +x).
name: tuning_slots
description: training-only scene with a 0.40 m slot along x and a 0.45 m slot along y
bounds: [0.0, 0.0, 18.0, 12.0]
obstacles:
  # W1: vertical wall x 5.0..5.8, slot y 2.80..3.20 (0.40 m), passed along +-x
  - [[5.0, -0.5], [5.8, -0.5], [5.8, 2.80], [5.0, 2.80]]
  - [[5.0, 3.20], [5.8, 3.20], [5.8, 12.5], [5.0, 12.5]]
  # W2: horizontal wall y 7.0..7.8 east of W1, slot x 11.775..12.225 (0.45 m), passed along +-y
  - [[5.8, 7.0], [11.775, 7.0], [11.775, 7.8], [5.8, 7.8]]
  - [[12.225, 7.0], [18.5, 7.0], [18.5, 7.8], [12.225, 7.8]]
robot:
  footprint: {rectangle: [0.6, 0.3]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
  max_wheel_accel: 40.0
start: [1.0, 1.0, 0.0]
goal: [15.0, 10.5, 0.0]
