# Thesis 9.2: trajectory T1 on the unloaded robot (no tool). The thesis does not give T1; here it
# is three rests in different poses — the working point P3, then two poses that load joints 1–6
# differently — joined by slow joint moves of several joints at once (a tenth of v_max).
torque-model-error:
  waypoints_rad: [0, 0.3928, 0, -1.1781, 0, 1.5709, 0,
                  0.5, 0.7, 0.3, -0.9, 0.4, 1.2, 0.5,
                  -0.4, 0.2, -0.3, -1.4, -0.3, 0.9, -0.5]
  velocity_fraction: 0.1
  rest_s: 2
  settle_s: 0.5
  peaks: 2
