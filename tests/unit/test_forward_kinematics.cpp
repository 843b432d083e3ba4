// Forward kinematics against values worked out by hand from the DH table (thesis 2.2).
#include <gtest/gtest.h>

#include <cmath>

#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

TEST(ForwardKinematics, StretchedArmPointsStraightUp) {
  const KinematicState k = forward_kinematics(RobotDescription::builtin(), JointVector::Zero());
  EXPECT_TRUE(k.S.isApprox(Eigen::Vector3d(0, 0, 0.34)));
  EXPECT_TRUE(k.E.isApprox(Eigen::Vector3d(0, 0, 0.74)));
  EXPECT_TRUE(k.W.isApprox(Eigen::Vector3d(0, 0, 1.14)));
  EXPECT_TRUE(k.F.isApprox(Eigen::Vector3d(0, 0, 1.266)));
  EXPECT_TRUE(k.flange.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(ForwardKinematics, ShoulderAtNinetyDegreesLaysTheArmAlongX) {
  // P2 of the thesis: joint 2 at +90° turns S→E from +z to +x (z2 = [c1 s2, s1 s2, c2]).
  JointVector q = JointVector::Zero();
  q[1] = kPi / 2;
  const KinematicState k = forward_kinematics(RobotDescription::builtin(), q);
  EXPECT_NEAR(k.E.x(), 0.40, 1e-15);
  EXPECT_NEAR(k.E.z(), 0.34, 1e-15);
  EXPECT_NEAR(k.F.x(), 0.926, 1e-15);
  EXPECT_NEAR(k.F.z(), 0.34, 1e-15);
}

TEST(ForwardKinematics, ThesisWorkingPointP3HasTheFlangeFacingDown) {
  const JointVector p3 = (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();
  const KinematicState k = forward_kinematics(RobotDescription::builtin(), p3);
  // The flange z axis points (almost) straight down, 0.55 m in front of the base.
  EXPECT_NEAR(k.flange.linear()(2, 2), -1, 1e-6);
  EXPECT_NEAR(k.F.x(), 0.553, 1e-3);
  EXPECT_NEAR(k.F.y(), 0, 1e-12);
  EXPECT_NEAR(k.F.z(), 0.583, 1e-3);
  // Segment lengths are invariant: |SE| = d3, |EW| = d5, |WF| = d7.
  EXPECT_NEAR((k.E - k.S).norm(), 0.40, 1e-14);
  EXPECT_NEAR((k.W - k.E).norm(), 0.40, 1e-14);
  EXPECT_NEAR((k.F - k.W).norm(), 0.126, 1e-14);
}

TEST(ForwardKinematics, FlangeOffsetIsAppliedAfterFrameSeven) {
  RobotDescription r = RobotDescription::builtin();
  r.flange_from_frame7.translation() = Eigen::Vector3d(0, 0, 0.1);
  const KinematicState k = forward_kinematics(r, JointVector::Zero());
  EXPECT_NEAR(k.F.z(), 1.366, 1e-15);
  EXPECT_NEAR(k.frames[7].translation().z(), 1.266, 1e-15);
}

}  // namespace
}  // namespace capek
