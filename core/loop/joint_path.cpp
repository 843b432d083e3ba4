#include "loop/joint_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace capek {

std::optional<JointPath> JointPath::make(const RobotDescription& robot, std::vector<JointVector> q,
                                         std::vector<Eigen::Quaterniond> frames, double dt_s,
                                         double velocity_fraction, std::string* why) {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return std::optional<JointPath>();
  };
  if (q.size() < 2) return fail("a path needs at least two samples");
  if (frames.size() != q.size()) return fail("a path needs one task frame per sample");
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return fail("the path's sample spacing must be positive");
  char b[200];
  for (std::size_t k = 0; k < q.size(); ++k) {
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& js = robot.joints[i];
      if (!std::isfinite(q[k][i]) || q[k][i] < js.position_min_rad || q[k][i] > js.position_max_rad) {
        std::snprintf(b, sizeof b, "sample %zu: A%d at %.4g rad is outside its limits", k, i + 1, q[k][i]);
        return fail(b);
      }
      if (k == 0) continue;
      const double v = std::abs(q[k][i] - q[k - 1][i]) / dt_s;
      if (v > velocity_fraction * js.velocity_max_rad_s) {
        std::snprintf(b, sizeof b, "sample %zu: A%d would turn at %.3g rad/s, above %.0f %% of its %.3g rad/s", k,
                      i + 1, v, 100 * velocity_fraction, js.velocity_max_rad_s);
        return fail(b);
      }
    }
    frames[k].normalize();
  }
  JointPath p;
  p.q_ = std::move(q);
  p.frames_ = std::move(frames);
  p.dt_ = dt_s;
  return p;
}

JointVector JointPath::at(double t_s) const {
  const double u = std::clamp(t_s / dt_, 0.0, static_cast<double>(q_.size() - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(u), q_.size() - 2);
  const double s = u - static_cast<double>(k);
  return q_[k] + s * (q_[k + 1] - q_[k]);
}

Eigen::Matrix3d JointPath::frame_at(double t_s) const {
  const double u = std::clamp(t_s / dt_, 0.0, static_cast<double>(q_.size() - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(u), q_.size() - 2);
  return frames_[k].slerp(u - static_cast<double>(k), frames_[k + 1]).toRotationMatrix();
}

}  // namespace capek
