# KUKA LBR iiwa 7 R800 ("Čapek"), the single source of truth for its kinematics and limits.
# DH (standard, thesis 2.2): T_i = Rz(q_i + theta_offset) · Tz(d) · Tx(a) · Rx(alpha).
# Limits: thesis tables 2.2/2.3 and KUKA's specification; torque limits are the commonly
# cited iiwa 7 values (176/176/110/110/110/40/40 Nm, see shared/docs/iiwa7-model.md).
# The built-in default of every program is this very file, compiled in.
robot:
  name: KUKA LBR iiwa 7 R800
  joints:
    - {name: A1, d_m: 0.34,  a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0, position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 98,  torque_max_nm: 176}
    - {name: A2, d_m: 0.0,   a_m: 0.0, alpha_deg:  90, theta_offset_deg: 0, position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 98,  torque_max_nm: 176}
    - {name: A3, d_m: 0.40,  a_m: 0.0, alpha_deg:  90, theta_offset_deg: 0, position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 100, torque_max_nm: 110}
    - {name: A4, d_m: 0.0,   a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0, position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 130, torque_max_nm: 110}
    - {name: A5, d_m: 0.40,  a_m: 0.0, alpha_deg: -90, theta_offset_deg: 0, position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 140, torque_max_nm: 110}
    - {name: A6, d_m: 0.0,   a_m: 0.0, alpha_deg:  90, theta_offset_deg: 0, position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 180, torque_max_nm: 40}
    - {name: A7, d_m: 0.126, a_m: 0.0, alpha_deg:   0, theta_offset_deg: 0, position_min_deg: -175, position_max_deg: 175, velocity_max_deg_s: 180, torque_max_nm: 40}
  # The flange frame F relative to DH frame 7 (the thesis puts F at frame 7's origin).
  flange:
    xyz_m: [0, 0, 0]
    rpy_deg: [0, 0, 0]
