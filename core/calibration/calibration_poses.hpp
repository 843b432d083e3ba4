#pragma once
#include <string>
#include <vector>

#include "model/robot_description.hpp"
#include "util/phrase.hpp"

namespace capek {

// The static poses of a payload calibration: the flange at one point, its orientations spread
// over the sphere (the tool's weight must pull along many flange directions, or mass, centre of
// mass and offset cannot be told apart). Every pose is checked before any motion: the analytic
// IK reaches it with every joint at least `margin_rad` inside its limits.
struct CalibrationPoseSettings {
  int count = 8;
  Eigen::Vector3d flange_point_m{0.5, 0.0, 0.62};  // above the shoe's stand: the tool hangs clear of it
  double margin_rad = 0.1745;                      // 10°: well inside the supervisor's 2° margin
};

// Condition number of the identification's regressor (column-scaled) for these orientations.
double payload_condition(const std::vector<Eigen::Matrix3d>& orientations);

// `count` poses as joint vectors, the first the closest to `start`, each next the closest to the
// one before; empty with the reason when the reachable orientations cannot make a well-conditioned
// set (payload_condition above kMaxPayloadCondition).
std::vector<JointVector> calibration_poses(const RobotDescription& robot, const CalibrationPoseSettings& settings,
                                           const JointVector& start, Phrase* why = nullptr);

}  // namespace capek
