#pragma once
#include "model/types.hpp"

namespace capek {

// Damped least squares near singularities (Maciejewski & Klein; Chiaverini): with σ_min the
// smallest singular value of J, the damping is λ² = (1 − (σ_min/ε)²)·λ_max² when σ_min < ε,
// else 0, so far from singularities the pseudo-inverses are exact.
struct DampingSettings {
  double singular_threshold = 0.04;  // ε; singular values of J below it get damped [m or 1]
  double max_damping = 0.04;         // λ_max
};

struct PseudoInverses {
  JacobianPinv j_pinv;                        // J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹ — Cartesian deflection → joints
  Eigen::Matrix<double, 6, kJoints> jt_pinv;  // (Jᵀ)⁺ = (J Jᵀ + λ² I)⁻¹ J — joint torques → flange wrench
  double sigma_min = 0;                       // estimate of J's smallest singular value
  double damping = 0;                         // the effective λ used
};

void damped_pseudo_inverses(const Jacobian& j, const DampingSettings& settings, PseudoInverses& out);

}  // namespace capek
