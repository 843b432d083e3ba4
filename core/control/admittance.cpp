#include "control/admittance.hpp"

#include <algorithm>
#include <cmath>

namespace capek {
namespace {

// exp(A) of a small matrix by scaling and squaring with a Taylor series: exact to rounding for
// the small norms left after scaling.
Eigen::Matrix3d expm(const Eigen::Matrix3d& a) {
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix3d scaled = a / std::ldexp(1.0, squarings);
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), sum = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 16; ++k) {
    term = term * scaled / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

// An estimated stiffness above this is a surface. In free space the transients of a 25 N step at
// K = 500 N/m (the flange tool) still read as up to ~3.3 kN/m, even with the tool's inertia
// compensated: a softer surface is recognised only when pressed on with a force reference.
constexpr double kContactStiffness = 4000;
// The softest surface the contact masses are ever designed for. Pressing finds a surface before
// K̂ has seen enough motion to be trusted; designing then for a soft one makes a stiff one respond
// too fast (20 kN/m at 0.01 m/s: 14 N peak for a 10 N reference with 2 kN/m here, 11.6 N with
// 3 kN/m), designing for a stiff one makes soft ones sluggish (with 4 kN/m, 2 kN/m at a 1 ms period
// was still 2.3 N short of the reference after 2.5 s).
constexpr double kMinDesignStiffness = 3000;
// The design stiffness is this much above the largest estimate (see the class comment).
constexpr double kDesignMargin = 1.5;

double apply_dead_band(double f, double band) {
  if (std::abs(f) <= band) return 0;
  return f > 0 ? f - band : f + band;
}

}  // namespace

AxisModel AxisModel::discretise(double m, double d, double k, double t) {
  // exp of the augmented [[A, B], [0, 0]]·T holds Φ and Γ = ∫Φ B together, which needs no A⁻¹ and
  // so holds for K = 0 as well.
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug(0, 1) = 1;
  aug(1, 0) = -k / m;
  aug(1, 1) = -d / m;
  aug(1, 2) = 1 / m;
  const Eigen::Matrix3d e = expm(aug * t);
  AxisModel out;
  out.phi = e.topLeftCorner<2, 2>();
  out.gamma = e.topRightCorner<2, 1>();
  return out;
}

void CartesianAdmittance::configure(const ControllerSettings& s) {
  for (int i = 0; i < 6; ++i) {
    k_[i] = s.stiffness[i];
    m_[i] = s.virtual_mass[i];
    zeta_[i] = s.damping_ratio[i];
    free_[i] = AxisModel::discretise(m_[i], 2 * zeta_[i] * std::sqrt(k_[i] * m_[i]), k_[i], s.period_s);
    force_ref_[i] = s.force_reference[i];
    const bool force_axis = s.force_reference[i] != 0;
    if (contact_ && force_axis && !force_axis_[i]) {  // becomes a force controller mid-contact: one state
      xe_[i] += xr_[i];
      ve_[i] += vr_[i];
      xr_[i] = vr_[i] = 0;
    }
    force_axis_[i] = force_axis;
    // Before contact is recognised the axis is still a spring: pressing with a stiff K on a soft
    // surface its force only reaches F_ref·K_s/(K + K_s) (K 5000 on 2 kN/m: 2.7 N of 10), so the
    // press is recognised at a fifth of the reference already (never below the filtered wrench's
    // noise, ~1 N: 1.5 N; never above contact_force_n). Earlier at a stiff surface, too.
    press_on_n_[i] = std::clamp(0.2 * std::abs(s.force_reference[i]), 1.5, std::max(1.5, s.contact_force_n));
    dead_band_[i] = s.dead_band[i];
  }
  lever2_ = s.contact_lever_m * s.contact_lever_m;
  k_env_max_ = std::max(s.environment_stiffness_n_per_m, kContactStiffness);
  bandwidth_ = s.max_bandwidth_rad_s;
  approach_speed_ = s.approach_speed_m_s;
  // The estimator and the contact timers count time, not cycles: the same at 1 ms as at 10 ms.
  const int lag = std::clamp(static_cast<int>(std::lround(0.1 / s.period_s)), 1, kMaxLag);
  if (lag != lag_ || s.period_s != period_) {
    lag_ = lag;
    past_n_ = past_i_ = 0;
  }
  period_ = s.period_s;
  forget_ = std::pow(0.95, s.period_s / 0.01);
  sxx_floor_ = 1e-6 * 0.01 / s.period_s;  // the sums hold 0.01/T times as many increments
  press_cycles_ = std::max(3, static_cast<int>(std::lround(0.03 / s.period_s)));
  quiet_limit_ = std::max(20, static_cast<int>(std::lround(0.2 / s.period_s)));
  contact_on_n_ = s.contact_force_n;
  contact_off_n_ = 0.5 * s.contact_force_n;  // hysteresis: noise at the threshold must not chatter
  design_contact(contact_ ? k_design_ : k_env_max_);
}

// The contact models for a surface of stiffness k_surface (see the class comment).
void CartesianAdmittance::design_contact(double k_surface) {
  k_design_ = k_surface;
  for (int i = 0; i < 6; ++i) {
    const double k = force_axis_[i] ? 0.0 : k_[i];
    const bool normal_axis = i < 3 && normal_[i] * normal_[i] >= 0.75;  // within 30° of the normal
    const double k_axis = normal_axis ? k_surface : std::max(k_env_max_, k_surface);
    const double k_total = k + k_axis * (i < 3 ? 1.0 : lever2_);
    const double mc = std::max(m_[i], k_total / (bandwidth_ * bandwidth_));
    contact_model_[i] = AxisModel::discretise(mc, 2 * std::max(zeta_[i], 1.0) * std::sqrt(k_total * mc), k, period_);
  }
}

// A force-controlled axis has no spring to split the motion into a response to the measured wrench
// and a bounded approach to the reference: in contact it is one state driven by F − F_ref.
void CartesianAdmittance::enter_contact(const Eigen::Vector3d& force) {
  contact_ = true;
  const Eigen::Vector3d pressing(force_ref_[0], force_ref_[1], force_ref_[2]);
  if (pressing.norm() > 0)
    normal_ = pressing.normalized();
  else if (force.norm() > 0)
    normal_ = force.normalized();
  design_contact(std::clamp(kDesignMargin * k_env_, kMinDesignStiffness, k_env_max_));
  for (int i = 0; i < 6; ++i) {
    if (!force_axis_[i]) continue;
    xe_[i] += xr_[i];
    ve_[i] += vr_[i];
    xr_[i] = vr_[i] = 0;
  }
}

// Back in free space the whole displacement of a force-controlled axis becomes the bounded
// approach again: it seeks the surface at approach_speed, never faster.
void CartesianAdmittance::leave_contact() {
  contact_ = false;
  for (int i = 0; i < 6; ++i) {
    if (!force_axis_[i]) continue;
    xr_[i] += xe_[i];
    vr_[i] = std::clamp(vr_[i] + ve_[i], -approach_speed_, approach_speed_);
    xe_[i] = ve_[i] = 0;
  }
}

void CartesianAdmittance::change_frame(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  const Eigen::Matrix3d r = to.transpose() * from;  // old task coordinates → new
  if ((r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12) return;
  for (Wrench* w : {&x_, &v_, &xe_, &ve_, &xr_, &vr_}) {
    w->head<3>() = r * w->head<3>().eval();
    w->tail<3>() = r * w->tail<3>().eval();
  }
}

void CartesianAdmittance::reset() {
  x_.setZero();
  x_base_.setZero();
  v_.setZero();
  xe_.setZero();
  ve_.setZero();
  xr_.setZero();
  vr_.setZero();
  contact_ = false;
  normal_ = Eigen::Vector3d::UnitZ();
  past_n_ = past_i_ = 0;
  sxf_ = sxx_ = k_env_ = 0;
  quiet_cycles_ = pressed_cycles_ = 0;
}

const Wrench& CartesianAdmittance::step(const Wrench& f_base, const Eigen::Vector3d& p, const Eigen::Matrix3d& frame) {
  Wrench f;  // the wrench along the task frame's axes
  f.head<3>() = frame.transpose() * f_base.head<3>();
  f.tail<3>() = frame.transpose() * f_base.tail<3>();
  // The surface's stiffness along the motion: increments over 100 ms are large enough against
  // sensor noise; forgetting 0.95 per 10 ms keeps about 0.2 s of them.
  const Eigen::Vector3d force3 = f_base.head<3>();
  bool pushed_back = false;  // a surface pushes against the motion into it; a push drags along
  if (past_n_ == lag_) {
    const Eigen::Vector3d dx = p - past_x_[past_i_];
    pushed_back = force3.dot(dx) < 0;
    const Eigen::Vector3d df = force3 - past_f_[past_i_];
    sxf_ = forget_ * sxf_ + dx.dot(df);
    sxx_ = forget_ * sxx_ + dx.squaredNorm();
    k_env_ =
        std::max(0.0, -sxf_ / (sxx_ + sxx_floor_));  // needs ~1 mm of motion: at rest noise must not read as a wall
  }
  past_x_[past_i_] = p;
  past_f_[past_i_] = force3;
  past_i_ = (past_i_ + 1) % lag_;
  past_n_ = std::min(past_n_ + 1, lag_);
  const double force = force3.norm();
  // Pressing with a force reference, the force it asks for appearing is the surface itself: no need
  // to wait for the stiffness estimate, which takes 100 ms of motion into it (the impact is over by then).
  bool pressing = false;
  for (int i = 0; i < 3; ++i)
    pressing |= force_axis_[i] && f[i] * force_ref_[i] > press_on_n_[i] * std::abs(force_ref_[i]);
  pressed_cycles_ = pressing ? pressed_cycles_ + 1 : 0;
  const bool pressed = pressed_cycles_ >= press_cycles_;  // 30 ms: one noisy reading is not a surface
  if (!contact_ && ((force > contact_on_n_ && k_env_ > kContactStiffness && pushed_back) || pressed)) {
    enter_contact(f.head<3>());
  } else if (contact_ && kDesignMargin * k_env_ > 1.1 * k_design_ && k_design_ < k_env_max_) {
    // A stiffer surface than designed for (or the estimate still rising as the contact builds up):
    // heavier masses, continuing from the same state. Only ever upwards within a contact.
    design_contact(std::min(kDesignMargin * k_env_, k_env_max_));
  }
  // Leaving contact needs the force gone for 0.2 s: a bounce must not switch the fast mass back.
  quiet_cycles_ = force < contact_off_n_ ? quiet_cycles_ + 1 : 0;
  if (contact_ && quiet_cycles_ > quiet_limit_) leave_contact();
  for (int i = 0; i < 6; ++i) {
    const AxisModel& m = contact_ ? contact_model_[i] : free_[i];
    if (contact_ && force_axis_[i]) {
      const Eigen::Vector2d e =
          m.phi * Eigen::Vector2d(xe_[i], ve_[i]) + m.gamma * (apply_dead_band(f[i], dead_band_[i]) - force_ref_[i]);
      xe_[i] = e[0];
      ve_[i] = e[1];
      x_[i] = xe_[i];
      v_[i] = ve_[i];
      continue;
    }
    // The response to the measured wrench, at the admittance's full speed.
    const Eigen::Vector2d e = m.phi * Eigen::Vector2d(xe_[i], ve_[i]) + m.gamma * apply_dead_band(f[i], dead_band_[i]);
    xe_[i] = e[0];
    ve_[i] = e[1];
    // The part that seeks the force reference (the same dynamics, input −F_ref) approaches at a
    // bounded speed, so reaching for a surface never hits it faster than the contact schedule can
    // follow: the loop sees a surface only after touching it.
    const Eigen::Vector2d r = m.phi * Eigen::Vector2d(xr_[i], vr_[i]) - m.gamma * force_ref_[i];
    const double cap = i < 3 ? approach_speed_ : approach_speed_ * 10;  // m/s; rad/s for rotations
    if (std::abs(r[1]) > cap) {
      vr_[i] = std::copysign(cap, r[1]);
      xr_[i] += vr_[i] * period_;
    } else {
      xr_[i] = r[0];
      vr_[i] = r[1];
    }
    x_[i] = xe_[i] + xr_[i];
    v_[i] = ve_[i] + vr_[i];
  }
  x_base_.head<3>() = frame * x_.head<3>();
  x_base_.tail<3>() = frame * x_.tail<3>();
  return x_base_;
}

}  // namespace capek
