# Crossing traffic at a doorway: behind the doorway two carts (discs, r = 0.35 m) shuttle across
# the robot's way at 0.7 m/s, in opposite phase; the robot must time its crossing.
name: doorway_crossing
description: crossing traffic just behind a doorway
scene: doorway.scene.yaml
timeout: 60
sensor: {range: 6.0, fov: 6.2832, noise: 0.03, rate: 10}
moving:
  - name: cart_a
    disc: 0.35
    waypoints: [[0, 9.8, 1.0], [11.43, 9.8, 9.0], [22.86, 9.8, 1.0], [34.29, 9.8, 9.0],
                [45.71, 9.8, 1.0], [57.14, 9.8, 9.0], [68.57, 9.8, 1.0]]
  - name: cart_b
    disc: 0.35
    waypoints: [[0, 11.6, 9.0], [11.43, 11.6, 1.0], [22.86, 11.6, 9.0], [34.29, 11.6, 1.0],
                [45.71, 11.6, 9.0], [57.14, 11.6, 1.0], [68.57, 11.6, 9.0]]
