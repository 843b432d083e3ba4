#pragma once
// "A first check before anything moves" (issue 15): a monitor-only FRI session that answers the
// robot with its own position and never commands a motion, and judges what it saw: the period,
// the link's quality and latency, the robot's safety state, modes and drives, the joints against
// the model's limits, τ_ext at rest against the tool file, the e-stop circuits and I/O, and the
// controller's clock. Each finding is pass / warn / fail with its figure.
//
// Three parts, so each can be tested alone: ConnectionCheck collects the states (any front end
// feeds it: `capek check`, the console's worker), evaluate() judges the collection with the link's
// figures (a pure function: tests give it controlled inputs), and run_connection_check() is the
// whole session over a FriLink. check_report_md() and check_summary_json() write the report.
//
// Entering COMMANDING: a robot application may start its overlay during the check (capek-sim does
// after 25 periods). The check then answers with the held position — the interpolator's pose the
// commanding started from, which FriLink keeps as Θ_c — so the overlay is zero and nothing moves;
// the report says that it happened and how far the measured joints went meanwhile.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "link/robot_state.hpp"
#include "model/robot_description.hpp"
#include "util/json.hpp"
#include "util/phrase.hpp"

namespace capek {

namespace fri {
class FriLink;
struct FriLinkStats;
}

enum class Verdict : std::uint8_t { Pass = 0, Warn = 1, Fail = 2 };
const char* to_string(Verdict v);  // "pass", "warn", "fail"

// What to do about a warn or a fail, as data (issue 16): to_string() words it in English for the
// report and the command line, the console's check dialog in the operator's language. `tool` is
// the tool's name or file (Calibrate only).
enum class CheckHint : std::uint8_t {
  None,
  StartFri,
  SendPeriodConfig,
  PeriodNotAllowed,
  SessionEnds,
  Network,
  RepliesMissing,
  IdlePc,
  HoldPosition,
  ReleaseStop,
  FriConfig,
  KeepMode,
  SwitchToAut,
  DrivesOn,
  PositionHold,
  AwayFromLimit,
  FartherFromLimits,
  Calibrate,
  EStopIo,
  ReleaseEStop,
  IoBoxIo,
  IoWiring,
  BrushOff,
  ClockSync
};
std::string to_string(CheckHint h, const std::string& tool = {});

struct CheckFinding {
  std::string key;      // stable, for summary.json and tests: "period", "quality", …
  std::string title;    // "Period and receive multiplier"
  Verdict verdict = Verdict::Pass;
  // Phrases (util/phrase.hpp): the report files and the CLI write them in English (to_string), the
  // console in the operator's language with its number format (Texts::phrase).
  Phrase figure;  // the measured figure in one line, with units
  Phrase detail;  // why this verdict (the threshold), or what was not reported
  std::string hint;     // what to do about a warn or fail ("" for a pass): to_string(hint_code, hint_tool)
  CheckHint hint_code = CheckHint::None;
  std::string hint_tool;  // Calibrate: the tool's name or file
  nlohmann::ordered_json values = nlohmann::ordered_json::object();  // the figures as numbers
};

struct CheckSettings {
  double seconds = 5;           // of the controller's time (its cycles), from the first state
  // The controller's settings: the loop follows the session's period where they are valid at it,
  // and a commanding session is refused where they are not.
  ControllerSettings controller;
  ToolDescription tool = ToolDescription::none();
  std::string tool_label = "none";  // its name or file, for the report
  // The supervisor's joint-limit margin (a joint inside it stops the loop at once) and the margin
  // below which the check warns: less than 10° leaves little room for a cleaning's wrist motion.
  double joint_stop_margin_rad = deg_to_rad(2);
  double joint_warn_margin_rad = deg_to_rad(10);
  // τ_ext at rest as a force at the flange against the tool file's weight: more than 3 N (0.3 kg)
  // is a wrong or stale tool file. The cleaning presses 10 N, so 3 N is 30 % of its force, and a
  // calibrated tool leaves well under 1 N (resources/tools/*.yaml's calibration residuals); the
  // arm's own model error at the rest poses stays below that too (issue 8's baseline runs).
  double payload_warn_n = 3;
  // "At rest": the measured joints moved less than this over the run, else τ_ext is not judged.
  double rest_motion_rad = deg_to_rad(0.2);
  // Clock: the timestamps' spacing against the controller's cycles (its sequence counter × sendPeriod).
  // A cabinet stamps each message with its cycle, within tens of µs; more than 10 % of the period at
  // p99 or 50 % at worst is an irregular clock (or stamps made apart from the cycle).
  double stamp_p99_warn_fraction = 0.10;
  double stamp_max_warn_fraction = 0.50;
  // The controller's clock against this PC's, over the run: two quartz clocks differ by < 100 ppm;
  // 0.5 % (5 ms per second) is not a clock any more but cycles late or a clock being stepped.
  double drift_warn_ppm = 5000;
  // Reply latency: warn when p99.9 exceeds this fraction of the period (the reply deadline is 0.8).
  double latency_warn_fraction = 0.5;
};

// One state as the check keeps it.
struct CheckSample {
  double t_s = 0;        // the controller's time (cycles)
  double local_s = 0;    // this PC's steady clock when the state was received
  double unix_s = std::numeric_limits<double>::quiet_NaN();  // and its Unix time then
  double stamp_s = std::numeric_limits<double>::quiet_NaN();  // the controller's timestamp
  SessionState session = SessionState::Idle;
  ConnectionQuality quality = ConnectionQuality::Poor;
};

// The link's own figures at the end (FriLinkStats and the session's end), filled by the caller.
struct CheckLinkFigures {
  std::string description;          // "KUKA FRI 1.15 client on port 30200, controller 127.0.0.1"
  std::uint32_t send_period_ms = 0, receive_multiplier = 0;
  std::uint64_t received = 0, answered = 0, late_replies = 0;
  double latency_p50_us = 0, latency_p999_us = 0;
  double latency_cap_us = 2000;     // the histogram's last bin starts here: a p99.9 there is "≥"
  bool ended_early = false;         // the session ended (IDLE, link lost) before the check's time
  std::string end_reason;           // the link's error when it ended early
};

struct CheckReport {
  Verdict verdict = Verdict::Pass;  // the worst finding
  std::vector<CheckFinding> findings;
  double duration_s = 0;            // of the controller's time covered
  std::uint64_t states = 0;
  bool commanding_seen = false;     // the application entered COMMANDING_* (answered with the hold)
  double commanding_from_s = std::numeric_limits<double>::quiet_NaN();
  double max_joint_motion_rad = 0;  // the measured joints' largest excursion from the first state
  std::string link, tool;
  std::string robot_name;
  const CheckFinding* find(const std::string& key) const;
};

class ConnectionCheck {
 public:
  ConnectionCheck(const RobotDescription& robot, CheckSettings settings);

  // Every state received (from the first on), with this PC's steady-clock time of its arrival and
  // its Unix time (for the clocks' offset; NaN: not known).
  void observe(const RobotState& state, double local_s, double unix_s = std::numeric_limits<double>::quiet_NaN());
  std::size_t states() const { return samples_.size(); }
  // The controller's time since the first state (0 before it).
  double elapsed_s() const;
  bool done() const { return elapsed_s() >= settings_.seconds; }

  CheckReport evaluate(const CheckLinkFigures& link) const;

  const CheckSettings& settings() const { return settings_; }

 private:
  const RobotDescription& robot_;
  CheckSettings settings_;
  std::vector<CheckSample> samples_;
  RobotState last_;
  // Over the whole run: anything not normal, ever.
  bool safety_abnormal_ = false, drives_not_active_ = false, estop_active_ = false, brush_on_ = false;
  SafetyState worst_safety_ = SafetyState::Normal;
  bool estop_unreported_ = false, io_unreported_ = false, tau_ext_unreported_ = false;
  bool mode_unreported_ = false, control_unreported_ = false, safety_unreported_ = false, drives_unreported_ = false;
  bool operation_mode_changed_ = false, control_mode_changed_ = false;
  EStopInputs estop_seen_;          // each circuit active at some time
  int io_inconsistent_ = 0;         // states whose terminals contradicted the named circuits
  Phrase io_inconsistent_what_;
  JointVector q_min_, q_max_;       // measured, over the run
  JointVector tau_ext_sum_ = JointVector::Zero();
  Wrench wrench_raw_sum_ = Wrench::Zero();  // (Jᵀ)⁺ τ_ext, base frame, at the flange point
  Wrench expected_sum_ = Wrench::Zero();    // the tool file's weight and offset there
  Eigen::Vector3d residual_flange_sum_ = Eigen::Vector3d::Zero();  // raw − expected, flange frame
};

// The whole check over a started FriLink: receives until settings.seconds of the controller's time
// have passed (or the session ends, or `cancel` returns true), answering every state with the
// robot's own position, then evaluates. `progress` (optional) gets the fraction done, about 10 Hz.
CheckReport run_connection_check(fri::FriLink& link, const RobotDescription& robot, const CheckSettings& settings,
                                 const std::function<bool()>& cancel = {},
                                 const std::function<void(double)>& progress = {});

// The link's figures from its stats (and `ended_early`, `end_reason` from how the run ended).
CheckLinkFigures link_figures(const fri::FriLink& link);
// The same for a check that ran on a link already in use (the console's): the counts and the
// latency since `before`, the link's stats when the check began.
CheckLinkFigures link_figures(const fri::FriLink& link, const fri::FriLinkStats& before);

std::string check_report_md(const CheckReport& report, const CheckSettings& settings);
nlohmann::ordered_json check_summary_json(const CheckReport& report, const CheckSettings& settings);
// report.md and summary.json into `dir` (which must exist). False with the reason.
bool write_check_report(const std::string& dir, const CheckReport& report, const CheckSettings& settings,
                        std::string* error);

}  // namespace capek
