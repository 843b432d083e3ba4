#pragma once
#include <array>

#include "model/robot_description.hpp"

namespace capek {

// Every DH frame, the flange and the arm's characteristic points for one joint vector.
// For the iiwa structure S (shoulder), E (elbow) and W (wrist) are the centres of the
// three spherical joint groups 1-2-3, 3-4-5 and 5-6-7; F is the flange origin.
struct KinematicState {
  std::array<Pose, kJoints + 1> frames;  // frames[i] = 0T_i, frames[0] = identity
  Pose flange = Pose::Identity();        // 0T7 · 7T_F
  Eigen::Vector3d S, E, W, F;
};

// The DH transform of one joint: Rz(q + offset) Tz(d) Tx(a) Rx(alpha).
Pose dh_transform(const JointSpec& joint, double q);

void forward_kinematics(const RobotDescription& robot, const JointVector& q, KinematicState& out);
KinematicState forward_kinematics(const RobotDescription& robot, const JointVector& q);

// The 6×7 geometric Jacobian of the flange point in the base frame: rows [v; ω].
Jacobian flange_jacobian(const KinematicState& state);

}  // namespace capek
