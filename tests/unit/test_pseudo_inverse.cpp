// The damped pseudo-inverses against an SVD: exact away from singularities, damped and finite
// at them, and the σ_min estimate that decides the damping bracketed by the true spectrum.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "random_joints.hpp"

namespace capek {
namespace {

constexpr int kSamples = 2000;
constexpr std::uint64_t kSeed = 7031;

using Mat6 = Eigen::Matrix<double, 6, 6>;

Jacobian jacobian_at(const JointVector& q) {
  return flange_jacobian(forward_kinematics(RobotDescription::builtin(), q));
}

// Singular values in decreasing order (Eigen's convention); J is 6×7, so there are six.
Eigen::Matrix<double, 6, 1> singular_values(const Jacobian& j) {
  return Eigen::JacobiSVD<Jacobian>(j).singularValues();
}

void report(const char* name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("[ measured ] %s = %.3e\n", name, value);
}
void report(const char* name, int value) {
  ::testing::Test::RecordProperty(name, value);
  std::printf("[ measured ] %s = %d\n", name, value);
}

TEST(PseudoInverse, ExactAwayFromSingularities) {
  const DampingSettings settings;
  std::mt19937_64 rng(kSeed);
  int checked = 0;
  double max_error = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Jacobian j = jacobian_at(testing::random_joints(RobotDescription::builtin(), rng));
    const auto sigma = singular_values(j);
    if (sigma[5] <= 1.5 * settings.singular_threshold) continue;  // margin: the estimate is an upper bound
    ++checked;
    PseudoInverses p;
    damped_pseudo_inverses(j, settings, p);
    EXPECT_EQ(p.damping, 0.0);
    // The reference solves with an LU of J Jᵀ, not the Cholesky factor the code under test uses.
    const Mat6 jjt_inv = (j * j.transpose()).eval().partialPivLu().inverse();
    const Eigen::Matrix<double, 6, kJoints> jt_ref = jjt_inv * j;
    const JacobianPinv j_ref = j.transpose() * jjt_inv;
    // Entries scale with 1/σ_min; relative to that the bound is 1e-9.
    const double scale = 1.0 / sigma[5];
    const double error = std::max((p.jt_pinv - jt_ref).cwiseAbs().maxCoeff(), (p.j_pinv - j_ref).cwiseAbs().maxCoeff());
    max_error = std::max(max_error, error / scale);
    ASSERT_LE(error, 1e-9 * scale) << "sigma_min " << sigma[5];
    // J J⁺ = I: J⁺ is a right inverse, as the undamped pseudo-inverse of a full-rank J must be.
    ASSERT_LE((j * p.j_pinv - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-9 * scale);
  }
  EXPECT_GT(checked, kSamples / 2) << "too few non-singular samples to mean anything";
  report("pinv_max_rel_error", max_error);
}

// Inverse iteration gives a Rayleigh quotient, so the estimate can never fall below σ₆: damping is
// never overestimated. It reaches σ₆ at rate (σ₆/σ₅)² per step; with its fixed ten steps it stays
// below σ₅ only where σ₆ is well separated. That holds where the estimate decides the damping (σ₆
// near or below ε; above ε any estimate ≥ σ₆ correctly gives none). Where σ₅ ≈ σ₆ far from any
// singularity (about 0.1 % of random configurations) it may exceed σ₅: that is counted and
// reported, not asserted, because it cannot change the damping.
// The bound below σ₆ is 1e-9 relative plus the rounding of forming J Jᵀ: the estimate is the square
// root of an eigenvalue of J Jᵀ, which carries an absolute error of a few ε·σ₁², so for σ₆ → 0 no
// relative bound on σ₆ itself can hold (measured: ≤ 1.1 ε·σ₁², i.e. 4e-6 relative at σ₆ = 1e-4).
TEST(PseudoInverse, SigmaMinEstimateIsBracketedByTheTwoSmallestSingularValues) {
  const DampingSettings settings;
  std::mt19937_64 rng(kSeed + 1);
  double worst_low = 0;   // how far below σ₆ the estimate went, relative
  double worst_high = 0;  // the largest estimate / σ₅ near singularities (< 1 expected)
  int relevant = 0, above_second_elsewhere = 0;
  for (int n = 0; n < kSamples * 10; ++n) {
    const Jacobian j = jacobian_at(testing::random_joints(RobotDescription::builtin(), rng));
    const auto sigma = singular_values(j);
    PseudoInverses p;
    damped_pseudo_inverses(j, settings, p);
    const double smallest = sigma[5], second = sigma[4];
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * sigma[0] * sigma[0];
    worst_low = std::max(worst_low, (smallest - p.sigma_min) / smallest);
    ASSERT_GE(p.sigma_min * p.sigma_min, smallest * smallest * (1 - 2e-9) - rounding) << "sigma " << sigma.transpose();
    if (smallest < 2 * settings.singular_threshold) {
      ++relevant;
      worst_high = std::max(worst_high, p.sigma_min / second);
      ASSERT_LE(p.sigma_min, second * (1 + 1e-9)) << "sigma " << sigma.transpose();
    } else if (p.sigma_min > second * (1 + 1e-9)) {
      ++above_second_elsewhere;
    }
  }
  EXPECT_GT(relevant, kSamples) << "too few samples near singularities to mean anything";
  report("sigma_min_rel_below_smallest", worst_low);
  report("sigma_min_max_over_second_near_singular", worst_high);
  report("sigma_min_above_second_far_from_singular_count", above_second_elsewhere);
}

// The damping law λ² = (1 − (σ_min/ε)²)·λ_max² wherever the estimate falls below ε.
TEST(PseudoInverse, DampingFollowsTheLaw) {
  const DampingSettings settings;
  std::mt19937_64 rng(kSeed + 2);
  for (int n = 0; n < kSamples; ++n) {
    const Jacobian j = jacobian_at(testing::random_joints(RobotDescription::builtin(), rng));
    PseudoInverses p;
    damped_pseudo_inverses(j, settings, p);
    const double ratio = std::min(1.0, p.sigma_min / settings.singular_threshold);
    ASSERT_NEAR(p.damping, settings.max_damping * std::sqrt(1 - ratio * ratio), 1e-12);
  }
}

// q = 0 is the stretched arm: axes 1, 3, 5 and 7 coincide and J has rank 3.
TEST(PseudoInverse, StretchedArmIsDampedAndFinite) {
  const DampingSettings settings;
  const Jacobian j = jacobian_at(JointVector::Zero());
  EXPECT_LT(singular_values(j)[5], 1e-12);
  PseudoInverses p;
  damped_pseudo_inverses(j, settings, p);
  EXPECT_GT(p.damping, 0.0);
  EXPECT_NEAR(p.damping, settings.max_damping, 1e-6);
  EXPECT_LT(p.sigma_min, 1e-6);
  EXPECT_TRUE(p.j_pinv.allFinite());
  EXPECT_TRUE(p.jt_pinv.allFinite());
  EXPECT_TRUE(std::isfinite(p.sigma_min));
  // Damping bounds the gain: ‖J⁺‖ ≤ 1/(2λ) for damped least squares.
  EXPECT_LE(Eigen::JacobiSVD<JacobianPinv>(p.j_pinv).singularValues()[0], 1 / (2 * p.damping) * (1 + 1e-9));
}

// Joint torques τ = Jᵀ F of a wrench F map back to F through (Jᵀ)⁺ when J has full rank.
TEST(PseudoInverse, TransposePinvRecoversTheWrench) {
  const DampingSettings settings;
  const JointVector q = (JointVector() << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2).finished();
  const Jacobian j = jacobian_at(q);
  ASSERT_GT(singular_values(j)[5], 1.5 * settings.singular_threshold);
  PseudoInverses p;
  damped_pseudo_inverses(j, settings, p);
  ASSERT_EQ(p.damping, 0.0);
  std::mt19937_64 rng(kSeed + 3);
  std::uniform_real_distribution<double> d(-50, 50);
  for (int n = 0; n < 100; ++n) {
    Wrench f;
    for (int k = 0; k < 6; ++k) f[k] = d(rng);
    const JointVector tau = j.transpose() * f;
    const Wrench back = p.jt_pinv * tau;
    ASSERT_LE((back - f).cwiseAbs().maxCoeff(), 1e-9 * f.cwiseAbs().maxCoeff()) << "F = " << f.transpose();
  }
}

}  // namespace
}  // namespace capek
