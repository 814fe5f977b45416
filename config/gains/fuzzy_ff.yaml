# Shipped default: GA-tuned by python/ga_experiment.py (docs/RESULTS.md), ideal robot, seed 5 of 1 2 3 4 5, G = 100, selected on validation (lowest validation cost among seeds).
# Tuned by `wmrnav tune` (binary GA, /work/wt/tracker/out/ga/tune_ideal.yaml)
# controller fuzzy_ff, disturbances ideal, chromosome fuzzy_ff: parameters 5 genes/40 bits; membership 12 genes/72 bits;
# population 30, generations 100, seed 5, elitism 1, mutation 0.08 per_chromosome
# selected on validation among the best of generations 1..100: generation 1, training cost 1.06299, validation cost 10.7035
# Fuzzy tracker scaling factors (wmrnav::Gains)
K_d: 2.9286274509803927         # [1/m]   distance -> d_e in [0, 1]
K_theta: 2.2870588235294114     # [1/rad] heading error -> theta_e in [-1, 1]
K_vartheta: 3.2811764705882349  # [1/rad] line-of-sight angle -> vartheta_e in [-1, 1]
K_v: 0.69999999999999996         # [m/s]   ds1 -> linear velocity
K_omega: 3.567843137254902     # [rad/s] ds2 -> angular velocity
lookahead: 0.28666666666666663  # [m]
membership:  # peaks of each triangular partition
  d_e: [0, 0.4732142857142857, 0.7767857142857143, 1]
  ds1: [0, 0.4598540145985402, 0.66423357664233573, 1]
  ds2: [-1, -0.93137254901960775, -0.36274509803921567, 0, 0.36274509803921567, 0.93137254901960775, 1]
  vartheta_e: [-1, -0.57936507936507942, -0.46825396825396826, 0, 0.46825396825396826, 0.57936507936507942, 1]
