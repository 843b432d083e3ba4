// Straight-line flange moves through the analytic IK: on the line, in one configuration, with δ
// where it was asked, within the joints' velocity limits, and refused whole when not possible.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "config/named_poses.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "loop/cartesian_trajectory.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

const RobotDescription& robot() {
  return RobotDescription::builtin();
}

Pose flange_of(const JointVector& q) {
  KinematicState fk;
  forward_kinematics(robot(), q, fk);
  return fk.flange;
}

// Distance of p from the segment a–b.
double off_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * d)).norm();
}

TEST(CartesianTrajectory, FollowsTheLineInOneConfigurationWithinTheJointLimits) {
  const JointVector p3 = named_pose("P3").value();
  const Pose start = flange_of(p3);
  Pose target = start;
  target.translation() += Eigen::Vector3d(0.05, 0.15, -0.1);
  target.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.linear();
  const double t0 = 2.0, period = 0.01;
  Phrase why;
  const auto c = CartesianTrajectory::plan(robot(), p3, target, 0.4, t0, {}, &why);
  ASSERT_TRUE(c) << to_string(why);
  const double length = (target.translation() - start.translation()).norm();
  EXPECT_GE(c->duration_s(), 1.875 * length / 0.1 - 1e-9) << "at least what 0.1 m/s (peak) allows";
  const ArmConfiguration config = configuration_of(robot(), p3);
  EXPECT_LT((c->at(t0 - 1) - p3).norm(), 1e-9) << "starts exactly at the start's joints";
  JointVector previous = c->at(t0);
  EXPECT_LT((previous - p3).norm(), 1e-9);
  double worst_off = 0, worst_rate = 0;
  for (double t = t0 + period; t <= t0 + c->duration_s() + 0.05; t += period) {
    const JointVector q = c->at(t);
    EXPECT_TRUE(configuration_of(robot(), q) == config) << "t " << t;
    for (int i = 0; i < kJoints; ++i) {
      EXPECT_GE(q[i], robot().joints[i].position_min_rad);
      EXPECT_LE(q[i], robot().joints[i].position_max_rad);
      worst_rate = std::max(worst_rate, std::abs(q[i] - previous[i]) / period / robot().joints[i].velocity_max_rad_s);
    }
    const Pose at = flange_of(q);
    worst_off = std::max(worst_off, off_line(at.translation(), start.translation(), target.translation()));
    EXPECT_LT((at.translation() - c->pose_at(t).translation()).norm(), 1e-9) << "the joints are the line's pose";
    previous = q;
  }
  std::printf("line of %.3f s: %.2e m off the line at most, joints at %.0f %% of v_max at most\n", c->duration_s(),
              worst_off, 100 * worst_rate);
  EXPECT_LT(worst_off, 1e-9);
  EXPECT_LE(worst_rate, 0.5 + 0.02);  // the fraction asked for, up to the sampling between checks
  const Pose end = flange_of(c->end());
  EXPECT_LT((end.translation() - target.translation()).norm(), 1e-9);
  EXPECT_LT((end.linear() - target.linear()).norm(), 1e-9);
  EXPECT_NEAR(arm_angle(robot(), c->end()), 0.4, 1e-9);
}

TEST(CartesianTrajectory, KeepsTheStartsElbowAngleWhenNoneIsGivenAndSamplesWithoutAllocating) {
  const JointVector p3 = named_pose("P3").value();
  Pose target = flange_of(p3);
  target.translation().z() -= 0.1;
  const auto c = CartesianTrajectory::plan(robot(), p3, target, std::nullopt, 0, {});
  ASSERT_TRUE(c);
  const long before = test::allocation_count();
  double sum = 0;
  for (double t = 0; t < c->duration_s(); t += 0.01) sum += c->at(t)[1];
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_NEAR(arm_angle(robot(), c->end()), arm_angle(robot(), p3), 1e-9);
}

TEST(CartesianTrajectory, AnUnreachableOrLimitBreakingLineIsRefusedWithItsReason) {
  const JointVector p3 = named_pose("P3").value();
  Phrase phrase;
  std::string why;
  auto plan = [&](const JointVector& start, const Pose& target) {
    const bool planned = CartesianTrajectory::plan(robot(), start, target, std::nullopt, 0, {}, &phrase).has_value();
    why = to_string(phrase);
    return planned;
  };
  Pose far = flange_of(p3);
  far.translation().x() += 1.0;  // beyond the arm's reach part way along
  EXPECT_FALSE(plan(p3, far));
  EXPECT_NE(why.find("leaves the reachable space"), std::string::npos) << why;
  EXPECT_NE(why.find("%"), std::string::npos) << why;
  Pose nan_pose = flange_of(p3);
  nan_pose.translation().y() = NAN;
  EXPECT_FALSE(plan(p3, nan_pose));
  EXPECT_NE(why.find("not finite"), std::string::npos) << why;
  // P1: the arm stretched up, δ undefined.
  EXPECT_FALSE(plan(JointVector::Zero(), flange_of(p3)));
  EXPECT_NE(why.find("elbow angle is undefined"), std::string::npos) << why;
}

}  // namespace
}  // namespace capek
