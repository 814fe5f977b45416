# Shipped default of `fuzzy`: the hand-set gains (= paper_hand_set.yaml). With gear-aware tracking and
# docking (session 4) they reach the goal without collision on every shipped scene and benchmark-config
# query (tests/control/check_track_defaults.py). The GA-tuned set (config/gains/fuzzy_tuned.yaml) does
# too, with a lower RMS cross-track on 16 of 17 queries, but makes the fuzzy-governed navigation loop
# collide more among moving obstacles (crowd 18/20, corridor_oncoming 19/20: tests/navigation), so it
# is not the default yet (docs/RESULTS.md).
# Read by wmrnav::Gains::fromYamlFile; the GA (module tuning) writes files of the same shape.
# Inputs are clamped to the FLL universes after scaling.
K_d: 1.4          # [1/m]   distance to the look-ahead target -> d_e in [0, 1]
K_theta: 1.0      # [1/rad] heading error theta_d - theta_r -> theta_e in [-1, 1]
K_vartheta: 1.5   # [1/rad] line-of-sight angle atan2(eta_e, xi_e) -> vartheta_e in [-1, 1]
K_v: 0.7          # [m/s]   ds1 (calibrated to [0, 1]) -> linear velocity
K_omega: 2.0      # [rad/s] ds2 (calibrated to [-1, 1]) -> angular velocity
