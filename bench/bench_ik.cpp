// capek-bench ik: the analytic IK (all 8 columns) against KDL's Newton-Raphson with joint limits
// on the same reachable poses.
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "kdl_chain.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

constexpr double kSingularMargin = 1e-3;     // θ2, θ4, θ6 this close to 0 are singular for the analytic IK
constexpr double kAnalyticTolerance = 1e-9;  // m and rad: an exact method must reproduce the pose
constexpr double kKdlTolerance = 1e-5;       // m and rad: KDL stops at eps = 1e-6 on the twist
constexpr int kKdlMaxIterations = 100;
constexpr double kKdlEps = 1e-6;
// Each analytic round repeats the pose loop until it holds this many solves, so that a small
// --poses still gives rounds far longer than the clock's resolution.
constexpr long kMinSolvesPerRound = 20000;

struct Sample {
  Pose flange;
  double delta;
};

// Away from the shoulder, elbow and wrist singularities, where the configuration signs (and so the
// column to look in) would be ambiguous. make_samples also drops configurations without a δ.
bool usable(const RobotDescription& robot, const JointVector& q) {
  for (int i : {1, 3, 5})
    if (std::abs(q[i] + robot.joints[i].theta_offset_rad) < kSingularMargin) return false;
  return true;
}

std::vector<Sample> make_samples(const RobotDescription& robot, int n, std::mt19937_64& rng) {
  std::vector<Sample> samples;
  samples.reserve(n);
  while (static_cast<int>(samples.size()) < n) {
    const JointVector q = random_configuration(robot, rng);
    if (!usable(robot, q)) continue;
    const double delta = arm_angle(robot, q);
    if (!std::isfinite(delta)) continue;
    samples.push_back({forward_kinematics(robot, q).flange, delta});
  }
  return samples;
}

bool analytic_success(const RobotDescription& robot, const Sample& s) {
  const IkResult result = solve_ik(robot, s.flange, s.delta);
  for (const IkSolution& c : result.columns) {
    if (!c.valid()) continue;
    const PoseError e = pose_error(forward_kinematics(robot, c.q).flange, s.flange);
    if (e.position_m < kAnalyticTolerance && e.rotation_rad < kAnalyticTolerance) return true;
  }
  return false;
}

// Per-pose ns of each round over all samples; the median over rounds is reported.
double time_analytic(const RobotDescription& robot, const std::vector<Sample>& samples) {
  const long n = static_cast<long>(samples.size());
  const long repeats = (kMinSolvesPerRound + n - 1) / n;
  std::vector<double> per_pose;
  for (int round = -1; round < kRounds; ++round) {  // round −1 warms caches and the branch predictor
    const Clock::time_point start = Clock::now();
    for (long r = 0; r < repeats; ++r)
      for (const Sample& s : samples) {
        IkResult result = solve_ik(robot, s.flange, s.delta);
        keep(result);
      }
    const Clock::time_point end = Clock::now();
    if (round >= 0) per_pose.push_back(elapsed_ns(start, end) / static_cast<double>(repeats * n));
  }
  return median(per_pose);
}

struct KdlOutcome {
  double ns_median;
  double success;
};

// One timed CartToJnt per pose (each takes tens of µs or more, so the clock's overhead does not
// matter); the median over poses is reported, failures included.
KdlOutcome time_kdl(const RobotDescription& robot, const std::vector<Sample>& samples, std::mt19937_64& rng) {
  const KDL::Chain chain = kdl::make_chain(robot);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv ik_vel(chain);
  KDL::ChainIkSolverPos_NR_JL ik(chain, kdl::to_kdl(robot.position_min()), kdl::to_kdl(robot.position_max()), fk,
                                 ik_vel, kKdlMaxIterations, kKdlEps);
  std::vector<KDL::JntArray> seeds;
  std::vector<KDL::Frame> targets;
  seeds.reserve(samples.size());
  targets.reserve(samples.size());
  for (const Sample& s : samples) {
    seeds.push_back(kdl::to_kdl(random_configuration(robot, rng)));
    targets.push_back(kdl::to_kdl(s.flange));
  }
  KDL::JntArray q_out(kJoints);
  for (std::size_t i = 0; i < std::min<std::size_t>(samples.size(), 20); ++i) ik.CartToJnt(seeds[i], targets[i], q_out);

  std::vector<double> ns;
  ns.reserve(samples.size());
  long successes = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Clock::time_point start = Clock::now();
    const int rc = ik.CartToJnt(seeds[i], targets[i], q_out);
    const Clock::time_point end = Clock::now();
    ns.push_back(elapsed_ns(start, end));
    if (rc < 0) continue;
    const PoseError e = pose_error(forward_kinematics(robot, kdl::from_kdl(q_out)).flange, samples[i].flange);
    if (e.position_m < kKdlTolerance && e.rotation_rad < kKdlTolerance) ++successes;
  }
  return {median(ns), static_cast<double>(successes) / static_cast<double>(samples.size())};
}

}  // namespace

int run_ik(const std::vector<std::string>& args) {
  int poses = 10000;
  bool json = false;
  std::uint64_t seed = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--poses") {
      poses = static_cast<int>(parse_integer("--poses", option_value(args, i), 1, 10'000'000));
    } else if (args[i] == "--seed") {
      seed = parse_seed("--seed", option_value(args, i));
    } else {
      throw UsageError("unknown argument '" + args[i] + "' (usage: capek-bench ik [--poses N] [--json] [--seed S])");
    }
  }

  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 pose_rng(seed);
  // A separate stream for KDL's seeds, so they are independent of the target configurations.
  std::mt19937_64 seed_rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const std::vector<Sample> samples = make_samples(robot, poses, pose_rng);

  long analytic_ok = 0;
  for (const Sample& s : samples) analytic_ok += analytic_success(robot, s);
  const double analytic_ns = time_analytic(robot, samples);
  const KdlOutcome kdl = time_kdl(robot, samples, seed_rng);
  const double analytic_rate = static_cast<double>(analytic_ok) / poses;
  const double ratio = kdl.ns_median / analytic_ns;

  if (json) {
    const nlohmann::ordered_json out = {{"poses", poses},
                                        {"analytic_ns_median", round_to(analytic_ns, 1)},
                                        {"kdl_ns_median", round_to(kdl.ns_median, 1)},
                                        {"ratio", round_to(ratio, 1)},
                                        {"analytic_success", analytic_rate},
                                        {"kdl_success", kdl.success}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench ik: %d reachable poses (seed %llu), analytic median of %d rounds, KDL median over poses\n",
              poses, static_cast<unsigned long long>(seed), kRounds);
  std::printf("  %-44s %14s %10s\n", "solver", "ns per pose", "success");
  std::printf("  %-44s %14.1f %9.2f%%\n", "capek::solve_ik (analytic, all 8 columns)", analytic_ns,
              100 * analytic_rate);
  std::printf("  %-44s %14.1f %9.2f%%\n", "KDL ChainIkSolverPos_NR_JL (random seed)", kdl.ns_median, 100 * kdl.success);
  std::printf("  %-44s %14.1f\n", "ratio KDL / analytic", ratio);
  std::printf("  targets (not asserted): analytic <= 1000 ns %s, ratio >= 300 %s\n",
              analytic_ns <= 1000 ? "met" : "MISSED", ratio >= 300 ? "met" : "MISSED");
  return 0;
}

}  // namespace capek::bench
