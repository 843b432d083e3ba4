// Properties of the analytic IK beyond the thesis: every column reproduces the pose and δ,
// the δ intervals agree with a dense scan, bad input is answered, never thrown.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "random_joints.hpp"

namespace capek {
namespace {

double pose_error(const Pose& a, const Pose& b) {
  return std::max((a.translation() - b.translation()).cwiseAbs().maxCoeff(),
                  (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

TEST(IkProperties, EveryComputedColumnReproducesThePoseAndDelta) {
  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any_delta(-kPi, kPi);
  int columns = 0, valid = 0;
  for (int n = 0; n < 3000; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    const Pose t = forward_kinematics(robot, q).flange;
    const double delta = any_delta(rng);  // any δ, not only the one q has
    const IkResult ik = solve_ik(robot, t, delta);
    for (int c = 0; c < 8; ++c) {
      const IkSolution& s = ik.columns[c];
      if (!s.has_q) continue;
      ++columns;
      valid += s.valid();
      EXPECT_LT(pose_error(forward_kinematics(robot, s.q).flange, t), 1e-9) << "column " << c;
      EXPECT_NEAR(std::remainder(arm_angle(robot, s.q) - delta, 2 * kPi), 0, 1e-9) << "column " << c;
      EXPECT_EQ(configuration_of(robot, s.q).column(), c);
      EXPECT_EQ(robot.within_limits(s.q), s.valid()) << "column " << c << ": " << to_string(s.reason());
    }
  }
  EXPECT_GT(columns, 20000);
  EXPECT_GT(valid, 2000);
}

TEST(IkProperties, DeltaIntervalsAgreeWithADenseScan) {
  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 rng(11);
  constexpr int kScan = 10000;
  int checked = 0, feasible_points = 0, disagreements = 0;
  for (int n = 0; n < 40; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    const Pose t = forward_kinematics(robot, q).flange;
    for (int c = 0; c < 8; ++c) {
      const ArmConfiguration cfg = ArmConfiguration::from_column(c);
      const auto intervals = feasible_delta_intervals(robot, t, cfg);
      for (const auto& iv : intervals) EXPECT_LE(iv.lo, iv.hi);
      for (int k = 0; k < kScan; ++k) {
        const double delta = -kPi + 2 * kPi * (k + 0.5) / kScan;
        const bool scanned = solve_ik(robot, t, delta).columns[c].valid();
        bool near_edge = false;
        bool inside = false;
        for (const auto& iv : intervals) {
          inside = inside || iv.contains(delta);
          for (double edge : {iv.lo, iv.hi})
            near_edge = near_edge || std::abs(std::remainder(delta - edge, 2 * kPi)) < 1e-6;
        }
        if (near_edge) continue;
        ++checked;
        feasible_points += scanned;
        if (scanned != inside) ++disagreements;
      }
    }
    // q's own δ must lie in its own configuration's intervals.
    const auto own = feasible_delta_intervals(robot, t, configuration_of(robot, q));
    const double own_delta = arm_angle(robot, q);
    bool found = false;
    for (const auto& iv : own) found = found || iv.contains(own_delta);
    EXPECT_TRUE(found) << "q = " << q.transpose();
  }
  EXPECT_EQ(disagreements, 0) << "of " << checked << " scanned points";
  EXPECT_GT(feasible_points, checked / 20);
}

TEST(IkProperties, NearestPicksTheSeedsOwnSolution) {
  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 rng(5);
  for (int n = 0; n < 500; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    if (std::abs(q[1]) < 0.05 || std::abs(q[3]) < 0.05 || std::abs(q[5]) < 0.05) continue;
    const IkResult ik = solve_ik(robot, forward_kinematics(robot, q).flange, arm_angle(robot, q));
    const auto best = ik.nearest(q + JointVector::Constant(1e-3));
    ASSERT_TRUE(best.has_value());
    EXPECT_LT((*best - q).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(IkProperties, BadInputIsAnsweredWithAReason) {
  const RobotDescription& robot = RobotDescription::builtin();
  auto all = [](const IkResult& r, IkStatus s) {
    for (const auto& c : r.columns)
      if (c.status != s || c.valid() || c.reason().empty()) return false;
    return true;
  };
  Pose t = forward_kinematics(robot, (JointVector() << 0, 0.4, 0, -1.2, 0, 1.5, 0).finished()).flange;
  EXPECT_TRUE(all(solve_ik(robot, t, std::numeric_limits<double>::quiet_NaN()), IkStatus::InvalidPose));
  Pose nan_pose = t;
  nan_pose.matrix()(0, 3) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(all(solve_ik(robot, nan_pose, 0), IkStatus::InvalidPose));
  Pose skew = t;
  skew.matrix()(0, 0) += 0.01;
  EXPECT_TRUE(all(solve_ik(robot, skew, 0), IkStatus::InvalidPose));
  Pose mirrored = t;
  mirrored.matrix().col(0) *= -1;  // orthonormal but a reflection
  EXPECT_TRUE(all(solve_ik(robot, mirrored, 0), IkStatus::InvalidPose));
  Pose far = t;
  far.translation() << 2.0, 0, 0.3;
  EXPECT_TRUE(all(solve_ik(robot, far, 0), IkStatus::Unreachable));
  // The stretched arm: W exactly d3 + d5 above S.
  Pose stretched = forward_kinematics(robot, JointVector::Zero()).flange;
  EXPECT_TRUE(all(solve_ik(robot, stretched, 0), IkStatus::ElbowSingular));
  EXPECT_TRUE(std::isnan(arm_angle(robot, JointVector::Zero())));
  // W on the base axis: δ's reference plane is undefined.
  const JointVector on_axis = (JointVector() << 0, 0.5, 0, 1.0, 0, 0.7, 0).finished();
  EXPECT_TRUE(all(solve_ik(robot, forward_kinematics(robot, on_axis).flange, 0), IkStatus::ShoulderSingular));
  // Wrist singular: joints 5 and 7 aligned.
  const JointVector wrist = (JointVector() << 0.3, 0.6, 0.2, -1.1, 0.4, 0, 0.5).finished();
  const IkResult w = solve_ik(robot, forward_kinematics(robot, wrist).flange, arm_angle(robot, wrist));
  EXPECT_EQ(w.columns[0].status, IkStatus::WristSingular);
  // A description of another structure is refused, not solved wrongly.
  RobotDescription other = robot;
  other.joints[1].a_m = 0.05;
  EXPECT_TRUE(all(solve_ik(other, t, 0), IkStatus::UnsupportedRobot));
}

TEST(IkProperties, JointLimitColumnsNameTheJoint) {
  const RobotDescription& robot = RobotDescription::builtin();
  // P3 from the thesis: the flipped-shoulder columns put joint 1 at ±180°, outside ±170°.
  const JointVector p3 = (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();
  const IkResult ik = solve_ik(robot, forward_kinematics(robot, p3).flange, arm_angle(robot, p3));
  int limit_columns = 0;
  for (const auto& c : ik.columns) {
    if (c.status != IkStatus::JointLimit) continue;
    ++limit_columns;
    EXPECT_TRUE(c.has_q);
    EXPECT_GE(c.joint, 0);
    EXPECT_NE(to_string(c.reason()).find("joint " + std::to_string(c.joint + 1)), std::string::npos);
  }
  EXPECT_GT(limit_columns, 0);
  EXPECT_TRUE(ik.in_configuration(configuration_of(robot, p3)).valid());
}

}  // namespace
}  // namespace capek
