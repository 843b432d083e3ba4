# The simulated cell (issue 3): physics, KUKA's joint-position servo as we model it, the
# torque sensors, the controller's deliberately imperfect model, the tool, the brush motor
# and the shoe. Robot kinematics and inertials come from resources/robots/iiwa7.yaml.
# The built-in default of every program is this very file, compiled in.
cell:
  physics:
    timestep_s: 0.001        # MuJoCo step; the control period must be a whole multiple of it
    period_s: 0.01           # control period (FRI sendPeriod), 0.001 … 0.01
  # KUKA's joint-position mode as we model it: the cabinet spreads each new command over the
  # period (a linear ramp from the last one, as an interpolator does); the servo's reference
  # chases that ramp within a few ms, but never faster than it can brake at an acceleration
  # limit (so the thesis's 0.017 rad step is reached smoothly and asymptotically in ~0.1 s,
  # 9.3); a stiff PD with gravity feed-forward tracks the reference. Joint damping carries
  # Kd (MuJoCo integrates it implicitly, so the gains stay stable at 1 ms) and the armature is
  # the reflected rotor inertia. The fixed gains meet a pose-dependent inertia: at P1 the joint
  # is well damped, at P2 (arm out, M11 ≈ 6 kg·m²) it rings at √(Kp/(M11 + armature)) ≈ 40 Hz —
  # sampled at 100 Hz, the thesis's "50 Hz" (9.3). The robot is within a few ms of each command,
  # so a command reached in one period is what the thesis's loop (8.14) assumes. Gains and
  # armature are our assumptions, not KUKA data.
  servo:
    smoothing_s: 0.003
    acceleration_max_rad_s2: 15
    kp_nm_per_rad: [4.0e5, 4.0e5, 2.0e5, 2.0e5, 8.0e4, 4.0e4, 4.0e4]
    kd_nms_per_rad: [700, 700, 350, 350, 140, 70, 70]
    armature_kgm2: [0.4, 0.4, 0.2, 0.2, 0.08, 0.04, 0.04]
  sensors:
    torque_noise_nm: [0.08, 0.08, 0.05, 0.05, 0.03, 0.02, 0.02]   # std of each joint's sensor
  # τ_c comes from a copy of the true inertials with these errors (thesis 9.2: offsets at rest,
  # noise in motion). At P3 with no tool they read as about 0.3 N at the flange.
  controller_model:
    mass_scale: [1.02, 0.98, 1.01, 0.99, 1.015, 0.985, 1.03]
    com_offset_m:
      - [0.0, 0.001, 0.0]
      - [0.0, -0.001, 0.001]
      - [0.001, 0.0, 0.0]
      - [0.0, 0.0, -0.001]
      - [0.0, 0.001, 0.0]
      - [0.0005, 0.0, 0.0]
      - [0.0, 0.0, 0.001]
  tool:
    # Thesis 2.8 and 6.2; centres of mass in the flange frame, deliberately off the flange axis
    # (the calibration must find them back).
    flange: {mass_kg: 0.346, com_m: [0.002, -0.001, 0.018]}
    brush_motor: {mass_kg: 2.645, com_m: [0.025, 0.025, 0.085]}
    motor_axis_deg: -45      # motor axis in the flange xy plane, 45° from the flange x axis: along
                             # the base y axis at P5, so the unbalance shakes x and z (thesis 9.6)
    brush_centre_m: [0.0, 0.0, 0.16]   # centre of the roller brush in the flange frame
    brush_radius_m: 0.04
    brush_length_m: 0.10
  brush:
    speed_rpm: 1476          # measured in the thesis (9.6): 24.6 Hz
    spinup_s: 0.3            # time constant of the motor reaching speed
    unbalance_kgm: 6.0e-5    # m·e of the rotor's unbalance: about 1.4 N at speed
    reaction_torque_nm: 0.15 # about the motor axis while running
    on_force_offset_n: [0.35, 0.02, -0.25]   # the offset shift the thesis saw when switching on; flange frame
    bristle_stiffness_n_per_m: 3000
    friction: 0.6
  shoe:
    present: true
    xyz_m: [0.62, 0.0, 0.20]   # the sole's centre on the stand
    rpy_deg: [0, 0, 0]
    stiffness_n_per_m: 8000    # leather-like, 2–20 kN/m
    damping_ratio: 0.7
    friction: 0.5
    # Where the shoe really stands against where the plan expects it (xyz_m, rpy_deg above): the
    # shoe and its stand moved in the base frame and turned about the shoe's own vertical axis
    # through the sole's centre. |xyz_m| ≤ 0.1 m on each axis, |yaw_deg| ≤ 30.
    shift: {xyz_m: [0, 0, 0], yaw_deg: 0}
