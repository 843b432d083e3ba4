// Shoe cleaning (issue 14) on the simulated cell: the plan, and closed-loop runs against the issue's
// targets with a coarser, quicker plan than the default (the full plan's figures are in the bench
// and the note).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "clean/cleaning_plan.hpp"
#include "clean/cleaning_run.hpp"
#include "clean/shoe_registration.hpp"
#include "shoe/coverage.hpp"
#include "shoe/shoe_description.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "test_session.hpp"

namespace capek {
namespace {

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("capek_clean_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

CleaningSettings quick() {
  CleaningSettings s;
  s.stroke_spacing_m = 0.09;
  s.stroke_speed_m_s = 0.05;
  return s;
}

struct Cell {
  CellSettings settings = CellSettings::builtin();
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<SimLink> link;
  std::unique_ptr<TestSession> ts;
  Cell(const CleaningPlan& plan, const std::function<void(CellSettings&)>& adjust = {}) {
    settings.tool = ToolMount::Brush;
    settings.shoe_pose = builtin_shoe().pose;
    settings.shoe_parts = builtin_shoe().primitives;
    if (adjust) adjust(settings);
    std::string error;
    cell = SimulatedCell::create(RobotDescription::builtin(), settings, plan.strokes.front().approach->front(), &error);
    EXPECT_TRUE(cell) << error;
    link = std::make_unique<SimLink>(*cell, false);
    ts = std::make_unique<TestSession>(*link, cell.get(), ControllerSettings{}, ToolDescription::builtin());
  }
};

CleaningPlan plan_for(const CleaningSettings& s, const Pose& pose = builtin_shoe().pose) {
  std::string why;
  const auto plan = plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, pose, *ToolDescription::builtin().roller,
                                  s, 0.01, &why);
  EXPECT_TRUE(plan) << why;
  return plan ? *plan : CleaningPlan{};
}

TEST(CleaningPlan, BuiltinShoeIsReachedStrokeByStrokeWithoutAFlip) {
  const CleaningPlan plan = plan_for(CleaningSettings{});
  ASSERT_FALSE(plan.strokes.empty());
  std::array<int, kShoeRegions> regions{};
  for (const Stroke& st : plan.strokes) {
    ++regions[static_cast<int>(st.region)];
    EXPECT_GT(st.margin_rad, deg_to_rad(5)) << st.name;
    // Continuity along the stroke: neighbouring samples 20 ms apart never jump.
    for (double t = 0; t < st.brush->duration_s(); t += 0.02)
      EXPECT_LT((st.brush->at(t + 0.02) - st.brush->at(t)).cwiseAbs().maxCoeff(), 0.05) << st.name << " at " << t;
    EXPECT_NEAR((st.approach->back() - st.brush->front()).norm(), 0, 1e-6) << st.name;
    EXPECT_NEAR((st.brush->back() - st.retreat->front()).norm(), 0, 1e-6) << st.name;
  }
  EXPECT_EQ(regions[static_cast<int>(ShoeRegion::Sole)], 0);
  for (ShoeRegion r : {ShoeRegion::Toe, ShoeRegion::Heel}) EXPECT_GT(regions[static_cast<int>(r)], 0) << to_string(r);
  EXPECT_LE(plan.estimated_s, 180);
  std::printf("plan: %zu strokes, %.1f s estimated\n", plan.strokes.size(), plan.estimated_s);
}

TEST(ShoeRegistration, ContactsOnAShiftedTurnedShoeGiveItsShiftAndTurnBack) {
  const Eigen::Vector3d centre(0.58, 0, 0.2), shift(0.03, -0.02, 0.01);
  const double yaw = deg_to_rad(4);
  ShoeRegistration r(centre);
  // Contacts on the top and both sides of a box-like upper, each saying how far along its normal
  // the surface lies from where the plan has it: 30 s of pressing, which outweighs the prior.
  for (int i = 0; i < 3000; ++i) {
    const double u = (i % 1000) / 1000.0 - 0.5;
    Eigen::Vector3d p, n;
    switch (i / 1000 % 3) {
      case 0: p = centre + Eigen::Vector3d(0.05 * u, 0.28 * u, 0.1), n = Eigen::Vector3d::UnitZ(); break;
      case 1: p = centre + Eigen::Vector3d(0.05, 0.28 * u, 0.05), n = Eigen::Vector3d::UnitX(); break;
      default: p = centre + Eigen::Vector3d(0.05 * u, 0.14, 0.05), n = Eigen::Vector3d::UnitY(); break;
    }
    const Eigen::Vector3d moved = shift + yaw * Eigen::Vector3d::UnitZ().cross(p - centre);
    r.add(p, n, n.dot(moved));
  }
  EXPECT_LT((r.shift() - shift).norm(), 0.002) << r.shift().transpose();
  EXPECT_NEAR(r.yaw_rad(), yaw, deg_to_rad(0.5));
  const Eigen::Vector3d p = centre + Eigen::Vector3d(0, 0.14, 0.1);
  EXPECT_LT((r.displacement_at(p) - (shift + yaw * Eigen::Vector3d::UnitZ().cross(p - centre))).norm(), 0.002);
}

TEST(JointPath, IsRefusedBeyondAJointsSpeedOrLimitAndInterpolatesBetweenSamples) {
  const RobotDescription& robot = RobotDescription::builtin();
  const JointVector a = JointVector::Zero();
  JointVector b = a;
  b[0] = 0.01;
  std::string why;
  const std::vector<Eigen::Quaterniond> frames(2, Eigen::Quaterniond::Identity());
  const auto ok = JointPath::make(robot, {a, b}, frames, 0.02, 0.5, &why);
  ASSERT_TRUE(ok) << why;
  EXPECT_NEAR(ok->at(0.01)[0], 0.005, 1e-12);
  EXPECT_NEAR(ok->at(1.0)[0], 0.01, 1e-12);
  b[0] = 0.5;  // 25 rad/s
  EXPECT_FALSE(JointPath::make(robot, {a, b}, frames, 0.02, 0.5, &why));
  EXPECT_NE(why.find("A1"), std::string::npos) << why;
  b[0] = 10;
  EXPECT_FALSE(JointPath::make(robot, {a, b}, frames, 100, 0.5, &why));
  EXPECT_NE(why.find("outside its limits"), std::string::npos) << why;
}

TEST(CleaningPlan, AShoeOutOfReachIsRefusedNamingTheStroke) {
  Pose far = builtin_shoe().pose;
  far.translation().x() = 1.3;
  std::string why;
  const auto plan = plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, far, *ToolDescription::builtin().roller,
                                  CleaningSettings{}, 0.01, &why);
  EXPECT_FALSE(plan);
  EXPECT_NE(why.find("stroke '"), std::string::npos) << why;
}

TEST(CleaningPlan, BadSettingsAreRefusedByName) {
  CleaningSettings s;
  s.force_n = 50;
  std::string why;
  EXPECT_FALSE(plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, builtin_shoe().pose,
                             *ToolDescription::builtin().roller, s, 0.01, &why));
  EXPECT_NE(why.find("force_n"), std::string::npos) << why;
}

struct RunResult {
  CleaningOutcome outcome;
  double coverage = 0;
};

RunResult run(const CleaningPlan& plan, const CleaningSettings& s, Cell& c, const CleaningHooks& hooks = {},
              const std::string& name = "run") {
  CoverageGrid grid(builtin_shoe().mesh);
  RunMeta meta;
  RunResult r;
  r.outcome = run_cleaning(plan, c.ts->session, s, grid, c.settings.actual_shoe_pose(), *ToolDescription::builtin().roller,
                           temp_dir(name), meta, hooks);
  r.coverage = grid.fraction();
  return r;
}

void expect_targets(const CleaningOutcome& o, double coverage_at_least) {
  EXPECT_TRUE(o.completed) << o.reason;
  EXPECT_TRUE(o.truth);
  EXPECT_LE(o.normal_force_rms_error_n, 1.0);
  EXPECT_LE(o.max_contact_force_n, 30.0);
  EXPECT_GE(o.coverage, coverage_at_least);
  EXPECT_LE(o.duration_s, 180);
  // The RMS is over the contact time: contact is not lost while brushing, so none is left out of it.
  for (const auto& st : o.strokes) EXPECT_LT(st.lost_contact_s, 0.1) << st.name;
  std::printf("rms %.3f N, max %.2f N, coverage %.3f, %.1f s\n", o.normal_force_rms_error_n, o.max_contact_force_n,
              o.coverage, o.duration_s);
}

TEST(Cleaning, BuiltinShoeMeetsTheTargets) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  const RunResult r = run(plan, s, c, {}, "builtin");
  expect_targets(r.outcome, 0.85);
  // The brush ran while it brushed, and is off afterwards.
  EXPECT_FALSE(c.ts->session.command().brush_on);
}

// Leather 2–20 kN/m: no stop and no limit cycle above 1 N peak to peak in the true force.
void leather(double k) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan, [&](CellSettings& cs) { cs.shoe_stiffness_n_per_m = k; });
  const RunResult r = run(plan, s, c, {}, "leather");
  std::printf("leather %.0f N/m: ", k);
  expect_targets(r.outcome, 0.95);
  EXPECT_LT(r.outcome.max_limit_cycle_p2p_n, 1.0);
}

TEST(Cleaning, SoftLeatherIsBrushedWithoutALimitCycle) { leather(2000); }
TEST(Cleaning, StiffLeatherIsBrushedWithoutALimitCycle) { leather(20000); }

TEST(Cleaning, BuiltinShoeIsBrushedAllOverWithinTheTime) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  const RunResult r = run(plan, s, c, {}, "allover");
  EXPECT_TRUE(r.outcome.completed) << r.outcome.reason;
  EXPECT_TRUE(r.outcome.truth);
  EXPECT_GE(r.outcome.coverage, 0.95);
  EXPECT_LE(r.outcome.duration_s, 180);
  for (const auto& st : r.outcome.strokes) EXPECT_TRUE(st.contact_found) << st.name;
  EXPECT_FALSE(c.ts->session.command().brush_on);
}

// A stop `stop_after_s` into the third stroke's brushing (in contact), held, acknowledged, resumed.
void stop_and_resume(double stop_after_s) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  Session& session = c.ts->session;
  ControlLoop& loop = session.loop();
  // The stop: 2 s into the third stroke's brushing; then 1 s held, then the operator's Acknowledge.
  int stroke = -1;
  double stroke_t = 0;
  int stopped_cycles = 0, brush_on_while_stopped = 0;
  bool stop_sent = false, acknowledged = false;
  JointVector held = JointVector::Zero();
  double held_drift = 0;
  CleaningHooks hooks;
  hooks.resume_after_stop = true;
  hooks.fraction = [&](int k, double f, double) {
    if (k != stroke) stroke = k, stroke_t = 0;
    if (f > 0) stroke_t += 0.01;
  };
  hooks.should_abort = [&] {
    if (!stop_sent && stroke == 2 && stroke_t > stop_after_s) {
      loop.request_stop();
      stop_sent = true;
    }
    if (loop.stopped()) {
      if (stopped_cycles == 0) held = session.state().q_rad;
      ++stopped_cycles;
      held_drift = std::max(held_drift, (session.state().q_rad - held).cwiseAbs().maxCoeff());
      if (session.command().brush_on) ++brush_on_while_stopped;
      if (stopped_cycles == 100 && !acknowledged) {
        loop.request_acknowledge();
        acknowledged = true;
      }
    }
    return false;
  };
  const RunResult r = run(plan, s, c, hooks, "resume");
  EXPECT_TRUE(stop_sent);
  EXPECT_GE(stopped_cycles, 100);
  EXPECT_EQ(brush_on_while_stopped, 0);  // off in the cycle of the stop, and while it is latched
  EXPECT_LT(held_drift, 0.002);          // held where the stop caught it
  EXPECT_TRUE(r.outcome.completed) << r.outcome.reason;
  EXPECT_EQ(r.outcome.resumes, 1);
  // Asked to resume, from the stroke the stop interrupted.
  ASSERT_GE(c.ts->asked.size(), 2u);
  EXPECT_EQ(c.ts->asked.back().kind, Question::Kind::ResumeCleaning);
  EXPECT_EQ(c.ts->asked.back().pose, 2);
  EXPECT_TRUE(r.outcome.strokes[2].completed);
}

TEST(Cleaning, AStopEarlyInAStrokeHoldsLatchedWithTheBrushOffAndResumesFromThatStroke) { stop_and_resume(1.0); }
// Late in the stroke, far from its start: the resume leaves the surface first (a joint move from here
// to the stroke's start would sweep the roller through the shoe).
TEST(Cleaning, AStopLateInAStrokeResumesWithoutAFurtherStop) { stop_and_resume(5.5); }

TEST(Cleaning, AResumeAnsweredNoEndsTheRunAndAStopWithoutResumeEndsItToo) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  ControlLoop& loop = c.ts->session.loop();
  int cycles = 0;
  CleaningHooks hooks;  // the command line's: a stop ends the run
  hooks.should_abort = [&] {
    if (++cycles == 600) loop.request_stop();
    return false;
  };
  const RunResult r = run(plan, s, c, hooks, "stop");
  EXPECT_FALSE(r.outcome.completed);
  EXPECT_NE(r.outcome.reason.find("software stop"), std::string::npos) << r.outcome.reason;
  EXPECT_GE(r.outcome.stopped_in, 0);
  EXPECT_TRUE(loop.stopped());  // still latched: only the operator acknowledges
}

TEST(Cleaning, AForceAboveTheLimitStopsLatchedWithItsReason) {
  CleaningSettings s = quick();
  s.force_n = 10;
  s.force_limit_n = 10.5;  // the approach's transient crosses it
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  const RunResult r = run(plan, s, c, {}, "limit");
  EXPECT_FALSE(r.outcome.completed);
  EXPECT_EQ(c.ts->session.loop().supervisor().reason(), StopReason::WrenchLimit) << r.outcome.reason;
  EXPECT_FALSE(c.ts->session.command().brush_on);
  // Afterwards the session's own limit is back.
  EXPECT_DOUBLE_EQ(c.ts->session.loop().force_limit(), SupervisorSettings{}.wrench_force_limit_n);
}

TEST(Cleaning, ARunIsRefusedWhileAStopIsLatchedAndNothingMoves) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  ControlLoop& loop = c.ts->session.loop();
  loop.request_stop();
  c.ts->session.cycle();
  const JointVector before = c.ts->session.state().q_rad;
  const RunResult r = run(plan, s, c, {}, "refused");
  EXPECT_TRUE(r.outcome.refused);
  EXPECT_TRUE(c.ts->asked.empty());
  EXPECT_LT((c.ts->session.state().q_rad - before).norm(), 1e-9);
}

}  // namespace
}  // namespace capek
