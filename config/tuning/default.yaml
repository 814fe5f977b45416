# GA tuning of the fuzzy path tracker (paper sections 4 and 6): the genes are the scaling
# factors of config/gains/default.yaml; the objective is wmrnav::TrackingCost (see
# include/wmrnav/tuning/TrackingCost.h) averaged over the training paths. Held-out paths
# (scenes not used for training) are for `wmrnav tune-eval` and docs/RESULTS.md only.
# Format: include/wmrnav/tuning/TuningConfig.h. Relative paths: from this file's folder.
fuzzy: ../fuzzy/path_tracker.fll
base_gains: ../gains/default.yaml
lookahead: 0.5            # [m]

genes:                    # eq. (27): x = B2D (max - min) / (2^bits - 1) + min
  - {name: K_d,        bits: 8, min: 0.2, max: 5.0}
  - {name: K_theta,    bits: 8, min: 0.1, max: 4.0}
  - {name: K_vartheta, bits: 8, min: 0.1, max: 4.0}
  - {name: K_v,        bits: 8, min: 0.1, max: 1.0}
  - {name: K_omega,    bits: 8, min: 0.2, max: 4.0}

ga:
  preset: paper           # roulette, single-point crossover, per-chromosome mutation
  population: 30
  generations: 100
  crossover: 0.8
  mutation: 0.08
  mutation_mode: per_chromosome
  elitism: 1              # keeps the best; off in the paper (preset: paper, elitism: 0)
  seed: 1
  threads: 0              # all cores; results do not depend on it
  cache: run              # the simulation is deterministic: evaluate each chromosome once

simulation:
  rate: 50.0              # [Hz]
  reference_speed: 0.5    # [m/s] ideal wheel-speed profile v_ref (1 +- kappa L) / r
  timeout_factor: 3.0     # time-out = 3 T_ref + slack, T_ref = length / v_ref
  timeout_slack: 10.0     # [s]
  goal_tolerance: 0.1     # [m]
  yaw_tolerance: 0.1      # [rad]

cost:                     # per path, averaged; see TrackingCost.h
  wheel_speed: 0.5        # per rad/s of rms wheel-speed error
  cross_track: 20.0       # per m of rms cross-track error
  max_cross_track: 20.0   # per m of peak cross-track error: peaks are what collide in a tight
                          # gap, so the GA must see them before they become a collision
  time: 1.0               # per unit of lateness max(0, T / T_ref - 1)
  collision: 100.0
  timeout: 50.0
  not_reached: 50.0
  remaining: 10.0         # failures: per fraction of the path left

# Reference paths: clamped cubic B-splines over these control points (metres).
training:
  - name: default_main    # start to goal: over wall W1, through the corridor, under W2
    scene: ../../maps/default.yaml
    waypoints: [[1.5, 1.5], [1.5, 3.5], [1.2, 7.5], [2.5, 10.5], [5.0, 11.0], [7.0, 10.5],
                [7.25, 8.8], [8.5, 7.5], [11.5, 7.5], [12.75, 6.5], [12.75, 4.0], [14.0, 2.8],
                [16.0, 2.2], [18.5, 1.5]]
  - name: default_east    # open area east of W2, around the boxes
    scene: ../../maps/default.yaml
    waypoints: [[15.2, 5.5], [15.2, 7.5], [15.2, 10.0], [16.0, 11.2], [19.0, 11.2],
                [19.3, 13.5], [19.0, 14.5]]
  - name: default_west    # slalom west of W1, past the two boxes
    scene: ../../maps/default.yaml
    waypoints: [[4.5, 1.0], [4.5, 3.5], [4.6, 5.0], [4.6, 7.5], [3.0, 8.5], [1.2, 9.5],
                [0.9, 11.0], [0.9, 13.5], [3.0, 14.2], [5.0, 14.0]]

  # Synthetic tight slots (config/tuning/scenes/slots.yaml, training only): without them no
  # training gap is under 1 m and the GA's gains cut corners into the held-out 0.42 m slot.
  - name: slots_east_north  # 0.40 m slot along +x after a bend, then the 0.45 m slot along +y
    scene: scenes/slots.yaml
    waypoints: [[1.0, 1.0], [2.0, 1.0], [3.0, 2.2], [3.8, 3.0], [4.5, 3.0], [5.4, 3.0], [6.3, 3.0],
                [7.0, 3.0], [9.0, 2.6], [11.0, 3.6], [12.0, 5.0], [12.0, 6.3], [12.0, 7.4],
                [12.0, 8.5], [12.0, 9.3], [13.5, 10.5], [15.0, 10.5]]
  - name: slots_south_west  # the same slots the other way, with tighter approach bends
    scene: scenes/slots.yaml
    waypoints: [[16.5, 10.5], [15.0, 10.5], [13.0, 9.8], [12.0, 9.0], [12.0, 8.2], [12.0, 7.4],
                [12.0, 6.6], [12.0, 5.8], [11.5, 4.2], [9.0, 3.0], [7.5, 3.0], [6.2, 3.0],
                [5.4, 3.0], [4.6, 3.0], [3.8, 3.0], [2.5, 3.8], [1.5, 5.0]]

held_out:                 # scenes that no training case uses (tests/tuning checks it)
  - name: office_main     # lower-left room, corridor, upper-right room (1.2 m doorways)
    scene: ../../maps/office.yaml
    waypoints: [[2.0, 2.0], [3.0, 2.2], [3.6, 4.0], [3.6, 7.0], [3.6, 8.0], [3.6, 9.0],
                [3.6, 10.0], [5.0, 10.0], [12.0, 10.0], [20.6, 10.0], [21.6, 10.0],
                [21.6, 11.0], [21.6, 12.0], [21.6, 13.5], [23.0, 14.5], [23.0, 17.0]]
  - name: narrow_slot     # through the 0.42 m slot, heading along it
    scene: ../../maps/narrow_passage.yaml
    waypoints: [[3.0, 2.0], [5.0, 2.0], [7.0, 5.0], [8.0, 5.0], [9.0, 5.0], [10.0, 5.0],
                [11.0, 5.0], [12.0, 5.0], [13.0, 5.0], [15.0, 8.0], [17.0, 8.0]]
