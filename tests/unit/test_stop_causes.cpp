// The supervisor's causes as figures (issue 16): every condition holding now, not only the
// latched one, each with the joint, circuit or value the console words in the operator's language;
// and the acknowledge refusal naming every persisting cause, in English for logs and as figures.
#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.hpp"
#include "link/robot_state.hpp"
#include "model/robot_description.hpp"
#include "safety/supervisor.hpp"

namespace capek {
namespace {

RobotState nominal(double time_s = 1.0) {
  RobotState s;
  s.time_s = time_s;
  s.q_rad << 0.1, 0.5, -0.2, -1.2, 0.3, 0.8, -0.4;
  s.q_commanded_rad = s.q_rad;
  s.session = SessionState::CommandingActive;
  s.quality = ConnectionQuality::Excellent;
  s.drives.fill(DriveState::Active);
  return s;
}

const Wrench kZero = Wrench::Zero();

TEST(StopCauses, PresentCausesListEveryConditionInPriorityOrder) {
  Supervisor sup(RobotDescription::builtin(), {});
  RobotState s = nominal();
  s.estop.smartpad = true;
  s.estop.external_channel_a = true;
  s.drives[4] = DriveState::Off;
  sup.check_state(s, kZero);
  const StopCauses c = sup.present_causes(s);
  ASSERT_EQ(c.count, 3);
  EXPECT_EQ(c.items[0].reason, StopReason::EStopSmartPad);
  EXPECT_EQ(c.items[1].reason, StopReason::EStopExternal);
  EXPECT_TRUE(c.items[1].channel_a);
  EXPECT_FALSE(c.items[1].channel_b);
  EXPECT_EQ(c.items[2].reason, StopReason::DrivesOff);
  EXPECT_EQ(c.items[2].index, 4);
  EXPECT_EQ(c.items[2].drive, DriveState::Off);
  EXPECT_TRUE(c.has(StopReason::EStopExternal));
  EXPECT_FALSE(c.has(StopReason::EStopPartner));
  // The latch keeps the first, with its figures and its English detail.
  EXPECT_EQ(sup.latched_cause().reason, StopReason::EStopSmartPad);
  EXPECT_EQ(sup.detail(), "smartPAD emergency stop active");
}

TEST(StopCauses, AReleasedCauseIsNoLongerPresentWhileTheLatchHolds) {
  Supervisor sup(RobotDescription::builtin(), {});
  RobotState s = nominal();
  s.estop.smartpad = true;
  s.estop.external_channel_b = true;
  sup.check_state(s, kZero);
  s.estop.external_channel_b = false;
  sup.check_state(s, kZero);
  const StopCauses c = sup.present_causes(s);
  ASSERT_EQ(c.count, 1);
  EXPECT_EQ(c.items[0].reason, StopReason::EStopSmartPad);
  s.estop.smartpad = false;
  EXPECT_TRUE(sup.present_causes(s).empty());
  EXPECT_TRUE(sup.stopped());  // released is not acknowledged
  EXPECT_EQ(sup.latched_cause().reason, StopReason::EStopSmartPad);
}

TEST(StopCauses, AcknowledgeRefusalNamesEveryPersistingCause) {
  Supervisor sup(RobotDescription::builtin(), {});
  RobotState s = nominal();
  s.estop.smartpad = true;
  s.estop.external_channel_a = true;
  s.estop.partner = true;
  sup.check_state(s, kZero);
  std::string why;
  StopCauses still;
  EXPECT_FALSE(sup.acknowledge(s, &why, &still));
  EXPECT_EQ(still.count, 3);
  EXPECT_NE(why.find("estop_smartpad: smartPAD emergency stop active"), std::string::npos) << why;
  EXPECT_NE(why.find("estop_external: external emergency stop active (channel A only)"), std::string::npos) << why;
  EXPECT_NE(why.find("estop_partner: "), std::string::npos) << why;
  EXPECT_EQ(why.find("more"), std::string::npos) << why;  // no "(and 2 more)"

  s.estop.smartpad = false;
  s.estop.partner = false;
  EXPECT_FALSE(sup.acknowledge(s, &why, &still));
  ASSERT_EQ(still.count, 1);
  EXPECT_EQ(still.items[0].reason, StopReason::EStopExternal);
  EXPECT_EQ(why.find("smartPAD"), std::string::npos) << why;

  s.estop.external_channel_a = false;
  EXPECT_TRUE(sup.acknowledge(s, &why, &still));
  EXPECT_EQ(still.count, 0);
  EXPECT_TRUE(why.empty());
  EXPECT_EQ(sup.latched_cause().reason, StopReason::None);
}

TEST(StopCauses, FiguresOfLimitsAndCommands) {
  const RobotDescription& robot = RobotDescription::builtin();
  {
    Supervisor sup(robot, {});
    RobotState s = nominal();
    s.q_rad[2] = robot.joints[2].position_max_rad - deg_to_rad(1);
    sup.check_state(s, kZero);
    const StopCause& c = sup.latched_cause();
    EXPECT_EQ(c.reason, StopReason::JointLimitMargin);
    EXPECT_EQ(c.index, 2);
    EXPECT_FALSE(c.command);
    EXPECT_DOUBLE_EQ(c.limit, robot.joints[2].position_max_rad);
    EXPECT_DOUBLE_EQ(c.extra, sup.settings().joint_limit_margin_rad);
    EXPECT_EQ(sup.describe_cause(c), std::string(sup.detail()));
  }
  {
    Supervisor sup(robot, {});
    sup.check_state(nominal(), (Wrench() << 200, 0, 0, 0, 0, 0).finished());
    const StopCause& c = sup.latched_cause();
    EXPECT_EQ(c.reason, StopReason::WrenchLimit);
    EXPECT_FALSE(c.torque);
    EXPECT_DOUBLE_EQ(c.value, 200);
    EXPECT_DOUBLE_EQ(c.limit, 150);
  }
  {
    Supervisor sup(robot, {});
    JointVector cmd = nominal().q_rad;
    cmd[5] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(sup.check_command(cmd, nominal().q_rad, 0.01));
    const StopCause& c = sup.latched_cause();
    EXPECT_EQ(c.reason, StopReason::NonFiniteCommand);
    EXPECT_EQ(c.field, CauseField::Command);
    EXPECT_EQ(c.index, 5);
    EXPECT_NE(std::string(sup.detail()).find("command A6 = nan"), std::string::npos) << sup.detail();
  }
}

// The console asks for the present causes on the loop's thread, every cycle: no allocation.
TEST(StopCauses, PresentCausesDoNotAllocate) {
  Supervisor sup(RobotDescription::builtin(), {});
  RobotState s = nominal();
  s.estop.smartpad = true;
  sup.check_state(s, kZero);
  const long before = capek::test::allocation_count();
  int n = 0;
  for (int k = 0; k < 100; ++k) n += sup.present_causes(s).count;
  EXPECT_EQ(capek::test::allocation_count(), before);
  EXPECT_EQ(n, 100);
}

}  // namespace
}  // namespace capek
