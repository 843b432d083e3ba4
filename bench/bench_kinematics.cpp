// capek-bench kinematics: one control cycle's model work (FK, the flange Jacobian and both damped
// pseudo-inverses) against KDL's FK and Jacobian on the same configurations.
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "kdl_chain.hpp"
#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

constexpr int kConfigurations = 10000;

// Runs `body(i)` over all configurations per round; returns the median over rounds of ns per
// configuration. A warm-up round first, so caches and the branch predictor are in steady state.
template <class Body>
double time_rounds(int n, Body&& body) {
  std::vector<double> per_item;
  for (int round = -1; round < kRounds; ++round) {
    const Clock::time_point start = Clock::now();
    for (int i = 0; i < n; ++i) body(i);
    const Clock::time_point end = Clock::now();
    if (round >= 0) per_item.push_back(elapsed_ns(start, end) / n);
  }
  return median(per_item);
}

}  // namespace

int run_kinematics(const std::vector<std::string>& args) {
  bool json = false;
  std::uint64_t seed = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--seed") {
      seed = parse_seed("--seed", option_value(args, i));
    } else {
      throw UsageError("unknown argument '" + args[i] + "' (usage: capek-bench kinematics [--json] [--seed S])");
    }
  }

  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 rng(seed);
  std::vector<JointVector> qs;
  std::vector<KDL::JntArray> kdl_qs;
  for (int i = 0; i < kConfigurations; ++i) {
    qs.push_back(random_configuration(robot, rng));
    kdl_qs.push_back(kdl::to_kdl(qs.back()));
  }

  const DampingSettings settings;
  KinematicState state;
  PseudoInverses pinv;
  const double capek_ns = time_rounds(kConfigurations, [&](int i) {
    forward_kinematics(robot, qs[i], state);
    const Jacobian j = flange_jacobian(state);
    damped_pseudo_inverses(j, settings, pinv);
    keep(pinv);
  });

  const KDL::Chain chain = kdl::make_chain(robot);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::Frame frame;
  KDL::Jacobian jac(kJoints);
  const double kdl_ns = time_rounds(kConfigurations, [&](int i) {
    fk.JntToCart(kdl_qs[i], frame);
    jac_solver.JntToJac(kdl_qs[i], jac);
    keep(frame);
    keep(jac.data);
  });
  const double ratio = kdl_ns / capek_ns;

  if (json) {
    const nlohmann::ordered_json out = {{"fk_jacobian_pinv_ns_median", round_to(capek_ns, 1)},
                                        {"kdl_fk_jacobian_ns_median", round_to(kdl_ns, 1)},
                                        {"ratio", round_to(ratio, 2)}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench kinematics: %d random configurations (seed %llu), median of %d rounds\n", kConfigurations,
              static_cast<unsigned long long>(seed), kRounds);
  std::printf("  %-58s %12s\n", "work", "ns per q");
  std::printf("  %-58s %12.1f\n", "capek FK + flange_jacobian + damped_pseudo_inverses", capek_ns);
  std::printf("  %-58s %12.1f\n", "KDL ChainFkSolverPos_recursive + ChainJntToJacSolver", kdl_ns);
  std::printf("  %-58s %12.2f\n", "ratio KDL / capek (KDL does no pseudo-inverse)", ratio);
  std::printf("  target (not asserted): capek <= 2000 ns %s\n", capek_ns <= 2000 ? "met" : "MISSED");
  return 0;
}

}  // namespace capek::bench
