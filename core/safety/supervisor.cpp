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

int Supervisor::state_violations(const RobotState& s, const Wrench& wrench, Violations& out) const {
  int n = 0;
  auto add = [&](StopReason r) -> Violation& {
    out[n] = Violation{};
    out[n].reason = r;
    return out[n++];
  };

  // E-stops first: they also switch the drives off and the controller into a safety stop, and
  // the e-stop is the cause the operator has to act on.
  if (s.estop.smartpad) add(StopReason::EStopSmartPad);
  if (s.estop.external_channel_a || s.estop.external_channel_b) {
    add(StopReason::EStopExternal).what = s.estop.external_channel_a && s.estop.external_channel_b ? "channels A and B"
                                          : s.estop.external_channel_a                             ? "channel A only"
                                                                                                   : "channel B only";
  }
  if (s.estop.partner) add(StopReason::EStopPartner);

  if (s.safety != SafetyState::Normal) add(StopReason::RobotSafetyStop).what = to_string(s.safety);

  for (int i = 0; i < kJoints; ++i) {
    if (s.drives[i] != DriveState::Active) {
      Violation& v = add(StopReason::DrivesOff);
      v.label = names_[i].c_str();
      v.what = to_string(s.drives[i]);
      break;
    }
  }

  if (link_lost_) add(StopReason::LinkLost);

  {
    const JointVector* fields[] = {&s.q_rad, &s.q_commanded_rad, &s.tau_measured_nm, &s.tau_commanded_nm,
                                   &s.tau_ext_nm};
    const char* field_names[] = {"q_rad", "q_commanded_rad", "tau_measured_nm", "tau_commanded_nm", "tau_ext_nm"};
    bool found = false;
    if (!std::isfinite(s.time_s)) {  // the cycle's clock: trajectories are sampled at it
      Violation& v = add(StopReason::NonFiniteState);
      v.what = "time_s";
      v.value = s.time_s;
      found = true;
    }
    for (int f = 0; f < 5 && !found; ++f) {
      const int i = first_non_finite(*fields[f]);
      if (i < 0) continue;
      Violation& v = add(StopReason::NonFiniteState);
      v.what = field_names[f];
      v.label = names_[i].c_str();
      v.value = (*fields[f])[i];
      found = true;
    }
    for (int i = 0; i < 6 && !found; ++i) {
      if (std::isfinite(wrench[i])) continue;
      Violation& v = add(StopReason::NonFiniteState);
      v.what = "controller wrench";
      v.label = kWrenchComponents[i];
      v.value = wrench[i];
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
      Violation& v = add(StopReason::JointLimitMargin);
      v.label = names_[i].c_str();
      v.value = q;
      v.limit = low ? q_min_[i] : q_max_[i];
      v.extra = margin;
      break;
    }
  }

  if (wrench.allFinite()) {
    const double f = wrench.head<3>().norm(), m = wrench.tail<3>().norm();
    if (f > settings_.wrench_force_limit_n) {
      Violation& v = add(StopReason::WrenchLimit);
      v.what = "force";
      v.label = "N";
      v.value = f;
      v.limit = settings_.wrench_force_limit_n;
    } else if (m > settings_.wrench_torque_limit_nm) {
      Violation& v = add(StopReason::WrenchLimit);
      v.what = "torque";
      v.label = "N m";
      v.value = m;
      v.limit = settings_.wrench_torque_limit_nm;
    }
  }

  // Outside commanding the quality only decides whether FRI lets commanding start; the
  // simulated link reports EXCELLENT, so this never fires there.
  if (settings_.require_quality_good && commanding(s.session) &&
      static_cast<int>(s.quality) < static_cast<int>(ConnectionQuality::Good)) {
    Violation& v = add(StopReason::ConnectionQuality);
    v.what = to_string(s.quality);
    v.label = to_string(s.session);
  }
  return n;
}

std::size_t Supervisor::format(const Violation& v, char* buf, std::size_t size) const {
  int n = 0;
  switch (v.reason) {
    case StopReason::None:
    case StopReason::LinkSilent:  // retired: nothing latches it
      n = std::snprintf(buf, size, "%s", "");
      break;
    case StopReason::SoftwareStop: n = std::snprintf(buf, size, "software stop requested by the operator"); break;
    case StopReason::EStopSmartPad: n = std::snprintf(buf, size, "smartPAD emergency stop active"); break;
    case StopReason::EStopExternal: n = std::snprintf(buf, size, "external emergency stop active (%s)", v.what); break;
    case StopReason::EStopPartner:
      n = std::snprintf(buf, size, "partner e-stop circuit open (partner robot's e-stop, or jumper plug removed)");
      break;
    case StopReason::RobotSafetyStop: n = std::snprintf(buf, size, "robot controller reports %s", v.what); break;
    case StopReason::DrivesOff: n = std::snprintf(buf, size, "drive of %s is %s", v.label, v.what); break;
    case StopReason::LinkLost: n = std::snprintf(buf, size, "session ended; no state received since"); break;
    case StopReason::NonFiniteState:
      n = *v.label ? std::snprintf(buf, size, "%s %s = %g", v.what, v.label, v.value)
                   : std::snprintf(buf, size, "%s = %g", v.what, v.value);
      break;
    case StopReason::NonFiniteCommand:
      if (*v.label)
        n = std::snprintf(buf, size, "%s %s = %g", v.what, v.label, v.value);
      else
        n = std::snprintf(buf, size, "%s = %g", v.what, v.value);
      break;
    case StopReason::CommandStepTooLarge:
      if (*v.label)
        n = std::snprintf(buf, size, "%s command step %.6g rad exceeds v_max*T = %.6g rad (%.1f deg/s * %.4g s)",
                          v.label, v.value, v.limit, rad_to_deg(v.extra), v.limit / v.extra);
      else
        n = std::snprintf(buf, size, "period_s = %g is not a positive finite control period", v.value);
      break;
    case StopReason::JointLimitMargin:
      if (v.command)
        n = std::snprintf(buf, size, "%s commanded to %.6g deg, outside its range [%.2f, %.2f] deg", v.label,
                          rad_to_deg(v.value), rad_to_deg(v.limit), rad_to_deg(v.extra));
      else
        n = std::snprintf(buf, size, "%s at %.6g deg, within %.2f deg of its limit %.2f deg", v.label,
                          rad_to_deg(v.value), rad_to_deg(v.extra), rad_to_deg(v.limit));
      break;
    case StopReason::WrenchLimit:
      n = std::snprintf(buf, size, "%s %.1f %s exceeds the limit %.1f %s", v.what, v.value, v.label, v.limit, v.label);
      break;
    case StopReason::ConnectionQuality:
      n = std::snprintf(buf, size, "FRI connection quality %s in %s; GOOD or better required", v.what, v.label);
      break;
  }
  if (n < 0) n = 0;
  return static_cast<std::size_t>(n) < size ? static_cast<std::size_t>(n) : size - 1;
}

void Supervisor::trip(const Violation& v) {
  if (stopped()) {
    if (v.reason != reason_) further_causes_ |= bit(v.reason);
    return;
  }
  reason_ = v.reason;
  detail_length_ = format(v, detail_.data(), detail_.size());
  stopped_at_s_ = last_time_s_;
}

bool Supervisor::check_state(const RobotState& state, const Wrench& controller_wrench) {
  // A state arrived: the link is alive again, whatever it did before.
  link_lost_ = false;
  if (std::isfinite(state.time_s)) last_time_s_ = state.time_s;
  last_wrench_ = controller_wrench;

  Violations v;
  const int n = state_violations(state, controller_wrench, v);
  for (int i = 0; i < n; ++i) trip(v[i]);
  return !stopped();
}

bool Supervisor::check_command(const JointVector& command, const JointVector& previous_command, double period_s) {
  Violation v;
  if (const int i = first_non_finite(command); i >= 0) {
    v = {StopReason::NonFiniteCommand, "command", names_[i].c_str(), command[i]};
  } else if (const int j = first_non_finite(previous_command); j >= 0) {
    v = {StopReason::NonFiniteCommand, "previous command", names_[j].c_str(), previous_command[j]};
  } else if (!finite_positive(period_s)) {
    v = {StopReason::CommandStepTooLarge, "period_s", "", period_s};
  } else {
    for (int k = 0; k < kJoints; ++k) {
      const double step = std::abs(command[k] - previous_command[k]), max_step = v_max_[k] * period_s;
      if (step > max_step + kStepToleranceRad) {
        v = {StopReason::CommandStepTooLarge, "", names_[k].c_str(), step, max_step, v_max_[k]};
        break;
      }
    }
    if (v.reason == StopReason::None) {
      for (int k = 0; k < kJoints; ++k) {
        if (command[k] < q_min_[k] || command[k] > q_max_[k]) {
          v = {StopReason::JointLimitMargin, "", names_[k].c_str(), command[k], q_min_[k], q_max_[k], true};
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
  trip({StopReason::SoftwareStop});
}

void Supervisor::link_lost() {
  link_lost_ = true;
  trip({StopReason::LinkLost});
}

bool Supervisor::only_joint_margin_persists(const RobotState& current) const {
  if (reason_ != StopReason::JointLimitMargin) return false;
  Violations v;
  const int n = state_violations(current, last_wrench_, v);
  return n == 1 && v[0].reason == StopReason::JointLimitMargin && !v[0].command;
}

bool Supervisor::causes_besides_joint_margin(const RobotState& current) const {
  Violations v;
  const int n = state_violations(current, last_wrench_, v);
  for (int i = 0; i < n; ++i)
    if (v[i].reason != StopReason::JointLimitMargin || v[i].command) return true;
  return false;
}

bool Supervisor::acknowledge(const RobotState& current, std::string* why) {
  if (why) why->clear();
  if (!stopped()) return true;

  Violations v;
  const int n = state_violations(current, last_wrench_, v);
  if (n > 0) {
    if (why) {
      std::array<char, 160> buf{};
      const std::size_t len = format(v[0], buf.data(), buf.size());
      *why = std::string(code_name(v[0].reason)) + ": " + std::string(buf.data(), len);
      if (n > 1) *why += " (and " + std::to_string(n - 1) + " more)";
    }
    return false;
  }

  reason_ = StopReason::None;
  detail_length_ = 0;
  detail_[0] = '\0';
  stopped_at_s_ = kNaN;
  further_causes_ = 0;
  return true;
}

}  // namespace capek
