// capek-bench sim: the simulated cell free-running with the tool on and the brush pressed on
// the shoe, against MuJoCo stepping the bare arm (same model, no servo, no tool, no contact)
// in the same run: how much of MuJoCo's raw speed the cell keeps.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/mujoco_model.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

// The brush on the shoe's vamp, about 8 mm into the leather (IK of the flange facing down
// over x = 0.64 m, z = 0.492 m).
JointVector brush_on_shoe() {
  return (JointVector() << 0, 0.6499, 0, -1.0222, 0, 1.4695, 0).finished();
}

}  // namespace

int run_sim(const std::vector<std::string>& args) {
  bool json = false;
  double seconds = 20;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--seconds") {
      seconds = static_cast<double>(parse_integer("--seconds", option_value(args, i), 1, 600));
    } else {
      throw UsageError("unknown argument '" + args[i] + "' (usage: capek-bench sim [--seconds S] [--json])");
    }
  }
  const RobotDescription& robot = RobotDescription::builtin();
  const CellSettings& settings = CellSettings::builtin();

  std::vector<double> factors, contact_counts;
  double contact_force = 0;
  for (int round = 0; round < kRounds; ++round) {
    std::string error;
    auto cell = SimulatedCell::create(robot, settings, brush_on_shoe(), &error);
    if (!cell) throw std::runtime_error(error);
    RobotCommand cmd;
    cmd.q_rad = brush_on_shoe();
    cmd.brush_on = true;
    const long periods = std::lround(seconds / settings.period_s);
    const Clock::time_point start = Clock::now();
    for (long k = 0; k < periods; ++k) cell->step(cmd);
    const double wall_s = elapsed_ns(start, Clock::now()) * 1e-9;
    factors.push_back(seconds / wall_s);
    contact_force = cell->brush_contact_force().norm();
  }

  // MuJoCo alone: the bare arm, mj_step only.
  MjcfOptions bare;
  bare.tool = bare.scene = false;
  bare.motors = true;  // the baseline as it always was: MuJoCo's own actuators, no fusing to do
  std::string error;
  auto arm = MujocoModel::from_xml(generate_mjcf(robot, settings, bare), &error);
  if (!arm) throw std::runtime_error(error);
  std::vector<double> bare_rates;
  const long steps = std::lround(seconds / settings.timestep_s);
  for (int round = 0; round < kRounds; ++round) {
    for (int i = 0; i < kJoints; ++i) arm->d()->qpos[i] = brush_on_shoe()[i];
    const Clock::time_point start = Clock::now();
    for (long k = 0; k < steps; ++k) mj_step(arm->m(), arm->d());
    bare_rates.push_back(steps / (elapsed_ns(start, Clock::now()) * 1e-9));
  }
  const double factor = median(factors);
  const double steps_per_s = factor / settings.timestep_s;
  const double bare_steps = median(bare_rates);
  if (json) {
    const nlohmann::ordered_json out = {{"realtime_factor", round_to(factor, 1)},
                                        {"cell_steps_per_s", round_to(steps_per_s, 0)},
                                        {"mujoco_bare_arm_steps_per_s", round_to(bare_steps, 0)},
                                        {"ratio_to_bare", round_to(steps_per_s / bare_steps, 3)},
                                        {"brush_contact_force_n", round_to(contact_force, 2)},
                                        {"timestep_s", settings.timestep_s}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench sim: %g s simulated, brush on the shoe (%.1f N), median of %d rounds\n", seconds,
              contact_force, kRounds);
  std::printf("  real-time factor        %10.1f x  (target, not asserted: >= 200)\n", factor);
  std::printf("  cell physics steps/s    %10.0f\n", steps_per_s);
  std::printf("  MuJoCo bare arm steps/s %10.0f  (mj_step alone, same run)\n", bare_steps);
  std::printf("  ratio cell / bare       %10.3f\n", steps_per_s / bare_steps);
  return 0;
}

}  // namespace capek::bench
