#include "calibration/payload_identification.hpp"

#include <cmath>
#include <cstdio>

#include "control/tool.hpp"

namespace capek {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

const Eigen::Vector3d kG(0, 0, kGravityZ);

}  // namespace

PayloadEstimate identify_payload(const std::vector<PayloadObservation>& poses, bool baseline) {
  PayloadEstimate out;
  const int n = static_cast<int>(poses.size());
  if (n < 6) {
    out.error = Phrase(CAPEK_PHRASE("calibration", "at least 6 poses are needed, got %1"), {n});
    return out;
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6 * n, 10);
  Eigen::VectorXd b(6 * n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d& r = poses[k].r_base_flange;
    // f = m g + R f₀
    a.block<3, 1>(6 * k, 0) = kG;
    a.block<3, 3>(6 * k, 4) = r;
    // μ = (R s) × g + R μ₀ = −[g]× R s + R μ₀
    a.block<3, 3>(6 * k + 3, 1) = -skew(kG) * r;
    a.block<3, 3>(6 * k + 3, 7) = r;
    b.segment<6>(6 * k) = poses[k].wrench;
  }
  if (!a.allFinite() || !b.allFinite()) {
    out.error = Phrase(CAPEK_PHRASE("calibration", "a recorded pose holds a value that is not a number"));
    return out;
  }
  // Scale the columns to unit norm so the condition number compares the poses, not the units.
  const Eigen::VectorXd scale = a.colwise().norm().transpose();
  const Eigen::MatrixXd as = a * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(as, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  out.condition = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
  if (!(out.condition <= kMaxPayloadCondition)) {
    out.error = Phrase(CAPEK_PHRASE("calibration",
                                    "the poses are too alike to separate the unknowns (condition number %1, "
                                    "at most %2): spread the flange's orientations more"),
                       {Phrase::Arg::f(out.condition, 0), Phrase::Arg::f(kMaxPayloadCondition, 0)});
    return out;
  }
  const Eigen::VectorXd x = scale.cwiseInverse().asDiagonal() * svd.solve(b);
  out.mass_kg = x(0);
  out.first_moment = x.segment<3>(1);
  if (!baseline && !(out.mass_kg > 0.01)) {
    // std::to_string's %f
    out.error = Phrase(CAPEK_PHRASE("calibration", "the fitted mass is %1 kg: no tool, or the wrench is wrong"),
                       {Phrase::Arg::f(out.mass_kg, 6)});
    return out;
  }
  out.com_m = std::abs(out.mass_kg) > 1e-9 ? Eigen::Vector3d(out.first_moment / out.mass_kg) : Eigen::Vector3d::Zero();
  out.offset << x.segment<3>(4), x.segment<3>(7);
  const Eigen::VectorXd res = a * x - b;
  for (int k = 0; k < n; ++k) {
    out.residual_force_n.push_back(res.segment<3>(6 * k).norm());
    out.residual_moment_nm.push_back(res.segment<3>(6 * k + 3).norm());
  }
  out.ok = true;
  return out;
}

PayloadEstimate subtract_baseline(const PayloadEstimate& t, const PayloadEstimate& b) {
  PayloadEstimate out = t;
  out.mass_kg = t.mass_kg - b.mass_kg;
  out.first_moment = t.first_moment - b.first_moment;
  out.offset = t.offset - b.offset;
  if (!(out.mass_kg > 0.01)) {
    out.ok = false;
    out.error = Phrase(CAPEK_PHRASE("calibration", "the tool's mass less the baseline's is %1 kg"),
                       {Phrase::Arg::f(out.mass_kg, 6)});
    return out;
  }
  out.com_m = out.first_moment / out.mass_kg;
  return out;
}

Wrench fit_wrench_offset(const std::vector<PayloadObservation>& poses, double mass_kg,
                         const Eigen::Vector3d& first_moment) {
  // With m and s known each pose gives R f₀ = f − m g and R μ₀ = μ − (R s) × g: the offset in the
  // flange frame is the mean of Rᵀ(…) over the poses (the least-squares solution, R orthonormal).
  Wrench sum = Wrench::Zero();
  for (const auto& p : poses) {
    const Eigen::Matrix3d& r = p.r_base_flange;
    sum.head<3>() += r.transpose() * (p.wrench.head<3>() - mass_kg * kG);
    sum.tail<3>() += r.transpose() * (p.wrench.tail<3>() - (r * first_moment).cross(kG));
  }
  return poses.empty() ? sum : Wrench(sum / static_cast<double>(poses.size()));
}

}  // namespace capek
