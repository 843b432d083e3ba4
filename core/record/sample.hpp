#pragma once
#include <cstdint>
#include <limits>

#include "model/types.hpp"

namespace capek {

// One control cycle as it is recorded (shared/docs/sample-format.md): the same record in
// `capek sim`, experiment outputs and the console's recordings. Plain data, no allocation,
// so the loop can publish it through a lock-free ring.
struct Sample {
  double t_s = 0;                                // since the start of the record
  JointVector q_rad = JointVector::Zero();       // Θ_m
  JointVector qc_rad = JointVector::Zero();      // Θ_c sent this cycle
  JointVector tau_m_nm = JointVector::Zero();    // τ_m
  JointVector tau_c_nm = JointVector::Zero();    // τ_c
  JointVector tau_ext_nm = JointVector::Zero();  // τ_ext = τ_m − τ_c
  Wrench wrench_raw = Wrench::Zero();            // (Jᵀ)⁺ τ_ext, before tool compensation [N, Nm]
  Eigen::Vector3d flange_p_m = Eigen::Vector3d::Zero();
  bool brush_on = false;
  bool estop = false;
  std::uint16_t fault = 0;  // the supervisor's latched reason, 0 for none

  // Controller columns, written when a controller runs (has_controller).
  bool has_controller = false;
  Wrench wrench_ctrl = Wrench::Zero();  // tool-compensated, filtered
  Wrench deflection = Wrench::Zero();   // x_d [m, rad]
  Eigen::Vector3d reference_p_m = Eigen::Vector3d::Zero();

  // The physics' brush–shoe normal force (RobotState::contact_n): NaN unless a simulated cell
  // knows it. The writer adds its column when the record's first sample has it (csv_sample_writer.hpp).
  double contact_n = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace capek
