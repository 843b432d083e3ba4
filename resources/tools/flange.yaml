# The extended flange alone (thesis 2.8, drawing B.1): 0.346 kg with screws, −3.394 N on z.
# Centre of mass a first guess on the flange axis, in the flange frame [m]; the tool
# calibration (issue 8) replaces it.
tool:
  name: flange
  parts:
    - name: flange
      mass_kg: 0.346
      com_m: [0.0, 0.0, 0.015]
