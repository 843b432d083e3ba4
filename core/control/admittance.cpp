#include "control/admittance.hpp"

#include <cmath>

namespace capek {
namespace {

// exp(A T) of a 2×2 matrix by scaling and squaring with a Taylor series: exact to rounding
// for the small norms left after scaling.
Eigen::Matrix2d expm(const Eigen::Matrix2d& a) {
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix2d scaled = a / std::ldexp(1.0, squarings);
  Eigen::Matrix2d term = Eigen::Matrix2d::Identity(), sum = Eigen::Matrix2d::Identity();
  for (int k = 1; k <= 16; ++k) {
    term = term * scaled / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

// An estimated stiffness above this is a surface. The tool's own inertia, which the controller
// model lacks, reads as up to ~2.5 kN/m while the flange accelerates freely at K = 500 N/m.
constexpr double kContactStiffness = 4000;

double apply_dead_band(double f, double band) {
  if (std::abs(f) <= band) return 0;
  return f > 0 ? f - band : f + band;
}

}  // namespace

AxisModel AxisModel::discretise(double m, double d, double k, double t) {
  Eigen::Matrix2d a;
  a << 0, 1, -k / m, -d / m;
  AxisModel out;
  out.phi = expm(a * t);
  // Γ = A⁻¹(Φ − I)B with B = [0, 1/m]ᵀ; A is invertible because K > 0.
  out.gamma = a.inverse() * (out.phi - Eigen::Matrix2d::Identity()) * Eigen::Vector2d(0, 1 / m);
  return out;
}

void CartesianAdmittance::configure(const ControllerSettings& s) {
  for (int i = 0; i < 6; ++i) {
    const double k = s.stiffness[i], m = s.virtual_mass[i], z = s.damping_ratio[i];
    free_[i] = AxisModel::discretise(m, 2 * z * std::sqrt(k * m), k, s.period_s);
    if (i < 3) {
      const double k_total = k + s.environment_stiffness_n_per_m;
      const double w = s.max_bandwidth_rad_s;
      const double mc = std::max(m, k_total / (w * w));
      contact_model_[i] = AxisModel::discretise(mc, 2 * std::max(z, 1.0) * std::sqrt(k_total * mc), k, s.period_s);
    } else {
      contact_model_[i] = free_[i];
    }
    force_ref_[i] = s.force_reference[i];
    dead_band_[i] = s.dead_band[i];
  }
  approach_speed_ = s.approach_speed_m_s;
  period_ = s.period_s;
  contact_on_n_ = s.contact_force_n;
  contact_off_n_ = 0.5 * s.contact_force_n;  // hysteresis: noise at the threshold must not chatter
}

void CartesianAdmittance::reset() {
  x_.setZero();
  v_.setZero();
  xe_.setZero();
  ve_.setZero();
  xr_.setZero();
  vr_.setZero();
  contact_ = false;
  past_n_ = past_i_ = 0;
  sxf_ = sxx_ = k_env_ = 0;
  quiet_cycles_ = 0;
}

const Wrench& CartesianAdmittance::step(const Wrench& f, const Eigen::Vector3d& p) {
  // The surface's stiffness along the motion: increments over kLag cycles (50 ms at 10 ms) are
  // large enough against sensor noise; forgetting 0.9 per cycle keeps about 10 of them.
  const Eigen::Vector3d force3 = f.head<3>();
  if (past_n_ == kLag) {
    const Eigen::Vector3d dx = p - past_x_[past_i_];
    const Eigen::Vector3d df = force3 - past_f_[past_i_];
    sxf_ = 0.95 * sxf_ + dx.dot(df);
    sxx_ = 0.95 * sxx_ + dx.squaredNorm();
    k_env_ = std::max(0.0, -sxf_ / (sxx_ + 1e-6));  // needs ~1 mm of motion: at rest noise must not read as a wall
  }
  past_x_[past_i_] = p;
  past_f_[past_i_] = force3;
  past_i_ = (past_i_ + 1) % kLag;
  past_n_ = std::min(past_n_ + 1, kLag);
  const double force = force3.norm();
  if (!contact_ && force > contact_on_n_ && k_env_ > kContactStiffness) contact_ = true;
  // Leaving contact needs the force gone for 0.2 s: a bounce must not switch the fast mass back.
  quiet_cycles_ = force < contact_off_n_ ? quiet_cycles_ + 1 : 0;
  if (contact_ && quiet_cycles_ > 20) contact_ = false;
  for (int i = 0; i < 6; ++i) {
    const AxisModel& m = contact_ ? contact_model_[i] : free_[i];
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
  return x_;
}

}  // namespace capek
