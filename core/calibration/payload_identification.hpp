#pragma once
#include <string>
#include <vector>

#include "model/types.hpp"
#include "util/phrase.hpp"

namespace capek {

// One static pose of the calibration: the flange's orientation and the raw wrench (Jᵀ)⁺τ_ext
// averaged over the recording, base frame, about the flange point.
struct PayloadObservation {
  Eigen::Matrix3d r_base_flange = Eigen::Matrix3d::Identity();
  Wrench wrench = Wrench::Zero();
};

// The tool as the wrench at rest sees it: mass, centre of mass (flange frame) and a constant
// wrench offset in the flange frame (a sensor bias; here mostly the controller model's error).
struct PayloadEstimate {
  bool ok = false;
  Phrase error;  // why not, when !ok
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // m·c: what the fit is linear in
  Wrench offset = Wrench::Zero();                          // flange frame
  double condition = 0;  // of the column-scaled regressor: how well the poses separate the unknowns
  std::vector<double> residual_force_n, residual_moment_nm;  // per pose, after the fit
};

// Least squares on 6 equations per pose, 10 unknowns, all linear:
//   f = m g + R f₀,   μ = (R s) × g + R μ₀,   s = m c   (the first moment)
// so x = [m, s, f₀, μ₀]. Refuses fewer than 6 poses, and poses too alike to separate the mass from
// the offset or the centre of mass from the moment offset: a condition number above
// kMaxCondition (with the columns scaled to unit norm).
inline constexpr double kMaxPayloadCondition = 30;
// `baseline`: the same fit without a tool (the arm's own model error as an apparent payload) —
// then any mass, even a negative one, is a result, not a failure.
PayloadEstimate identify_payload(const std::vector<PayloadObservation>& poses, bool baseline = false);

// The tool alone: a fit at the same poses minus the fit without the tool. The fit is linear in the
// wrenches, so this equals fitting their pose-by-pose differences — the arm's model error, which
// pulls like a payload of a few tens of grams and which no static fit can tell from the tool
// (the base-z force of the error is collinear with the weight), cancels exactly.
PayloadEstimate subtract_baseline(const PayloadEstimate& with_tool, const PayloadEstimate& without_tool);

// The offset alone, the mass and first moment known: for the brush motor's switch-on shift
// (the same poses recorded with the motor running), flange frame.
Wrench fit_wrench_offset(const std::vector<PayloadObservation>& poses, double mass_kg,
                         const Eigen::Vector3d& first_moment);

}  // namespace capek
