#pragma once
// Shared pieces of capek-bench: argument parsing that fails the way the capek CLI does (one line
// naming the argument, exit 2), random joint configurations, timing and robust statistics.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/robot_description.hpp"

namespace capek::bench {

// Bad usage: main prints it as one line on stderr and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `value` of option `name` as an integer in [lo, hi]; throws UsageError naming the option.
std::int64_t parse_integer(const std::string& name, const std::string& value, std::int64_t lo, std::int64_t hi);
std::uint64_t parse_seed(const std::string& name, const std::string& value);

// Reads the value following option args[i], advancing i; throws if there is none.
const std::string& option_value(const std::vector<std::string>& args, std::size_t& i);

// Uniform inside the joint limits.
JointVector random_configuration(const RobotDescription& robot, std::mt19937_64& rng);

// The median; averages the two middle values for an even count. Takes a copy it may reorder.
double median(std::vector<double> values);

using Clock = std::chrono::steady_clock;

inline double elapsed_ns(Clock::time_point start, Clock::time_point end) {
  return std::chrono::duration<double, std::nano>(end - start).count();
}

// Keeps the optimizer from discarding a result nobody reads (an empty asm that "uses" it).
template <class T>
inline void keep(T& value) {
  benchmark::DoNotOptimize(value);
}

// Position error [m] and rotation angle [rad] between two poses. The angle is atan2 of the
// skew and symmetric parts, accurate near 0 (where acos of the trace is not) and near π.
struct PoseError {
  double position_m, rotation_rad;
};
PoseError pose_error(const Pose& a, const Pose& b);

// How many timed rounds the batch benchmarks run; the reported figure is their median, so a
// round disturbed by the scheduler or a frequency change does not move it.
inline constexpr int kRounds = 11;

}  // namespace capek::bench
