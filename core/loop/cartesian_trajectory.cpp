#include "loop/cartesian_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

// Minimum jerk: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, whose peak rate is 1.875/T and peak acceleration 5.7735/T².
double minimum_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

}  // namespace

std::optional<CartesianTrajectory> CartesianTrajectory::plan(const RobotDescription& robot, const JointVector& start,
                                                             const Pose& target, std::optional<double> delta,
                                                             double t0_s, const Limits& limits, Phrase* why) {
  auto refuse = [&](Phrase reason) -> std::optional<CartesianTrajectory> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  if (!target.matrix().allFinite()) return refuse({CAPEK_PHRASE("line", "the target pose is not finite")});
  if (!analytic_ik_supported(robot))
    return refuse({CAPEK_PHRASE("line", "the robot is not of the iiwa's structure: no analytic IK")});
  CartesianTrajectory c;
  c.robot_ = &robot;
  KinematicState fk;
  forward_kinematics(robot, start, fk);
  c.start_pose_ = fk.flange;
  c.target_ = target;
  c.q_start_ = Eigen::Quaterniond(fk.flange.linear());
  c.q_target_ = Eigen::Quaterniond(target.linear());
  c.delta_start_ = arm_angle(robot, start);
  if (!std::isfinite(c.delta_start_))
    return refuse(
        {CAPEK_PHRASE("line", "the elbow angle is undefined at the start (arm stretched or wrist on the base axis)")});
  c.delta_end_ = delta.value_or(c.delta_start_);
  if (!std::isfinite(c.delta_end_)) return refuse({CAPEK_PHRASE("line", "the target elbow angle is not finite")});
  c.configuration_ = configuration_of(robot, start);
  c.start_ = c.last_ = start;
  c.t0_ = t0_s;

  // The duration the Cartesian limits ask for (minimum jerk: peak rate 1.875/T, acceleration 5.7735/T²).
  const double length = (target.translation() - fk.flange.translation()).norm();
  const double angle = c.q_start_.angularDistance(c.q_target_);
  double t = std::max({1.875 * length / limits.speed_m_s, 1.875 * angle / limits.angular_speed_rad_s,
                       std::sqrt(5.7735 * length / limits.acceleration_m_s2),
                       1.875 * std::abs(c.delta_end_ - c.delta_start_) / limits.angular_speed_rad_s});
  // Every check point solvable in the start's configuration; the joints' worst rate between them.
  std::array<JointVector, kChecks + 1> q;
  for (int k = 0; k <= kChecks; ++k) {
    const double s = static_cast<double>(k) / kChecks;
    const auto sol = c.solve(s);
    if (!sol) {
      const IkResult all = solve_ik(robot, c.pose_at_fraction(s), c.delta_start_ + s * (c.delta_end_ - c.delta_start_));
      const IkSolution& col = all.in_configuration(c.configuration_);
      const int percent = static_cast<int>(100 * s);
      return refuse(col.valid() ? Phrase(CAPEK_PHRASE("line", "the line leaves the reachable space at %1 % of its "
                                                              "length: configuration changes"),
                                         {percent})
                                : Phrase(CAPEK_PHRASE("line", "the line leaves the reachable space at %1 % of its "
                                                              "length: %2"),
                                         {percent, col.reason()}));
    }
    q[k] = *sol;
  }
  // The path's joint rate dq/ds between checks; the scaling's peak ds/dt is 1.875/T.
  for (int k = 0; k < kChecks; ++k) {
    for (int i = 0; i < kJoints; ++i) {
      const double dq_ds = std::abs(q[k + 1][i] - q[k][i]) * kChecks;
      const double v = limits.velocity_fraction * robot.joints[i].velocity_max_rad_s;
      t = std::max(t, 1.875 * dq_ds / v);
    }
  }
  c.end_ = q[kChecks];
  c.duration_ = t;
  return c;
}

double CartesianTrajectory::scaling(double t_s) const {
  if (duration_ <= 0) return 1;
  return minimum_jerk((t_s - t0_) / duration_);
}

Pose CartesianTrajectory::pose_at_fraction(double s) const {
  Pose p = Pose::Identity();
  p.translation() = start_pose_.translation() + s * (target_.translation() - start_pose_.translation());
  p.linear() = q_start_.slerp(s, q_target_).toRotationMatrix();
  return p;
}

Pose CartesianTrajectory::pose_at(double t_s) const {
  return pose_at_fraction(scaling(t_s));
}

std::optional<JointVector> CartesianTrajectory::solve(double s) const {
  const double delta = delta_start_ + s * (delta_end_ - delta_start_);
  const IkResult all = solve_ik(*robot_, pose_at_fraction(s), delta);
  const IkSolution& sol = all.in_configuration(configuration_);
  if (!sol.valid()) return std::nullopt;
  return sol.q;
}

JointVector CartesianTrajectory::at(double t_s) const {
  if (t_s <= t0_) return start_;
  if (t_s >= t0_ + duration_) return end_;
  if (const auto q = solve(scaling(t_s))) last_ = *q;
  return last_;
}

}  // namespace capek
