# `nmpc_enhanced` defaults: the NMPC keys plus the estimator, compensation and INDI keys.
horizon: 20
step_s: 0.05
q_p: 200
q_v: 1
q_q: 100
q_omega: 1
r: 1
rate_hz: 100
time_budget_s: 0     # wall-clock cap per control step, s; 0 = iteration caps only (reproducible)
acceleration_cutoff_hz: 10   # force estimate: acceleration and thrust-vector filters
angular_cutoff_hz: 20        # INDI: angular acceleration and rotor-torque filters
force_compensation: true     # Eq. 15-16
lateral_force_in_model: true # the part of F_ext normal to z_B goes into the NMPC model
indi: true                   # Eq. 17
max_force_ratio: 0.5         # |F_ext| <= 0.5 m g
