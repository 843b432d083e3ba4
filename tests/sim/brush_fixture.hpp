#pragma once
// The brush on the shoe without a controller: joint poses that put the bristles on a part of the
// shoe or its stand (the flange facing down as at P3), for tests that hold or move the arm there.
#include <gtest/gtest.h>

#include <cmath>

#include "config/named_poses.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "sim/cell_settings.hpp"

namespace capek::testing {

// The brush pressed onto the shoe's vamp, flange facing down (the pose of capek bench sim),
// about 8 mm into the leather.
inline JointVector brush_on_the_vamp() {
  return (JointVector() << 0, 0.6499, 0, -1.0222, 0, 1.4695, 0).finished();
}

// `q` with the flange moved by `d` in the base frame, its orientation and elbow angle kept.
inline JointVector flange_moved(const JointVector& q, const Eigen::Vector3d& d) {
  const RobotDescription& robot = RobotDescription::builtin();
  Pose target = forward_kinematics(robot, q).flange;
  target.translation() += d;
  const double delta = arm_angle(robot, q);
  const auto moved = solve_ik(robot, target, std::isfinite(delta) ? delta : 0.0).nearest(q);
  EXPECT_TRUE(moved.has_value());
  return moved.value_or(q);
}

// The flange facing down as at P3 with the bristles' lowest point at `bottom` (base frame).
inline JointVector brush_bottom_at(const CellSettings& cs, const Eigen::Vector3d& bottom) {
  const RobotDescription& robot = RobotDescription::builtin();
  Pose target = forward_kinematics(robot, named_pose("P3").value()).flange;
  target.translation() = bottom + Eigen::Vector3d(0, 0, cs.brush_centre_m.z() + cs.brush_radius_m);
  const auto q = solve_ik(robot, target, 0.0).nearest(named_pose("P3").value());
  EXPECT_TRUE(q.has_value());
  return q.value_or(named_pose("P3").value());
}

}  // namespace capek::testing
