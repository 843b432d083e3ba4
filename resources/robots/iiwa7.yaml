# KUKA LBR iiwa 7 R800 ("Čapek"), the single source of truth for its kinematics and limits.
# DH (standard, thesis 2.2): T_i = Rz(q_i + theta_offset) · Tz(d) · Tx(a) · Rx(alpha).
# Limits: thesis tables 2.2/2.3 and KUKA's specification; torque limits are the commonly
# cited iiwa 7 values (176/176/110/110/110/40/40 Nm, see shared/docs/iiwa7-model.md).
# Inertials (link i in DH frame i; CoM in m; inertia about the CoM, [xx, yy, zz, xy, xz, yz]
# in kg·m²): lbr_description's iiwa7 (shared/docs/iiwa7-model.md), carried into the DH frames
# by the fixed transform between each URDF link frame and DH frame i (the chains agree to
# 5e−16 over 200 random joint vectors; MuJoCo's own URDF import gives the same M, C and g to
# 1e−13). Chosen over iiwa_stack's set because with its base it weighs KUKA's 23.9 kg
# (iiwa_stack: 27.1 kg, 3.1 kg on link 7). The simulated cell uses these as the true
# dynamics; its controller model is a deliberately perturbed copy (resources/sim/cell.yaml).
# The built-in default of every program is this very file, compiled in.
robot:
  name: KUKA LBR iiwa 7 R800
  joints:
    - name: A1
      dh: {d_m: 0.34, a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0}
      limits: {position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 98, torque_max_nm: 176}
      inertial: {mass_kg: 3.394011, com_m: [0, 0.069201, -0.034819], inertia_kgm2: [0.021383, 0.007563, 0.020403, 0, 0, -0.003797]}
    - name: A2
      dh: {d_m: 0.0, a_m: 0.0, alpha_deg: 90, theta_offset_deg: 0}
      limits: {position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 98, torque_max_nm: 176}
      inertial: {mass_kg: 4.031991, com_m: [0, 0.029293, 0.086944], inertia_kgm2: [0.031697, 0.03008, 0.009666, 0, 0, 0.005889]}
    - name: A3
      dh: {d_m: 0.40, a_m: 0.0, alpha_deg: 90, theta_offset_deg: 0}
      limits: {position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 100, torque_max_nm: 110}
      inertial: {mass_kg: 3.394011, com_m: [0, -0.069201, -0.034819], inertia_kgm2: [0.021383, 0.007563, 0.020403, 0, 0, 0.003797]}
    - name: A4
      dh: {d_m: 0.0, a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0}
      limits: {position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 130, torque_max_nm: 110}
      inertial: {mass_kg: 4.031989, com_m: [0, -0.029293, 0.086944], inertia_kgm2: [0.031695, 0.030079, 0.009665, 0, 0, -0.005889]}
    - name: A5
      dh: {d_m: 0.40, a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0}
      limits: {position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 140, torque_max_nm: 110}
      inertial: {mass_kg: 1.529239, com_m: [0, 0.116233, -0.029824], inertia_kgm2: [0.008485, 0.003848, 0.007136, 0, 0, -0.002806]}
    - name: A6
      dh: {d_m: 0.0, a_m: 0.0, alpha_deg: 90, theta_offset_deg: 0}
      limits: {position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 180, torque_max_nm: 40}
      inertial: {mass_kg: 2.403626, com_m: [0, 0.00032, 0.00495], inertia_kgm2: [0.007067, 0.006804, 0.004629, 0, 0, 0.000311]}
    - name: A7
      dh: {d_m: 0.126, a_m: 0.0, alpha_deg: 0, theta_offset_deg: 0}
      limits: {position_min_deg: -175, position_max_deg: 175, velocity_max_deg_s: 180, torque_max_nm: 40}
      inertial: {mass_kg: 0.259474, com_m: [3e-06, -2e-06, -0.021218], inertia_kgm2: [0.000171, 0.000171, 0.000299, 0, 0, 0]}
  # The flange frame F relative to DH frame 7 (the thesis puts F at frame 7's origin).
  flange:
    xyz_m: [0, 0, 0]
    rpy_deg: [0, 0, 0]
