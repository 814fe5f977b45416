# A crowd of random walkers: ten people (discs, r = 0.25 m) wander the middle of the hall at
# 0.4 m/s (seeded random walk, reflecting at the region's edges); people step aside when the
# robot is within keep_out (they do not walk into it), but they do not clear its way; the
# robot often has to wait, hence 120 s.
name: crowd
description: ten random walkers across the hall
scene: hall.scene.yaml
timeout: 120
sensor: {range: 5.0, fov: 6.2832, noise: 0.03, rate: 10}
moving:
  - {name: p1, disc: 0.25, random_walk: {start: [4.0, 2.0], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p2, disc: 0.25, random_walk: {start: [5.0, 7.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p3, disc: 0.25, random_walk: {start: [6.0, 4.0], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p4, disc: 0.25, random_walk: {start: [7.0, 6.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p5, disc: 0.25, random_walk: {start: [8.0, 2.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p6, disc: 0.25, random_walk: {start: [8.5, 5.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p7, disc: 0.25, random_walk: {start: [9.5, 8.0], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p8, disc: 0.25, random_walk: {start: [10.5, 3.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p9, disc: 0.25, random_walk: {start: [11.5, 6.0], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
  - {name: p10, disc: 0.25, random_walk: {start: [12.5, 1.5], speed: 0.4, turn_std: 1.0, region: [3, 1, 13, 9], keep_out: 0.45}}
