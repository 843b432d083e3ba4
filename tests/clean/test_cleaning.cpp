// Shoe cleaning (issue 14) on the simulated cell: the plan, and closed-loop runs against the issue's
// targets with a coarser, quicker plan than the default (the full plan's figures are in the bench
// and the note).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <filesystem>
#include <fstream>

#include "clean/cleaning_plan.hpp"
#include "clean/cleaning_run.hpp"
#include "clean/shoe_locating.hpp"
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
  return s;
}

// The unpaced cell as a link whose time passes on its own (a robot's, a paced cell's): what an
// activity must keep cycling while it computes, here without waiting for the wall clock.
class RealTimeLink : public RobotLink {
 public:
  explicit RealTimeLink(RobotLink& inner) : inner_(inner) {}
  bool receive(RobotState& state) override { return inner_.receive(state); }
  void send(const RobotCommand& command) override { inner_.send(command); }
  double period_s() const override { return inner_.period_s(); }
  std::string description() const override { return inner_.description(); }
  bool real_time() const override { return true; }

 private:
  RobotLink& inner_;
};

struct Cell {
  CellSettings settings = CellSettings::builtin();
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<SimLink> link;
  std::unique_ptr<RealTimeLink> real_time;
  std::unique_ptr<TestSession> ts;
  Cell(const CleaningPlan& plan, const std::function<void(CellSettings&)>& adjust = {}, bool as_real_time = false) {
    settings.tool = ToolMount::Brush;
    settings.shoe_pose = builtin_shoe().pose;
    settings.shoe_parts = builtin_shoe().primitives;
    if (adjust) adjust(settings);
    std::string error;
    cell = SimulatedCell::create(RobotDescription::builtin(), settings, plan.entry, &error);
    EXPECT_TRUE(cell) << error;
    link = std::make_unique<SimLink>(*cell, false);
    if (as_real_time) real_time = std::make_unique<RealTimeLink>(*link);
    ts = std::make_unique<TestSession>(as_real_time ? static_cast<RobotLink&>(*real_time) : *link, cell.get(),
                                       ControllerSettings{}, ToolDescription::builtin());
  }
};

CleaningPlan plan_for(const CleaningSettings& s, const Pose& pose = builtin_shoe().pose) {
  Phrase why;
  const auto plan = plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, pose, *ToolDescription::builtin().roller,
                                  s, 0.01, &why);
  EXPECT_TRUE(plan) << to_string(why);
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

TEST(ShoeLocating, TouchesOfAShiftedTurnedShoeGiveItsPoseBackAndAForeignShapeIsRefused) {
  const ShoeDescription shoe = builtin_shoe();
  const RollerGeometry roller;
  Phrase why;
  const auto plan = plan_cleaning(RobotDescription::builtin(), shoe.mesh, shoe.pose, roller, CleaningSettings{}, 0.01, &why);
  ASSERT_TRUE(plan) << to_string(why);
  ASSERT_EQ(plan->probes.size(), 6u);
  const SurfaceSamples surface(shoe.mesh);
  // Each touch as the roller would really make it on the displaced shoe: from its start along the
  // normal, until its capsule meets the surface.
  auto touches_at = [&](const Pose& actual, const SurfaceSamples& s) {
    std::vector<ProbeTouch> t;
    for (const Stroke& p : plan->probes) {
      const KinematicState k = forward_kinematics(RobotDescription::builtin(), p.approach->front());
      ProbeTouch pt;
      pt.start_centre = k.F + k.flange.linear() * roller.centre_m;
      pt.axis = k.flange.linear() * roller.axis();
      pt.normal = p.normals.front();
      pt.travel_m = touch_travel(s, actual, pt, roller.radius_m, roller.length_m / 2, 0.2);
      EXPECT_LT(pt.travel_m, 0.1) << p.name;
      t.push_back(pt);
    }
    return t;
  };
  // At the expected pose every touch travels the standoff.
  for (const ProbeTouch& t : touches_at(shoe.pose, surface)) EXPECT_NEAR(t.travel_m, CleaningSettings{}.standoff_m, 0.002);
  for (const auto& [shift, yaw_deg] : {std::pair{Eigen::Vector3d(0.03, -0.03, 0.03), 5.0},
                                       std::pair{Eigen::Vector3d(-0.03, 0.03, -0.03), -5.0},
                                       std::pair{Eigen::Vector3d(0.0, 0.0, 0.0), 0.0}}) {
    const Pose actual = displaced_pose(shoe.pose, shift, deg_to_rad(yaw_deg));
    const ShoeFix fix = locate_shoe(surface, shoe.pose, touches_at(actual, surface), roller);
    ASSERT_TRUE(fix.ok) << to_string(fix.why);
    EXPECT_LT((fix.shift_m - shift).norm(), 0.001) << fix.shift_m.transpose();
    EXPECT_NEAR(rad_to_deg(fix.yaw_rad), yaw_deg, 0.3);
    EXPECT_LT(fix.rms_residual_m, 0.0005);
  }
  // Fewer than four touches fix nothing.
  auto three = touches_at(shoe.pose, surface);
  three.resize(3);
  EXPECT_FALSE(locate_shoe(surface, shoe.pose, three, roller).ok);
  // A shoe 2 cm wider than described: no pose explains the touches on both sides.
  auto wide = touches_at(shoe.pose, surface);
  for (ProbeTouch& t : wide)
    if (std::abs(t.normal.x()) > 0.9) t.travel_m -= 0.02;
  const ShoeFix foreign = locate_shoe(surface, shoe.pose, wide, roller);
  EXPECT_FALSE(foreign.ok);
  EXPECT_NE(to_string(foreign.why).find("not the one described"), std::string::npos) << to_string(foreign.why);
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
  Phrase why;
  CleaningSettings s;
  // The touches come first: the first one out of reach is named …
  EXPECT_FALSE(plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, far, *ToolDescription::builtin().roller, s,
                             0.01, &why));
  EXPECT_NE(to_string(why).find("touch '"), std::string::npos) << to_string(why);
  // … and without them, the first stroke.
  s.locate_shoe = false;
  EXPECT_FALSE(plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, far, *ToolDescription::builtin().roller, s,
                             0.01, &why));
  EXPECT_NE(to_string(why).find("stroke '"), std::string::npos) << to_string(why);
}

TEST(CleaningPlan, BadSettingsAreRefusedByName) {
  CleaningSettings s;
  s.force_n = 50;
  Phrase why;
  EXPECT_FALSE(plan_cleaning(RobotDescription::builtin(), builtin_shoe().mesh, builtin_shoe().pose,
                             *ToolDescription::builtin().roller, s, 0.01, &why));
  EXPECT_NE(to_string(why).find("force_n"), std::string::npos) << to_string(why);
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

// Where the shoe really is: 3 cm off in x, y and z and turned 5°, two opposite corners of the
// issue's box. The touches find it, the strokes are planned there, and it is brushed as well.
void displaced(const Eigen::Vector3d& shift, double yaw_deg) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan, [&](CellSettings& cs) {
    cs.shoe_shift_m = shift;
    cs.shoe_shift_yaw_rad = deg_to_rad(yaw_deg);
  });
  std::optional<ShoeFix> found;
  CleaningHooks hooks;
  hooks.replanned = [&](const CleaningPlan& p, const ShoeFix& fix) {
    found = fix;
    EXPECT_TRUE(p.located);
    EXPECT_EQ(p.strokes.size(), plan.strokes.size());
  };
  const RunResult r = run(plan, s, c, hooks, "displaced");
  ASSERT_TRUE(found) << r.outcome.reason;
  EXPECT_LT((found->shift_m - shift).norm(), 0.003) << found->shift_m.transpose();
  EXPECT_NEAR(rad_to_deg(found->yaw_rad), yaw_deg, 1.0);
  std::printf("shifted %+.0f %+.0f %+.0f mm %+.0f°: ", 1000 * shift.x(), 1000 * shift.y(), 1000 * shift.z(), yaw_deg);
  expect_targets(r.outcome, 0.95);
  EXPECT_TRUE(r.outcome.summary["located"]["found"].get<bool>());
}

TEST(Cleaning, AShoeDisplacedUpAwayAndTurnedIsFoundAndBrushed) { displaced({0.03, -0.03, 0.03}, -5); }
TEST(Cleaning, AShoeDisplacedDownNearerAndTurnedIsFoundAndBrushed) { displaced({-0.03, 0.03, -0.03}, 5); }

// The fit and the plan where the shoe was found take a second or two: on a robot (a link whose time
// passes on its own) the loop keeps cycling meanwhile, holding the arm where the last touch left it.
TEST(Cleaning, WhileTheShoeIsPlannedAgainTheLoopKeepsCyclingAndHolds) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan, {}, true);
  bool waiting = false;
  int cycles_waiting = 0;
  JointVector at = JointVector::Zero();
  double drift = 0;
  CleaningHooks hooks;
  hooks.touching = [&](int touch, int) {
    waiting = touch < 0;
    at = c.ts->session.state().q_rad;
  };
  hooks.replanned = [&](const CleaningPlan&, const ShoeFix&) { waiting = false; };
  hooks.should_abort = [&] {
    if (waiting) {
      ++cycles_waiting;
      drift = std::max(drift, (c.ts->session.state().q_rad - at).cwiseAbs().maxCoeff());
    }
    return false;
  };
  const RunResult r = run(plan, s, c, hooks, "replan-cycling");
  EXPECT_TRUE(r.outcome.completed) << r.outcome.reason;
  EXPECT_GT(cycles_waiting, 10);  // none before: the loop stood still for the whole computation
  // Held: it moves no further than the arm settles after the last touch's retreat (2.3 mrad
  // measured; a move to the first stroke would be tenths of a radian).
  EXPECT_LT(drift, 0.005);
  std::printf("%d cycles while planning again, %.2g rad of drift\n", cycles_waiting, drift);
}

TEST(Cleaning, AShoeNotAsDescribedIsRefusedAfterTheTouchesBeforeAnyStroke) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  // The cell's shoe 2 cm wider across its quarters and heel than the description.
  Cell c(plan, [&](CellSettings& cs) {
    for (ShoePrimitive& p : cs.shoe_parts)
      if (p.region == ShoeRegion::Quarters || p.region == ShoeRegion::Heel) p.half_size_m.y() += 0.01;
  });
  bool replanned = false;
  CleaningHooks hooks;
  hooks.replanned = [&](const CleaningPlan&, const ShoeFix&) { replanned = true; };
  const RunResult r = run(plan, s, c, hooks, "foreign");
  EXPECT_FALSE(r.outcome.completed);
  EXPECT_FALSE(replanned);
  EXPECT_NE(r.outcome.reason.find("not the one described"), std::string::npos) << r.outcome.reason;
  for (const auto& st : r.outcome.strokes) EXPECT_FALSE(st.contact_found) << st.name;  // no stroke began
  EXPECT_FALSE(c.ts->session.loop().stopped());  // refused, not a stop: nothing to acknowledge
}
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

// A stop at `fraction` of stroke `k`'s brushing (in contact), held, acknowledged, resumed.
void stop_and_resume(int k, double fraction) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  Session& session = c.ts->session;
  ControlLoop& loop = session.loop();
  // The stop; then 1 s held, then the operator's Acknowledge.
  int stroke = -1;
  double stroke_f = 0;
  int stopped_cycles = 0, brush_on_while_stopped = 0;
  bool stop_sent = false, acknowledged = false;
  JointVector held = JointVector::Zero();
  double held_drift = 0;
  CleaningHooks hooks;
  hooks.resume_after_stop = true;
  hooks.fraction = [&](int at, double f, double) { stroke = at, stroke_f = f; };
  hooks.should_abort = [&] {
    if (!stop_sent && stroke == k && stroke_f > fraction) {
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
  EXPECT_EQ(c.ts->asked.back().pose, k);
  EXPECT_TRUE(r.outcome.strokes[k].completed);
}

TEST(Cleaning, AStopEarlyInAStrokeHoldsLatchedWithTheBrushOffAndResumesFromThatStroke) { stop_and_resume(2, 0.15); }
// Late in the stroke, far from its start: the resume leaves the surface first (a joint move from here
// to the stroke's start would sweep the roller through the shoe) …
TEST(Cleaning, AStopLateInAStrokeResumesWithoutAFurtherStop) { stop_and_resume(2, 0.85); }
// … and rises above the shoe before it goes over the start: low on the shoe's side at the end of an
// arch's second half, the start lies beyond the top (the console's resume test met 50 N there).
TEST(Cleaning, AStopLowOnTheShoesSideResumesOverTheTop) { stop_and_resume(1, 0.8); }

TEST(Cleaning, AStopWhileLocatingTheShoeResumesFromThatTouch) {
  const CleaningSettings s = quick();
  const CleaningPlan plan = plan_for(s);
  Cell c(plan);
  ControlLoop& loop = c.ts->session.loop();
  bool in_second_touch = false, stop_sent = false;
  int cycles = 0, stopped_cycles = 0;
  CleaningHooks hooks;
  hooks.resume_after_stop = true;
  hooks.progress = [&](const std::string& what) { in_second_touch = what.find("locating the shoe, 2/") != std::string::npos; };
  hooks.should_abort = [&] {
    if (in_second_touch && !stop_sent && ++cycles == 250) {  // 2.5 s in: seeking, or on the way back
      loop.request_stop();
      stop_sent = true;
    }
    if (loop.stopped() && ++stopped_cycles == 50) loop.request_acknowledge();
    return false;
  };
  const RunResult r = run(plan, s, c, hooks, "touch-stop");
  EXPECT_TRUE(stop_sent);
  EXPECT_TRUE(r.outcome.completed) << r.outcome.reason;
  EXPECT_EQ(r.outcome.resumes, 1);
  ASSERT_GE(c.ts->asked.size(), 2u);
  EXPECT_EQ(c.ts->asked.back().kind, Question::Kind::ResumeCleaning);
  EXPECT_NE(c.ts->asked.back().text.find("touch 2"), std::string::npos) << c.ts->asked.back().text;
  EXPECT_TRUE(r.outcome.fix.ok) << to_string(r.outcome.fix.why);
  EXPECT_EQ(r.outcome.touches_found, 6);
}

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
