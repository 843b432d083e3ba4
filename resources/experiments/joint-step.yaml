# Thesis 9.3: a step of one period's maximum travel on joint 1, 0.01 s · v_max,1 = 0.017 rad
# (0.974°), at P1 (least loaded) and P2 (most loaded), no tool, the servo alone.
joint-step:
  poses: [P1, P2]
  joint: 1
  step_rad: 0.017
  lead_s: 0.2
  record_s: 1.5
  max_order: 6
