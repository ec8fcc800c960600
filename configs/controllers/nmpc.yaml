# `nmpc` defaults (the predecessor's NMPC): pass with `morphplan track --params`.
horizon: 20          # stages
step_s: 0.05         # stage length
q_p: 200
q_v: 1
q_q: 100
q_omega: 1
r: 1                 # on [F, tau_x, tau_y, tau_z]
terminal_scale: 1    # Q_N = terminal_scale * Q
rate_hz: 100
time_budget_s: 0     # wall-clock cap per control step, s; 0 = iteration caps only (reproducible)
iterations_per_step: 1   # real-time iteration
initial_iterations: 10   # cold start at the first step
