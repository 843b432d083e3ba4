#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_description.hpp"
#include "util/phrase.hpp"

namespace capek {

// Why an IK column is not usable.
enum class IkStatus {
  Valid,
  JointLimit,        // `joint` (0-based) is outside its limits; q is still given
  ShoulderSingular,  // joints 1 and 3 aligned, or W on the base axis (δ undefined)
  ElbowSingular,     // arm stretched (or folded): the elbow circle has no radius
  WristSingular,     // joints 5 and 7 aligned
  Unreachable,       // the wrist point lies outside the arm's reach
  InvalidPose,       // NaN/Inf, or a rotation that is not orthonormal
  UnsupportedRobot,  // the description is not of the iiwa's S-R-S structure
};

struct IkSolution {
  JointVector q = JointVector::Zero();
  bool has_q = false;  // q could be computed (also for JointLimit)
  IkStatus status = IkStatus::InvalidPose;
  int joint = -1;  // the offending joint for JointLimit
  bool valid() const { return status == IkStatus::Valid; }
  Phrase reason() const;  // empty when valid
};

// The configuration signs: shoulder = sign θ2, elbow = sign θ4, wrist = sign θ6 (zero counts +).
struct ArmConfiguration {
  int shoulder = 1, elbow = 1, wrist = 1;
  // Column of the 7×8 result: 4·(shoulder < 0) + 2·(elbow < 0) + (wrist < 0).
  int column() const { return 4 * (shoulder < 0) + 2 * (elbow < 0) + (wrist < 0); }
  static ArmConfiguration from_column(int column);
  bool operator==(const ArmConfiguration&) const = default;
};

ArmConfiguration configuration_of(const RobotDescription& robot, const JointVector& q);

// All 8 solutions for a flange pose 0T_F and elbow angle δ (thesis chapter 5), as columns.
struct IkResult {
  std::array<IkSolution, 8> columns;
  const IkSolution& in_configuration(const ArmConfiguration& c) const { return columns[c.column()]; }
  // The valid solution closest (Euclidean in joint space) to `seed`, for continuous motion.
  std::optional<JointVector> nearest(const JointVector& seed) const;
};

// True when the analytic IK applies: a_i = 0, d2 = d4 = d6 = 0, α = (−,+,+,−,−,+,0)·π/2.
bool analytic_ik_supported(const RobotDescription& robot);

IkResult solve_ik(const RobotDescription& robot, const Pose& flange, double delta);

// The elbow angle δ of a joint vector (thesis 5.2–5.9); NaN where it is undefined
// (W on the base axis, or the arm stretched).
double arm_angle(const RobotDescription& robot, const JointVector& q);

// An interval of δ; `hi` may exceed π when the interval wraps through ±π.
struct DeltaInterval {
  double lo, hi;
  bool contains(double delta) const;
};

// For a pose and configuration, the δ intervals in which all seven joints stay inside their
// limits (after Shimizu et al. 2008): every joint angle is atan2 or acos of terms of the form
// a·sin δ + b·cos δ + c, so the limit crossings are roots in closed form.
std::vector<DeltaInterval> feasible_delta_intervals(const RobotDescription& robot, const Pose& flange,
                                                    const ArmConfiguration& configuration);

}  // namespace capek
