# Error bounds of the controller grid (test_controller_grid.cpp) for every registered controller,
# per reference and disturbance file (`default`: a disturbance file added later, until it gets its
# own entry). max_error_m: largest position error over the 5 s run; final_error_m: largest over
# its last second (where the controller settles).
#
# How they were set (measured 2026-12-18, Release build, all three built-in controllers, seed 1;
# the runs are deterministic): bound = max(1.5 x the worst controller's value, that value + 1 cm),
# rounded up to 5 mm; the values are in the comments (worst max / worst final, and which
# controller). Two bounds come from the set-up instead: without disturbance the simulator equals
# the controllers' model up to rotor and servo dynamics and the 100 Hz hold, so 1 cm is ample;
# and the step's max error is the jump itself (|(0.3, 0, 0.1)| = 0.316 m at t = 1 s), so 0.35 m
# allows 10 % overshoot. The unknown 0.16 kg payload (grasp) is the worst case for the
# controllers without force estimation: 1.6 N of missing thrust leaves the nmpc baseline about
# 0.13 m low; nmpc_enhanced estimates it and settles within 1 mm.
# `onboard` (added 2026-12-18 with configs/disturbances/onboard.yaml): the same rule on the values
# measured then (seed 1, Release); the worst case is still the nmpc baseline, which reads no
# accelerometer, so the bias and vibration do not reach it. nmpc_enhanced, which does, measured
# 0.019 / 0.017 (hover), 0.180 / 0.017 (step), 0.019 / 0.017 (figure8_slice).
hover:
  grasp: {max_error_m: 0.205, final_error_m: 0.2}          # 0.134 / 0.130 nmpc
  gust: {max_error_m: 0.195, final_error_m: 0.135}         # 0.128 / 0.087 nmpc
  none: {max_error_m: 0.01, final_error_m: 0.01}           # 0.0000 / 0.0000 (starts on the set point)
  onboard: {max_error_m: 0.15, final_error_m: 0.15}        # 0.097 / 0.097 nmpc
  realistic: {max_error_m: 0.145, final_error_m: 0.145}    # 0.096 / 0.096 nmpc
  torque_step: {max_error_m: 0.045, final_error_m: 0.045}  # 0.030 / 0.028 nmpc
  default: {max_error_m: 0.205, final_error_m: 0.2}        # the largest above
step:
  grasp: {max_error_m: 0.35, final_error_m: 0.2}           # 0.316 geometric / 0.130 nmpc
  gust: {max_error_m: 0.35, final_error_m: 0.135}          # 0.272 geometric / 0.087 nmpc
  none: {max_error_m: 0.35, final_error_m: 0.015}          # 0.316 geometric / 0.0044 geometric
  onboard: {max_error_m: 0.35, final_error_m: 0.255}       # 0.297 geometric / 0.169 nmpc
  realistic: {max_error_m: 0.35, final_error_m: 0.255}     # 0.298 geometric / 0.168 nmpc
  torque_step: {max_error_m: 0.35, final_error_m: 0.1}     # 0.316 geometric / 0.064 nmpc
  default: {max_error_m: 0.35, final_error_m: 0.255}
figure8_slice:
  grasp: {max_error_m: 0.205, final_error_m: 0.2}          # 0.135 / 0.131 nmpc
  gust: {max_error_m: 0.195, final_error_m: 0.135}         # 0.127 / 0.087 nmpc
  none: {max_error_m: 0.015, final_error_m: 0.015}         # 0.0003 / 0.0003: the 1 cm rule, rounded up
  onboard: {max_error_m: 0.15, final_error_m: 0.15}        # 0.099 / 0.099 nmpc
  realistic: {max_error_m: 0.15, final_error_m: 0.15}      # 0.098 / 0.098 nmpc
  torque_step: {max_error_m: 0.1, final_error_m: 0.06}     # 0.064 / 0.038 nmpc
  default: {max_error_m: 0.205, final_error_m: 0.2}
