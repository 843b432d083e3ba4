// capek-bench loop: one ControlLoop::cycle in robust mode (FK, Jacobian, pseudo-inverses, tool
// compensation, filters, admittance, supervisor) on states recorded from the simulated cell,
// beside the thesis mode's cycle measured in the same run.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "loop/control_loop.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

// Cycle times [ns] of a loop fed the same states, each cycle timed on its own.
std::vector<double> cycle_times(const std::vector<RobotState>& states, ComplianceMode mode) {
  ControllerSettings s;
  s.mode = mode;
  ControlLoop loop(RobotDescription::builtin(), s, SupervisorSettings{}, *builtin_tool("brush"));
  std::vector<double> ns;
  ns.reserve(states.size());
  for (const RobotState& state : states) {
    const Clock::time_point start = Clock::now();
    const RobotCommand& c = loop.cycle(state);
    const Clock::time_point end = Clock::now();
    keep(c);
    ns.push_back(elapsed_ns(start, end));
  }
  return ns;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

int run_loop(const std::vector<std::string>& args) {
  bool json = false;
  for (const auto& a : args) {
    if (a == "--json")
      json = true;
    else
      throw UsageError("unknown argument '" + a + "' (usage: capek-bench loop [--json])");
  }
  // 20 s of the cell holding P5 with the brush running: realistic wrenches for the filters.
  std::string error;
  auto cell =
      SimulatedCell::create(RobotDescription::builtin(), CellSettings::builtin(), named_pose("P5").value(), &error);
  if (!cell) throw std::runtime_error(error);
  std::vector<RobotState> states;
  RobotCommand hold;
  hold.q_rad = named_pose("P5").value();
  hold.brush_on = true;
  for (int k = 0; k < 2000; ++k) states.push_back(cell->step(hold));
  std::vector<double> robust, thesis;
  for (int round = 0; round < kRounds; ++round) {
    const auto r = cycle_times(states, ComplianceMode::Robust);
    const auto t = cycle_times(states, ComplianceMode::Thesis);
    robust.insert(robust.end(), r.begin() + 100, r.end());  // the first cycles warm the caches
    thesis.insert(thesis.end(), t.begin() + 100, t.end());
  }
  const double median_ns = percentile(robust, 0.5), p99_ns = percentile(robust, 0.99);
  const double thesis_ns = percentile(thesis, 0.5);
  if (json) {
    const nlohmann::ordered_json out = {{"cycle_ns_median", round_to(median_ns, 0)},
                                        {"cycle_ns_p99", round_to(p99_ns, 0)},
                                        {"thesis_cycle_ns_median", round_to(thesis_ns, 0)},
                                        {"ratio_robust_to_thesis", round_to(median_ns / thesis_ns, 2)},
                                        {"cycles", robust.size()}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench loop: %zu cycles on recorded states (P5, brush on)\n", robust.size());
  std::printf("  robust cycle  median %8.0f ns   p99 %8.0f ns   (target, not asserted: median <= 5000 ns)\n", median_ns,
              p99_ns);
  std::printf("  thesis cycle  median %8.0f ns   ratio robust/thesis %.2f\n", thesis_ns, median_ns / thesis_ns);
  return 0;
}

}  // namespace capek::bench
