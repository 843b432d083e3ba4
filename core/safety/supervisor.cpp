#include "safety/supervisor.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace capek {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kWrenchComponents[6] = {"f_x", "f_y", "f_z", "m_x", "m_y", "m_z"};

bool finite_positive(double x) {
  return std::isfinite(x) && x > 0;
}

// The first non-finite element of v, or −1.
int first_non_finite(const JointVector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return i;
  return -1;
}

bool commanding(SessionState s) {
  return s == SessionState::CommandingWait || s == SessionState::CommandingActive;
}

}  // namespace

const char* to_string(CauseField f) {
  switch (f) {
    case CauseField::None: return "";
    case CauseField::TimeS: return "time_s";
    case CauseField::QRad: return "q_rad";
    case CauseField::QCommandedRad: return "q_commanded_rad";
    case CauseField::TauMeasuredNm: return "tau_measured_nm";
    case CauseField::TauCommandedNm: return "tau_commanded_nm";
    case CauseField::TauExtNm: return "tau_ext_nm";
    case CauseField::ControllerWrench: return "controller wrench";
    case CauseField::Command: return "command";
    case CauseField::PreviousCommand: return "previous command";
    case CauseField::PeriodS: return "period_s";
  }
  return "";
}

const char* code_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::SoftwareStop: return "software_stop";
    case StopReason::EStopSmartPad: return "estop_smartpad";
    case StopReason::EStopExternal: return "estop_external";
    case StopReason::EStopPartner: return "estop_partner";
    case StopReason::RobotSafetyStop: return "robot_safety_stop";
    case StopReason::DrivesOff: return "drives_off";
    case StopReason::LinkSilent: return "link_silent";
    case StopReason::NonFiniteState: return "non_finite_state";
    case StopReason::NonFiniteCommand: return "non_finite_command";
    case StopReason::CommandStepTooLarge: return "command_step_too_large";
    case StopReason::JointLimitMargin: return "joint_limit_margin";
    case StopReason::WrenchLimit: return "wrench_limit";
    case StopReason::ConnectionQuality: return "connection_quality";
    case StopReason::LinkLost: return "link_lost";
  }
  return "unknown";
}

const char* describe(StopReason r) {
  switch (r) {
    case StopReason::None: return "No stop.";
    case StopReason::SoftwareStop: return "The operator pressed the software Stop.";
    case StopReason::EStopSmartPad: return "The smartPAD's emergency stop is pressed.";
    case StopReason::EStopExternal:
      return "The external emergency-stop button is pressed, or one of its two circuits is open.";
    case StopReason::EStopPartner:
      return "The partner robot's emergency stop is active, or the jumper plug that closes its circuit is removed.";
    case StopReason::RobotSafetyStop: return "The robot controller reports a safety stop.";
    case StopReason::DrivesOff: return "The robot's drives are not all active.";
    case StopReason::LinkSilent:  // in old recordings only
      return "The robot link missed too many consecutive cycles (retired: a silent link latches link_lost).";
    case StopReason::NonFiniteState:
      return "The robot state, or the wrench estimated from it, contains a NaN or infinite value.";
    case StopReason::NonFiniteCommand: return "The controller computed a NaN or infinite joint command.";
    case StopReason::CommandStepTooLarge:
      return "The controller's command would move a joint faster than its velocity limit.";
    case StopReason::JointLimitMargin:
      return "A joint came within the safety margin of its limit, or a command left the joint range.";
    case StopReason::WrenchLimit: return "The force or torque on the tool exceeded its limit.";
    case StopReason::ConnectionQuality: return "The FRI connection quality fell below GOOD while commanding.";
    case StopReason::LinkLost: return "The link to the robot was lost: the session ended.";
  }
  return "Unknown stop reason.";
}

std::map<std::uint16_t, std::string> fault_code_table() {
  std::map<std::uint16_t, std::string> table;
  for (int i = 0; i < kStopReasonCount; ++i) {
    const auto r = static_cast<StopReason>(i);
    table[static_cast<std::uint16_t>(i)] = std::string(code_name(r)) + ": " + describe(r);
  }
  return table;
}

std::optional<std::string> SupervisorSettings::validate() const {
  // Written as !(x >= 0) and finite_positive so that NaN fails every check.
  if (!std::isfinite(joint_limit_margin_rad) || !(joint_limit_margin_rad >= 0))
    return "joint_limit_margin_rad must be finite and >= 0";
  if (!finite_positive(wrench_force_limit_n)) return "wrench_force_limit_n must be finite and > 0";
  if (!finite_positive(wrench_torque_limit_nm)) return "wrench_torque_limit_nm must be finite and > 0";
  return std::nullopt;
}

Supervisor::Supervisor(const RobotDescription& robot, SupervisorSettings s)
    : settings_(s),
      q_min_(robot.position_min()),
      q_max_(robot.position_max()),
      v_max_(robot.velocity_max()),
      stopped_at_s_(kNaN) {
  if (auto error = settings_.validate()) throw std::invalid_argument("supervisor settings: " + *error);
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = robot.joints[i];
    names_[i] = j.name;
    if (names_[i].empty()) {  // a hand-built description; assembled this way as GCC 12 misreports -Wrestrict
      std::string fallback(1, 'A');
      fallback += std::to_string(i + 1);
      names_[i] = std::move(fallback);
    }
    // A joint whose whole range lies inside the margin could never be acknowledged.
    if (!std::isfinite(q_min_[i]) || !std::isfinite(q_max_[i]) ||
        !(q_max_[i] - q_min_[i] > 2 * settings_.joint_limit_margin_rad))
      throw std::invalid_argument("supervisor: joint " + names_[i] +
                                  " has no room between its limits once the margin is taken off");
    if (!finite_positive(v_max_[i]))
      throw std::invalid_argument("supervisor: joint " + names_[i] + " has no positive velocity limit");
  }
}

void Supervisor::state_violations(const RobotState& s, const Wrench& wrench, StopCauses& out) const {
  out.count = 0;
  auto add = [&](StopReason r) -> StopCause& {
    StopCause& c = out.items[out.count++];
    c = StopCause{};
    c.reason = r;
    return c;
  };

  // E-stops first: they also switch the drives off and the controller into a safety stop, and
  // the e-stop is the cause the operator has to act on.
  if (s.estop.smartpad) add(StopReason::EStopSmartPad);
  if (s.estop.external_channel_a || s.estop.external_channel_b) {
    StopCause& c = add(StopReason::EStopExternal);
    c.channel_a = s.estop.external_channel_a;
    c.channel_b = s.estop.external_channel_b;
  }
  if (s.estop.partner) add(StopReason::EStopPartner);

  if (s.safety != SafetyState::Normal) add(StopReason::RobotSafetyStop).safety = s.safety;

  for (int i = 0; i < kJoints; ++i) {
    if (s.drives[i] != DriveState::Active) {
      StopCause& c = add(StopReason::DrivesOff);
      c.index = i;
      c.drive = s.drives[i];
      break;
    }
  }

  if (link_lost_) add(StopReason::LinkLost);

  {
    const JointVector* fields[] = {&s.q_rad, &s.q_commanded_rad, &s.tau_measured_nm, &s.tau_commanded_nm,
                                   &s.tau_ext_nm};
    const CauseField field_names[] = {CauseField::QRad, CauseField::QCommandedRad, CauseField::TauMeasuredNm,
                                      CauseField::TauCommandedNm, CauseField::TauExtNm};
    bool found = false;
    if (!std::isfinite(s.time_s)) {  // the cycle's clock: trajectories are sampled at it
      StopCause& c = add(StopReason::NonFiniteState);
      c.field = CauseField::TimeS;
      c.value = s.time_s;
      found = true;
    }
    for (int f = 0; f < 5 && !found; ++f) {
      const int i = first_non_finite(*fields[f]);
      if (i < 0) continue;
      StopCause& c = add(StopReason::NonFiniteState);
      c.field = field_names[f];
      c.index = i;
      c.value = (*fields[f])[i];
      found = true;
    }
    for (int i = 0; i < 6 && !found; ++i) {
      if (std::isfinite(wrench[i])) continue;
      StopCause& c = add(StopReason::NonFiniteState);
      c.field = CauseField::ControllerWrench;
      c.index = i;
      c.value = wrench[i];
      found = true;
    }
  }

  // Strictly inside the margin stops; a non-finite position is NonFiniteState's, not ours.
  const double margin = settings_.joint_limit_margin_rad;
  for (int i = 0; i < kJoints; ++i) {
    const double q = s.q_rad[i];
    if (!std::isfinite(q)) continue;
    const bool low = q - q_min_[i] < margin, high = q_max_[i] - q < margin;
    if (low || high) {
      StopCause& c = add(StopReason::JointLimitMargin);
      c.index = i;
      c.value = q;
      c.limit = low ? q_min_[i] : q_max_[i];
      c.extra = margin;
      break;
    }
  }

  if (wrench.allFinite()) {
    const double f = wrench.head<3>().norm(), m = wrench.tail<3>().norm();
    if (f > settings_.wrench_force_limit_n) {
      StopCause& c = add(StopReason::WrenchLimit);
      c.value = f;
      c.limit = settings_.wrench_force_limit_n;
    } else if (m > settings_.wrench_torque_limit_nm) {
      StopCause& c = add(StopReason::WrenchLimit);
      c.torque = true;
      c.value = m;
      c.limit = settings_.wrench_torque_limit_nm;
    }
  }

  // Outside commanding the quality only decides whether FRI lets commanding start; the
  // simulated link reports EXCELLENT, so this never fires there.
  if (settings_.require_quality_good && commanding(s.session) &&
      static_cast<int>(s.quality) < static_cast<int>(ConnectionQuality::Good)) {
    StopCause& c = add(StopReason::ConnectionQuality);
    c.quality = s.quality;
    c.session = s.session;
  }
}

std::size_t Supervisor::format(const StopCause& v, char* buf, std::size_t size) const {
  int n = 0;
  const char* joint = joint_name(v.index);
  switch (v.reason) {
    case StopReason::None:
    case StopReason::LinkSilent:  // retired: nothing latches it
      n = std::snprintf(buf, size, "%s", "");
      break;
    case StopReason::SoftwareStop: n = std::snprintf(buf, size, "software stop requested by the operator"); break;
    case StopReason::EStopSmartPad: n = std::snprintf(buf, size, "smartPAD emergency stop active"); break;
    case StopReason::EStopExternal:
      n = std::snprintf(buf, size, "external emergency stop active (%s)",
                        v.channel_a && v.channel_b ? "channels A and B"
                        : v.channel_a              ? "channel A only"
                                                   : "channel B only");
      break;
    case StopReason::EStopPartner:
      n = std::snprintf(buf, size, "partner e-stop circuit open (partner robot's e-stop, or jumper plug removed)");
      break;
    case StopReason::RobotSafetyStop:
      n = std::snprintf(buf, size, "robot controller reports %s", to_string(v.safety));
      break;
    case StopReason::DrivesOff: n = std::snprintf(buf, size, "drive of %s is %s", joint, to_string(v.drive)); break;
    case StopReason::LinkLost: n = std::snprintf(buf, size, "session ended; no state received since"); break;
    case StopReason::NonFiniteState:
    case StopReason::NonFiniteCommand: {
      const char* label = v.field == CauseField::ControllerWrench ? (v.index >= 0 && v.index < 6 ? kWrenchComponents[v.index] : "")
                                                                  : joint;
      n = *label ? std::snprintf(buf, size, "%s %s = %g", to_string(v.field), label, v.value)
                 : std::snprintf(buf, size, "%s = %g", to_string(v.field), v.value);
      break;
    }
    case StopReason::CommandStepTooLarge:
      if (v.field != CauseField::PeriodS)
        n = std::snprintf(buf, size, "%s command step %.6g rad exceeds v_max*T = %.6g rad (%.1f deg/s * %.4g s)",
                          joint, v.value, v.limit, rad_to_deg(v.extra), v.limit / v.extra);
      else
        n = std::snprintf(buf, size, "period_s = %g is not a positive finite control period", v.value);
      break;
    case StopReason::JointLimitMargin:
      if (v.command)
        n = std::snprintf(buf, size, "%s commanded to %.6g deg, outside its range [%.2f, %.2f] deg", joint,
                          rad_to_deg(v.value), rad_to_deg(v.limit), rad_to_deg(v.extra));
      else
        n = std::snprintf(buf, size, "%s at %.6g deg, within %.2f deg of its limit %.2f deg", joint,
                          rad_to_deg(v.value), rad_to_deg(v.extra), rad_to_deg(v.limit));
      break;
    case StopReason::WrenchLimit: {
      const char* unit = v.torque ? "N m" : "N";
      n = std::snprintf(buf, size, "%s %.1f %s exceeds the limit %.1f %s", v.torque ? "torque" : "force", v.value, unit,
                        v.limit, unit);
      break;
    }
    case StopReason::ConnectionQuality:
      n = std::snprintf(buf, size, "FRI connection quality %s in %s; GOOD or better required", to_string(v.quality),
                        to_string(v.session));
      break;
  }
  if (n < 0) n = 0;
  return static_cast<std::size_t>(n) < size ? static_cast<std::size_t>(n) : size - 1;
}

std::string Supervisor::describe_cause(const StopCause& c) const {
  std::array<char, 160> buf{};
  return std::string(buf.data(), format(c, buf.data(), buf.size()));
}

void Supervisor::trip(const StopCause& v) {
  if (stopped()) {
    if (v.reason != reason_) further_causes_ |= bit(v.reason);
    return;
  }
  reason_ = v.reason;
  latched_ = v;
  detail_length_ = format(v, detail_.data(), detail_.size());
  stopped_at_s_ = last_time_s_;
}

bool Supervisor::check_state(const RobotState& state, const Wrench& controller_wrench) {
  // A state arrived: the link is alive again, whatever it did before.
  link_lost_ = false;
  if (std::isfinite(state.time_s)) last_time_s_ = state.time_s;
  last_wrench_ = controller_wrench;

  StopCauses v;
  state_violations(state, controller_wrench, v);
  for (const StopCause& c : v) trip(c);
  return !stopped();
}

bool Supervisor::check_command(const JointVector& command, const JointVector& previous_command, double period_s) {
  StopCause v;
  auto set = [&v](StopReason r, CauseField f, int index, double value, double limit = 0, double extra = 0) {
    v.reason = r;
    v.field = f;
    v.index = index;
    v.value = value;
    v.limit = limit;
    v.extra = extra;
  };
  if (const int i = first_non_finite(command); i >= 0) {
    set(StopReason::NonFiniteCommand, CauseField::Command, i, command[i]);
  } else if (const int j = first_non_finite(previous_command); j >= 0) {
    set(StopReason::NonFiniteCommand, CauseField::PreviousCommand, j, previous_command[j]);
  } else if (!finite_positive(period_s)) {
    set(StopReason::CommandStepTooLarge, CauseField::PeriodS, -1, period_s);
  } else {
    for (int k = 0; k < kJoints; ++k) {
      const double step = std::abs(command[k] - previous_command[k]), max_step = v_max_[k] * period_s;
      if (step > max_step + kStepToleranceRad) {
        set(StopReason::CommandStepTooLarge, CauseField::None, k, step, max_step, v_max_[k]);
        break;
      }
    }
    if (v.reason == StopReason::None) {
      for (int k = 0; k < kJoints; ++k) {
        if (command[k] < q_min_[k] || command[k] > q_max_[k]) {
          set(StopReason::JointLimitMargin, CauseField::None, k, command[k], q_min_[k], q_max_[k]);
          v.command = true;
          break;
        }
      }
    }
  }
  if (v.reason != StopReason::None) {
    trip(v);
    return false;
  }
  return !stopped();
}

void Supervisor::software_stop() {
  StopCause c;
  c.reason = StopReason::SoftwareStop;
  trip(c);
}

void Supervisor::link_lost() {
  link_lost_ = true;
  StopCause c;
  c.reason = StopReason::LinkLost;
  trip(c);
}

StopCauses Supervisor::present_causes(const RobotState& current) const {
  StopCauses v;
  state_violations(current, last_wrench_, v);
  return v;
}

bool Supervisor::only_joint_margin_persists(const RobotState& current) const {
  if (reason_ != StopReason::JointLimitMargin) return false;
  const StopCauses v = present_causes(current);
  return v.count == 1 && v.items[0].reason == StopReason::JointLimitMargin && !v.items[0].command;
}

bool Supervisor::causes_besides_joint_margin(const RobotState& current) const {
  for (const StopCause& c : present_causes(current))
    if (c.reason != StopReason::JointLimitMargin || c.command) return true;
  return false;
}

bool Supervisor::acknowledge(const RobotState& current, std::string* why, StopCauses* still) {
  if (why) why->clear();
  if (still) still->count = 0;
  if (!stopped()) return true;

  const StopCauses v = present_causes(current);
  if (!v.empty()) {
    if (still) *still = v;
    // Every cause, not the first and a count: the operator has to clear each one.
    if (why)
      for (const StopCause& c : v) {
        if (!why->empty()) *why += "; ";
        *why += std::string(code_name(c.reason)) + ": " + describe_cause(c);
      }
    return false;
  }

  reason_ = StopReason::None;
  latched_ = StopCause{};
  detail_length_ = 0;
  detail_[0] = '\0';
  stopped_at_s_ = kNaN;
  further_causes_ = 0;
  return true;
}

}  // namespace capek
