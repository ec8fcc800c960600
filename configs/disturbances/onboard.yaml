# realistic.yaml plus what a real flight has on board and realistic.yaml lacks: accelerometer
# bias (random walk), rotor vibration, one control period of actuation delay and a slower rotor
# than the identified one. docs/CONTROL.md ("On-board effects") derives every figure from the
# platform's physics; they were set before any run with this file and not tuned afterwards.
drag:
  linear_n_per_mps: 0.15
  quadratic_n_per_mps2: 0.05
morphing:
  controller_model: actual
  overlap_thrust_loss: 0.05
  overlap_onset_radius_m: 0.17
  inertia_rate_torque: true
rotors:
  thrust_scale: 0.96
  time_constant_scale: 1.3   # true motor time constant 1.3 x the identified 0.03 s
wind:
  mean_force_n: [0.3, -0.2, 0.0]
  gust_std_n: 0.3
  gust_time_constant_s: 1.0
external_torque:
  torque_nm: [0.02, -0.015, 0.005]
imu_noise:
  position_std_m: 0.002
  velocity_std_mps: 0.01
  attitude_std_rad: 0.005
  gyro_std_radps: 0.01
  accelerometer_std_mps2: 0.1
  angular_acceleration_std_radps2: 1.0
accelerometer_bias:          # body frame, on the accelerometer reading only
  initial_mps2: [0.04, -0.03, 0.05]
  random_walk_mps2_per_sqrt_s: 0.003
vibration:                   # frequency_hz omitted: the hover rotor frequency (389 Hz)
  bandwidth_hz: 80
  accelerometer_std_mps2: 3.0
  gyro_std_radps: 0.01
  accelerometer_lowpass_hz: 30   # the flight controller's IMU filters at 1 kHz
  gyro_lowpass_hz: 40
actuation:
  delay_s: 0.01              # one 100 Hz control period
