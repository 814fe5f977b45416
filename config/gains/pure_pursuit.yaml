# Pure pursuit parameters (wmrnav::PurePursuitOptions; keys: ControllerFactory.h)
desired_speed: 0.5
lookahead: 0.6
velocity_scaled_lookahead: 1
lookahead_time: 1.5
min_lookahead: 0.3
max_lookahead: 0.9
