#pragma once
#include <array>

#include "control/controller_settings.hpp"

namespace capek {

// One axis of M ẍ + D ẋ + K x = u, discretised exactly (zero-order hold on u): the discrete
// system has the continuous one's poles mapped through exp(sT), so it is stable for every
// M, D > 0, K ≥ 0 and every period — unlike explicit Euler, which the thesis's loop resembled.
// K = 0 (a mass and a damper: force control against a surface) is exact too.
struct AxisModel {
  Eigen::Matrix2d phi = Eigen::Matrix2d::Identity();
  Eigen::Vector2d gamma = Eigen::Vector2d::Zero();
  static AxisModel discretise(double mass, double damping, double stiffness, double period_s);
};

// The robust mode's Cartesian admittance, six independent axes, with the contact schedule.
//
// In free space each axis has the settings' M and ζ (fast). Contact is recognised by what a
// surface does and a push does not: the force grows as the flange moves into it. A running
// estimate of that stiffness, K̂ = −Σ Δx·ΔF / Σ Δx² over 100 ms increments with forgetting, above
// 4 kN/m together with a force above contact_force_n pushing against the motion means contact.
// (The tool's own inertia would read as such a stiffness while it accelerates; the loop removes
// it, ToolCompensation's m(g − a).) With a force reference set, a fifth of the force it asks for
// appearing for 30 ms is contact too: the surface the reference presses on, however soft.
//
// In contact the surface's stiffness adds to every axis, and the loop's delay bounds the bandwidth
// of any loop closed through it. Along the contact normal n (the force reference's direction when
// one is set, else the force's when contact began) that is the surface's K_s. Across it the tool
// is held by friction, whose sticking stiffness nobody estimates and which can be far stiffer
// than the surface's give (with stiff bristles the tangential axes rang at 18 Hz against a
// 2 kN/m sole at 1–5 ms periods), so the tangential axes are designed for the stiffest surface
// allowed, K_t = environment_stiffness_n_per_m: a translation within 30° of n gets K_s, the
// others K_t; rotations, which move the bristles sideways at the lever l = contact_lever_m, K_t·l².
// Each axis's mass is raised so that the coupled bandwidth √((K + K_s)/M) is max_bandwidth_rad_s,
// damped critically, for the design stiffness K_s = 1.5 × the largest K̂ seen in this contact
// (never below 3 kN/m, never above environment_stiffness_n_per_m).
// Designing for a stiffer surface than the real one only lowers the real bandwidth, so the margin
// and the peak hold can only err on the stable side; a stiffer surface met later raises K̂ and the
// mass with it.
// Axes with a force reference become force controllers in contact: the spring is dropped
// (M ẍ + D ẋ = F − F_ref), so the surface alone balances the reference and the force settles on
// F_ref exactly, at the same bounded bandwidth.
class CartesianAdmittance {
 public:
  void configure(const ControllerSettings& s);  // no allocation: may run at a cycle boundary
  void reset();
  // One cycle: the wrench the law sees (compensated, filtered) and the measured flange position,
  // both in the base frame → the deflection x_d in the base frame. The six axes (their K, M, ζ,
  // force references and dead bands) are those of the task frame `frame` (its columns in the base
  // frame): the base frame itself unless an activity sets one, e.g. shoe brushing's, whose z is the
  // surface's outward normal, so that one axis presses along the normal wherever the surface
  // faces and the others hold the brush stiffly along it. The stiffness estimate and the contact
  // test use base-frame vectors (they only take norms and dot products), so a frame turning along
  // a stroke does not read as motion.
  const Wrench& step(const Wrench& wrench, const Eigen::Vector3d& flange_position,
                     const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity());
  // The task frame changes at once from `from` to `to` (a new motion): the state is re-expressed in
  // the new axes, so that the deflection stays where it is in the base frame. Stepping in a new
  // frame without this turns the deflection with the axes: a 5 cm press along one normal would
  // become 5 cm along another in one cycle.
  void change_frame(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to);
  double environment_stiffness_estimate() const { return k_env_; }
  double design_stiffness() const { return k_design_; }  // K_s the contact masses are made for
  const Wrench& deflection() const { return x_base_; }  // base frame, as step() returned it
  bool in_contact() const { return contact_; }

 private:
  void design_contact(double k_surface);
  void enter_contact(const Eigen::Vector3d& force);
  void leave_contact();

  std::array<AxisModel, 6> free_, contact_model_;
  std::array<double, 6> k_{}, m_{}, zeta_{};
  std::array<double, 6> force_ref_{}, dead_band_{}, press_on_n_{};
  std::array<bool, 6> force_axis_{};  // has a force reference: a force controller in contact
  double lever2_ = 0.04, k_env_max_ = 20000, bandwidth_ = 12;
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();  // of the contact, from the force entering it
  double contact_on_n_ = 3, contact_off_n_ = 1.5;
  Wrench x_ = Wrench::Zero(), v_ = Wrench::Zero();  // in the task frame
  Wrench x_base_ = Wrench::Zero();
  Wrench xe_ = Wrench::Zero(), ve_ = Wrench::Zero();  // response to the measured wrench
  Wrench xr_ = Wrench::Zero(), vr_ = Wrench::Zero();  // response to the force reference, speed-bounded
  double approach_speed_ = 0.05, period_ = 0.01;
  bool contact_ = false;
  double k_design_ = 0;
  // Contact stiffness estimate: a ring of the last increments' endpoints, and forgetting sums.
  // Increments span 100 ms whatever the period: up to 100 cycles at 1 ms.
  static constexpr int kMaxLag = 100;
  std::array<Eigen::Vector3d, kMaxLag> past_x_{}, past_f_{};
  int lag_ = 10;          // cycles in 100 ms
  int press_cycles_ = 3;  // cycles in 30 ms
  int quiet_limit_ = 20;  // cycles in 200 ms
  double forget_ = 0.95, sxx_floor_ = 1e-6;
  int past_n_ = 0, past_i_ = 0;
  double sxf_ = 0, sxx_ = 0, k_env_ = 0;
  int quiet_cycles_ = 0, pressed_cycles_ = 0;
};

}  // namespace capek
