#include "kdl_chain.hpp"

#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <stdexcept>
#include <string>

namespace capek::kdl {

KDL::Chain make_chain(const RobotDescription& robot) {
  KDL::Chain chain;
  for (const JointSpec& j : robot.joints)
    chain.addSegment(KDL::Segment(j.name, KDL::Joint(j.name, KDL::Joint::RotZ),
                                  KDL::Frame::DH(j.a_m, j.alpha_rad, j.d_m, j.theta_offset_rad)));
  // Always appended, identity or not, so the tip is the flange for any description.
  chain.addSegment(KDL::Segment("flange", KDL::Joint(KDL::Joint::Fixed), to_kdl(robot.flange_from_frame7)));
  return chain;
}

KDL::Frame to_kdl(const Pose& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const Eigen::Vector3d& p = pose.translation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

Pose from_kdl(const KDL::Frame& frame) {
  Pose pose = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = frame.M(r, c);
    pose.translation()[r] = frame.p(r);
  }
  return pose;
}

KDL::JntArray to_kdl(const JointVector& q) {
  KDL::JntArray out(kJoints);
  out.data = q;
  return out;
}

// A fixed-size head of a shorter array would read past its end: refuse instead.
JointVector from_kdl(const KDL::JntArray& q) {
  if (q.rows() != kJoints) throw std::invalid_argument("from_kdl: JntArray has " + std::to_string(q.rows()) + " rows");
  return q.data.head<kJoints>();
}

Jacobian from_kdl(const KDL::Jacobian& j) {
  if (j.columns() != kJoints)
    throw std::invalid_argument("from_kdl: Jacobian has " + std::to_string(j.columns()) + " columns");
  return j.data.leftCols<kJoints>();
}

}  // namespace capek::kdl
