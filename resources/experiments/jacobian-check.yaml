# Thesis 9.1: simulated deflections in steps along each axis at the working point P3 (flange, no
# brush), with the thesis's controller at K = 1000 N/m; each level held ~4 of its time constants.
jacobian-check:
  axes: [x, y, z]
  deflections_m: [0.005, 0.01, 0.02, 0.04]
  mode: thesis
  stiffness_n_per_m: 1000
  hold_s: 3
  average_s: 0.5
