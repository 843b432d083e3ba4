# Thesis 9.6: at P5 with the brush mounted (flange + brush weights compensated), K = 500 N/m and
# K_p halved; motor on at 7 s, off at 14 s. Then the brush on the shoe's vamp (flange facing down).
brush-noise:
  on_s: 7
  off_s: 14
  after_s: 2
  spinup_s: 1
  stiffness_n_per_m: 500
  mode: thesis
  contact_pose_rad: [0, 0.6499, 0, -1.0222, 0, 1.4695, 0]
  contact_s: 3
