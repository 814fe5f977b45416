# `realistic` disturbance profile: a TurtleBot3-class differential drive (ROBOTIS TurtleBot3
# Burger/Waffle datasheet: DYNAMIXEL XL430-W250-T / XL430-W210-T wheel actuators in velocity
# mode, 4096-count/rev contactless absolute encoders, 11.1 V Li-Po battery) applied to the
# scene's robot. Keys: include/wmrnav/robot/DisturbanceProfile.h; the derivation of every number:
# docs/control.md, "Realistic robot".
seed: 1
max_wheel_accel: 20.0          # [rad/s^2] ~1 m/s^2 at r = 0.05 m; Nav2's TB3 acc_lim_x 2.5 m/s^2 is the driver's upper limit
motor_time_constant: 0.1       # [s] speed-loop step response of an XL430 in velocity mode (about 0.1 s)
wheel_speed_limit_factor: 0.925  # XL430-W250: 57 rpm no-load at 11.1 V vs 61 rpm at 12 V
pose_noise_position: 0.01      # [m] std-dev per axis (AMCL/odometry fusion class)
pose_noise_yaw: 0.02           # [rad] (about 1 degree)
wheel_speed_noise: 0.1         # [rad/s] per wheel and 20 ms step (encoder quantisation 2 pi/4096 per 20 ms = 0.077 rad/s, plus speed ripple)
slip_mean: 0.02                # 2 % of wheel speed lost on the ground (rubber tyres on smooth floor)
slip_std: 0.01                 # per-wheel random part every step
