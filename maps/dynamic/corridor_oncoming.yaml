# Corridor with an oncoming robot: another robot (disc, r = 0.3 m) drives the corridor's centre
# line towards us at 0.6 m/s and never gives way; ours must pick a side in time.
name: corridor_oncoming
description: corridor with an oncoming robot on the centre line
scene: corridor.scene.yaml
timeout: 60
sensor: {range: 8.0, fov: 3.1416, noise: 0.03, rate: 10}
moving:
  - name: oncoming_robot
    disc: 0.3
    waypoints: [[0.0, 15.5, 2.2], [25.0, 0.5, 2.2]]
