#include "model/forward_kinematics.hpp"

#include <cmath>

namespace capek {

Pose dh_transform(const JointSpec& joint, double q) {
  const double th = q + joint.theta_offset_rad;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = std::cos(joint.alpha_rad), sa = std::sin(joint.alpha_rad);
  Pose t;
  // Closed form of Rz(th)·Tz(d)·Tx(a)·Rx(alpha): cheaper than composing four transforms.
  t.matrix() << ct, -st * ca, st * sa, joint.a_m * ct,  //
      st, ct * ca, -ct * sa, joint.a_m * st,            //
      0, sa, ca, joint.d_m,                             //
      0, 0, 0, 1;
  return t;
}

void forward_kinematics(const RobotDescription& robot, const JointVector& q, KinematicState& out) {
  out.frames[0] = Pose::Identity();
  for (int i = 0; i < kJoints; ++i) {
    const Pose step = dh_transform(robot.joints[i], q[i]);
    out.frames[i + 1].linear().noalias() = out.frames[i].linear() * step.linear();
    out.frames[i + 1].translation().noalias() =
        out.frames[i].linear() * step.translation() + out.frames[i].translation();
    out.frames[i + 1].makeAffine();
  }
  out.flange = out.frames[kJoints] * robot.flange_from_frame7;
  out.S = out.frames[1].translation();
  out.E = out.frames[3].translation();
  out.W = out.frames[5].translation();
  out.F = out.flange.translation();
}

KinematicState forward_kinematics(const RobotDescription& robot, const JointVector& q) {
  KinematicState s;
  forward_kinematics(robot, q, s);
  return s;
}

Jacobian flange_jacobian(const KinematicState& state) {
  Jacobian j;
  // Joint i turns about z of frame i-1 (standard DH).
  for (int i = 0; i < kJoints; ++i) {
    const Eigen::Vector3d z = state.frames[i].linear().col(2);
    const Eigen::Vector3d r = state.F - state.frames[i].translation();
    j.block<3, 1>(0, i) = z.cross(r);
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

}  // namespace capek
