# A blocked aisle that forces a detour: a pallet the map does not know closes the central aisle;
# the robot sees it (4 m range, 120 deg field of view) and detours through an outer aisle, where a
# worker walks towards it along the shelves.
name: blocked_aisle
description: unknown pallet closes the direct aisle; detour past a walking worker
scene: aisles.scene.yaml
timeout: 60
sensor: {range: 4.0, fov: 2.0944, noise: 0.03, rate: 10}
moving:
  - name: worker
    disc: 0.25
    waypoints: [[0, 13.0, 7.6], [25.0, 3.0, 7.6]]
  - name: worker2
    disc: 0.25
    waypoints: [[0, 13.0, 2.4], [25.0, 3.0, 2.4]]
unknown:
  - rectangle: {center: [8.0, 5.0], size: [1.2, 2.0]}
