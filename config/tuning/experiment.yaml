# The GA experiment of docs/RESULTS.md (python/ga_experiment.py): every controller tuned with
# the same GA budget, cost and paths. The training / validation / held-out cases are A* ->
# B-spline (k = 3) paths of the real pipeline on disjoint maps; the script appends them (cached
# in out/ga/paths.yaml) and writes the complete config next to them. Format: TuningConfig.h.
# The paper's own experiment (scaling factors only) is the preset config/tuning/default.yaml.
fuzzy: ../fuzzy/path_tracker.fll
base_gains: ../gains/paper_hand_set.yaml   # hand-set, untuned: not the shipped (tuned) defaults
lookahead: 0.5
controller: fuzzy

genes:
  fuzzy:                    # group "scaling" (eq. 27, 8 bits each)
    - {name: K_d,        bits: 8, min: 0.2, max: 5.0}
    - {name: K_theta,    bits: 8, min: 0.1, max: 4.0}
    - {name: K_vartheta, bits: 8, min: 0.1, max: 4.0}
    - {name: K_v,        bits: 8, min: 0.1, max: 1.0}
    - {name: K_omega,    bits: 8, min: 0.2, max: 4.0}
  fuzzy_ff:                 # v comes from the reference profile: no K_v
    - {name: K_d,        bits: 8, min: 0.2, max: 10.0}
    - {name: K_theta,    bits: 8, min: 0.1, max: 4.0}
    - {name: K_vartheta, bits: 8, min: 0.1, max: 4.0}
    - {name: K_omega,    bits: 8, min: 0.2, max: 4.0}
    - {name: lookahead,  bits: 8, min: 0.1, max: 1.5}
  pure_pursuit:
    - {name: desired_speed,  bits: 8, min: 0.1, max: 1.0}
    - {name: lookahead_time, bits: 8, min: 0.2, max: 4.0}
    - {name: min_lookahead,  bits: 8, min: 0.1, max: 1.0}
    - {name: max_lookahead,  bits: 8, min: 0.2, max: 2.0}
  kanayama:
    - {name: k_x,     bits: 8, min: 0.5, max: 20.0}
    - {name: k_y,     bits: 8, min: 1.0, max: 100.0}
    - {name: k_theta, bits: 8, min: 0.5, max: 20.0}
    - {name: max_reference_yaw_rate, bits: 8, min: 0.5, max: 5.0}   # v_r |kappa| bound [rad/s]

groups: {scaling: true, membership: true, rules: false}
membership: {bits: 6, min: 0.1, max: 1.0, variables: [d_e, vartheta_e, ds1, ds2]}
rules: {symmetric: true}

ga:
  preset: paper
  population: 30
  generations: 100
  crossover: 0.8
  mutation: 0.08
  mutation_mode: per_chromosome
  elitism: 1
  seed: 1
  threads: 0
  cache: run

simulation:
  rate: 50.0
  reference_speed: 0.5
  timeout_factor: 2.0     # failing chromosomes cost their whole time-out: keep it short
  timeout_slack: 5.0
  goal_tolerance: 0.1
  yaw_tolerance: 0.1
  disturbances: ideal
  abort_cross_track: 0.5  # [m] give up: hopeless chromosomes do not run to the time-out
  abort_stall_time: 5.0   # [s] without 5 cm of progress

cost:
  objective: composite
  wheel_speed: 0.5
  cross_track: 20.0
  max_cross_track: 20.0
  time: 1.0
  collision: 100.0
  timeout: 50.0
  not_reached: 50.0
  remaining: 10.0

training: []   # appended by python/ga_experiment.py
