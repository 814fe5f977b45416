# Crossing traffic at a doorway: behind the doorway two carts (discs, r = 0.35 m) shuttle across
# the robot's way at 0.6 m/s (lanes x = 9.8 and 12.8), in opposite phase; the robot must time its crossing.
name: doorway_crossing
description: crossing traffic just behind a doorway
scene: doorway.scene.yaml
timeout: 60
sensor: {range: 6.0, fov: 6.2832, noise: 0.03, rate: 10}
moving:
  - name: cart_a
    disc: 0.35
    waypoints: [[0.00, 9.8, 1.0], [13.33, 9.8, 9.0], [26.67, 9.8, 1.0], [40.00, 9.8, 9.0],
                [53.33, 9.8, 1.0], [66.67, 9.8, 9.0], [80.00, 9.8, 1.0]]
  - name: cart_b
    disc: 0.35
    waypoints: [[0.00, 12.8, 9.0], [13.33, 12.8, 1.0], [26.67, 12.8, 9.0], [40.00, 12.8, 1.0],
                [53.33, 12.8, 9.0], [66.67, 12.8, 1.0], [80.00, 12.8, 9.0]]
