# Thesis 9.5: at P4 (= P3) with the gains of 9.4, the flange pushed along each axis both ways.
# On the simulated cell the operator is a scripted profile: ramp, hold, ramp down, release.
real-force:
  axes: [x, y, z]
  push_n: 15
  ramp_s: 0.3
  push_s: 3
  release_s: 2
  mode: thesis
  stiffness_n_per_m: 1000
