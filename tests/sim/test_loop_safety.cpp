// The control loop's stops on the simulated cell, through SimLink as a program drives it: e-stops
// pressed in the cell, the software Stop, a push above the wrench limit and a move into the joint
// limit margin. In every cycle of every run the command is finite, inside the joint limits and
// within v_max·T of the previous one, and the sample's fault column is the supervisor's reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "loop/control_loop.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"

namespace capek {
namespace {

const RobotDescription& robot() {
  return RobotDescription::builtin();
}

JointVector pose(const char* name) {
  return named_pose(name).value();
}

// The cell with the brush tool, the loop with the brush tool file, joined by SimLink; every
// cycle is recorded and checked against the loop's invariants.
class Rig {
 public:
  explicit Rig(ComplianceMode mode = ComplianceMode::Robust, const char* start = "P3") {
    std::string error;
    cell_ = SimulatedCell::create(robot(), CellSettings::builtin(), pose(start), &error);
    EXPECT_TRUE(cell_) << error;
    link_ = std::make_unique<SimLink>(*cell_, false);
    ControllerSettings settings;
    settings.mode = mode;
    settings.period_s = cell_->settings().period_s;
    const ToolDescription* tool = builtin_tool("brush");
    EXPECT_NE(tool, nullptr);
    loop_ = std::make_unique<ControlLoop>(robot(), settings, SupervisorSettings{}, *tool);
  }

  SimulatedCell& cell() { return *cell_; }
  ControlLoop& loop() { return *loop_; }
  const RobotState& state() const { return state_; }
  const RobotCommand& command() const { return command_; }
  double period() const { return cell_->settings().period_s; }

  // One exchange: the cell runs a period with the last command, the loop answers its state.
  void cycle() {
    ASSERT_TRUE(link_->receive(state_));
    command_ = loop_->cycle(state_);
    link_->send(command_);
    check();
    states_.push_back(state_);
    commands_.push_back(command_.q_rad);
  }
  // `seconds` of cycles; `each` runs before every cycle. Stops early when `until` holds.
  void run(double seconds, const std::function<void()>& each = {}, const std::function<bool()>& until = {}) {
    const int n = static_cast<int>(std::lround(seconds / period()));
    for (int k = 0; k < n; ++k) {
      if (each) each();
      cycle();
      if (::testing::Test::HasFatalFailure() || (until && until())) return;
    }
  }
  // Runs until the loop has finished its trajectory (or `timeout_s`); false on the timeout.
  bool run_until_done(double timeout_s) {
    run(timeout_s, {}, [&] { return loop_->trajectory_done(); });
    return loop_->trajectory_done();
  }

  // Cycles recorded so far; the largest joint motion between recorded cycle `from` and the end.
  std::size_t cycles() const { return states_.size(); }
  double motion_since(std::size_t from) const {
    double worst = 0;
    for (std::size_t k = from; k < states_.size(); ++k)
      worst = std::max(worst, (states_[k].q_rad - states_[from].q_rad).cwiseAbs().maxCoeff());
    return worst;
  }
  // Whether every command from recorded cycle `from` on equals the one of cycle `from`.
  bool command_constant_since(std::size_t from) const {
    for (std::size_t k = from; k < commands_.size(); ++k)
      if (commands_[k] != commands_[from]) return false;
    return true;
  }
  const std::vector<RobotState>& states() const { return states_; }
  const std::vector<JointVector>& commands() const { return commands_; }

  // Invariant violations seen in any cycle (the first one described).
  int violations() const { return violations_; }
  const std::string& first_violation() const { return first_violation_; }

 private:
  void check() {
    const JointVector& q = command_.q_rad;
    std::ostringstream why;
    if (!q.allFinite()) why << "non-finite command " << q.transpose();
    for (int i = 0; i < kJoints && why.str().empty(); ++i) {
      const JointSpec& j = robot().joints[i];
      if (q[i] < j.position_min_rad || q[i] > j.position_max_rad)
        why << j.name << " commanded to " << rad_to_deg(q[i]) << " deg, outside its limits";
      else if (!commands_.empty() &&
               std::abs(q[i] - commands_.back()[i]) > j.velocity_max_rad_s * loop_->settings().period_s + 1e-12)
        why << j.name << " command step " << std::abs(q[i] - commands_.back()[i]) << " rad beyond v_max*T";
    }
    if (why.str().empty() && loop_->sample().fault != static_cast<std::uint16_t>(loop_->supervisor().reason()))
      why << "sample fault " << loop_->sample().fault << " is not the supervisor's reason";
    if (!why.str().empty()) {
      if (violations_++ == 0)
        first_violation_ =
            "cycle " + std::to_string(states_.size()) + " (t = " + std::to_string(state_.time_s) + " s): " + why.str();
    }
  }

  std::unique_ptr<SimulatedCell> cell_;
  std::unique_ptr<SimLink> link_;
  std::unique_ptr<ControlLoop> loop_;
  RobotState state_;
  RobotCommand command_;
  std::vector<RobotState> states_;
  std::vector<JointVector> commands_;
  int violations_ = 0;
  std::string first_violation_;
};

#define EXPECT_NO_VIOLATIONS(rig) EXPECT_EQ((rig).violations(), 0) << (rig).first_violation()

// The loop is at rest at P3 before anything happens.
void settle(Rig& rig) {
  rig.run(0.5);
  ASSERT_FALSE(rig.loop().supervisor().stopped()) << rig.loop().supervisor().detail();
}

// After a stop: acknowledge, then a move to `target` completes.
void expect_motion_resumes(Rig& rig, const JointVector& target) {
  rig.loop().request_acknowledge();
  rig.cycle();
  ASSERT_FALSE(rig.loop().supervisor().stopped())
      << code_name(rig.loop().supervisor().reason()) << ": " << rig.loop().last_acknowledge_refusal();
  rig.loop().move_to(target);
  rig.cycle();
  EXPECT_FALSE(rig.loop().trajectory_done());
  EXPECT_TRUE(rig.run_until_done(10));
  // The thesis law closes the last of the gap slowly (K_p = 0.015 … 0.05 per cycle); both modes
  // stay a little off the target, by the compliance's answer to the tool model's error.
  rig.run(rig.loop().settings().mode == ComplianceMode::Thesis ? 3.0 : 0.5);
  EXPECT_FALSE(rig.loop().supervisor().stopped()) << rig.loop().supervisor().detail();
  EXPECT_LT((rig.state().q_rad - target).cwiseAbs().maxCoeff(), 5e-3) << (rig.state().q_rad - target).transpose();
}

// ---------------------------------------------------------------------------------------------
// (a) E-stops pressed in the cell.

struct EStopCase {
  EStopSource source;
  StopReason reason;
};

class LoopEStop : public ::testing::TestWithParam<EStopCase> {};

TEST_P(LoopEStop, StopsWithinOneCycleHoldsAndResumesOnlyAfterReleaseResetAndAcknowledge) {
  const EStopCase c = GetParam();
  Rig rig;
  settle(rig);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());

  // Pressed, and in the same moment a move towards P5 is requested.
  rig.cell().set_estop(c.source, true);
  rig.loop().move_to(pose("P5"));
  rig.cycle();
  const ControlLoop& loop = rig.loop();
  ASSERT_TRUE(loop.supervisor().stopped()) << "not stopped one cycle after the e-stop";
  EXPECT_EQ(loop.supervisor().reason(), c.reason) << code_name(loop.supervisor().reason());
  EXPECT_EQ(loop.sample().fault, static_cast<std::uint16_t>(c.reason));
  EXPECT_TRUE(loop.sample().estop);
  EXPECT_LT((rig.command().q_rad - rig.state().q_rad).cwiseAbs().maxCoeff(), 1e-9)
      << "the command does not hold the measured position";
  const std::size_t at_stop = rig.cycles() - 1;

  // No motion over the next second, though another move is requested in the middle of it.
  rig.run(0.5);
  rig.loop().move_to(pose("P5"));
  rig.run(0.5);
  EXPECT_LT(rig.motion_since(at_stop), 1e-4);
  EXPECT_TRUE(rig.command_constant_since(at_stop));
  EXPECT_EQ(loop.supervisor().reason(), c.reason);

  // Acknowledge is refused while the button is pressed, and names it.
  rig.loop().request_acknowledge();
  rig.cycle();
  EXPECT_TRUE(loop.supervisor().stopped());
  EXPECT_FALSE(loop.last_acknowledge_refusal().empty());
  EXPECT_NE(loop.last_acknowledge_refusal().find(code_name(c.reason)), std::string::npos)
      << loop.last_acknowledge_refusal();

  // Released, but the cabinet not reset: the drives are still off, acknowledge still refused.
  rig.cell().set_estop(c.source, false);
  rig.cycle();
  rig.loop().request_acknowledge();
  rig.cycle();
  EXPECT_TRUE(loop.supervisor().stopped());
  EXPECT_EQ(loop.last_acknowledge_refusal().find(code_name(c.reason)), std::string::npos)
      << loop.last_acknowledge_refusal();
  EXPECT_FALSE(loop.last_acknowledge_refusal().empty());
  EXPECT_LT(rig.motion_since(at_stop), 1e-4);

  // Reset and acknowledge: the move then completes.
  EXPECT_TRUE(rig.cell().reset()) << rig.cell().stop_reason();
  rig.cycle();
  expect_motion_resumes(rig, pose("P5"));
  EXPECT_NO_VIOLATIONS(rig);
}

std::string estop_case_name(const ::testing::TestParamInfo<EStopCase>& info) {
  switch (info.param.source) {
    case EStopSource::SmartPad: return "SmartPad";
    case EStopSource::ExternalA: return "ExternalA";
    case EStopSource::ExternalB: return "ExternalB";
    case EStopSource::Partner: return "Partner";
  }
  return "Unknown";
}

INSTANTIATE_TEST_SUITE_P(Sources, LoopEStop,
                         ::testing::Values(EStopCase{EStopSource::SmartPad, StopReason::EStopSmartPad},
                                           EStopCase{EStopSource::ExternalA, StopReason::EStopExternal},
                                           EStopCase{EStopSource::ExternalB, StopReason::EStopExternal},
                                           EStopCase{EStopSource::Partner, StopReason::EStopPartner}),
                         estop_case_name);

// Pressed in the middle of a move: the command stops where the robot is, the arm brakes.
TEST(LoopSafety, EStopDuringAMoveHoldsWhereTheArmIs) {
  Rig rig;
  settle(rig);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  rig.loop().move_to(pose("P5"));
  rig.run(0.4);
  ASSERT_FALSE(rig.loop().trajectory_done());
  rig.cell().set_estop(EStopSource::ExternalA, true);
  rig.cycle();
  ASSERT_EQ(rig.loop().supervisor().reason(), StopReason::EStopExternal);
  const std::size_t at_stop = rig.cycles() - 1;
  rig.run(1.0);
  // The command settles on the hold within a cycle and stays there; the arm is braked.
  EXPECT_TRUE(rig.command_constant_since(at_stop + 1));
  EXPECT_LT((rig.commands()[at_stop + 1] - rig.states()[at_stop].q_rad).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(rig.motion_since(at_stop + 20), 1e-4);
  EXPECT_GT((rig.state().q_rad - pose("P5")).cwiseAbs().maxCoeff(), 0.1) << "the move went on";
  rig.cell().set_estop(EStopSource::ExternalA, false);
  EXPECT_TRUE(rig.cell().reset());
  rig.cycle();
  expect_motion_resumes(rig, pose("P5"));
  EXPECT_NO_VIOLATIONS(rig);
}

// ---------------------------------------------------------------------------------------------
// (b) The software Stop.

TEST(LoopSafety, SoftwareStopLatchesAndHolds) {
  for (ComplianceMode mode : {ComplianceMode::Robust, ComplianceMode::Thesis}) {
    SCOPED_TRACE(to_string(mode));
    Rig rig(mode);
    settle(rig);
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    rig.loop().move_to(pose("P5"));
    rig.run(0.4);
    ASSERT_FALSE(rig.loop().trajectory_done());
    rig.loop().request_stop();
    rig.cycle();
    const ControlLoop& loop = rig.loop();
    ASSERT_EQ(loop.supervisor().reason(), StopReason::SoftwareStop);
    EXPECT_EQ(loop.sample().fault, static_cast<std::uint16_t>(StopReason::SoftwareStop));
    const std::size_t at_stop = rig.cycles() - 1;
    // Latched for as long as nobody acknowledges, a requested move notwithstanding; the arm
    // comes to rest at the hold (drives on: it brakes within its acceleration limit).
    rig.run(0.5);
    rig.loop().move_to(pose("P3"));
    rig.run(1.0);
    EXPECT_EQ(loop.supervisor().reason(), StopReason::SoftwareStop);
    EXPECT_TRUE(rig.command_constant_since(at_stop + 1));
    EXPECT_LT((rig.state().q_rad - rig.command().q_rad).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(rig.motion_since(rig.cycles() - 100), 1e-4);
    EXPECT_GT((rig.state().q_rad - pose("P5")).cwiseAbs().maxCoeff(), 0.1) << "the move went on";
    EXPECT_TRUE(rig.cell().stop_reason().empty()) << "the cabinet refused a command: " << rig.cell().stop_reason();
    // Nothing persists: acknowledge succeeds and the move completes.
    expect_motion_resumes(rig, pose("P5"));
    EXPECT_NO_VIOLATIONS(rig);
  }
}

// ---------------------------------------------------------------------------------------------
// (c) A push above the wrench limit.

TEST(LoopSafety, PushAboveTheWrenchLimitLatchesWrenchLimit) {
  Rig rig;
  settle(rig);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  Wrench push = Wrench::Zero();
  push[0] = 200;  // N, base x; the limit is 150 N
  rig.cell().set_push(push);
  const std::size_t pushed = rig.cycles();
  rig.run(0.5, {}, [&] { return rig.loop().supervisor().stopped(); });
  const ControlLoop& loop = rig.loop();
  ASSERT_EQ(loop.supervisor().reason(), StopReason::WrenchLimit) << code_name(loop.supervisor().reason());
  EXPECT_EQ(loop.sample().fault, static_cast<std::uint16_t>(StopReason::WrenchLimit));
  const std::size_t at_stop = rig.cycles() - 1;
  std::printf("WrenchLimit %zu cycles after the push: %s\n", at_stop - pushed + 1,
              std::string(loop.supervisor().detail()).c_str());
  EXPECT_LE(at_stop - pushed + 1, 5u);
  // Held while pushed; acknowledge refused while the wrench is above the limit.
  rig.run(0.5);
  EXPECT_TRUE(rig.command_constant_since(at_stop + 1));
  rig.loop().request_acknowledge();
  rig.cycle();
  EXPECT_TRUE(loop.supervisor().stopped());
  EXPECT_NE(loop.last_acknowledge_refusal().find("wrench_limit"), std::string::npos) << loop.last_acknowledge_refusal();
  // Let go: once the wrench has decayed the stop can be acknowledged, and motion resumes.
  rig.cell().set_push(Wrench::Zero());
  rig.run(0.5);
  EXPECT_EQ(loop.supervisor().reason(), StopReason::WrenchLimit);
  expect_motion_resumes(rig, pose("P5"));
  EXPECT_NO_VIOLATIONS(rig);
}

// ---------------------------------------------------------------------------------------------
// (d) The joint limit margin.

void expect_stop_before_the_limit(double target_a4_deg) {
  SCOPED_TRACE("A4 target " + std::to_string(target_a4_deg) + " deg");
  Rig rig;
  settle(rig);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  const JointSpec& a4 = robot().joints[3];
  // Folded at P3 the brush would meet the shoe in front of the robot: turn A1 aside first.
  JointVector aside = pose("P3");
  aside[0] = deg_to_rad(90);
  rig.loop().move_to(aside);
  rig.cycle();
  ASSERT_TRUE(rig.run_until_done(10));
  rig.run(0.3);
  ASSERT_FALSE(rig.loop().supervisor().stopped()) << rig.loop().supervisor().detail();
  JointVector target = aside;
  target[3] = deg_to_rad(target_a4_deg);
  rig.loop().move_to(target);
  rig.run(6, {}, [&] { return rig.loop().supervisor().stopped(); });
  const ControlLoop& loop = rig.loop();
  ASSERT_EQ(loop.supervisor().reason(), StopReason::JointLimitMargin) << code_name(loop.supervisor().reason());
  EXPECT_EQ(loop.sample().fault, static_cast<std::uint16_t>(StopReason::JointLimitMargin));
  EXPECT_NE(loop.supervisor().detail().find("A4"), std::string_view::npos) << loop.supervisor().detail();
  const double at_stop = rig.state().q_rad[3];
  std::printf("stopped with A4 at %.3f deg (limit %.1f deg): %s\n", rad_to_deg(at_stop),
              rad_to_deg(a4.position_min_rad), std::string(loop.supervisor().detail()).c_str());
  EXPECT_GT(at_stop, a4.position_min_rad);
  EXPECT_LT(at_stop - a4.position_min_rad, SupervisorSettings{}.joint_limit_margin_rad);
  rig.run(1.0);
  // Before the limit, and never commanded beyond it, in the whole run.
  for (std::size_t k = 0; k < rig.cycles(); ++k) {
    EXPECT_GE(rig.commands()[k][3], a4.position_min_rad) << "cycle " << k;
    EXPECT_GT(rig.states()[k].q_rad[3], a4.position_min_rad) << "cycle " << k;
  }
  EXPECT_EQ(loop.supervisor().reason(), StopReason::JointLimitMargin);
  // Inside the margin the cause persists, so acknowledge is refused.
  rig.loop().request_acknowledge();
  rig.cycle();
  EXPECT_TRUE(loop.supervisor().stopped());
  EXPECT_NE(loop.last_acknowledge_refusal().find("joint_limit_margin"), std::string::npos)
      << loop.last_acknowledge_refusal();
  // A move while stopped is refused, visibly.
  rig.loop().move_to(aside);
  rig.cycle();
  EXPECT_TRUE(loop.last_move_refused());
  EXPECT_TRUE(loop.supervisor().stopped());
  // The way out: the limit recovery moves A4 out of the margin while the stop stays latched …
  rig.loop().request_limit_recovery();
  rig.cycle();
  EXPECT_TRUE(loop.recovering());
  rig.run(10, {}, [&] { return !rig.loop().recovering(); });
  EXPECT_FALSE(loop.recovering());
  EXPECT_TRUE(loop.supervisor().stopped());
  rig.run(0.3);
  const double out = rig.state().q_rad[3] - a4.position_min_rad;
  std::printf("limit recovery: A4 %.3f deg from its limit\n", rad_to_deg(out));
  EXPECT_GT(out, SupervisorSettings{}.joint_limit_margin_rad);
  EXPECT_NEAR(out, SupervisorSettings{}.joint_limit_margin_rad + deg_to_rad(1), deg_to_rad(0.1));
  // … and only then acknowledge succeeds and motion is accepted again.
  rig.loop().request_acknowledge();
  rig.cycle();
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.last_acknowledge_refusal();
  rig.loop().move_to(aside);
  rig.cycle();
  EXPECT_FALSE(loop.last_move_refused());
  ASSERT_TRUE(rig.run_until_done(10));
  rig.run(0.5);
  EXPECT_NEAR(rad_to_deg(rig.state().q_rad[3]), rad_to_deg(aside[3]), 0.5);  // compliance holds it near, not at
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
  EXPECT_TRUE(rig.cell().stop_reason().empty()) << "the cabinet refused a command: " << rig.cell().stop_reason();
  EXPECT_NO_VIOLATIONS(rig);
}

TEST(LoopSafety, MoveWithinADegreeOfTheJointLimitStopsAtTheMargin) {
  const double limit_deg = rad_to_deg(robot().joints[3].position_min_rad);
  expect_stop_before_the_limit(limit_deg + 0.5);
}

TEST(LoopSafety, MoveBeyondTheJointLimitStopsAtTheMarginAndIsNeverCommandedBeyond) {
  const double limit_deg = rad_to_deg(robot().joints[3].position_min_rad);
  expect_stop_before_the_limit(limit_deg - 5);
}

}  // namespace
}  // namespace capek
