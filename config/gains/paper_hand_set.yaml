# Hand-set scaling factors of the fuzzy path tracker (the untuned baseline of docs/RESULTS.md;
# config/gains/default.yaml holds the GA-tuned defaults).
# Read by wmrnav::Gains::fromYamlFile; the GA (module tuning) writes files of the same shape.
# Inputs are clamped to the FLL universes after scaling.
K_d: 1.4          # [1/m]   distance to the look-ahead target -> d_e in [0, 1]
K_theta: 1.0      # [1/rad] heading error theta_d - theta_r -> theta_e in [-1, 1]
K_vartheta: 1.5   # [1/rad] line-of-sight angle atan2(eta_e, xi_e) -> vartheta_e in [-1, 1]
K_v: 0.7          # [m/s]   ds1 (calibrated to [0, 1]) -> linear velocity
K_omega: 2.0      # [rad/s] ds2 (calibrated to [-1, 1]) -> angular velocity
