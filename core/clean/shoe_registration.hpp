#pragma once
#include <Eigen/Core>

namespace capek {

// Where the shoe really is, learnt from where the bristles found its surface. Each pressing cycle
// tells how far along the normal n the surface lies from where the plan has it (y, + outwards);
// a shoe displaced by s and turned by θ about the vertical through its centre c moves a surface
// point p by s + θ·(e_z × (p − c)), so y = n · (s + θ·(e_z × (p − c))) — linear in (s, θ), solved by
// least squares over every cycle so far, with a prior of no displacement that the first contacts
// outweigh. The run adds the displacement to the reference, so the compliance only absorbs what the
// estimate has not yet learnt (and the bristles' own give) instead of the whole of a 3 cm shift at
// the speed the stroke turns through it.
class ShoeRegistration {
 public:
  explicit ShoeRegistration(const Eigen::Vector3d& centre_base);
  void add(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double offset_m);
  Eigen::Vector3d displacement_at(const Eigen::Vector3d& point) const;
  const Eigen::Vector3d& shift() const { return shift_; }
  double yaw_rad() const { return yaw_; }
  long samples() const { return samples_; }

 private:
  Eigen::Vector3d centre_;
  Eigen::Matrix4d a_;
  Eigen::Vector4d b_ = Eigen::Vector4d::Zero();
  Eigen::Vector3d shift_ = Eigen::Vector3d::Zero();
  double yaw_ = 0;
  long samples_ = 0;
};

}  // namespace capek
