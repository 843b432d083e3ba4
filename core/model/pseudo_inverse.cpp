#include "model/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace capek {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Smallest eigenvalue of the SPD matrix A = J Jᵀ by power iteration on A⁻¹ with a Rayleigh
// quotient: matrix-vector products with an inverse we need anyway, far cheaper than an SVD.
// The Rayleigh quotient never falls below the true minimum, so damping is never overestimated.
double smallest_eigenvalue(const Mat6& a_inv, const Mat6& a) {
  Vec6 v;
  v << 1.1, 1.0, 0.9, 1.05, 0.95, 1.0;  // generic: not orthogonal to any eigenvector in practice
  v.normalize();
  for (int k = 0; k < 24; ++k) {
    const Vec6 w = a_inv * v;
    v = w / w.norm();
  }
  return v.dot(a * v);
}

}  // namespace

void damped_pseudo_inverses(const Jacobian& j, const DampingSettings& settings, PseudoInverses& out) {
  Mat6 a;
  a.noalias() = j * j.transpose();
  Eigen::LLT<Mat6> llt(a);
  double sigma_min = 0;
  Mat6 a_inv;
  if (llt.info() == Eigen::Success) {
    a_inv = llt.solve(Mat6::Identity());
    sigma_min = std::sqrt(std::max(0.0, smallest_eigenvalue(a_inv, a)));
  }
  double lambda_sq = 0;
  const double eps = settings.singular_threshold;
  if (sigma_min < eps) {
    const double ratio = sigma_min / eps;
    lambda_sq = (1.0 - ratio * ratio) * settings.max_damping * settings.max_damping;
    Mat6 damped = a;
    damped.diagonal().array() += lambda_sq;
    a_inv = damped.llt().solve(Mat6::Identity());
  }
  out.jt_pinv.noalias() = a_inv * j;
  out.j_pinv = out.jt_pinv.transpose();
  out.sigma_min = sigma_min;
  out.damping = std::sqrt(lambda_sq);
}

}  // namespace capek
