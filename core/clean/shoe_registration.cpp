#include "clean/shoe_registration.hpp"

#include <Eigen/Dense>

namespace capek {
namespace {
// The prior: as much weight as this many cycles (0.3 s at 10 ms) of contact saying "no
// displacement", for the translation; for the turn the same at a 0.14 m lever (half a shoe).
constexpr double kPriorSamples = 30;
constexpr double kLever = 0.14;
}  // namespace

ShoeRegistration::ShoeRegistration(const Eigen::Vector3d& centre_base) : centre_(centre_base) {
  a_.setZero();
  a_.diagonal() << kPriorSamples, kPriorSamples, kPriorSamples, kPriorSamples * kLever * kLever;
}

void ShoeRegistration::add(const Eigen::Vector3d& point, const Eigen::Vector3d& n, double offset_m) {
  const Eigen::Vector3d arm = Eigen::Vector3d::UnitZ().cross(point - centre_);
  Eigen::Vector4d phi;
  phi << n, n.dot(arm);
  a_ += phi * phi.transpose();
  b_ += phi * offset_m;
  ++samples_;
  const Eigen::Vector4d x = a_.ldlt().solve(b_);
  shift_ = x.head<3>();
  yaw_ = x[3];
}

Eigen::Vector3d ShoeRegistration::displacement_at(const Eigen::Vector3d& point) const {
  return shift_ + yaw_ * Eigen::Vector3d::UnitZ().cross(point - centre_);
}

}  // namespace capek
