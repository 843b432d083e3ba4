#include "bench_common.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>

namespace capek::bench {

std::int64_t parse_integer(const std::string& name, const std::string& value, std::int64_t lo, std::int64_t hi) {
  std::int64_t out = 0;
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, out);
  if (ec != std::errc() || ptr != end || value.empty() || out < lo || out > hi)
    throw UsageError(name + " needs an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                     value + "'");
  return out;
}

std::uint64_t parse_seed(const std::string& name, const std::string& value) {
  std::uint64_t out = 0;
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, out);
  if (ec != std::errc() || ptr != end || value.empty())
    throw UsageError(name + " needs a non-negative integer, got '" + value + "'");
  return out;
}

const std::string& option_value(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
  return args[++i];
}

JointVector random_configuration(const RobotDescription& robot, std::mt19937_64& rng) {
  JointVector q;
  for (int i = 0; i < kJoints; ++i) {
    std::uniform_real_distribution<double> d(robot.joints[i].position_min_rad, robot.joints[i].position_max_rad);
    q[i] = d(rng);
  }
  return q;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

PoseError pose_error(const Pose& a, const Pose& b) {
  const Eigen::Matrix3d r = a.linear().transpose() * b.linear();
  const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sin θ · axis
  const double angle = std::atan2(0.5 * skew.norm(), 0.5 * (r.trace() - 1));
  return {(a.translation() - b.translation()).norm(), angle};
}

}  // namespace capek::bench
