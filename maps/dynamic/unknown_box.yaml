# An unknown box on the planned path: the known map is empty, so the first plan runs straight
# through a 1.2 m box the robot sees only within 3 m in a 90 deg field of view.
name: unknown_box
description: an unknown box on the straight-line plan
scene: room.scene.yaml
timeout: 60
sensor: {range: 3.0, fov: 1.5708, noise: 0.03, rate: 10}
unknown:
  - rectangle: {center: [7.0, 4.1], size: [1.2, 1.2], yaw: 0.3}
