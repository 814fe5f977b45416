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
