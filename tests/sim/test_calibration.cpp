// The payload calibration on the simulated cell, whose true tool is known (resources/sim/cell.yaml:
// the flange 0.346 kg and the brush motor 2.645 kg, centres of mass off the flange axis).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "calibration/calibration_run.hpp"
#include "config/named_poses.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "loop/control_loop.hpp"
#include "model/forward_kinematics.hpp"
#include "sim/sim_link.hpp"
#include "test_session.hpp"

namespace capek {
namespace {

const RobotDescription& robot() {
  return RobotDescription::builtin();
}

struct Cell {
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<SimLink> link;
  std::unique_ptr<TestSession> test;
  Session& session() { return test->session; }
  explicit Cell(ToolMount tool = ToolMount::Brush) {
    std::string error;
    CellSettings settings = CellSettings::builtin();
    settings.tool = tool;
    cell = SimulatedCell::create(robot(), settings, named_pose("P3").value(), &error);
    EXPECT_TRUE(cell) << error;
    link = std::make_unique<SimLink>(*cell, false);
    test = std::make_unique<TestSession>(*link, cell.get());
  }
};

// The true tool of the cell, as one rigid body: mass and centre of mass in the flange frame.
double true_mass() {
  return CellSettings::builtin().flange.mass_kg + CellSettings::builtin().brush_motor.mass_kg;
}
Eigen::Vector3d true_com() {
  const CellSettings& c = CellSettings::builtin();
  return (c.flange.mass_kg * c.flange.com_m + c.brush_motor.mass_kg * c.brush_motor.com_m) / true_mass();
}

// Random flange poses clear of the shoe (the tool hangs above its stand), reachable well inside
// the joint limits, none of them the calibration's own.
std::vector<JointVector> random_poses(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<JointVector> out;
  while (static_cast<int>(out.size()) < n) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();  // uses std::rand: seeded below
    p.translation() = Eigen::Vector3d(0.35 + 0.2 * u(rng), -0.2 + 0.4 * u(rng), 0.6 + 0.1 * u(rng));
    const auto q = solve_ik(robot(), p, -0.5 + u(rng)).nearest(named_pose("P3").value());
    if (!q) continue;
    bool inside = true;
    for (int i = 0; i < kJoints; ++i)
      inside &=
          (*q)[i] > robot().joints[i].position_min_rad + 0.2 && (*q)[i] < robot().joints[i].position_max_rad - 0.2;
    if (inside) out.push_back(*q);
  }
  return out;
}

// The arm's own model error as an apparent payload: the same calibration with no tool mounted
// (thesis 9.2 measures that error the same way, unloaded). Run once, used by the tests below.
const PayloadEstimate& baseline() {
  static const PayloadEstimate b = [] {
    Cell bare(ToolMount::None);
    CalibrationRunSettings s;
    s.no_tool = true;
    const CalibrationRunResult r = run_calibration(bare.session(), s);
    EXPECT_TRUE(r.completed) << r.error;
    std::printf("baseline without a tool: apparent mass %.4f kg, offset f [%.3f %.3f %.3f] N\n", r.estimate.mass_kg,
                r.estimate.offset[0], r.estimate.offset[1], r.estimate.offset[2]);
    // README: "like a payload of a few tens of grams" (32 g here): too much to ignore, far below a tool.
    EXPECT_GT(std::abs(r.estimate.mass_kg), 0.01);
    EXPECT_LT(std::abs(r.estimate.mass_kg), 0.1);
    return r.estimate;
  }();
  return b;
}

TEST(Calibration, FindsTheToolsMassCentreOfMassAndBrushOffset) {
  Cell c;
  CalibrationRunSettings s;
  s.brush_on = true;
  s.baseline = baseline();
  const CalibrationRunResult r = run_calibration(c.session(), s);
  ASSERT_TRUE(r.completed) << "'" << r.error << "' after " << r.records.size() << " of " << r.poses.size() << " poses";
  const PayloadEstimate& e = r.estimate;
  double worst_f = 0;
  for (double v : e.residual_force_n) worst_f = std::max(worst_f, v);
  std::printf(
      "calibration: %zu poses, condition %.1f; mass %.4f kg (true %.4f), centre of mass [%.4f %.4f %.4f] m "
      "(true [%.4f %.4f %.4f]), %.1f mm off; offset f [%.3f %.3f %.3f] N; worst pose residual %.3f N; "
      "brush-on shift f [%.3f %.3f %.3f] N\n",
      r.poses.size(), e.condition, e.mass_kg, true_mass(), e.com_m.x(), e.com_m.y(), e.com_m.z(), true_com().x(),
      true_com().y(), true_com().z(), 1e3 * (e.com_m - true_com()).norm(), e.offset[0], e.offset[1], e.offset[2],
      worst_f, (*r.brush_on_offset)[0], (*r.brush_on_offset)[1], (*r.brush_on_offset)[2]);
  EXPECT_NEAR(e.mass_kg, true_mass(), 0.01 * true_mass());
  EXPECT_LT((e.com_m - true_com()).norm(), 0.005);
  EXPECT_EQ(r.repeats, 0);
  ASSERT_TRUE(r.brush_on_offset.has_value());
  // The cell's motor shifts the wrench by on_force_offset_n in the flange frame (resources/sim/cell.yaml).
  EXPECT_LT((r.brush_on_offset->head<3>() - CellSettings::builtin().brush_on_force_offset_n).norm(), 0.05);

  // The calibrated tool's compensation leaves ≤ 0.5 N at 10 other poses (the nominal tool file,
  // centres of mass on the flange axis, for comparison).
  std::optional<ToolPartSpec> flange = ToolPartSpec{"flange", 0.346, Eigen::Vector3d(0, 0, 0.015)};
  const ToolDescription tool = calibrated_tool("brush", r, ToolDescription::none(), flange);
  ASSERT_EQ(tool.parts.size(), 2u);
  EXPECT_NEAR(tool.parts[1].mass_kg, CellSettings::builtin().brush_motor.mass_kg, 0.03);
  const auto reloaded = load_tool_yaml_text(tool_yaml(tool, "calibrated"), "calibrated.yaml");
  ASSERT_TRUE(reloaded.ok()) << reloaded.error_text();
  EXPECT_NEAR(reloaded.value->total_mass(), tool.total_mass(), 1e-9);

  std::srand(7);
  const std::vector<JointVector> others = random_poses(10, 7);
  for (const ToolDescription* t : {&tool, &ToolDescription::builtin()}) {
    Cell check;
    ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, *t);
    loop.set_compliance(false);
    RobotState state = check.cell->state();
    auto cycle = [&] { state = check.cell->step(loop.cycle(state)); };
    double worst = 0;
    for (const JointVector& q : others) {
      loop.move_to(q);
      cycle();
      for (int k = 0; k < 3000 && !loop.trajectory_done(); ++k) cycle();
      for (int k = 0; k < 80; ++k) cycle();
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int k = 0; k < 50; ++k) {
        cycle();
        mean += loop.sample().wrench_ctrl.head<3>() / 50.0;
      }
      ASSERT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
      worst = std::max(worst, mean.norm());
    }
    std::printf("%s tool: largest residual force at 10 other poses %.3f N\n", t == &tool ? "calibrated" : "nominal",
                worst);
    if (t == &tool) {
      EXPECT_LE(worst, 0.5);
    }
  }
}

// The brush on alone (no motor-off pass): refused before any motion without a baseline, since the
// fitted offset would be the arm's error and the motor's shift in one; with a baseline the offset
// left is the motor's and is stored as its switch-on shift, the motor-off offset zero.
TEST(Calibration, BrushOnAloneNeedsABaselineAndThenStoresTheShiftAsTheBrushOnOffset) {
  {
    Cell c;
    CalibrationRunSettings s;
    s.brush_off = false;
    s.brush_on = true;
    const JointVector q0 = c.cell->state().q_rad;
    const CalibrationRunResult r = run_calibration(c.session(), s);
    EXPECT_FALSE(r.completed);
    EXPECT_NE(r.error.find("needs a baseline"), std::string::npos) << r.error;
    EXPECT_TRUE(r.records.empty());
    EXPECT_LT((c.cell->state().q_rad - q0).cwiseAbs().maxCoeff(), 1e-9);  // nothing moved
  }
  Cell c;
  CalibrationRunSettings s;
  s.brush_off = false;
  s.brush_on = true;
  s.baseline = baseline();
  const CalibrationRunResult r = run_calibration(c.session(), s);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_TRUE(r.brush_on_offset.has_value());
  std::printf("brush on alone: mass %.4f kg (true %.4f), brush-on shift f [%.3f %.3f %.3f] N (true [%.3f %.3f %.3f])\n",
              r.estimate.mass_kg, true_mass(), (*r.brush_on_offset)[0], (*r.brush_on_offset)[1],
              (*r.brush_on_offset)[2], CellSettings::builtin().brush_on_force_offset_n.x(),
              CellSettings::builtin().brush_on_force_offset_n.y(), CellSettings::builtin().brush_on_force_offset_n.z());
  EXPECT_NEAR(r.estimate.mass_kg, true_mass(), 0.01 * true_mass());
  EXPECT_LT((r.brush_on_offset->head<3>() - CellSettings::builtin().brush_on_force_offset_n).norm(), 0.02);  // README
  const ToolDescription tool = calibrated_tool("brush", r, ToolDescription::none());
  EXPECT_EQ(tool.wrench_offset, Wrench::Zero());
  EXPECT_EQ(tool.brush_on_offset, *r.brush_on_offset);
}

TEST(Calibration, ADisturbedRecordingIsDetectedAndRepeated) {
  Cell c;
  CalibrationRunSettings s;
  s.baseline = baseline();
  int recordings = 0;
  CalibrationHooks hooks;
  hooks.progress = [&](const CalibrationProgress& p) {
    // Someone leans on the tool during the third recording: 8 N for the whole of it.
    if (p.phase == CalibrationPhase::Recording && ++recordings == 3)
      c.cell->set_push((Wrench() << 0, 0, -8, 0, 0, 0).finished());
    if (p.phase != CalibrationPhase::Recording) c.cell->set_push(Wrench::Zero());
  };
  // The push must end before the repeat: the next phase after "recording" is "repeating".
  const CalibrationRunResult r = run_calibration(c.session(), s, hooks);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_GE(r.repeats, 1);
  EXPECT_NEAR(r.estimate.mass_kg, true_mass(), 0.01 * true_mass());
}

TEST(Calibration, AbortLeavesWhatWasRecordedAndHolds) {
  Cell c;
  CalibrationRunSettings s;
  int moves = 0;
  c.test->answer = [&](const Question&) { return ++moves < 3; };  // the operator declines the third move
  const CalibrationRunResult r = run_calibration(c.session(), s);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_NE(r.error.find("not confirmed"), std::string::npos) << r.error;
  // Holding: the cell does not move any more.
  const JointVector q = c.cell->state().q_rad;
  RobotCommand hold;
  hold.q_rad = c.cell->state().q_commanded_rad;
  for (int k = 0; k < 50; ++k) c.cell->step(hold);
  EXPECT_LT((c.cell->state().q_rad - q).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace capek
