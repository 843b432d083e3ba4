#include "calibration/calibration_poses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "calibration/payload_identification.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

struct Candidate {
  Eigen::Matrix3d r;
  JointVector q;
};

bool inside(const RobotDescription& robot, const JointVector& q, double margin) {
  for (int i = 0; i < kJoints; ++i)
    if (q[i] < robot.joints[i].position_min_rad + margin || q[i] > robot.joints[i].position_max_rad - margin)
      return false;
  return true;
}

// Orientations: the flange's z axis on a Fibonacci sphere, each turned about itself in quarter
// turns; reachable ones with their joints (the solution nearest `seed` over a few elbow angles).
std::vector<Candidate> reachable(const RobotDescription& robot, const CalibrationPoseSettings& s,
                                 const JointVector& seed) {
  std::vector<Candidate> out;
  const int directions = 48;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int k = 0; k < directions; ++k) {
    const double z = 1 - 2 * (k + 0.5) / directions;
    const double rho = std::sqrt(1 - z * z);
    const Eigen::Vector3d d(rho * std::cos(golden * k), rho * std::sin(golden * k), z);
    const Eigen::Matrix3d tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
    for (int turn = 0; turn < 4; ++turn) {
      Pose pose = Pose::Identity();
      pose.linear() = tilt * Eigen::AngleAxisd(turn * kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      pose.translation() = s.flange_point_m;
      double best = std::numeric_limits<double>::infinity();
      JointVector best_q = JointVector::Zero();
      for (double delta : {0.0, 0.6, -0.6, 1.2, -1.2}) {
        const IkResult ik = solve_ik(robot, pose, delta);
        for (const IkSolution& sol : ik.columns) {
          if (!sol.valid() || !inside(robot, sol.q, s.margin_rad)) continue;
          const double dist = (sol.q - seed).norm();
          if (dist < best) best = dist, best_q = sol.q;
        }
      }
      if (std::isfinite(best)) out.push_back({pose.linear(), best_q});
    }
  }
  return out;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

double payload_condition(const std::vector<Eigen::Matrix3d>& orientations) {
  std::vector<PayloadObservation> poses;
  for (const auto& r : orientations) poses.push_back({r, Wrench::Zero()});
  // The regressor depends on the orientations alone; identify_payload reports its condition even
  // when it then refuses the (zero) wrenches.
  return identify_payload(poses).condition;
}

std::vector<JointVector> calibration_poses(const RobotDescription& robot, const CalibrationPoseSettings& s,
                                           const JointVector& start, Phrase* why) {
  auto refuse = [&](const Phrase& reason) {
    if (why) *why = reason;
    return std::vector<JointVector>{};
  };
  if (s.count < 6) return refuse(Phrase(CAPEK_PHRASE("calibration", "at least 6 poses are needed, got %1"), {s.count}));
  const std::vector<Candidate> all = reachable(robot, s, start);
  if (static_cast<int>(all.size()) < s.count)
    return refuse(Phrase(CAPEK_PHRASE("calibration", "only %1 orientations are reachable at the calibration point"),
                         {all.size()}));
  // Farthest-point selection: start with the orientation nearest the arm's own, then always add
  // the candidate farthest (in rotation angle) from every one chosen.
  std::vector<int> chosen;
  KinematicState fk;
  forward_kinematics(robot, start, fk);
  int first = 0;
  for (int i = 1; i < static_cast<int>(all.size()); ++i)
    if (angle_between(all[i].r, fk.flange.linear()) < angle_between(all[first].r, fk.flange.linear())) first = i;
  chosen.push_back(first);
  while (static_cast<int>(chosen.size()) < s.count) {
    int best = -1;
    double best_d = -1;
    for (int i = 0; i < static_cast<int>(all.size()); ++i) {
      double d = std::numeric_limits<double>::infinity();
      for (int c : chosen) d = std::min(d, angle_between(all[i].r, all[c].r));
      if (d > best_d) best_d = d, best = i;
    }
    chosen.push_back(best);
  }
  std::vector<Eigen::Matrix3d> rs;
  for (int c : chosen) rs.push_back(all[c].r);
  const double cond = payload_condition(rs);
  if (!(cond <= kMaxPayloadCondition))
    return refuse(Phrase(
        CAPEK_PHRASE("calibration", "the reachable orientations make a badly conditioned set (condition number %1)"),
        {static_cast<int>(cond)}));
  // Visit order: each next pose the nearest in joint space to the one before.
  std::vector<JointVector> out;
  std::vector<bool> used(chosen.size(), false);
  JointVector at = start;
  for (std::size_t n = 0; n < chosen.size(); ++n) {
    std::size_t next = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (used[i]) continue;
      const double d = (all[chosen[i]].q - at).norm();
      if (d < best) best = d, next = i;
    }
    used[next] = true;
    at = all[chosen[next]].q;
    out.push_back(at);
  }
  return out;
}

}  // namespace capek
