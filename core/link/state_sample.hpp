#pragma once
#include "link/robot_state.hpp"
#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "record/sample.hpp"

namespace capek {

// Fills a Sample's robot columns from one cycle's state: the flange wrench (Jᵀ)⁺ τ_ext and
// the flange position at the measured joints. Reuses the caller's scratch, so a control loop
// can call it every cycle without allocating.
class StateSampler {
 public:
  explicit StateSampler(const RobotDescription& robot, DampingSettings damping = {})
      : robot_(robot), damping_(damping) {}
  void fill(const RobotState& state, double t0_s, std::uint16_t fault, Sample& out);
  const KinematicState& kinematics() const { return fk_; }
  const PseudoInverses& pseudo_inverses() const { return pinv_; }

 private:
  const RobotDescription& robot_;
  DampingSettings damping_;
  KinematicState fk_;
  PseudoInverses pinv_;
};

}  // namespace capek
