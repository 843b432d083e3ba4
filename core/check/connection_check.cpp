#include "check/connection_check.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "config/io_box.hpp"
#include "control/controller_settings.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_session.hpp"
#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "record/meta_json.hpp"

namespace capek {
namespace {

std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

using A = Phrase::Arg;

// printf's %+.*f: a figure whose sign matters (a drift, an offset), "+" written for a positive one.
A signed_f(double v, int decimals) {
  if (std::signbit(v)) return A::f(v, decimals);
  return Phrase(CAPEK_PHRASE("check", "+%1"), {A::f(v, decimals)});
}

bool commanding(SessionState s) {
  return s == SessionState::CommandingWait || s == SessionState::CommandingActive;
}

const char* mode_text(OperationMode m) {
  switch (m) {
    case OperationMode::Test1: return "T1";
    case OperationMode::Test2: return "T2";
    case OperationMode::Automatic: return "AUT";
  }
  return "?";
}

const char* control_text(ControlMode m) {
  switch (m) {
    case ControlMode::Position: return "POSITION";
    case ControlMode::CartesianImpedance: return "CARTESIAN_IMPEDANCE";
    case ControlMode::JointImpedance: return "JOINT_IMPEDANCE";
    case ControlMode::None: return "NO_CONTROL";
  }
  return "?";
}

// The hint as data and in English, the one way each finding gets one.
void set_hint(CheckFinding& f, CheckHint h, const std::string& tool = {}) {
  f.hint_code = h;
  f.hint_tool = tool;
  f.hint = to_string(h, tool);
}

CheckFinding finding(std::string key, std::string title) {
  CheckFinding f;
  f.key = std::move(key);
  f.title = std::move(title);
  return f;
}

// The value at quantile p (0–1) of v (copied, sorted); NaN when empty.
double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

double local_unix_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string to_string(CheckHint h, const std::string& tool) {
  switch (h) {
    case CheckHint::None: return {};
    case CheckHint::StartFri:
      return "Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.";
    case CheckHint::SendPeriodConfig:
      return "Check the FRI configuration (setSendPeriodMilliSec) of the robot application.";
    case CheckHint::PeriodNotAllowed:
      return "Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.";
    case CheckHint::SessionEnds:
      return "Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.";
    case CheckHint::Network:
      return "Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.";
    case CheckHint::RepliesMissing:
      return "Replies were missing: look at this PC's load and the network; run the check again.";
    case CheckHint::IdlePc:
      return "Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.";
    case CheckHint::HoldPosition:
      return "Run the check while the robot application holds its position (positionHold).";
    case CheckHint::ReleaseStop:
      return "Release the stop and acknowledge it on the smartPAD before commanding.";
    case CheckHint::FriConfig:
      return "Check the robot application's FRI configuration.";
    case CheckHint::KeepMode:
      return "Keep the mode selector in one position while the cell runs.";
    case CheckHint::SwitchToAut:
      return "Switch to AUT for the cell's runs (T1 is fine for a first careful motion).";
    case CheckHint::DrivesOn:
      return "Switch the drives on (the robot application's motion enables them) and check again.";
    case CheckHint::PositionHold:
      return "Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.";
    case CheckHint::AwayFromLimit:
      return "Move the robot away from the limit on the smartPAD (or with the console's limit recovery).";
    case CheckHint::FartherFromLimits:
      return "Start from a pose farther from the limits (the cell's P3).";
    case CheckHint::EStopIo:
      return "Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.";
    case CheckHint::ReleaseEStop:
      return "Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.";
    case CheckHint::IoBoxIo:
      return "Add IOBox.Terminals to the FRI I/O configuration.";
    case CheckHint::IoWiring:
      return "Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).";
    case CheckHint::BrushOff:
      return "Switch the brush output off on the smartPAD.";
    case CheckHint::ClockSync:
      return "Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.";
    case CheckHint::Calibrate:
      return "Check which tool is mounted, or run `capek calibrate --tool " + tool +
             " --out FILE --robot HOST` and use the calibrated file.";
  }
  return {};
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Warn: return "warn";
    case Verdict::Fail: return "fail";
  }
  return "?";
}

const CheckFinding* CheckReport::find(const std::string& key) const {
  for (const auto& f : findings)
    if (f.key == key) return &f;
  return nullptr;
}

ConnectionCheck::ConnectionCheck(const RobotDescription& robot, CheckSettings settings)
    : robot_(robot), settings_(std::move(settings)) {
  samples_.reserve(static_cast<std::size_t>(std::clamp(settings_.seconds / 0.001, 16.0, 1e6)));
}

double ConnectionCheck::elapsed_s() const {
  return samples_.empty() ? 0 : samples_.back().t_s - samples_.front().t_s;
}

void ConnectionCheck::observe(const RobotState& s, double local_s, double unix_s) {
  CheckSample c;
  c.t_s = s.time_s;
  c.local_s = local_s;
  c.unix_s = unix_s;
  c.stamp_s = s.controller_stamp_s;
  c.session = s.session;
  c.quality = s.quality;
  if (samples_.empty()) q_min_ = q_max_ = s.q_rad;
  samples_.push_back(c);
  q_min_ = q_min_.cwiseMin(s.q_rad);
  q_max_ = q_max_.cwiseMax(s.q_rad);
  if (s.safety != SafetyState::Normal) {
    safety_abnormal_ = true;
    worst_safety_ = std::max(worst_safety_, s.safety);
  }
  if (!s.drives_active()) drives_not_active_ = true;
  safety_unreported_ |= !s.reported.safety;
  mode_unreported_ |= !s.reported.operation_mode;
  control_unreported_ |= !s.reported.control_mode;
  drives_unreported_ |= !s.reported.drives;
  tau_ext_unreported_ |= !s.reported.tau_ext;
  estop_unreported_ |= !s.reported.estop;
  io_unreported_ |= !s.reported.io;
  if (samples_.size() > 1) {
    operation_mode_changed_ |= s.operation_mode != last_.operation_mode;
    control_mode_changed_ |= s.control_mode != last_.control_mode;
  }
  if (s.estop.any()) estop_active_ = true;
  estop_seen_.smartpad |= s.estop.smartpad;
  estop_seen_.external_channel_a |= s.estop.external_channel_a;
  estop_seen_.external_channel_b |= s.estop.external_channel_b;
  estop_seen_.partner |= s.estop.partner;
  brush_on_ |= s.brush_output;
  if (s.reported.io && s.reported.estop) {
    // The I/O box's normally-closed circuits read 1 while whole: a circuit the terminals show open
    // while its named e-stop says inactive (or the reverse) is a wiring or configuration fault.
    const IoBox& box = IoBox::builtin();
    const std::pair<IoRole, bool> circuits[] = {{IoRole::EStopExternalA, s.estop.external_channel_a},
                                                {IoRole::EStopExternalB, s.estop.external_channel_b},
                                                {IoRole::EStopPartner, s.estop.partner}};
    for (const auto& [role, active] : circuits) {
      bool open = false;
      for (int i : box.indexes_of(role))
        if (box.signals[static_cast<std::size_t>(i)].normally_closed && !s.io[static_cast<std::size_t>(i)]) open = true;
      if (open != active) {
        if (io_inconsistent_ == 0)
          io_inconsistent_what_ =
              Phrase(CAPEK_PHRASE("check", "%1: terminals %2, named circuit %3"),
                     {role == IoRole::EStopExternalA   ? Phrase(CAPEK_PHRASE("check", "external A"))
                      : role == IoRole::EStopExternalB ? Phrase(CAPEK_PHRASE("check", "external B"))
                                                       : Phrase(CAPEK_PHRASE("check", "partner")),
                      open ? Phrase(CAPEK_PHRASE("check", "open")) : Phrase(CAPEK_PHRASE("check", "closed")),
                      active ? Phrase(CAPEK_PHRASE("check", "active")) : Phrase(CAPEK_PHRASE("check", "inactive"))});
        ++io_inconsistent_;
        break;
      }
    }
  }
  // τ_ext as the loop reads it: (Jᵀ)⁺ τ_ext at the flange point, base frame; against the tool.
  const KinematicState fk = forward_kinematics(robot_, s.q_rad);
  PseudoInverses pinv;
  static const DampingSettings dls = ControllerSettings{}.dls;  // the loop's own
  damped_pseudo_inverses(flange_jacobian(fk), dls, pinv);
  const Wrench raw = pinv.jt_pinv * s.tau_ext_nm;
  const Eigen::Matrix3d& r = fk.flange.linear();
  const ToolCompensation tool(settings_.tool);
  const Wrench expected = tool.gravity_wrench(r) + rotate_wrench(r, tool.wrench_offset());
  tau_ext_sum_ += s.tau_ext_nm;
  wrench_raw_sum_ += raw;
  expected_sum_ += expected;
  residual_flange_sum_ += r.transpose() * (raw - expected).head<3>();
  last_ = s;
}

CheckReport ConnectionCheck::evaluate(const CheckLinkFigures& link) const {
  CheckReport rep;
  rep.link = link.description;
  rep.tool = settings_.tool_label;
  rep.robot_name = robot_.name;
  rep.states = samples_.size();
  rep.duration_s = elapsed_s();
  const auto add = [&rep](CheckFinding f) {
    rep.verdict = std::max(rep.verdict, f.verdict);
    rep.findings.push_back(std::move(f));
  };
  if (samples_.empty()) {
    CheckFinding f = finding("connection", "Connection");
    f.verdict = Verdict::Fail;
    f.figure = Phrase(CAPEK_PHRASE("check", "no monitoring message"));
    // The link's own reason as the link gave it.
    f.detail = link.end_reason.empty() ? Phrase(CAPEK_PHRASE("check", "the controller sent nothing")) : Phrase(link.end_reason);
    set_hint(f, CheckHint::StartFri);
    add(std::move(f));
    return rep;
  }
  const std::size_t n = samples_.size();
  for (const auto& c : samples_)
    if (commanding(c.session) && !rep.commanding_seen) {
      rep.commanding_seen = true;
      rep.commanding_from_s = c.t_s - samples_.front().t_s;
    }
  rep.max_joint_motion_rad = (q_max_ - q_min_).maxCoeff();

  // 1. The period.
  const double send_period_s = link.send_period_ms * 1e-3;
  const double period_s = send_period_s * std::max<std::uint32_t>(link.receive_multiplier, 1);
  {
    CheckFinding f = finding("period", "Period and receive multiplier");
    f.values = {{"send_period_ms", link.send_period_ms},
                {"receive_multiplier", link.receive_multiplier},
                {"period_ms", period_s * 1e3},
                {"settings_period_ms", settings_.controller.period_s * 1e3}};
    if (link.send_period_ms == 0) {
      f.verdict = Verdict::Fail;
      f.figure = Phrase(CAPEK_PHRASE("check", "sendPeriod not reported"));
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages carry no sendPeriod"));
      set_hint(f, CheckHint::SendPeriodConfig);
    } else {
      const double settings_period_s = settings_.controller.period_s;
      f.figure = Phrase(
          CAPEK_PHRASE("check", "sendPeriod %1 ms × receiveMultiplier %2 = %3 ms (the controller settings' period: %4 ms)"),
          {link.send_period_ms, link.receive_multiplier, A::g(period_s * 1e3), A::g(settings_period_s * 1e3)});
      ControllerSettings at = settings_.controller;
      Phrase why;
      if (!fri::follow_robot_period(period_s, at, &why)) {
        f.verdict = Verdict::Fail;
        f.detail = Phrase(CAPEK_PHRASE("check", "%1: a commanding session would be refused"), {why});
        set_hint(f, CheckHint::PeriodNotAllowed);
      } else if (fri::session_period_matches(period_s, settings_period_s)) {
        f.detail = Phrase(CAPEK_PHRASE("check", "the loop runs at the session's period"));
      } else {
        f.detail = Phrase(CAPEK_PHRASE("check", "the loop follows the session's period (its settings say %1 ms; the filters are sized for the session's)"),
                          {A::g(settings_period_s * 1e3)});
      }
    }
    add(std::move(f));
  }

  // 2. Quality over the run.
  {
    CheckFinding f = finding("quality", "Connection quality");
    std::array<std::size_t, 4> count{};
    std::size_t below_after_good = 0;
    double good_at = std::numeric_limits<double>::quiet_NaN();
    for (const auto& c : samples_) {
      ++count[static_cast<std::size_t>(c.quality)];
      if (std::isnan(good_at) && c.quality >= ConnectionQuality::Good) good_at = c.t_s - samples_.front().t_s;
      if (!std::isnan(good_at) && c.quality < ConnectionQuality::Good) ++below_after_good;
    }
    const auto pct = [&](ConnectionQuality q) { return 100.0 * static_cast<double>(count[static_cast<int>(q)]) / n; };
    f.values = {{"excellent_percent", pct(ConnectionQuality::Excellent)},
                {"good_percent", pct(ConnectionQuality::Good)},
                {"fair_percent", pct(ConnectionQuality::Fair)},
                {"poor_percent", pct(ConnectionQuality::Poor)},
                {"good_after_s", good_at},
                {"below_good_after_good", below_after_good},
                {"final", to_string(last_.quality)},
                {"ended_early", link.ended_early}};
    f.figure = Phrase(CAPEK_PHRASE("check", "EXCELLENT %1 %, GOOD %2 %, FAIR %3 %, POOR %4 % of %5 states; last %6"),
                      {A::f(pct(ConnectionQuality::Excellent), 1), A::f(pct(ConnectionQuality::Good), 1),
                       A::f(pct(ConnectionQuality::Fair), 1), A::f(pct(ConnectionQuality::Poor), 1), n,
                       to_string(last_.quality)});
    if (link.ended_early) {
      f.verdict = Verdict::Fail;
      f.detail = Phrase(CAPEK_PHRASE("check", "the session ended after %1 s: %2"), {A::f(rep.duration_s, 2), link.end_reason});
      set_hint(f, CheckHint::SessionEnds);
    } else if (std::isnan(good_at)) {
      f.verdict = Verdict::Fail;
      f.detail = Phrase(CAPEK_PHRASE("check", "the quality never reached GOOD: the controller would not allow commanding"));
      set_hint(f, CheckHint::Network);
    } else if (below_after_good > 0) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "reached GOOD after %1 s, then fell below it in %2 states (a commanding session stops on it)"),
                        {A::f(good_at, 2), below_after_good});
      set_hint(f, CheckHint::RepliesMissing);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "GOOD or better from %1 s on (the controller's own ramp-up before it)"), {A::f(good_at, 2)});
    }
    add(std::move(f));
  }

  // 3. Reply latency and missed periods.
  {
    CheckFinding f = finding("latency", "Reply latency and missed periods");
    std::uint64_t lost = 0;
    if (send_period_s > 0)
      for (std::size_t k = 1; k < n; ++k) {
        const double periods = std::round((samples_[k].t_s - samples_[k - 1].t_s) / send_period_s);
        const double expected = std::max<std::uint32_t>(link.receive_multiplier, 1);
        if (periods > expected) lost += static_cast<std::uint64_t>(periods - expected);
      }
    const bool p999_capped = link.latency_p999_us > link.latency_cap_us;
    f.values = {{"p50_us", link.latency_p50_us},         {"p999_us", link.latency_p999_us},
                {"p999_at_least", p999_capped},          {"late_replies", link.late_replies},
                {"missed_periods", lost},                 {"received", link.received},
                {"answered", link.answered}};
    // A p99.9 in the histogram's last bin is known only as at least its start.
    const A p999 = p999_capped ? A(Phrase(CAPEK_PHRASE("check", "≥ %1"), {A::f(link.latency_cap_us, 0)}))
                               : A::f(link.latency_p999_us, 0);
    f.figure = Phrase(CAPEK_PHRASE("check", "p50 %1 µs, p99.9 %2 µs; %3 late replies (the hold sent instead), %4 periods missed (lost, or held by the link while the check was late); %5 answered of %6 received"),
                      {A::f(link.latency_p50_us, 0), p999, link.late_replies, lost, link.answered, link.received});
    const double limit_us = settings_.latency_warn_fraction * period_s * 1e6;
    const bool slow = period_s > 0 && (p999_capped ? link.latency_cap_us >= limit_us : link.latency_p999_us > limit_us);
    if (link.late_replies > 0 || lost > 0 || slow) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "periods were missed or replies slow (p99.9 limit %1 µs: %2 % of the period)"),
                        {A::f(limit_us, 0), A::f(100 * settings_.latency_warn_fraction, 0)});
      set_hint(f, CheckHint::IdlePc);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "no period missed; p99.9 below %1 % of the period (%2 µs)"),
                        {A::f(100 * settings_.latency_warn_fraction, 0), A::f(limit_us, 0)});
    }
    add(std::move(f));
  }

  // 4. The session: what the application did, and that nothing moved.
  {
    CheckFinding f = finding("session", "Session and motion");
    std::string states;
    std::array<bool, 5> seen{};
    for (const auto& c : samples_) seen[static_cast<std::size_t>(c.session)] = true;
    for (int k = 0; k < 5; ++k)
      if (seen[static_cast<std::size_t>(k)]) states += std::string(states.empty() ? "" : ", ") + to_string(static_cast<SessionState>(k));
    f.values = {{"states", states},
                {"commanding_seen", rep.commanding_seen},
                {"commanding_from_s", rep.commanding_from_s},
                {"max_joint_motion_deg", rad_to_deg(rep.max_joint_motion_rad)}};
    f.figure = Phrase(CAPEK_PHRASE("check", "%1; measured joints moved at most %2° over %3 s"),
                      {states, A::f(rad_to_deg(rep.max_joint_motion_rad), 3), A::f(rep.duration_s, 2)});
    const Phrase answered =
        rep.commanding_seen
            ? Phrase(CAPEK_PHRASE("check", "The application entered commanding at %1 s: the check answered with the held position (the interpolator's pose), an overlay of zero."),
                     {A::f(rep.commanding_from_s, 2)})
            : Phrase(CAPEK_PHRASE("check", "Monitoring only: the check sent the monitoring reply."));
    if (rep.max_joint_motion_rad > settings_.rest_motion_rad) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "%1 The robot moved more than %2° (its own application moved it): the figures at rest are not judged"),
                        {answered, A::f(rad_to_deg(settings_.rest_motion_rad), 1)});
      set_hint(f, CheckHint::HoldPosition);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "%1 The robot stood still"), {answered});
    }
    add(std::move(f));
  }

  // 5. Safety, operation mode, drives, control mode.
  {
    CheckFinding f = finding("safety", "Safety state");
    f.values = {{"state", to_string(worst_safety_)}, {"reported", !safety_unreported_}};
    // The protocol's names of the states (ESTOP…, NORMAL) as they are.
    f.figure = safety_abnormal_ ? Phrase(CAPEK_PHRASE("check", "%1 during the run"), {to_string(worst_safety_)})
                                : Phrase(to_string(last_.safety));
    if (safety_abnormal_) {
      f.verdict = Verdict::Fail;
      f.detail = Phrase(CAPEK_PHRASE("check", "the robot reported a safety stop"));
      set_hint(f, CheckHint::ReleaseStop);
    } else if (safety_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages did not carry the safety state"));
      set_hint(f, CheckHint::FriConfig);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "normal operation throughout"));
    }
    add(std::move(f));
  }
  {
    CheckFinding f = finding("operation_mode", "Operation mode");
    f.values = {{"mode", mode_text(last_.operation_mode)}, {"changed", operation_mode_changed_}};
    f.figure = Phrase(mode_text(last_.operation_mode));  // the protocol's name
    if (mode_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages did not carry the operation mode"));
    } else if (operation_mode_changed_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the operation mode changed during the check"));
      set_hint(f, CheckHint::KeepMode);
    } else if (last_.operation_mode != OperationMode::Automatic) {
      f.verdict = Verdict::Warn;
      f.detail = last_.operation_mode == OperationMode::Test1
                     ? Phrase(CAPEK_PHRASE("check", "T1: the controller limits the speed to 250 mm/s and the enabling switch must be held; the cell's runs are made for AUT"))
                     : Phrase(CAPEK_PHRASE("check", "T2: test mode at full speed with the enabling switch held; the cell's runs are made for AUT"));
      set_hint(f, CheckHint::SwitchToAut);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "automatic: the cell's runs are made for it"));
    }
    add(std::move(f));
  }
  {
    CheckFinding f = finding("drives", "Drives");
    std::string d;
    for (int i = 0; i < kJoints; ++i)
      d += std::string(i ? " " : "") + "A" + std::to_string(i + 1) + " " + to_string(last_.drives[static_cast<std::size_t>(i)]);
    f.values = {{"all_active", !drives_not_active_}};
    f.figure = Phrase(d);  // the protocol's names of the drive states
    if (drives_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages did not carry the seven drive states"));
    } else if (drives_not_active_) {
      f.verdict = Verdict::Fail;
      f.detail = Phrase(CAPEK_PHRASE("check", "a drive was not ACTIVE during the check: nothing can move"));
      set_hint(f, CheckHint::DrivesOn);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "all seven ACTIVE throughout"));
    }
    add(std::move(f));
  }
  {
    CheckFinding f = finding("control_mode", "Control mode");
    f.values = {{"mode", control_text(last_.control_mode)}, {"changed", control_mode_changed_}};
    f.figure = Phrase(control_text(last_.control_mode));  // the protocol's name
    if (control_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages did not carry the control mode"));
    } else if (last_.control_mode == ControlMode::Position) {
      f.detail = Phrase(CAPEK_PHRASE("check", "suitable: the admittance commands joint positions, which position control follows stiffly (the thesis's set-up)"));
    } else if (last_.control_mode == ControlMode::JointImpedance) {
      f.detail = Phrase(CAPEK_PHRASE("check", "suitable: joint positions through the robot's joint springs (also the mode a torque overlay needs); the springs add their compliance to the admittance's"));
    } else {
      f.verdict = Verdict::Warn;
      f.detail = last_.control_mode == ControlMode::CartesianImpedance
                     ? Phrase(CAPEK_PHRASE("check", "not suitable: a Cartesian spring between the commanded joints and the robot changes the admittance's stiffness"))
                     : Phrase(CAPEK_PHRASE("check", "no control mode: the application's motion sets none"));
      set_hint(f, CheckHint::PositionHold);
    }
    add(std::move(f));
  }

  // 6. Joints against the model's limits.
  {
    CheckFinding f = finding("joints", "Joints and limit margins");
    double worst = std::numeric_limits<double>::infinity();
    int worst_joint = 0;
    nlohmann::ordered_json q = nlohmann::ordered_json::array(), margins = nlohmann::ordered_json::array();
    std::string table;
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& j = robot_.joints[static_cast<std::size_t>(i)];
      const double margin = std::min(q_min_[i] - j.position_min_rad, j.position_max_rad - q_max_[i]);
      q.push_back(rad_to_deg(last_.q_rad[i]));
      margins.push_back(rad_to_deg(margin));
      if (margin < worst) {
        worst = margin;
        worst_joint = i;
      }
    }
    f.values = {{"q_deg", q}, {"margin_deg", margins}, {"worst_joint", worst_joint + 1},
                {"worst_margin_deg", rad_to_deg(worst)},
                {"stop_margin_deg", rad_to_deg(settings_.joint_stop_margin_rad)},
                {"warn_margin_deg", rad_to_deg(settings_.joint_warn_margin_rad)}};
    f.figure = Phrase(CAPEK_PHRASE("check", "smallest margin A%1 %2° (limits of %3)"),
                      {worst_joint + 1, A::f(rad_to_deg(worst), 1), robot_.name});
    if (worst < settings_.joint_stop_margin_rad) {
      f.verdict = Verdict::Fail;
      f.detail = Phrase(CAPEK_PHRASE("check", "A%1 is within the supervisor's %2° margin (or beyond its limit): the loop would stop at once"),
                        {worst_joint + 1, A::f(rad_to_deg(settings_.joint_stop_margin_rad), 0)});
      set_hint(f, CheckHint::AwayFromLimit);
    } else if (worst < settings_.joint_warn_margin_rad) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "A%1 is within %2° of its limit: little room for the cleaning's motion"),
                        {worst_joint + 1, A::f(rad_to_deg(settings_.joint_warn_margin_rad), 0)});
      set_hint(f, CheckHint::FartherFromLimits);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "every joint at least %1° inside its limits"),
                        {A::f(rad_to_deg(settings_.joint_warn_margin_rad), 0)});
    }
    add(std::move(f));
  }

  // 7. τ_ext at rest against the tool file.
  {
    CheckFinding f = finding("payload", "Payload (τ_ext at rest against the tool file)");
    const double k = 1.0 / static_cast<double>(n);
    const Wrench raw = wrench_raw_sum_ * k, expected = expected_sum_ * k;
    const Eigen::Vector3d residual_base = (raw - expected).head<3>();
    const Eigen::Vector3d residual_flange = residual_flange_sum_ * k;
    const double mismatch = residual_base.norm();
    // A weight reads as f = m·g (down): extra mass on the flange makes the residual's z negative.
    const double mass_kg = residual_base.z() / kGravityZ;
    f.values = {{"tool", settings_.tool_label},
                {"tool_mass_kg", settings_.tool.total_mass()},
                {"measured_force_n", raw.head<3>().norm()},
                {"expected_force_n", expected.head<3>().norm()},
                {"mismatch_n", mismatch},
                {"mismatch_flange_n", json_numbers(residual_flange)},
                {"mass_mismatch_kg", mass_kg},
                {"tau_ext_nm", json_numbers(JointVector(tau_ext_sum_ * k))},
                {"threshold_n", settings_.payload_warn_n}};
    f.figure = Phrase(CAPEK_PHRASE("check", "mismatch %1 N at the flange (flange frame [%2, %3, %4] N; ≈ %5 kg): measured %6 N, tool file '%7' %8 N"),
                      {A::f(mismatch, 2), A::f(residual_flange.x(), 2), A::f(residual_flange.y(), 2),
                       A::f(residual_flange.z(), 2), signed_f(mass_kg, 3), A::f(raw.head<3>().norm(), 2),
                       settings_.tool_label, A::f(expected.head<3>().norm(), 2)});
    if (tau_ext_unreported_) {
      f.verdict = Verdict::Warn;
      f.figure = Phrase(CAPEK_PHRASE("check", "τ_ext not reported"));
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages did not carry the external torques"));
    } else if (rep.max_joint_motion_rad > settings_.rest_motion_rad) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "not judged: the robot moved during the check"));
    } else if (mismatch > settings_.payload_warn_n) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "above %1 N: the tool file does not describe what is mounted (the cleaning presses 10 N)"),
                        {A::f(settings_.payload_warn_n, 0)});
      set_hint(f, CheckHint::Calibrate, settings_.tool_label);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "within %1 N of the tool file's weight"), {A::f(settings_.payload_warn_n, 0)});
    }
    add(std::move(f));
  }

  // 8. E-stop circuits and I/O box signals.
  {
    CheckFinding f = finding("estop", "E-stop circuits");
    const EStopInputs& e = last_.estop;
    f.values = {{"smartpad", e.smartpad},
                {"external_a", e.external_channel_a},
                {"external_b", e.external_channel_b},
                {"partner", e.partner},
                {"active_during_run", estop_active_}};
    const auto word = [](bool active) {
      return active ? Phrase(CAPEK_PHRASE("check", "ACTIVE")) : Phrase(CAPEK_PHRASE("check", "released"));
    };
    f.figure = Phrase(CAPEK_PHRASE("check", "smartPAD %1, external A %2, external B %3, partner %4"),
                      {word(e.smartpad), word(e.external_channel_a), word(e.external_channel_b), word(e.partner)});
    if (estop_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's FRI I/O did not carry the four EStop.* circuits"));
      set_hint(f, CheckHint::EStopIo);
    } else if (estop_active_) {
      f.verdict = Verdict::Fail;
      std::string which;
      if (estop_seen_.smartpad) which += " smartPAD";
      if (estop_seen_.external_channel_a) which += " external-A";
      if (estop_seen_.external_channel_b) which += " external-B";
      if (estop_seen_.partner) which += " partner";
      f.detail = Phrase(CAPEK_PHRASE("check", "an e-stop was active during the check:%1"), {which});  // the circuits' names
      set_hint(f, CheckHint::ReleaseEStop);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "all four circuits released throughout"));
    }
    add(std::move(f));
  }
  {
    CheckFinding f = finding("io", "I/O box signals");
    std::string set;
    int count = 0;
    for (int i = 0; i < kIoSignals; ++i)
      if (last_.io[static_cast<std::size_t>(i)]) {
        set += std::string(set.empty() ? "" : ",") + std::to_string(i + 1);
        ++count;
      }
    f.values = {{"terminals_set", set}, {"count", count}, {"brush_output_on", brush_on_},
                {"inconsistent_states", io_inconsistent_}};
    f.figure = Phrase(CAPEK_PHRASE("check", "%1 of %2 terminals set (%3); brush output %4"),
                      {count, kIoSignals, set.empty() ? A(Phrase(CAPEK_PHRASE("check", "none"))) : A(set),
                       brush_on_ ? Phrase(CAPEK_PHRASE("check", "ON")) : Phrase(CAPEK_PHRASE("check", "off"))});
    if (io_unreported_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's FRI I/O did not carry IOBox.Terminals"));
      set_hint(f, CheckHint::IoBoxIo);
    } else if (io_inconsistent_ > 0) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "in %1 states the terminals contradicted the e-stop circuits (%2)"),
                        {io_inconsistent_, io_inconsistent_what_});
      set_hint(f, CheckHint::IoWiring);
    } else if (brush_on_) {
      f.verdict = Verdict::Warn;
      f.detail = Phrase(CAPEK_PHRASE("check", "the brush motor's output was on while nothing was commanded"));
      set_hint(f, CheckHint::BrushOff);
    } else {
      f.detail = Phrase(CAPEK_PHRASE("check", "the e-stop terminals agree with the circuits; the brush output is off"));
    }
    add(std::move(f));
  }

  // 9. The controller's clock.
  {
    CheckFinding f = finding("clock", "Clock and timestamp regularity");
    std::vector<double> spacing_ms, deviation_ms;
    std::size_t backwards = 0, stamps = 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, offset_sum = 0;
    std::size_t m = 0, offsets = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const CheckSample& c = samples_[k];
      if (std::isnan(c.stamp_s)) continue;
      ++stamps;
      const double x = c.local_s - samples_.front().local_s, y = c.stamp_s - c.local_s;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++m;
      if (!std::isnan(c.unix_s)) {
        offset_sum += c.stamp_s - c.unix_s;
        ++offsets;
      }
      if (k == 0 || std::isnan(samples_[k - 1].stamp_s)) continue;
      const double spacing = c.stamp_s - samples_[k - 1].stamp_s;
      if (spacing <= 0) ++backwards;
      spacing_ms.push_back(spacing * 1e3);
      deviation_ms.push_back(std::abs(spacing - (c.t_s - samples_[k - 1].t_s)) * 1e3);
    }
    if (spacing_ms.size() < 2) {
      f.verdict = Verdict::Warn;
      f.figure = Phrase(CAPEK_PHRASE("check", "no timestamps"));
      f.detail = Phrase(CAPEK_PHRASE("check", "the controller's messages carried no (or too few) timestamps"));
      set_hint(f, CheckHint::FriConfig);
      f.values = {{"stamps", stamps}};
    } else {
      const double den = static_cast<double>(m) * sxx - sx * sx;
      const double drift_ppm = den > 0 ? 1e6 * (static_cast<double>(m) * sxy - sx * sy) / den : 0;
      const double smin = *std::min_element(spacing_ms.begin(), spacing_ms.end());
      const double smax = *std::max_element(spacing_ms.begin(), spacing_ms.end());
      const double p99 = quantile(spacing_ms, 0.99);
      const double dev_p99 = quantile(deviation_ms, 0.99);
      const double dev_max = *std::max_element(deviation_ms.begin(), deviation_ms.end());
      const double offset_s =
          offsets ? offset_sum / static_cast<double>(offsets) : std::numeric_limits<double>::quiet_NaN();
      f.values = {{"stamps", stamps},
                  {"spacing_min_ms", smin},
                  {"spacing_max_ms", smax},
                  {"spacing_p99_ms", p99},
                  {"deviation_p99_ms", dev_p99},
                  {"deviation_max_ms", dev_max},
                  {"period_ms", period_s * 1e3},
                  {"backwards", backwards},
                  {"drift_ppm", drift_ppm},
                  {"offset_s", offset_s}};
      f.figure = Phrase(CAPEK_PHRASE("check", "spacing %1–%2 ms (p99 %3 ms) against %4 ms; from the cycles p99 %5 ms, max %6 ms; drift %7 ppm against this PC; offset %8 s"),
                        {A::f(smin, 3), A::f(smax, 3), A::f(p99, 3), A::g(period_s * 1e3), A::f(dev_p99, 3),
                         A::f(dev_max, 3), signed_f(drift_ppm, 0), signed_f(offset_s, 3)});
      const double period_ms = period_s * 1e3;
      // Every irregularity found, joined with "; ".
      Phrase why;
      const auto also = [&why](const Phrase& p) { why = why.empty() ? p : Phrase(CAPEK_PHRASE("check", "%1; %2"), {why, p}); };
      if (backwards > 0) also(Phrase(CAPEK_PHRASE("check", "%1 stamps stood or ran back"), {backwards}));
      if (dev_p99 > settings_.stamp_p99_warn_fraction * period_ms)
        also(Phrase(CAPEK_PHRASE("check", "p99 off the cycles above %1 % of the period"),
                    {A::f(100 * settings_.stamp_p99_warn_fraction, 0)}));
      if (dev_max > settings_.stamp_max_warn_fraction * period_ms)
        also(Phrase(CAPEK_PHRASE("check", "worst off the cycles above %1 % of the period"),
                    {A::f(100 * settings_.stamp_max_warn_fraction, 0)}));
      if (std::abs(drift_ppm) > settings_.drift_warn_ppm)
        also(Phrase(CAPEK_PHRASE("check", "drift beyond ±%1 ppm"), {A::f(settings_.drift_warn_ppm, 0)}));
      if (!why.empty()) {
        f.verdict = Verdict::Warn;
        f.detail = Phrase(CAPEK_PHRASE("check", "irregular: %1. The loop's time runs on the controller's cycles (its sequence counter), not on these stamps, but records that use them will be irregular too"),
                          {why});
        set_hint(f, CheckHint::ClockSync);
      } else {
        f.detail = Phrase(CAPEK_PHRASE("check", "regular: p99 within %1 % and worst within %2 % of the period, drift within ±%3 ppm"),
                          {A::f(100 * settings_.stamp_p99_warn_fraction, 0), A::f(100 * settings_.stamp_max_warn_fraction, 0),
                           A::f(settings_.drift_warn_ppm, 0)});
      }
    }
    add(std::move(f));
  }
  return rep;
}

CheckLinkFigures link_figures(const fri::FriLink& link) {
  return link_figures(link, fri::FriLinkStats{});
}

CheckLinkFigures link_figures(const fri::FriLink& link, const fri::FriLinkStats& before) {
  fri::FriLinkStats s = link.stats();
  s.received -= std::min(s.received, before.received);
  s.answered -= std::min(s.answered, before.answered);
  s.late_commands -= std::min(s.late_commands, before.late_commands);
  for (std::size_t i = 0; i < s.latency.bins.size(); ++i)
    s.latency.bins[i] -= std::min(s.latency.bins[i], before.latency.bins[i]);
  s.latency.count -= std::min(s.latency.count, before.latency.count);
  CheckLinkFigures f;
  f.description = link.description();
  f.send_period_ms = s.send_period_ms;
  f.receive_multiplier = s.receive_multiplier;
  f.received = s.received;
  f.answered = s.answered;
  f.late_replies = s.late_commands;
  f.latency_p50_us = s.latency.percentile_us(0.5);
  f.latency_p999_us = s.latency.percentile_us(0.999);
  f.latency_cap_us = fri::LatencyHistogram::kBins;
  return f;
}

CheckReport run_connection_check(fri::FriLink& link, const RobotDescription& robot, const CheckSettings& settings,
                                 const std::function<bool()>& cancel, const std::function<void(double)>& progress) {
  using Clock = std::chrono::steady_clock;
  ConnectionCheck check(robot, settings);
  RobotState state;
  bool ended = false, cancelled = false;
  double last_progress = -1;
  while (!check.done()) {
    if (cancel && cancel()) {
      cancelled = true;
      break;
    }
    if (!link.receive(state)) {
      ended = true;
      break;
    }
    // The robot's own position, at once: the monitoring reply while monitoring, the held pose
    // (zero overlay) while commanding. Never a motion; the brush stays off.
    link.send(RobotCommand{state.q_commanded_rad, false});
    check.observe(state, std::chrono::duration<double>(Clock::now().time_since_epoch()).count(), local_unix_s());
    if (progress && check.elapsed_s() - last_progress >= 0.1) {
      last_progress = check.elapsed_s();
      progress(std::min(1.0, last_progress / settings.seconds));
    }
  }
  CheckLinkFigures figures = link_figures(link);
  figures.ended_early = ended || cancelled;
  figures.end_reason = cancelled ? "cancelled" : ended ? to_string(link.last_error()) : "";
  return check.evaluate(figures);
}

std::string check_report_md(const CheckReport& r, const CheckSettings& s) {
  std::string md = "# Connection check: " + std::string(to_string(r.verdict)) + "\n\n";
  md += "Link: " + r.link + ". Robot model: " + r.robot_name + ". Tool file: " + r.tool + ". " +
        fmt("%.2f s of the controller's time (%llu states, asked for %g s).", r.duration_s,
            static_cast<unsigned long long>(r.states), s.seconds) +
        "\n\n";
  md += "Monitor-only: every state was answered with the robot's own position; nothing was commanded to move";
  md += r.commanding_seen ? fmt(" (the application entered commanding at %.2f s and was answered with its held "
                                "position, an overlay of zero).\n\n",
                                r.commanding_from_s)
                          : ".\n\n";
  md += "| finding | verdict | figure |\n|---|---|---|\n";
  for (const auto& f : r.findings) md += "| " + f.title + " | **" + to_string(f.verdict) + "** | " + to_string(f.figure) + " |\n";
  md += "\n";
  for (const auto& f : r.findings) {
    md += "## " + f.title + ": " + to_string(f.verdict) + "\n\n" + to_string(f.figure) + "\n\n" + to_string(f.detail) + ".\n";
    if (!f.hint.empty()) md += "\n*Hint:* " + f.hint + "\n";
    if (f.key == "joints" && f.values.contains("q_deg")) {
      md += "\n| joint | q [°] | margin [°] |\n|---|---|---|\n";
      for (int i = 0; i < kJoints; ++i)
        md += fmt("| A%d | %.2f | %.1f |\n", i + 1, f.values["q_deg"][static_cast<std::size_t>(i)].get<double>(),
                  f.values["margin_deg"][static_cast<std::size_t>(i)].get<double>());
    }
    md += "\n";
  }
  md += "The figures as numbers: summary.json beside this file.\n";
  return md;
}

nlohmann::ordered_json check_summary_json(const CheckReport& r, const CheckSettings& s) {
  nlohmann::ordered_json findings = nlohmann::ordered_json::array();
  for (const auto& f : r.findings)
    findings.push_back({{"key", f.key},
                        {"title", f.title},
                        {"verdict", to_string(f.verdict)},
                        {"figure", to_string(f.figure)},
                        {"detail", to_string(f.detail)},
                        {"hint", f.hint},
                        {"values", f.values}});
  return {{"verdict", to_string(r.verdict)},
          {"link", r.link},
          {"robot", r.robot_name},
          {"tool", r.tool},
          {"seconds", s.seconds},
          {"duration_s", r.duration_s},
          {"states", r.states},
          {"commanding_seen", r.commanding_seen},
          {"commanded_motion", false},
          {"findings", std::move(findings)}};
}

bool write_check_report(const std::string& dir, const CheckReport& report, const CheckSettings& settings,
                        std::string* error) {
  if (!std::filesystem::is_directory(dir)) {
    if (error) *error = "'" + dir + "' is not a directory";
    return false;
  }
  return write_text_file_atomically(dir + "/summary.json", json_text(check_summary_json(report, settings)) + "\n",
                                    error) &&
         write_text_file_atomically(dir + "/report.md", check_report_md(report, settings), error);
}

}  // namespace capek
