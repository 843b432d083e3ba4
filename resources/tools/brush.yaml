# The brush tool as the lab knows it before calibration: the extended flange (thesis 2.8,
# drawing B.1, with screws) and the brush motor with its brush and L bracket (thesis 6.2).
# Masses are weighed; the centres of mass are first guesses on the flange axis, in the flange
# frame [m]. The tool calibration (issue 8) replaces the centres of mass and the brush-on offset.
# The controller's built-in default tool is this very file, compiled in.
tool:
  name: brush
  parts:
    - name: flange
      mass_kg: 0.346         # −3.394 N on z (2.8)
      com_m: [0.0, 0.0, 0.015]
    - name: brush_motor
      mass_kg: 2.645         # −25.947 N on z (6.2)
      com_m: [0.0, 0.0, 0.09]
  # The shift of the flange wrench when the motor runs (thesis 9.6 saw one), [f; m] at the flange
  # point in the flange frame, so it turns with the tool. Zero until calibrated (issue 8).
  brush_on_offset:
    force_n: [0.0, 0.0, 0.0]
    moment_nm: [0.0, 0.0, 0.0]
  # The roller brush, for planning strokes (shoe cleaning): its centre in the flange frame, its
  # axis in the flange xy plane at the motor mount's angle from the flange x axis (the 45° mount,
  # thesis 6.2; the simulated cell's motor_axis_deg), and the bristles' radius and length.
  roller:
    centre_m: [0.0, 0.0, 0.16]
    axis_deg: -45
    radius_m: 0.04
    length_m: 0.10
