#pragma once
#include <optional>
#include <string>

#include "util/phrase.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/robot_description.hpp"

namespace capek {

// A straight-line flange move: the position along the segment, the orientation along the shortest
// rotation (slerp) and the elbow angle δ from its start to its end value, all on one minimum-jerk
// time scaling; each sample's joints come from the analytic IK in the start's configuration
// (shoulder, elbow and wrist signs never change), so the arm never flips mid-move.
//
// Planned once (plan(): checks the whole path at kChecks points — every one reachable, inside the
// joint limits and in the same configuration — and stretches the duration until no joint exceeds
// its share of v_max between checks); sampled every cycle (at(): one IK solve, no allocation).
class CartesianTrajectory {
 public:
  struct Limits {
    double speed_m_s = 0.1;  // along the line
    double angular_speed_rad_s = 0.5;
    double acceleration_m_s2 = 0.5;  // peak, along the line
    double velocity_fraction = 0.5;  // of each joint's v_max
  };
  static constexpr int kChecks = 64;

  // From the joints `start` (their pose, δ and configuration) to `target` with elbow angle
  // `delta` (the start's δ when not given). Empty, with the reason in *why, when the path leaves
  // the workspace, a joint limit or the configuration, or δ is undefined at the start.
  static std::optional<CartesianTrajectory> plan(const RobotDescription& robot, const JointVector& start,
                                                 const Pose& target, std::optional<double> delta, double t0_s,
                                                 const Limits& limits, Phrase* why = nullptr);

  // The joints at time t (the start before t0, the end after it). A sample the IK cannot solve
  // (not possible between checks that all passed, short of rounding) repeats the last good one.
  JointVector at(double t_s) const;
  bool done(double t_s) const { return t_s >= t0_ + duration_; }
  double duration_s() const { return duration_; }
  const JointVector& end() const { return end_; }
  const ArmConfiguration& configuration() const { return configuration_; }
  // The flange pose the line has at time t (for the record and the tests).
  Pose pose_at(double t_s) const;

 private:
  CartesianTrajectory() = default;
  double scaling(double t_s) const;
  Pose pose_at_fraction(double s) const;
  std::optional<JointVector> solve(double s) const;

  const RobotDescription* robot_ = nullptr;
  Pose start_pose_ = Pose::Identity(), target_ = Pose::Identity();
  Eigen::Quaterniond q_start_, q_target_;
  double delta_start_ = 0, delta_end_ = 0;
  ArmConfiguration configuration_;
  JointVector start_ = JointVector::Zero(), end_ = JointVector::Zero();
  double t0_ = 0, duration_ = 0;
  mutable JointVector last_ = JointVector::Zero();
};

}  // namespace capek
