# A forward-looking depth camera (RealSense D435-like field of view). The ray grid is coarser
# than the pixel grid but dense enough to carve the 0.1 m map without gaps between rays out to
# ~5 m (1.1 deg between rays): a sparser grid leaves unknown (= occupied for planning) voxels
# between the rays and the flights stall (docs/bench_notes/fly.md). The known map updates only
# voxels not yet known free, so the insert cost follows the newly seen space.
kind: depth_camera
rate_hz: 15
min_range_m: 0.3
max_range_m: 6.0
horizontal_fov_deg: 87
vertical_fov_deg: 58
columns: 80            # rays across: 1.1 deg apart, 0.1 m at 5.2 m
rows: 53               # rays down: 1.1 deg apart
range_noise_std_m: 0.02
dropout_probability: 0.02
mount:
  offset_m: [0.0, 0.0, 0.06]   # on top of the body, at its centre
  pitch_deg: 0
