K_d: 1.0
K_theta: 0.5
K_vartheta: 0.5
K_v: 0.5
K_omega: 1.5
