# Kanayama parameters (wmrnav::KanayamaOptions; keys: ControllerFactory.h)
reference_speed: 0.5
k_x: 10
k_y: 25
k_theta: 10
max_lead: 0.3
