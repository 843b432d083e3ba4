// capek-bench sim: the simulated cell free-running with the tool on and the brush pressed on
// the shoe, against MuJoCo stepping the bare arm (same model, no servo, no tool, no contact)
// in the same run: how much of MuJoCo's raw speed the cell keeps. Two cases: the arm holding
// the brush on the vamp, and brushing — the motor on, the arm stroking slowly along the shoe
// while the brush presses the vamp, so contacts, their gate and the bristles' friction change
// every step as they do while cleaning.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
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

// Brushing: strokes of ±2 cm along the shoe (base x) about brush_on_shoe() at 1 cm/s, the
// flange's orientation and elbow angle kept; the bristles stay in the vamp all along (about 17 N
// on average). One command per period, solved before the clock starts.
std::vector<JointVector> brushing_strokes(const RobotDescription& robot, double period_s, long periods) {
  constexpr double kAmplitude = 0.02, kSpeed = 0.01;
  const JointVector q0 = brush_on_shoe();
  const Pose start = forward_kinematics(robot, q0).flange;
  const double delta = arm_angle(robot, q0);
  std::vector<JointVector> q(static_cast<std::size_t>(periods), q0);
  JointVector seed = q0;
  for (long k = 0; k < periods; ++k) {
    // A triangle wave through 0: out to +A, back to −A, out again.
    const double s = std::fmod(kSpeed * period_s * static_cast<double>(k) + kAmplitude, 4 * kAmplitude);
    const double x = s < 2 * kAmplitude ? s - kAmplitude : 3 * kAmplitude - s;
    Pose target = start;
    target.translation().x() += x;
    const auto solved = solve_ik(robot, target, std::isfinite(delta) ? delta : 0.0).nearest(seed);
    if (!solved) throw std::runtime_error("brushing stroke: no IK solution at x offset " + std::to_string(x));
    q[static_cast<std::size_t>(k)] = seed = *solved;
  }
  return q;
}

struct CellTiming {
  double realtime_factor = 0;  // median over the rounds
  double contact_force_n = 0;  // |brush_contact_force| at the end
  double mean_contact_n = 0;   // the brush–shoe normal force over the run (RobotState::contact_n)
};

// The cell free-running under `command(k)` for `periods`, kRounds times.
template <class Command>
CellTiming time_cell(const RobotDescription& robot, const CellSettings& settings, long periods, Command command) {
  std::vector<double> factors;
  CellTiming out;
  for (int round = 0; round < kRounds; ++round) {
    std::string error;
    auto cell = SimulatedCell::create(robot, settings, command(0).q_rad, &error);
    if (!cell) throw std::runtime_error(error);
    double contact_sum = 0;
    const Clock::time_point start = Clock::now();
    for (long k = 0; k < periods; ++k) contact_sum += cell->step(command(k)).contact_n;
    const double wall_s = elapsed_ns(start, Clock::now()) * 1e-9;
    if (!cell->stop_reason().empty()) throw std::runtime_error("the cell stopped: " + cell->stop_reason());
    factors.push_back(static_cast<double>(periods) * settings.period_s / wall_s);
    out.contact_force_n = cell->brush_contact_force().norm();
    out.mean_contact_n = contact_sum / static_cast<double>(periods);
  }
  out.realtime_factor = median(factors);
  return out;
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

  const long periods = std::lround(seconds / settings.period_s);
  RobotCommand hold;
  hold.q_rad = brush_on_shoe();
  hold.brush_on = true;
  const CellTiming pressing = time_cell(robot, settings, periods, [&](long) -> const RobotCommand& { return hold; });
  const std::vector<JointVector> strokes = brushing_strokes(robot, settings.period_s, periods);
  RobotCommand stroke;
  stroke.brush_on = true;
  const CellTiming brushing = time_cell(robot, settings, periods, [&](long k) -> const RobotCommand& {
    stroke.q_rad = strokes[static_cast<std::size_t>(k)];
    return stroke;
  });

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
  const double factor = pressing.realtime_factor;
  const double steps_per_s = factor / settings.timestep_s;
  const double brushing_steps_per_s = brushing.realtime_factor / settings.timestep_s;
  const double bare_steps = median(bare_rates);
  if (json) {
    const nlohmann::ordered_json out = {{"realtime_factor", round_to(factor, 1)},
                                        {"cell_steps_per_s", round_to(steps_per_s, 0)},
                                        {"mujoco_bare_arm_steps_per_s", round_to(bare_steps, 0)},
                                        {"ratio_to_bare", round_to(steps_per_s / bare_steps, 3)},
                                        {"brush_contact_force_n", round_to(pressing.contact_force_n, 2)},
                                        {"brushing_realtime_factor", round_to(brushing.realtime_factor, 1)},
                                        {"brushing_cell_steps_per_s", round_to(brushing_steps_per_s, 0)},
                                        {"brushing_ratio_to_bare", round_to(brushing_steps_per_s / bare_steps, 3)},
                                        {"brushing_mean_contact_n", round_to(brushing.mean_contact_n, 2)},
                                        {"timestep_s", settings.timestep_s}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench sim: %g s simulated, median of %d rounds\n", seconds, kRounds);
  std::printf("  MuJoCo bare arm steps/s %10.0f  (mj_step alone, same run)\n", bare_steps);
  std::printf("  brush held on the shoe (%.1f N), motor on:\n", pressing.contact_force_n);
  std::printf("    real-time factor      %10.1f x  (target, not asserted: >= 200)\n", factor);
  std::printf("    cell physics steps/s  %10.0f\n", steps_per_s);
  std::printf("    ratio cell / bare     %10.3f\n", steps_per_s / bare_steps);
  std::printf("  brushing: strokes of ±2 cm at 1 cm/s along the vamp (mean normal force %.1f N), motor on:\n",
              brushing.mean_contact_n);
  std::printf("    real-time factor      %10.1f x\n", brushing.realtime_factor);
  std::printf("    cell physics steps/s  %10.0f\n", brushing_steps_per_s);
  std::printf("    ratio cell / bare     %10.3f\n", brushing_steps_per_s / bare_steps);
  return 0;
}

}  // namespace capek::bench
