# A 16-beam spinning lidar (VLP-16-like): +-15 deg elevation, a full revolution per scan.
# Columns are far fewer than the real 1800 per revolution: its 10 m rays cross about 100 voxels
# each, so even 720 rays cost tens of milliseconds to insert (docs/bench_notes/sensor.md).
kind: lidar
rate_hz: 10
min_range_m: 0.5
max_range_m: 10.0
horizontal_fov_deg: 360
vertical_fov_deg: 30   # beams from -15 to +15 deg
beams: 16
columns: 45            # one every 8 deg (0.7 m apart at 5 m)
range_noise_std_m: 0.03
dropout_probability: 0.01
mount:
  offset_m: [0.0, 0.0, 0.08]
  pitch_deg: 0
