# Shipped default: GA-tuned by python/ga_experiment.py (docs/RESULTS.md), ideal robot, seed 3 of 1 2 3 4 5, G = 100, selected on validation (lowest validation cost among seeds).
# Tuned by `wmrnav tune` (binary GA, /work/wt/tracker/out/ga/tune_ideal.yaml)
# controller kanayama, disturbances ideal, chromosome kanayama: parameters 4 genes/32 bits;
# population 30, generations 100, seed 3, elitism 1, mutation 0.08 per_chromosome
# selected on validation among the best of generations 1..100: generation 12, training cost 7.26037, validation cost 7.00683
# Kanayama parameters (wmrnav::KanayamaOptions)
reference_speed: 0.5
k_x: 1.9529411764705882
k_y: 87.964705882352945
k_theta: 14.111764705882353
max_reference_yaw_rate: 4.9823529411764707
max_lead: 0.29999999999999999
