#include "model/robot_description.hpp"

#include <stdexcept>

#include "capek/resources/embedded.hpp"
#include "config/robot_yaml.hpp"

namespace capek {

JointVector RobotDescription::position_min() const {
  JointVector v;
  for (int i = 0; i < kJoints; ++i) v[i] = joints[i].position_min_rad;
  return v;
}

JointVector RobotDescription::position_max() const {
  JointVector v;
  for (int i = 0; i < kJoints; ++i) v[i] = joints[i].position_max_rad;
  return v;
}

JointVector RobotDescription::velocity_max() const {
  JointVector v;
  for (int i = 0; i < kJoints; ++i) v[i] = joints[i].velocity_max_rad_s;
  return v;
}

bool RobotDescription::within_limits(const JointVector& q, double tolerance_rad) const {
  for (int i = 0; i < kJoints; ++i) {
    if (!(q[i] >= joints[i].position_min_rad - tolerance_rad && q[i] <= joints[i].position_max_rad + tolerance_rad))
      return false;
  }
  return true;
}

bool RobotDescription::has_inertials() const {
  for (const auto& j : joints)
    if (!j.inertial) return false;
  return true;
}

const RobotDescription& RobotDescription::builtin() {
  static const RobotDescription desc = [] {
    auto loaded = load_robot_yaml_text(resources::builtin_iiwa7_yaml(), "<built-in resources/robots/iiwa7.yaml>");
    // The embedded file is checked by the test suite; failing here is a build defect.
    if (!loaded.ok()) throw std::logic_error("built-in robot description invalid:\n" + loaded.error_text());
    return *loaded.value;
  }();
  return desc;
}

}  // namespace capek
