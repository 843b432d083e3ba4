#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace capek {

inline constexpr int kJoints = 7;
using JointVector = Eigen::Matrix<double, kJoints, 1>;
using Jacobian = Eigen::Matrix<double, 6, kJoints>;
using JacobianPinv = Eigen::Matrix<double, kJoints, 6>;
using Wrench = Eigen::Matrix<double, 6, 1>;  // [f; m] or a 6-D twist/deflection [v; w]
using Pose = Eigen::Isometry3d;

inline constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) {
  return deg * (kPi / 180.0);
}
constexpr double rad_to_deg(double rad) {
  return rad * (180.0 / kPi);
}

}  // namespace capek
