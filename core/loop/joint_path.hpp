#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_description.hpp"
#include "model/types.hpp"

namespace capek {

// A reference the loop follows that no single move describes: joints sampled at a fixed spacing
// in time (a brushing stroke's IK solutions along its time-parametrised curve), linearly
// interpolated, each sample with the task frame the compliance works in there (columns in the base
// frame; for brushing, z is the surface's outward normal). Built and checked once by the activity
// that plans it, off the cycle; the cycle only samples it (no allocation).
class JointPath {
 public:
  // Samples `q[i]` at t = i·dt_s. Refused (empty, *why says which sample and joint) when a sample
  // is outside the joint limits, a joint would exceed `velocity_fraction` of its v_max between two
  // samples, there are fewer than two samples, or the frames are not one per sample.
  static std::optional<JointPath> make(const RobotDescription& robot, std::vector<JointVector> q,
                                       std::vector<Eigen::Quaterniond> frames, double dt_s,
                                       double velocity_fraction, std::string* why = nullptr);

  // The joints and the task frame at time t from the path's start (its ends outside [0, duration]).
  JointVector at(double t_s) const;
  Eigen::Matrix3d frame_at(double t_s) const;
  double duration_s() const { return dt_ * static_cast<double>(q_.size() - 1); }
  const JointVector& front() const { return q_.front(); }
  const JointVector& back() const { return q_.back(); }
  std::size_t size() const { return q_.size(); }

 private:
  JointPath() = default;
  std::vector<JointVector> q_;
  std::vector<Eigen::Quaterniond> frames_;
  double dt_ = 0.01;
};

}  // namespace capek
