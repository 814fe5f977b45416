# Scaling factors of fuzzy_ff (FLC + curvature feed-forward, our extension; see docs/control.md).
# K_v is unused by fuzzy_ff (its speed is the reference profile).
K_d: 1.4
K_theta: 1.0
K_vartheta: 1.5
K_v: 0.7
K_omega: 2.0
