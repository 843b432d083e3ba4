#pragma once
#include <array>
#include <cstdint>

#include "link/robot_state.hpp"

namespace capek {

// Why motion stopped. The numeric value is the `fault` code in every recorded sample
// (shared/docs/sample-format.md), so values are never renumbered; new reasons go at the end.
enum class StopReason : std::uint16_t {
  None = 0,
  SoftwareStop = 1,
  EStopSmartPad = 2,
  EStopExternal = 3,
  EStopPartner = 4,
  RobotSafetyStop = 5,
  DrivesOff = 6,
  LinkSilent = 7,  // retired, never latched: silence ends the link itself, which latches LinkLost
  NonFiniteState = 8,
  NonFiniteCommand = 9,
  CommandStepTooLarge = 10,
  JointLimitMargin = 11,
  WrenchLimit = 12,
  ConnectionQuality = 13,
  LinkLost = 14
};
inline constexpr int kStopReasonCount = 15;  // None included

// The value a non-finite cause was found in (NonFiniteState, NonFiniteCommand, a bad period).
enum class CauseField : std::uint8_t {
  None,
  TimeS,
  QRad,
  QCommandedRad,
  TauMeasuredNm,
  TauCommandedNm,
  TauExtNm,
  ControllerWrench,  // `index` is the component 0…5 (f_x … m_z)
  Command,
  PreviousCommand,
  PeriodS
};
const char* to_string(CauseField f);  // "q_rad", "controller wrench", …

// One stop condition as plain data: the reason and the figures that say which joint, circuit or
// value, so that a display can word it in the operator's language (the supervisor words it in
// English for logs and the CLI). No strings and no pointers: it is copied through lock-free rings.
// Which fields mean something depends on `reason`:
//   EStopExternal        channel_a, channel_b (the open circuits)
//   RobotSafetyStop      safety
//   DrivesOff            index (the first joint not active), drive
//   NonFiniteState       field, index (joint or wrench component; −1 for time_s), value
//   NonFiniteCommand     field (Command or PreviousCommand), index (joint), value
//   CommandStepTooLarge  index (joint), value (the step, rad), limit (v_max·T, rad), extra (v_max, rad/s);
//                        or field PeriodS with value the period that is not finite and positive
//   JointLimitMargin     index (joint), value (q, rad); measured: limit (the limit), extra (the margin);
//                        command: limit and extra the range's minimum and maximum
//   WrenchLimit          torque (false: force), value and limit (N or N m)
//   ConnectionQuality    quality, session
struct StopCause {
  StopReason reason = StopReason::None;
  int index = -1;
  CauseField field = CauseField::None;
  bool channel_a = false, channel_b = false;
  bool command = false;  // JointLimitMargin: a command outside the range, not a measured joint
  bool torque = false;   // WrenchLimit: the torque, not the force
  SafetyState safety = SafetyState::Normal;
  DriveState drive = DriveState::Active;
  ConnectionQuality quality = ConnectionQuality::Excellent;
  SessionState session = SessionState::Idle;
  double value = 0, limit = 0, extra = 0;
};

// Every cause at once, at most one per reason, in the supervisor's priority order.
struct StopCauses {
  std::array<StopCause, kStopReasonCount> items{};
  int count = 0;
  const StopCause* begin() const { return items.data(); }
  const StopCause* end() const { return items.data() + count; }
  bool empty() const { return count == 0; }
  bool has(StopReason r) const {
    for (const StopCause& c : *this)
      if (c.reason == r) return true;
    return false;
  }
};

}  // namespace capek
