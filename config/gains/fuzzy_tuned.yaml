# GA-tuned fuzzy parameters (NOT the shipped default: with them `fuzzy` fails the shipped
# narrow-passage scene, see docs/RESULTS.md, default check). Use: wmrnav track --controller fuzzy --params config/gains/fuzzy_tuned.yaml
# Shipped default: GA-tuned by python/ga_experiment.py (docs/RESULTS.md), ideal robot, seed 5 of 1 2 3 4 5, G = 100, selected on validation (lowest validation cost among seeds).
# Tuned by `wmrnav tune` (binary GA, /work/wt/tracker/out/ga/tune_ideal.yaml)
# controller fuzzy, disturbances ideal, chromosome fuzzy: parameters 5 genes/40 bits; membership 12 genes/72 bits;
# population 30, generations 100, seed 5, elitism 1, mutation 0.08 per_chromosome
# selected on validation among the best of generations 1..100: generation 76, training cost 1.54361, validation cost 12.9422
# Fuzzy tracker scaling factors (wmrnav::Gains)
K_d: 4.8870588235294123         # [1/m]   distance -> d_e in [0, 1]
K_theta: 3.1282352941176468     # [1/rad] heading error -> theta_e in [-1, 1]
K_vartheta: 3.9847058823529413  # [1/rad] line-of-sight angle -> vartheta_e in [-1, 1]
K_v: 0.69647058823529406         # [m/s]   ds1 -> linear velocity
K_omega: 2.8823529411764706     # [rad/s] ds2 -> angular velocity
lookahead: 0.5  # [m]
membership:  # peaks of each triangular partition
  d_e: [0, 0.12121212121212122, 0.64393939393939403, 1]
  ds1: [0, 0.22666666666666668, 0.89333333333333342, 1]
  ds2: [-1, -0.52564102564102555, -0.20512820512820512, 0, 0.20512820512820512, 0.52564102564102555, 1]
  vartheta_e: [-1, -0.18072289156626506, -0.096385542168674704, 0, 0.096385542168674704, 0.18072289156626506, 1]
