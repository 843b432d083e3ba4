#pragma once
#include <array>

#include "control/controller_settings.hpp"

namespace capek {

// One axis of M ẍ + D ẋ + K x = u, discretised exactly (zero-order hold on u): the discrete
// system has the continuous one's poles mapped through exp(sT), so it is stable for every
// M, D, K > 0 and every period — unlike explicit Euler, which the thesis's loop resembled.
struct AxisModel {
  Eigen::Matrix2d phi = Eigen::Matrix2d::Identity();
  Eigen::Vector2d gamma = Eigen::Vector2d::Zero();
  static AxisModel discretise(double mass, double damping, double stiffness, double period_s);
};

// The robust mode's Cartesian admittance, six independent axes, with the contact schedule.
// In free space each axis has the settings' M and ζ (fast). Contact is recognised by what a
// surface does and a push does not: the force grows as the flange moves into it. A running
// estimate of that stiffness, K̂ = −Σ Δx·ΔF / Σ Δx² over 50 ms increments with forgetting, above
// 1 kN/m together with a force above contact_force_n switches the translational axes to a mass
// large enough that the coupled bandwidth √((K + K_env,max)/M) stays at max_bandwidth_rad_s for
// any surface up to environment_stiffness_n_per_m, critically damped against that worst case.
// The loop's delay (a period plus the robot's interpolation) bounds the bandwidth a loop closed
// through a stiff surface can have; holding the coupled bandwidth under it keeps the loop stable
// for every surface up to the stated stiffness — softer ones only lower the bandwidth.
class CartesianAdmittance {
 public:
  void configure(const ControllerSettings& s);  // no allocation: may run at a cycle boundary
  void reset();
  // One cycle: the wrench the law sees (compensated, filtered) and the measured flange position
  // → the deflection x_d.
  const Wrench& step(const Wrench& wrench, const Eigen::Vector3d& flange_position);
  double environment_stiffness_estimate() const { return k_env_; }
  const Wrench& deflection() const { return x_; }
  bool in_contact() const { return contact_; }

 private:
  std::array<AxisModel, 6> free_, contact_model_;
  std::array<double, 6> force_ref_{}, dead_band_{};
  double contact_on_n_ = 3, contact_off_n_ = 1.5;
  Wrench x_ = Wrench::Zero(), v_ = Wrench::Zero();
  Wrench xe_ = Wrench::Zero(), ve_ = Wrench::Zero();  // response to the measured wrench
  Wrench xr_ = Wrench::Zero(), vr_ = Wrench::Zero();  // response to the force reference, speed-bounded
  double approach_speed_ = 0.05, period_ = 0.01;
  bool contact_ = false;
  // Contact stiffness estimate: a ring of the last increments' endpoints, and forgetting sums.
  static constexpr int kLag = 10;
  std::array<Eigen::Vector3d, kLag> past_x_{}, past_f_{};
  int past_n_ = 0, past_i_ = 0;
  double sxf_ = 0, sxx_ = 0, k_env_ = 0;
  int quiet_cycles_ = 0;
};

}  // namespace capek
