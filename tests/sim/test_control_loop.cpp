// The control loop closed on the simulated cell: the thesis's own result (9.4) in thesis mode,
// and what the thesis could not get in robust mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

#include <unistd.h>

#include "analysis/step_metrics.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "control/tool.hpp"
#include "experiments/simulated_force.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "loop/control_loop.hpp"
#include "model/forward_kinematics.hpp"
#include "sim/sim_link.hpp"
#include "test_session.hpp"

namespace capek {
namespace {

ToolDescription flange_tool() {
  auto t = load_tool_yaml_file(std::string(CAPEK_SOURCE_DIR) + "/resources/tools/flange.yaml");
  EXPECT_TRUE(t.ok()) << t.error_text();
  return t.value.value_or(ToolDescription::none());
}

struct ForceRun {
  SimulatedForceResult result;
  std::string dir;
};

ForceRun simulated_force(const ControllerSettings& settings, int axis, double hold_s = 5, double force_n = 25) {
  CellSettings cell = CellSettings::builtin();
  cell.tool = ToolMount::Flange;
  cell.period_s = settings.period_s;
  std::string error;
  auto sim = SimulatedCell::create(RobotDescription::builtin(), cell, named_pose("P3").value(), &error);
  EXPECT_TRUE(sim) << error;
  SimLink link(*sim, false);
  SimulatedForceParams p;
  p.axis = axis;
  p.force_n = force_n;
  p.hold_s = hold_s;
  ForceRun r;
  r.dir = (std::filesystem::temp_directory_path() /
           ("capek_sf_" + std::to_string(getpid()) + "_" + std::to_string(axis) + to_string(settings.mode)))
              .string();
  std::filesystem::remove_all(r.dir);
  std::filesystem::create_directories(r.dir);
  RunMeta meta;
  TestSession test(link, sim.get(), settings, flange_tool());
  r.result = run_simulated_force(test.session, settings, flange_tool(), p, r.dir, meta);
  return r;
}

TEST(ControlLoop, ThesisModeReproducesThesis94) {
  ControllerSettings s;
  s.mode = ComplianceMode::Thesis;
  s.stiffness = {1000, 1000, 1000, 5000, 5000, 5000};  // the thesis's K; K_p of (9.2) is the default
  const double thesis_tau[3] = {0.66, 0.27, 0.66};
  for (int axis = 0; axis < 3; ++axis) {
    const ForceRun r = simulated_force(s, axis);
    ASSERT_TRUE(r.result.completed) << r.result.abort_reason;
    ASSERT_EQ(r.result.steps.size(), 4u);
    EXPECT_EQ(r.result.drops, 0u);
    for (const StepResult& step : r.result.steps) {
      std::printf("thesis mode, axis %c, %s: deflection %.4f m (expected %.4f), τ63 %.3f s (thesis %.2f)\n",
                  "xyz"[axis], step.step.c_str(), step.deflection_m, step.expected_m, step.time_constant_s,
                  thesis_tau[axis]);
      EXPECT_NEAR(step.deflection_m, step.expected_m, 0.001) << step.step;
      if (step.step == "0→+F" || step.step == "0→−F") {
        EXPECT_NEAR(step.time_constant_s, thesis_tau[axis], 0.2 * thesis_tau[axis])
            << "axis " << axis << " " << step.step;
      }
    }
    std::filesystem::remove_all(r.dir);
  }
}

// The fastest any position-commanding controller can move the flange by `step_m` along `axis`
// on this cell: the whole step's joint target sent at once (ramped at v_max·T, the most the cabinet
// accepts); the servo then chases it at its acceleration limit. τ63 of the flange's motion.
double cell_step_bound_s(int axis, double step_m, double period_s) {
  const RobotDescription& robot = RobotDescription::builtin();
  CellSettings cs = CellSettings::builtin();
  cs.tool = ToolMount::Flange;
  cs.period_s = period_s;
  std::string error;
  const JointVector q0 = named_pose("P3").value();
  auto cell = SimulatedCell::create(robot, cs, q0, &error);
  EXPECT_TRUE(cell) << error;
  RobotCommand c;
  c.q_rad = q0;
  for (int k = 0; k < static_cast<int>(0.5 / period_s); ++k) cell->step(c);
  // The joint target: the flange moved by step_m, its orientation and elbow angle kept.
  Pose target = forward_kinematics(robot, q0).flange;
  target.translation() += step_m * Eigen::Vector3d::Unit(axis);
  const auto solved = solve_ik(robot, target, arm_angle(robot, q0)).nearest(q0);
  EXPECT_TRUE(solved.has_value());
  const JointVector q = solved.value_or(q0);
  const double x0 = forward_kinematics(robot, cell->state().q_rad).flange.translation()[axis];
  std::vector<double> ts{0}, xs{0};
  JointVector command = cell->state().q_rad;
  const JointVector v_max = robot.velocity_max();
  for (int k = 1; k <= static_cast<int>(1.0 / period_s); ++k) {
    for (int i = 0; i < kJoints; ++i)
      command[i] += std::clamp(q[i] - command[i], -0.999 * v_max[i] * period_s, 0.999 * v_max[i] * period_s);
    c.q_rad = command;
    const RobotState& st = cell->step(c);
    ts.push_back(k * period_s);
    xs.push_back(forward_kinematics(robot, st.q_rad).flange.translation()[axis] - x0);
  }
  return step_metrics(ts, xs, 0).time_constant_63;  // τ63 does not depend on the settling band
}

// Robust mode at K = 500 N/m, where the thesis's loop oscillated and, with halved gains, took
// 1.28–1.46 s on x. The issue asks τ63 ≤ 0.1 s with ≤ 5 % overshoot on every axis. That holds
// while the motion is within what the cell's servo can follow — 5 N, a 10 mm step: 0.07–0.09 s.
// The thesis's 25 N ask 50 mm, and there no controller can: with the cabinet's reference limited
// to 15 rad/s² per joint (cell.yaml), the cell itself commanded the whole step at once reaches 63 %
// on x only after 0.124 s and on z after 0.111 s (A4 turns 3.7 rad per metre of x at P3). There the
// loop is asserted within 15 % of the cell's own bound (measured: 0.97–1.10 of it), elsewhere
// (y: 0.097 s) within the 0.1 s.
// Robust mode, K = 500 N/m, steps of ±force_n on each axis at 10 ms and the faster periods FRI
// allows: the deflection F/K, settled, ≤ 5 % overshoot, τ63 within tau_limit(axis, period).
void expect_robust_k500_steps(double force_n, const std::function<double(int, double)>& tau_limit) {
  ControllerSettings s;
  s.mode = ComplianceMode::Robust;
  s.stiffness = {500, 500, 500, 50, 50, 50};
  for (double period : {0.01, 0.005, 0.002})
    for (int axis = 0; axis < 3; ++axis) {
      s.period_s = period;
      SCOPED_TRACE("period " + std::to_string(period));
      const double limit = tau_limit(axis, period);
      const ForceRun r = simulated_force(s, axis, 2, force_n);
      ASSERT_TRUE(r.result.completed) << r.result.abort_reason;
      for (const StepResult& step : r.result.steps) {
        std::printf(
            "robust mode K=500, %.0f N, T %.0f ms, axis %c, %s: deflection %.4f m (expected %.4f), τ63 %.3f s "
            "(limit %.3f s), overshoot %.1f %%\n",
            force_n, 1e3 * period, "xyz"[axis], step.step.c_str(), step.deflection_m, step.expected_m,
            step.time_constant_s, limit, 100 * step.overshoot);
        EXPECT_NEAR(step.deflection_m, step.expected_m, 0.05 * std::abs(step.expected_m) + 0.001) << step.step;
        EXPECT_LE(step.time_constant_s, limit) << "axis " << axis << " " << step.step;
        EXPECT_LE(step.overshoot, 0.05) << "axis " << axis << " " << step.step;
        EXPECT_TRUE(step.settled) << "axis " << axis << " " << step.step;
      }
      std::filesystem::remove_all(r.dir);
    }
}

TEST(ControlLoop, RobustModeMeetsTheTimeConstantWithinTheServosReach) {
  expect_robust_k500_steps(5, [](int, double) { return 0.1; });
}

TEST(ControlLoop, RobustModeIsAsFastAsTheCellAllowsForTheThesisForce) {
  expect_robust_k500_steps(25, [](int axis, double period) {
    const double bound = cell_step_bound_s(axis, 0.05, period);
    std::printf("the cell's own bound, axis %c, T %.0f ms: τ63 %.3f s\n", "xyz"[axis], 1e3 * period, bound);
    return std::max(0.1, 1.15 * bound);
  });
}

// A straight-line move on the cell, compliance on (robust mode, brush tool): the measured flange
// stays on the line and arrives; and the loop refuses one while stopped.
TEST(ControlLoop, LinearMoveKeepsTheFlangeOnTheLine) {
  CellSettings cs = CellSettings::builtin();
  std::string error;
  const JointVector p3 = named_pose("P3").value();
  auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, p3, &error);
  ASSERT_TRUE(cell) << error;
  ControlLoop loop(RobotDescription::builtin(), ControllerSettings{}, SupervisorSettings{}, ToolDescription::builtin());
  const RobotState* state = &cell->state();
  auto cycle = [&] { state = &cell->step(loop.cycle(*state)); };
  for (int k = 0; k < 50; ++k) cycle();
  KinematicState fk;
  forward_kinematics(RobotDescription::builtin(), p3, fk);
  const Eigen::Vector3d a = fk.F;
  Pose target = fk.flange;
  target.translation() += Eigen::Vector3d(0, 0.12, 0.05);
  const Eigen::Vector3d b = target.translation();
  loop.move_linear(target);
  cycle();
  ASSERT_FALSE(loop.last_move_refused()) << to_string(loop.last_move_refusal());
  double worst = 0;
  int cycles = 0;
  while (!loop.trajectory_done() && cycles++ < 1000) {
    cycle();
    forward_kinematics(RobotDescription::builtin(), state->q_rad, fk);
    const Eigen::Vector3d d = b - a;
    const double s = std::clamp((fk.F - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    worst = std::max(worst, (fk.F - (a + s * d)).norm());
  }
  for (int k = 0; k < 50; ++k) cycle();
  forward_kinematics(RobotDescription::builtin(), state->q_rad, fk);
  std::printf("linear move of %.0f mm in %.2f s: %.2f mm off the line at most, %.2f mm from the target after\n",
              1e3 * (b - a).norm(), cycles * 0.01, 1e3 * worst, 1e3 * (fk.F - b).norm());
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
  EXPECT_LT(worst, 0.003);
  EXPECT_LT((fk.F - b).norm(), 0.003);
  loop.request_stop();
  cycle();
  loop.move_linear(fk.flange);
  cycle();
  EXPECT_TRUE(loop.last_move_refused());
  EXPECT_NE(to_string(loop.last_move_refusal()).find("acknowledge"), std::string::npos) << to_string(loop.last_move_refusal());
}

}  // namespace
}  // namespace capek
