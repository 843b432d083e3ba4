#pragma once
#include <cmath>
#include <random>

#include "model/robot_description.hpp"

namespace capek::testing {

// A uniformly random joint vector within the description's limits.
inline JointVector random_joints(const RobotDescription& robot, std::mt19937_64& rng) {
  JointVector q;
  for (int i = 0; i < kJoints; ++i) {
    std::uniform_real_distribution<double> d(robot.joints[i].position_min_rad, robot.joints[i].position_max_rad);
    q[i] = d(rng);
  }
  return q;
}

}  // namespace capek::testing
