# A forward-looking depth camera (RealSense D435-like field of view). The ray grid is far
# coarser than the pixel grid: it is sized so that inserting one scan into the 0.1 m OctoMap
# costs a few milliseconds on a small on-board computer (docs/bench_notes/sensor.md).
kind: depth_camera
rate_hz: 15
min_range_m: 0.3
max_range_m: 6.0
horizontal_fov_deg: 87
vertical_fov_deg: 58
columns: 20            # rays across: 4.6 deg apart, 0.2 m at 2.5 m
rows: 14               # rays down: 4.5 deg apart
range_noise_std_m: 0.02
dropout_probability: 0.02
mount:
  offset_m: [0.0, 0.0, 0.06]   # on top of the body, at its centre
  pitch_deg: 0
