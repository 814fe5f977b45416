# Shipped default: GA-tuned by python/ga_experiment.py (docs/RESULTS.md), ideal robot, seed 4 of 1 2 3 4 5, G = 100, selected on validation (lowest validation cost among seeds).
# Tuned by `wmrnav tune` (binary GA, /work/wt/tracker/out/ga/tune_ideal.yaml)
# controller pure_pursuit, disturbances ideal, chromosome pure_pursuit: parameters 4 genes/32 bits;
# population 30, generations 100, seed 4, elitism 1, mutation 0.08 per_chromosome
# selected on validation among the best of generations 1..100: generation 85, training cost 0.667781, validation cost 1.34451
# Pure pursuit parameters (wmrnav::PurePursuitOptions)
desired_speed: 0.50235294117647067
lookahead: 0.59999999999999998
velocity_scaled_lookahead: 1
lookahead_time: 0.20000000000000001
min_lookahead: 0.10000000000000001
max_lookahead: 1.9929411764705882
