#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "link/robot_state.hpp"
#include "model/robot_description.hpp"
#include "model/types.hpp"
#include "safety/stop_cause.hpp"

namespace capek {


const char* code_name(StopReason r);  // "estop_external", …; "unknown" for a value outside the enum
const char* describe(StopReason r);   // one sentence for operators
// Every code, None included → "code_name: sentence", for meta.json's fault_codes.
std::map<std::uint16_t, std::string> fault_code_table();

struct SupervisorSettings {
  double joint_limit_margin_rad = deg_to_rad(2);  // stop when a measured joint comes within this of a limit
  double wrench_force_limit_n = 150;              // on the controller's wrench, |f|
  double wrench_torque_limit_nm = 20;             // on the controller's wrench, |m|
  bool require_quality_good = true;               // FRI: quality below GOOD stops (only while commanding)

  // The first problem as text, or nothing when the settings are usable.
  std::optional<std::string> validate() const;
};

// The latched-fault discipline of architecture.md: the first cause of a stop is latched with
// its reason and a detail naming the joint or value; the latch holds until acknowledge()
// succeeds, and acknowledge() succeeds only when no stop condition holds any more.
//
// Not thread-safe: it belongs to the control loop's thread. check_state() and check_command()
// run in the control cycle and neither allocate, do I/O nor throw; the detail text is
// formatted into a fixed buffer, so detail() is a view of that buffer.
class Supervisor {
 public:
  // Throws std::invalid_argument when the settings do not validate or the robot's limits
  // leave no room inside the margin (a configuration error, found before any cycle runs).
  Supervisor(const RobotDescription& robot, SupervisorSettings s);

  // Every cycle, before control: checks the state; returns true when motion is allowed this
  // cycle (no stop latched, this one included). A state arriving also tells the supervisor
  // the link is alive: it ends a LinkLost condition.
  // `controller_wrench` is [f; m] in N and N m; its last value is also what acknowledge() checks.
  bool check_state(const RobotState& state, const Wrench& controller_wrench);

  // After control, before sending: a command that is non-finite, more than v_max·T from the
  // previous command, or outside the joint limits (without margin) is a defect: it latches
  // (NonFiniteCommand, CommandStepTooLarge, JointLimitMargin) and returns false, and the loop
  // then holds. Also false, without a new latch, while an earlier stop is latched.
  // A period that is not finite and positive is a defect too (CommandStepTooLarge).
  bool check_command(const JointVector& command, const JointVector& previous_command, double period_s);

  void software_stop();  // the operator's Stop: latches SoftwareStop
  // The session ended or went silent: the link's receive() returned false (FriLink ends a session
  // after receive_timeout_periods without a message). ControlLoop::notify_link_lost() calls it.
  void link_lost();

  // Explicit acknowledge. Refused (false) while any stop condition holds: every state condition
  // on `current` (not only the latched one), the last controller wrench check_state() saw and a
  // lost link (which ends only when check_state() receives a state). `why` then has every
  // persisting cause in English ("code: detail; code: detail"), `still` the same as figures.
  // Otherwise clears the latch; command defects and the software stop do not persist, so they
  // clear once the state is clean. True, and nothing changes, when no stop is latched.
  bool acknowledge(const RobotState& current, std::string* why = nullptr, StopCauses* still = nullptr);

  // Every stop condition holding now on `current`, the last controller wrench and a lost link:
  // what acknowledge() would refuse for. Neither allocates nor throws (the cycle may call it).
  StopCauses present_causes(const RobotState& current) const;
  // One cause in English, as detail() words the latched one ("drive of A5 is TRANSITIONING").
  std::string describe_cause(const StopCause& c) const;

  // A stop latched for the joint-limit margin whose only remaining cause is a measured joint
  // still inside the margin: acknowledge is refused (the cause persists), but the loop may then
  // run the operator's limit recovery — a slow joint move straight out of the margin — after
  // which the cause is gone and acknowledge succeeds. Without it the arm could never leave.
  bool only_joint_margin_persists(const RobotState& current) const;
  // Any persisting cause other than a measured joint inside the margin (an e-stop pressed during
  // the recovery, say): the recovery must stop and hold.
  bool causes_besides_joint_margin(const RobotState& current) const;

  bool stopped() const { return reason_ != StopReason::None; }
  StopReason reason() const { return reason_; }
  // Names the joint and value of the latched cause; empty when not stopped. Points into the
  // supervisor's own buffer: valid until the next latch or acknowledge, copy it to keep it.
  std::string_view detail() const { return {detail_.data(), detail_length_}; }
  // The latched cause as figures (reason None when not stopped): detail() is its English wording.
  const StopCause& latched_cause() const { return latched_; }
  // Controller time (RobotState::time_s) of the last state seen when the stop latched;
  // NaN when not stopped.
  double stopped_at_s() const { return stopped_at_s_; }
  // Other reasons that occurred while this stop was latched, bit i for StopReason value i
  // (the latched reason itself excluded); cleared by a successful acknowledge.
  std::uint32_t further_causes() const { return further_causes_; }
  static constexpr std::uint32_t bit(StopReason r) { return std::uint32_t{1} << static_cast<unsigned>(r); }

  const SupervisorSettings& settings() const { return settings_; }
  // An activity's own limit on the controller's |f| (the cleaning's 30 N), from the next check on.
  void set_wrench_force_limit(double newtons) { settings_.wrench_force_limit_n = newtons; }

  // Absolute slack on the v_max·T step check: a few ulps of a joint angle, so a rate limiter's
  // (previous + v_max·T) − previous passes despite rounding; far below anything physical.
  static constexpr double kStepToleranceRad = 1e-12;

 private:
  // The state conditions in priority order (e-stops, safety state, drives, link, non-finite,
  // limits, wrench, quality), at most one per reason: the first joint or field that fails it.
  void state_violations(const RobotState& s, const Wrench& wrench, StopCauses& out) const;
  void trip(const StopCause& v);
  std::size_t format(const StopCause& v, char* buf, std::size_t size) const;
  const char* joint_name(int i) const { return i >= 0 && i < kJoints ? names_[i].c_str() : ""; }

  SupervisorSettings settings_;
  JointVector q_min_, q_max_, v_max_;
  std::array<std::string, kJoints> names_;  // c_str() in the cycle: no allocation

  StopReason reason_ = StopReason::None;
  StopCause latched_;
  std::array<char, 160> detail_{};
  std::size_t detail_length_ = 0;
  double stopped_at_s_;
  std::uint32_t further_causes_ = 0;

  double last_time_s_ = 0;
  Wrench last_wrench_ = Wrench::Zero();
  bool link_lost_ = false;
};

}  // namespace capek
