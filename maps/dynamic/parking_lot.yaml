# A parking lot with a moving car: a car (4.0 m x 1.8 m) drives down the lane towards the robot
# at 1 m/s, slightly right of the lane's centre, and turns into a free bay at the end.
name: parking_lot
description: parking lot with a car driving down the lane
scene: parking.scene.yaml
timeout: 60
sensor: {range: 8.0, fov: 6.2832, noise: 0.05, rate: 10}
moving:
  - name: car
    rectangle: [4.0, 1.8]
    waypoints: [[0, 22.0, 5.2], [14.0, 8.0, 5.2], [16.0, 10.0, 4.5], [20.0, 10.0, 2.0]]
