// The safety supervisor against hand-built states and commands: every stop reason, the latch,
// acknowledge, the check order, the v_max·T step boundary, and a random property test that
// check_command never lets an unsafe command through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "allocation_counter.hpp"
#include "link/robot_state.hpp"
#include "model/robot_description.hpp"
#include "random_joints.hpp"
#include "safety/supervisor.hpp"

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kSeed = 20240611;
constexpr double kPeriod = 0.01;

const RobotDescription& robot() {
  return RobotDescription::builtin();
}

// A healthy cell mid-run: commanding, all drives on, no e-stop, joints well inside their limits.
RobotState nominal(double time_s = 1.0) {
  RobotState s;
  s.time_s = time_s;
  s.cycle = 100;
  s.q_rad << 0.1, 0.5, -0.2, -1.2, 0.3, 0.8, -0.4;
  s.q_commanded_rad = s.q_rad;
  s.tau_measured_nm << 0.5, -20, 1, 15, 0.2, 1, 0.1;
  s.tau_commanded_nm = s.tau_measured_nm;
  s.session = SessionState::CommandingActive;
  s.quality = ConnectionQuality::Excellent;
  s.safety = SafetyState::Normal;
  s.drives.fill(DriveState::Active);
  return s;
}

const Wrench kZeroWrench = Wrench::Zero();

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

// One way to cause each reason, and what ends the cause.
struct Case {
  StopReason reason;
  std::function<void(Supervisor&)> cause;
  // Acknowledge while the cause is still there; empty when the cause does not persist.
  std::function<bool(Supervisor&, std::string*)> acknowledge_while_present;
  // Ends a cause that lives in the supervisor's own bookkeeping (link, last wrench).
  std::function<void(Supervisor&)> remove = [](Supervisor&) {};
};

// A state with one thing wrong, as a Case whose cause persists in the state.
Case state_case(StopReason reason, std::function<void(RobotState&)> spoil) {
  RobotState bad = nominal();
  spoil(bad);
  return {reason, [bad](Supervisor& s) { s.check_state(bad, kZeroWrench); },
          [bad](Supervisor& s, std::string* why) { return s.acknowledge(bad, why); }};
}

std::vector<Case> all_cases() {
  const double margin = SupervisorSettings{}.joint_limit_margin_rad;
  const double q4_max = robot().joints[3].position_max_rad;
  Wrench push = Wrench::Zero();
  push[2] = -200;  // beyond 150 N
  auto receive_clean = [](Supervisor& s) { s.check_state(nominal(2.0), kZeroWrench); };
  auto ack_nominal = [](Supervisor& s, std::string* why) { return s.acknowledge(nominal(), why); };

  std::vector<Case> cases;
  cases.push_back({StopReason::SoftwareStop, [](Supervisor& s) { s.software_stop(); }, nullptr});
  cases.push_back(state_case(StopReason::EStopSmartPad, [](RobotState& s) { s.estop.smartpad = true; }));
  cases.push_back(state_case(StopReason::EStopExternal, [](RobotState& s) { s.estop.external_channel_a = true; }));
  cases.push_back(state_case(StopReason::EStopPartner, [](RobotState& s) { s.estop.partner = true; }));
  cases.push_back(state_case(StopReason::RobotSafetyStop, [](RobotState& s) { s.safety = SafetyState::StopLevel1; }));
  cases.push_back(state_case(StopReason::DrivesOff, [](RobotState& s) { s.drives[3] = DriveState::Off; }));
  cases.push_back(state_case(StopReason::NonFiniteState, [](RobotState& s) { s.tau_ext_nm[2] = kNaN; }));
  cases.push_back({StopReason::NonFiniteCommand,
                   [](Supervisor& s) {
                     JointVector c = nominal().q_rad;
                     c[1] = kNaN;
                     s.check_command(c, nominal().q_rad, kPeriod);
                   },
                   nullptr});
  cases.push_back({StopReason::CommandStepTooLarge,
                   [](Supervisor& s) {
                     JointVector c = nominal().q_rad;
                     c[0] += 0.5;
                     s.check_command(c, nominal().q_rad, kPeriod);
                   },
                   nullptr});
  cases.push_back(state_case(StopReason::JointLimitMargin,
                             [=](RobotState& s) { s.q_rad[3] = s.q_commanded_rad[3] = q4_max - margin / 2; }));
  cases.push_back(
      {StopReason::WrenchLimit, [push](Supervisor& s) { s.check_state(nominal(), push); }, ack_nominal, receive_clean});
  cases.push_back(
      state_case(StopReason::ConnectionQuality, [](RobotState& s) { s.quality = ConnectionQuality::Fair; }));
  cases.push_back({StopReason::LinkLost, [](Supervisor& s) { s.link_lost(); }, ack_nominal, receive_clean});
  return cases;
}

// --- names and codes -------------------------------------------------------------------------

TEST(StopReasonNames, EveryCodeHasAUniqueNameAndASentence) {
  std::set<std::string> names;
  for (int i = 0; i < kStopReasonCount; ++i) {
    const auto r = static_cast<StopReason>(i);
    const std::string name = code_name(r), sentence = describe(r);
    EXPECT_NE(name, "unknown") << i;
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_FALSE(sentence.empty()) << name;
    EXPECT_EQ(sentence.back(), '.') << name;
  }
  EXPECT_STREQ(code_name(StopReason::EStopExternal), "estop_external");
  EXPECT_STREQ(code_name(StopReason::None), "none");
  EXPECT_STREQ(code_name(static_cast<StopReason>(999)), "unknown");
}

TEST(StopReasonNames, FaultCodeTableListsEveryCode) {
  const auto table = fault_code_table();
  ASSERT_EQ(table.size(), static_cast<std::size_t>(kStopReasonCount));
  for (int i = 0; i < kStopReasonCount; ++i) {
    ASSERT_TRUE(table.count(static_cast<std::uint16_t>(i))) << i;
    EXPECT_EQ(table.at(static_cast<std::uint16_t>(i)).rfind(code_name(static_cast<StopReason>(i)), 0), 0u);
  }
  EXPECT_EQ(table.at(14), std::string("link_lost: ") + describe(StopReason::LinkLost));
}

// --- settings ----------------------------------------------------------------------------------

TEST(SupervisorSettings, DefaultsValidate) {
  EXPECT_FALSE(SupervisorSettings{}.validate().has_value());
  SupervisorSettings zero_margin;
  zero_margin.joint_limit_margin_rad = 0;
  EXPECT_FALSE(zero_margin.validate().has_value());
}

TEST(SupervisorSettings, BadValuesAreNamed) {
  struct Bad {
    std::function<void(SupervisorSettings&)> spoil;
    const char* key;
  };
  const std::vector<Bad> bad = {
      {[](auto& s) { s.joint_limit_margin_rad = -0.01; }, "joint_limit_margin_rad"},
      {[](auto& s) { s.joint_limit_margin_rad = kNaN; }, "joint_limit_margin_rad"},
      {[](auto& s) { s.joint_limit_margin_rad = kInf; }, "joint_limit_margin_rad"},
      {[](auto& s) { s.wrench_force_limit_n = 0; }, "wrench_force_limit_n"},
      {[](auto& s) { s.wrench_force_limit_n = kNaN; }, "wrench_force_limit_n"},
      {[](auto& s) { s.wrench_torque_limit_nm = -1; }, "wrench_torque_limit_nm"},
      {[](auto& s) { s.wrench_torque_limit_nm = kInf; }, "wrench_torque_limit_nm"},
  };
  for (const Bad& b : bad) {
    SupervisorSettings s;
    b.spoil(s);
    const auto error = s.validate();
    ASSERT_TRUE(error.has_value()) << b.key;
    EXPECT_TRUE(contains(*error, b.key)) << *error;
    EXPECT_THROW(Supervisor(robot(), s), std::invalid_argument) << b.key;
  }
}

TEST(SupervisorSettings, MarginWiderThanAJointRangeIsRefused) {
  SupervisorSettings s;
  s.joint_limit_margin_rad = deg_to_rad(120);  // A2's range is ±120°: nothing would be left
  EXPECT_FALSE(s.validate().has_value());
  EXPECT_THROW(Supervisor(robot(), s), std::invalid_argument);
}

// --- every reason ------------------------------------------------------------------------------

TEST(Supervisor, NominalStateAndCommandAllowMotion) {
  Supervisor sup(robot(), {});
  EXPECT_FALSE(sup.stopped());
  EXPECT_EQ(sup.reason(), StopReason::None);
  EXPECT_TRUE(sup.detail().empty());
  EXPECT_TRUE(std::isnan(sup.stopped_at_s()));
  for (int k = 0; k < 100; ++k) {
    EXPECT_TRUE(sup.check_state(nominal(k * kPeriod), kZeroWrench));
    EXPECT_TRUE(sup.check_command(nominal().q_rad, nominal().q_rad, kPeriod));
  }
  EXPECT_FALSE(sup.stopped());
}

TEST(Supervisor, EveryReasonLatchesWithADetail) {
  std::set<StopReason> covered;
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(code_name(c.reason));
    Supervisor sup(robot(), {});
    c.cause(sup);
    covered.insert(c.reason);
    EXPECT_TRUE(sup.stopped());
    EXPECT_EQ(sup.reason(), c.reason);
    EXPECT_FALSE(sup.detail().empty());
    EXPECT_EQ(sup.further_causes(), 0u);
    // Latched: a clean state and a clean command do not let motion resume.
    EXPECT_FALSE(sup.check_state(nominal(), kZeroWrench));
    EXPECT_FALSE(sup.check_command(nominal().q_rad, nominal().q_rad, kPeriod));
    EXPECT_EQ(sup.reason(), c.reason);
  }
  // All but None and the retired LinkSilent, which nothing latches (a silent link is LinkLost).
  EXPECT_EQ(covered.size(), static_cast<std::size_t>(kStopReasonCount - 2));
  EXPECT_EQ(covered.count(StopReason::LinkSilent), 0u);
}

TEST(Supervisor, DetailsNameTheJointOrValue) {
  {
    Supervisor sup(robot(), {});
    RobotState s = nominal();
    s.drives[4] = DriveState::Transitioning;
    sup.check_state(s, kZeroWrench);
    EXPECT_TRUE(contains(sup.detail(), "A5")) << sup.detail();
    EXPECT_TRUE(contains(sup.detail(), "TRANSITIONING")) << sup.detail();
  }
  {
    Supervisor sup(robot(), {});
    RobotState s = nominal();
    s.q_rad[6] = kInf;
    sup.check_state(s, kZeroWrench);
    EXPECT_TRUE(contains(sup.detail(), "q_rad A7 = inf")) << sup.detail();
  }
  {
    Supervisor sup(robot(), {});
    RobotState s = nominal();
    s.estop.external_channel_b = true;
    sup.check_state(s, kZeroWrench);
    EXPECT_TRUE(contains(sup.detail(), "channel B only")) << sup.detail();
  }
  {
    Supervisor sup(robot(), {});
    RobotState s = nominal();
    s.safety = SafetyState::StopLevel2;
    sup.check_state(s, kZeroWrench);
    EXPECT_TRUE(contains(sup.detail(), "SAFETY_STOP_LEVEL_2")) << sup.detail();
  }
}

TEST(Supervisor, StoppedAtIsTheTimeOfTheLastStateSeen) {
  Supervisor sup(robot(), {});
  sup.check_state(nominal(5.0), kZeroWrench);
  sup.check_state(nominal(5.01), kZeroWrench);
  sup.software_stop();
  EXPECT_DOUBLE_EQ(sup.stopped_at_s(), 5.01);
  sup.check_state(nominal(6.0), kZeroWrench);
  EXPECT_DOUBLE_EQ(sup.stopped_at_s(), 5.01);  // the latch keeps its time
  RobotState e = nominal(7.0);
  e.estop.smartpad = true;
  Supervisor sup2(robot(), {});
  sup2.check_state(e, kZeroWrench);
  EXPECT_DOUBLE_EQ(sup2.stopped_at_s(), 7.0);
  ASSERT_TRUE(sup.acknowledge(nominal(8.0)));
  EXPECT_TRUE(std::isnan(sup.stopped_at_s()));
}

// --- latch ---------------------------------------------------------------------------------------

TEST(Supervisor, FirstReasonIsLatchedAndLaterCausesAreOnlyNoted) {
  Supervisor sup(robot(), {});
  RobotState e = nominal(3.0);
  e.estop.external_channel_a = true;
  EXPECT_FALSE(sup.check_state(e, kZeroWrench));
  const std::string first_detail(sup.detail());

  RobotState nan_state = nominal(3.01);
  nan_state.tau_measured_nm[0] = kNaN;
  EXPECT_FALSE(sup.check_state(nan_state, kZeroWrench));
  sup.software_stop();
  JointVector c = nominal().q_rad;
  c[2] = kNaN;
  EXPECT_FALSE(sup.check_command(c, nominal().q_rad, kPeriod));
  sup.link_lost();

  EXPECT_EQ(sup.reason(), StopReason::EStopExternal);
  EXPECT_EQ(std::string(sup.detail()), first_detail);
  EXPECT_DOUBLE_EQ(sup.stopped_at_s(), 3.0);
  const std::uint32_t expected = Supervisor::bit(StopReason::NonFiniteState) |
                                 Supervisor::bit(StopReason::SoftwareStop) |
                                 Supervisor::bit(StopReason::NonFiniteCommand) | Supervisor::bit(StopReason::LinkLost);
  EXPECT_EQ(sup.further_causes(), expected);

  // The same cause again is not a further cause.
  sup.check_state(e, kZeroWrench);
  EXPECT_EQ(sup.further_causes() & Supervisor::bit(StopReason::EStopExternal), 0u);
}

TEST(Supervisor, SoftwareStopFirstThenEStopKeepsSoftwareStop) {
  Supervisor sup(robot(), {});
  sup.software_stop();
  RobotState e = nominal();
  e.estop.smartpad = true;
  sup.check_state(e, kZeroWrench);
  EXPECT_EQ(sup.reason(), StopReason::SoftwareStop);
  EXPECT_NE(sup.further_causes() & Supervisor::bit(StopReason::EStopSmartPad), 0u);
}

// --- acknowledge --------------------------------------------------------------------------------

TEST(Supervisor, AcknowledgeRefusedWhileTheCausePersistsAndAcceptedAfter) {
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(code_name(c.reason));
    Supervisor sup(robot(), {});
    c.cause(sup);
    ASSERT_TRUE(sup.stopped());
    if (c.acknowledge_while_present) {
      std::string why;
      EXPECT_FALSE(c.acknowledge_while_present(sup, &why));
      EXPECT_TRUE(contains(why, code_name(c.reason))) << why;
      EXPECT_TRUE(sup.stopped());
      EXPECT_EQ(sup.reason(), c.reason);
    }
    c.remove(sup);
    std::string why = "stale";
    EXPECT_TRUE(sup.acknowledge(nominal(), &why)) << why;
    EXPECT_TRUE(why.empty());
    EXPECT_FALSE(sup.stopped());
    EXPECT_EQ(sup.reason(), StopReason::None);
    EXPECT_TRUE(sup.detail().empty());
    EXPECT_EQ(sup.further_causes(), 0u);
    EXPECT_TRUE(sup.check_state(nominal(), kZeroWrench));
    EXPECT_TRUE(sup.check_command(nominal().q_rad, nominal().q_rad, kPeriod));
  }
}

TEST(Supervisor, AcknowledgeChecksEveryConditionNotOnlyTheLatchedOne) {
  Supervisor sup(robot(), {});
  sup.software_stop();
  std::string why;

  RobotState e = nominal();
  e.estop.partner = true;
  EXPECT_FALSE(sup.acknowledge(e, &why));
  EXPECT_TRUE(contains(why, "estop_partner")) << why;

  RobotState near_limit = nominal();
  near_limit.q_rad[0] = robot().joints[0].position_min_rad + deg_to_rad(1);
  EXPECT_FALSE(sup.acknowledge(near_limit, &why));
  EXPECT_TRUE(contains(why, "joint_limit_margin")) << why;
  EXPECT_TRUE(contains(why, "A1")) << why;

  RobotState fair = nominal();
  fair.quality = ConnectionQuality::Fair;
  EXPECT_FALSE(sup.acknowledge(fair, &why));
  EXPECT_TRUE(contains(why, "connection_quality")) << why;

  // Several at once: every one, in check order (issue 16: not the first and a count).
  RobotState many = nominal();
  many.estop.smartpad = true;
  many.drives.fill(DriveState::Off);
  many.safety = SafetyState::StopLevel0;
  EXPECT_FALSE(sup.acknowledge(many, &why));
  EXPECT_EQ(why, "estop_smartpad: smartPAD emergency stop active; "
                 "robot_safety_stop: robot controller reports SAFETY_STOP_LEVEL_0; drives_off: drive of A1 is OFF");

  EXPECT_EQ(sup.reason(), StopReason::SoftwareStop);
  EXPECT_TRUE(sup.acknowledge(nominal(), &why)) << why;
  EXPECT_FALSE(sup.stopped());
}

TEST(Supervisor, AcknowledgeWithoutAStopChangesNothing) {
  Supervisor sup(robot(), {});
  RobotState e = nominal();
  e.estop.smartpad = true;
  EXPECT_TRUE(sup.acknowledge(e));  // nothing latched; the next check_state sees the e-stop
  EXPECT_FALSE(sup.stopped());
  EXPECT_FALSE(sup.check_state(e, kZeroWrench));
  EXPECT_EQ(sup.reason(), StopReason::EStopSmartPad);
}

TEST(Supervisor, WrenchAcknowledgeUsesTheLastWrenchSeen) {
  Supervisor sup(robot(), {});
  Wrench w = Wrench::Zero();
  w[0] = 180;
  sup.check_state(nominal(), w);
  ASSERT_EQ(sup.reason(), StopReason::WrenchLimit);
  sup.check_state(nominal(), w);  // still pushing
  std::string why;
  EXPECT_FALSE(sup.acknowledge(nominal(), &why));
  EXPECT_TRUE(contains(why, "wrench_limit")) << why;
  w[0] = 20;
  sup.check_state(nominal(), w);
  EXPECT_TRUE(sup.acknowledge(nominal(), &why)) << why;
}

// --- check order --------------------------------------------------------------------------------

TEST(Supervisor, EStopIsPreferredToTheDrivesAndSafetyStateItCauses) {
  Supervisor sup(robot(), {});
  RobotState s = nominal();
  s.estop.external_channel_a = s.estop.external_channel_b = true;
  s.safety = SafetyState::StopLevel0;
  s.drives.fill(DriveState::Off);
  EXPECT_FALSE(sup.check_state(s, kZeroWrench));
  EXPECT_EQ(sup.reason(), StopReason::EStopExternal);
  EXPECT_TRUE(contains(sup.detail(), "channels A and B")) << sup.detail();
  EXPECT_EQ(sup.further_causes(),
            Supervisor::bit(StopReason::RobotSafetyStop) | Supervisor::bit(StopReason::DrivesOff));
}

TEST(Supervisor, CheckOrderWithinOneCycle) {
  struct Step {
    StopReason expected;
    std::function<void(RobotState&)> add;
  };
  // Each step adds a lower-priority fault to a state that has all the ones before it removed,
  // so the check order is: the reason the step expects wins over everything after it.
  const std::vector<StopReason> order = {
      StopReason::EStopSmartPad,    StopReason::EStopExternal, StopReason::EStopPartner,
      StopReason::RobotSafetyStop,  StopReason::DrivesOff,     StopReason::NonFiniteState,
      StopReason::JointLimitMargin, StopReason::WrenchLimit,   StopReason::ConnectionQuality};
  auto spoil = [](RobotState& s, Wrench& w, StopReason r) {
    switch (r) {
      case StopReason::EStopSmartPad: s.estop.smartpad = true; break;
      case StopReason::EStopExternal: s.estop.external_channel_b = true; break;
      case StopReason::EStopPartner: s.estop.partner = true; break;
      case StopReason::RobotSafetyStop: s.safety = SafetyState::StopLevel1; break;
      case StopReason::DrivesOff: s.drives[6] = DriveState::Off; break;
      case StopReason::NonFiniteState: s.tau_commanded_nm[5] = -kInf; break;
      case StopReason::JointLimitMargin: s.q_rad[1] = robot().joints[1].position_max_rad - 0.001; break;
      case StopReason::WrenchLimit: w[5] = 25; break;
      case StopReason::ConnectionQuality: s.quality = ConnectionQuality::Poor; break;
      default: break;
    }
  };
  for (std::size_t first = 0; first < order.size(); ++first) {
    SCOPED_TRACE(code_name(order[first]));
    RobotState s = nominal();
    Wrench w = Wrench::Zero();
    std::uint32_t rest = 0;
    for (std::size_t k = first; k < order.size(); ++k) {
      spoil(s, w, order[k]);
      if (k > first) rest |= Supervisor::bit(order[k]);
    }
    Supervisor sup(robot(), {});
    sup.check_state(s, w);
    EXPECT_EQ(sup.reason(), order[first]);
    EXPECT_EQ(sup.further_causes(), rest);
  }
}

TEST(Supervisor, PriorityHoldsOnlyWithinACycleTheFirstCycleWins) {
  // Drives seen off one cycle before the e-stop: the drives were first, and stay the reason.
  Supervisor sup(robot(), {});
  RobotState s = nominal();
  s.drives[0] = DriveState::Off;
  sup.check_state(s, kZeroWrench);
  s.estop.smartpad = true;
  sup.check_state(s, kZeroWrench);
  EXPECT_EQ(sup.reason(), StopReason::DrivesOff);
  EXPECT_NE(sup.further_causes() & Supervisor::bit(StopReason::EStopSmartPad), 0u);
}

// --- commands ------------------------------------------------------------------------------------

TEST(SupervisorCommand, StepExactlyAtVmaxTIsAcceptedAndJustAboveRefused) {
  const JointVector vmax = robot().velocity_max();
  std::mt19937_64 rng(kSeed);
  for (double period : {0.01, 0.005, 0.001}) {
    for (int k = 0; k < kJoints; ++k) {
      for (double sign : {1.0, -1.0}) {
        SCOPED_TRACE(::testing::Message() << "period " << period << " joint " << k << " sign " << sign);
        // From zero the step is exactly v_max·T; from a random start it is v_max·T up to rounding.
        for (const JointVector& prev : {JointVector::Zero().eval(), nominal().q_rad}) {
          JointVector at = prev, above = prev;
          at[k] += sign * vmax[k] * period;
          above[k] += sign * (vmax[k] * period + 1e-6);
          Supervisor sup(robot(), {});
          EXPECT_TRUE(sup.check_command(at, prev, period));
          EXPECT_FALSE(sup.stopped());
          EXPECT_FALSE(sup.check_command(above, prev, period));
          EXPECT_EQ(sup.reason(), StopReason::CommandStepTooLarge);
          EXPECT_TRUE(contains(sup.detail(), robot().joints[k].name)) << sup.detail();
        }
      }
    }
  }
}

TEST(SupervisorCommand, AllJointsAtTheirStepLimitTogetherAreAccepted) {
  Supervisor sup(robot(), {});
  const JointVector prev = nominal().q_rad;
  const JointVector cmd = prev + robot().velocity_max() * kPeriod;
  EXPECT_TRUE(sup.check_command(cmd, prev, kPeriod));
}

TEST(SupervisorCommand, NonFiniteCommandIsRefused) {
  for (double bad : {kNaN, kInf, -kInf}) {
    Supervisor sup(robot(), {});
    JointVector c = nominal().q_rad;
    c[2] = bad;
    EXPECT_FALSE(sup.check_command(c, nominal().q_rad, kPeriod));
    EXPECT_EQ(sup.reason(), StopReason::NonFiniteCommand);
    EXPECT_TRUE(contains(sup.detail(), "command A3")) << sup.detail();
  }
  Supervisor sup(robot(), {});
  JointVector p = nominal().q_rad;
  p[5] = kNaN;
  EXPECT_FALSE(sup.check_command(nominal().q_rad, p, kPeriod));
  EXPECT_EQ(sup.reason(), StopReason::NonFiniteCommand);
  EXPECT_TRUE(contains(sup.detail(), "previous command A6 = nan")) << sup.detail();
}

TEST(SupervisorCommand, InvalidPeriodIsRefused) {
  for (double period : {0.0, -0.01, kNaN, kInf}) {
    SCOPED_TRACE(period);
    Supervisor sup(robot(), {});
    EXPECT_FALSE(sup.check_command(nominal().q_rad, nominal().q_rad, period));
    EXPECT_EQ(sup.reason(), StopReason::CommandStepTooLarge);
    EXPECT_TRUE(contains(sup.detail(), "period_s")) << sup.detail();
  }
}

TEST(SupervisorCommand, CommandOutsideTheJointRangeIsRefused) {
  const RobotDescription& r = robot();
  for (int k = 0; k < kJoints; ++k) {
    for (bool upper : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "joint " << k << (upper ? " max" : " min"));
      const double limit = upper ? r.joints[k].position_max_rad : r.joints[k].position_min_rad;
      JointVector prev = nominal().q_rad;
      prev[k] = limit;
      // At the limit itself: allowed (the margin is for measured positions).
      Supervisor sup(r, {});
      EXPECT_TRUE(sup.check_command(prev, prev, kPeriod));
      JointVector beyond = prev;
      beyond[k] = upper ? std::nextafter(limit, kInf) : std::nextafter(limit, -kInf);
      EXPECT_FALSE(sup.check_command(beyond, prev, kPeriod));
      EXPECT_EQ(sup.reason(), StopReason::JointLimitMargin);
      EXPECT_TRUE(contains(sup.detail(), "commanded")) << sup.detail();
      EXPECT_TRUE(contains(sup.detail(), r.joints[k].name)) << sup.detail();
      // A command defect does not persist: a clean state acknowledges it.
      EXPECT_TRUE(sup.acknowledge(nominal()));
    }
  }
}

// --- state conditions ----------------------------------------------------------------------------

TEST(SupervisorState, JointLimitMarginOnBothSides) {
  const RobotDescription& r = robot();
  const double margin = SupervisorSettings{}.joint_limit_margin_rad;
  for (int k = 0; k < kJoints; ++k) {
    for (bool upper : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "joint " << k << (upper ? " max" : " min"));
      const double limit = upper ? r.joints[k].position_max_rad : r.joints[k].position_min_rad;
      const double inward = upper ? -1 : 1;
      RobotState outside_margin = nominal(), inside_margin = nominal(), beyond = nominal();
      outside_margin.q_rad[k] = limit + inward * (margin + 1e-9);
      inside_margin.q_rad[k] = limit + inward * (margin - 1e-9);
      beyond.q_rad[k] = limit - inward * 0.1;

      Supervisor sup(r, {});
      EXPECT_TRUE(sup.check_state(outside_margin, kZeroWrench));
      EXPECT_FALSE(sup.check_state(inside_margin, kZeroWrench));
      EXPECT_EQ(sup.reason(), StopReason::JointLimitMargin);
      EXPECT_TRUE(contains(sup.detail(), r.joints[k].name)) << sup.detail();
      EXPECT_FALSE(sup.acknowledge(inside_margin));
      EXPECT_FALSE(sup.acknowledge(beyond));
      EXPECT_TRUE(sup.acknowledge(outside_margin));

      Supervisor sup2(r, {});
      EXPECT_FALSE(sup2.check_state(beyond, kZeroWrench));
      EXPECT_EQ(sup2.reason(), StopReason::JointLimitMargin);
    }
  }
}

TEST(SupervisorState, CustomMargin) {
  SupervisorSettings s;
  s.joint_limit_margin_rad = deg_to_rad(10);
  Supervisor sup(robot(), s);
  RobotState st = nominal();
  st.q_rad[0] = robot().joints[0].position_max_rad - deg_to_rad(5);  // fine with 2°, not with 10°
  EXPECT_FALSE(sup.check_state(st, kZeroWrench));
  EXPECT_EQ(sup.reason(), StopReason::JointLimitMargin);
}

TEST(SupervisorState, NonFiniteAnywhereInTheMeasuredState) {
  using Field = JointVector RobotState::*;
  for (Field f : {&RobotState::q_rad, &RobotState::q_commanded_rad, &RobotState::tau_measured_nm,
                  &RobotState::tau_commanded_nm, &RobotState::tau_ext_nm}) {
    for (int k = 0; k < kJoints; ++k) {
      for (double bad : {kNaN, kInf, -kInf}) {
        RobotState s = nominal();
        (s.*f)[k] = bad;
        Supervisor sup(robot(), {});
        EXPECT_FALSE(sup.check_state(s, kZeroWrench));
        EXPECT_EQ(sup.reason(), StopReason::NonFiniteState) << k;
        EXPECT_TRUE(contains(sup.detail(), robot().joints[k].name)) << sup.detail();
        EXPECT_EQ(sup.further_causes(), 0u) << sup.detail();  // a NaN joint is not also "near its limit"
      }
    }
  }
}

TEST(SupervisorState, NonFiniteWrenchIsNonFiniteState) {
  Supervisor sup(robot(), {});
  Wrench w = Wrench::Zero();
  w[4] = kNaN;
  EXPECT_FALSE(sup.check_state(nominal(), w));
  EXPECT_EQ(sup.reason(), StopReason::NonFiniteState);
  EXPECT_TRUE(contains(sup.detail(), "controller wrench m_y")) << sup.detail();
}

TEST(SupervisorState, WrenchLimitOnForceAndTorqueNorms) {
  auto run = [](Wrench w) {
    Supervisor sup(robot(), {});
    sup.check_state(nominal(), w);
    return sup;
  };
  Wrench w;
  w << 100, 100, 0, 0, 0, 0;  // |f| = 141 N
  EXPECT_FALSE(run(w).stopped());
  w << 120, 100, 0, 0, 0, 0;  // |f| = 156 N
  Supervisor s1 = run(w);
  EXPECT_EQ(s1.reason(), StopReason::WrenchLimit);
  EXPECT_TRUE(contains(s1.detail(), "force 156.2 N")) << s1.detail();
  w << 0, 0, -150, 0, 0, 0;  // at the limit: allowed
  EXPECT_FALSE(run(w).stopped());
  w << 0, 0, 0, 10, 10, 10;  // |m| = 17.3 N m
  EXPECT_FALSE(run(w).stopped());
  w << 0, 0, 0, 15, -15, 0;  // |m| = 21.2 N m
  Supervisor s2 = run(w);
  EXPECT_EQ(s2.reason(), StopReason::WrenchLimit);
  EXPECT_TRUE(contains(s2.detail(), "torque 21.2 N m")) << s2.detail();

  SupervisorSettings loose;
  loose.wrench_force_limit_n = 500;
  loose.wrench_torque_limit_nm = 50;
  Supervisor sup(robot(), loose);
  w << 300, 0, 0, 30, 0, 0;
  EXPECT_TRUE(sup.check_state(nominal(), w));
}

TEST(SupervisorState, QualityBelowGoodStopsOnlyWhileCommanding) {
  const SessionState sessions[] = {SessionState::Idle, SessionState::MonitoringWait, SessionState::MonitoringReady,
                                   SessionState::CommandingWait, SessionState::CommandingActive};
  const ConnectionQuality qualities[] = {ConnectionQuality::Poor, ConnectionQuality::Fair, ConnectionQuality::Good,
                                         ConnectionQuality::Excellent};
  for (bool require : {true, false}) {
    for (SessionState session : sessions) {
      for (ConnectionQuality quality : qualities) {
        SCOPED_TRACE(::testing::Message() << to_string(session) << " " << to_string(quality) << " " << require);
        SupervisorSettings settings;
        settings.require_quality_good = require;
        Supervisor sup(robot(), settings);
        RobotState s = nominal();
        s.session = session;
        s.quality = quality;
        const bool commanding = session == SessionState::CommandingWait || session == SessionState::CommandingActive;
        const bool should_stop =
            require && commanding && (quality == ConnectionQuality::Poor || quality == ConnectionQuality::Fair);
        EXPECT_EQ(sup.check_state(s, kZeroWrench), !should_stop);
        EXPECT_EQ(sup.reason(), should_stop ? StopReason::ConnectionQuality : StopReason::None);
        if (should_stop) {
          EXPECT_TRUE(contains(sup.detail(), to_string(quality))) << sup.detail();
          EXPECT_FALSE(sup.acknowledge(s));
          RobotState monitoring = s;
          monitoring.session = SessionState::MonitoringReady;  // FRI dropped out of commanding
          EXPECT_TRUE(sup.acknowledge(monitoring));
        }
      }
    }
  }
}

// The caller's receive() returned false (FriLink: the session ended, or no message came for
// receive_timeout_periods): LinkLost latches, stays the one cause however often the loss is
// reported again, and blocks acknowledge until a state arrives.
TEST(SupervisorState, LinkLostBlocksAcknowledgeUntilAStateArrives) {
  Supervisor sup(robot(), {});
  sup.check_state(nominal(4.0), kZeroWrench);
  sup.link_lost();
  EXPECT_EQ(sup.reason(), StopReason::LinkLost);
  EXPECT_DOUBLE_EQ(sup.stopped_at_s(), 4.0);
  EXPECT_TRUE(contains(sup.detail(), "no state received")) << sup.detail();
  for (int k = 0; k < 100; ++k) sup.link_lost();  // still no session
  EXPECT_EQ(sup.reason(), StopReason::LinkLost);
  EXPECT_EQ(sup.further_causes(), 0u);
  std::string why;
  EXPECT_FALSE(sup.acknowledge(nominal(), &why));
  EXPECT_TRUE(contains(why, "link_lost")) << why;
  EXPECT_FALSE(sup.check_state(nominal(0.0), kZeroWrench));  // a new session's first state
  EXPECT_TRUE(sup.acknowledge(nominal(0.0), &why)) << why;
}

// --- the cycle does not allocate -----------------------------------------------------------------

TEST(Supervisor, CycleChecksDoNotAllocate) {
  std::vector<Case> cases = all_cases();
  std::vector<Supervisor> sups(cases.size(), Supervisor(robot(), {}));
  RobotState bad = nominal();
  bad.estop.smartpad = true;
  bad.drives.fill(DriveState::Off);
  bad.tau_ext_nm[3] = kNaN;
  bad.q_rad[1] = robot().joints[1].position_max_rad;
  bad.quality = ConnectionQuality::Poor;
  const RobotState good = nominal();
  JointVector nan_cmd = good.q_rad;
  nan_cmd[0] = kNaN;
  JointVector far_cmd = good.q_rad;
  far_cmd[6] += 1;
  Wrench big = Wrench::Constant(1000);

  const long before = capek::test::allocation_count();
  for (Supervisor& s : sups) {
    s.check_state(good, kZeroWrench);
    s.check_command(good.q_rad, good.q_rad, kPeriod);
    s.check_state(bad, big);
    s.check_command(nan_cmd, good.q_rad, kPeriod);
    s.check_command(far_cmd, good.q_rad, kPeriod);
    s.software_stop();
    s.link_lost();
    s.acknowledge(bad);  // refused, and without `why` it does not allocate either
    s.check_state(good, kZeroWrench);
    s.acknowledge(good);
  }
  for (std::size_t i = 0; i < cases.size(); ++i) cases[i].cause(sups[i]);
  const long after = capek::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  // The counter does see allocations (the test would be vacuous otherwise).
  auto* probe = new std::string(100, 'x');
  EXPECT_GT(capek::test::allocation_count(), after);
  delete probe;
}

// --- property ------------------------------------------------------------------------------------

struct Oracle {
  JointVector lo, hi, vmax;
  SupervisorSettings settings;

  bool command_safe(const JointVector& c, const JointVector& p, double period) const {
    if (!c.allFinite() || !p.allFinite() || !std::isfinite(period) || !(period > 0)) return false;
    for (int k = 0; k < kJoints; ++k) {
      if (std::abs(c[k] - p[k]) > vmax[k] * period + Supervisor::kStepToleranceRad) return false;
      if (c[k] < lo[k] || c[k] > hi[k]) return false;
    }
    return true;
  }
  bool state_safe(const RobotState& s, const Wrench& w) const {
    if (s.estop.any() || s.safety != SafetyState::Normal || !s.drives_active()) return false;
    if (!s.q_rad.allFinite() || !s.q_commanded_rad.allFinite() || !s.tau_measured_nm.allFinite() ||
        !s.tau_commanded_nm.allFinite() || !s.tau_ext_nm.allFinite() || !w.allFinite())
      return false;
    for (int k = 0; k < kJoints; ++k)
      if (s.q_rad[k] - lo[k] < settings.joint_limit_margin_rad || hi[k] - s.q_rad[k] < settings.joint_limit_margin_rad)
        return false;
    if (w.head<3>().norm() > settings.wrench_force_limit_n || w.tail<3>().norm() > settings.wrench_torque_limit_nm)
      return false;
    const bool commanding = s.session == SessionState::CommandingWait || s.session == SessionState::CommandingActive;
    if (commanding && (s.quality == ConnectionQuality::Poor || s.quality == ConnectionQuality::Fair)) return false;
    return true;
  }
};

TEST(SupervisorProperty, RandomStatesAndCommandsNeverLetAnUnsafeCommandThrough) {
  const RobotDescription& r = robot();
  const Oracle oracle{r.position_min(), r.position_max(), r.velocity_max(), SupervisorSettings{}};
  Supervisor sup(r, {});
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto chance = [&](double p) { return unit(rng) < p; };
  auto joint = [&] { return static_cast<int>(rng() % kJoints); };
  const double specials[] = {kNaN, kInf, -kInf, 1e300, -1e300};
  auto special = [&] { return specials[rng() % 5]; };

  int accepted = 0, unsafe_accepted = 0, safe_refused = 0, unsafe_state_passed = 0, latched = 0;
  std::string first_counterexample;
  for (int n = 0; n < 100000; ++n) {
    // A state: random joints, sometimes with one thing wrong.
    RobotState s = nominal(n * kPeriod);
    s.q_rad = capek::testing::random_joints(r, rng);
    s.q_commanded_rad = s.q_rad;
    Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = 20 * (unit(rng) - 0.5);
    if (chance(0.03)) s.estop.external_channel_a = true;
    if (chance(0.03)) s.drives[joint()] = DriveState::Transitioning;
    if (chance(0.02)) s.tau_ext_nm[joint()] = special();
    if (chance(0.02)) s.quality = ConnectionQuality::Fair;
    if (chance(0.02)) s.session = SessionState::MonitoringReady;
    if (chance(0.02)) w[rng() % 6] = 200 * (unit(rng) - 0.5) * 2;
    const bool state_ok = sup.check_state(s, w);
    if (state_ok && !oracle.state_safe(s, w)) ++unsafe_state_passed;

    // A command: a step of random size from a random previous command, often on the boundary.
    double period = kPeriod;
    if (chance(0.2)) period = 0.001 + 0.019 * unit(rng);
    if (chance(0.01)) period = chance(0.5) ? special() : -period;
    JointVector prev = capek::testing::random_joints(r, rng);
    if (chance(0.01)) prev[joint()] = special();
    JointVector cmd = prev;
    for (int k = 0; k < kJoints; ++k) {
      const double max_step = oracle.vmax[k] * period, u = unit(rng);
      const double sign = chance(0.5) ? 1 : -1;
      if (u < 0.80) {
        cmd[k] += max_step * 2 * (unit(rng) - 0.5);  // inside
      } else if (u < 0.85) {
        cmd[k] += max_step * 3 * (unit(rng) - 0.5);  // up to 1.5 steps
      } else if (u < 0.90) {
        cmd[k] += sign * max_step;  // exactly on the boundary (up to rounding)
      } else if (u < 0.93) {
        cmd[k] += sign * (max_step + 1e-9 * unit(rng));  // just beyond it
      } else if (u < 0.97) {
        // On a joint limit or one ulp beyond it, from within one step of it.
        const bool upper = chance(0.5);
        const double limit = upper ? oracle.hi[k] : oracle.lo[k];
        prev[k] = limit - (upper ? 1 : -1) * max_step * unit(rng);
        cmd[k] = chance(0.5) ? limit : std::nextafter(limit, upper ? kInf : -kInf);
      }  // else this joint holds still
    }
    if (chance(0.01)) cmd[joint()] = special();

    const bool was_stopped = sup.stopped();
    const bool ok = sup.check_command(cmd, prev, period);
    const bool safe = oracle.command_safe(cmd, prev, period);
    if (ok) {
      ++accepted;
      EXPECT_TRUE(state_ok);  // nothing passes while a stop is latched
    }
    if (ok && !safe && ++unsafe_accepted == 1) {
      first_counterexample = ::testing::PrintToString(cmd.transpose().eval()) + " from " +
                             ::testing::PrintToString(prev.transpose().eval()) + " T=" + std::to_string(period);
    }
    if (!ok && safe && !was_stopped) ++safe_refused;

    if (sup.stopped()) {
      ++latched;
      EXPECT_NE(sup.reason(), StopReason::None);
      EXPECT_FALSE(sup.detail().empty());
      sup.check_state(nominal(n * kPeriod), kZeroWrench);  // the operator clears the cause
      ASSERT_TRUE(sup.acknowledge(nominal(n * kPeriod)));
    }
  }
  RecordProperty("accepted", accepted);
  RecordProperty("latched", latched);
  EXPECT_EQ(unsafe_accepted, 0) << first_counterexample;
  EXPECT_EQ(unsafe_state_passed, 0);
  EXPECT_EQ(safe_refused, 0);  // and it is not merely refusing everything
  EXPECT_GT(accepted, 5000);
  EXPECT_GT(latched, 5000);
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {
TEST(SupervisorState, NonFiniteClockIsANonFiniteState) {
  Supervisor sup(robot(), {});
  RobotState s = nominal();
  s.time_s = kNaN;
  EXPECT_FALSE(sup.check_state(s, kZeroWrench));
  EXPECT_EQ(sup.reason(), StopReason::NonFiniteState);
  EXPECT_TRUE(contains(sup.detail(), "time_s")) << sup.detail();
  EXPECT_FALSE(sup.acknowledge(s));
  EXPECT_TRUE(sup.acknowledge(nominal()));
}

// Inside the margin acknowledge stays refused, but the supervisor tells the loop the margin is the
// only cause left (so the limit recovery may run) — and not when anything else persists.
TEST(SupervisorState, JointMarginAloneAllowsTheLimitRecovery) {
  const double margin = SupervisorSettings{}.joint_limit_margin_rad;
  Supervisor sup(robot(), {});
  RobotState inside = nominal();
  inside.q_rad[1] = robot().joints[1].position_max_rad - margin / 2;
  EXPECT_FALSE(sup.only_joint_margin_persists(inside)) << "not stopped yet";
  EXPECT_FALSE(sup.check_state(inside, kZeroWrench));
  EXPECT_TRUE(sup.only_joint_margin_persists(inside));
  EXPECT_FALSE(sup.causes_besides_joint_margin(inside));
  EXPECT_FALSE(sup.acknowledge(inside));
  RobotState pressed = inside;
  pressed.estop.smartpad = true;
  EXPECT_FALSE(sup.only_joint_margin_persists(pressed));
  EXPECT_TRUE(sup.causes_besides_joint_margin(pressed));
  EXPECT_FALSE(sup.only_joint_margin_persists(nominal())) << "out of the margin: nothing persists";
  EXPECT_TRUE(sup.acknowledge(nominal()));
  EXPECT_FALSE(sup.only_joint_margin_persists(inside)) << "not stopped any more";
}
}  // namespace
}  // namespace capek
