#pragma once
#include <array>
#include <optional>
#include <string>

#include "model/types.hpp"

namespace capek {

// The rigid-body data of the link a joint moves, in that link's DH frame.
struct LinkInertial {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about the CoM, axes of the DH frame
};

// One revolute joint in standard DH: T = Rz(q + theta_offset) Tz(d) Tx(a) Rx(alpha).
struct JointSpec {
  std::string name;
  double d_m = 0, a_m = 0, alpha_rad = 0, theta_offset_rad = 0;
  double position_min_rad = 0, position_max_rad = 0;
  double velocity_max_rad_s = 0;
  double torque_max_nm = 0;
  std::optional<LinkInertial> inertial;  // needed by the simulated cell, not by kinematics
};

// The robot as the controller sees it. Loaded from YAML (config/robot_yaml.hpp);
// the built-in default is resources/robots/iiwa7.yaml compiled in.
struct RobotDescription {
  std::string name;
  std::array<JointSpec, kJoints> joints;
  Pose flange_from_frame7 = Pose::Identity();  // F relative to DH frame 7

  JointVector position_min() const;
  JointVector position_max() const;
  JointVector velocity_max() const;
  bool within_limits(const JointVector& q, double tolerance_rad = 0) const;
  bool has_inertials() const;

  // The compiled-in iiwa 7 description (parsed once, from the embedded YAML).
  static const RobotDescription& builtin();
};

}  // namespace capek
