#include "link/state_sample.hpp"

namespace capek {

void StateSampler::fill(const RobotState& state, double t0_s, std::uint16_t fault, Sample& out) {
  forward_kinematics(robot_, state.q_rad, fk_);
  damped_pseudo_inverses(flange_jacobian(fk_), damping_, pinv_);
  out.t_s = state.time_s - t0_s;
  out.q_rad = state.q_rad;
  out.qc_rad = state.q_commanded_rad;
  out.tau_m_nm = state.tau_measured_nm;
  out.tau_c_nm = state.tau_commanded_nm;
  out.tau_ext_nm = state.tau_ext_nm;
  out.wrench_raw.noalias() = pinv_.jt_pinv * state.tau_ext_nm;
  out.flange_p_m = fk_.F;
  out.brush_on = state.brush_output;
  out.estop = state.estop.any();
  out.fault = fault;
  out.contact_n = state.contact_n;
}

}  // namespace capek
