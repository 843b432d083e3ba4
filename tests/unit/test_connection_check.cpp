// The connection check's judgement (core/check) on controlled inputs: a synthetic session of states
// as a healthy cabinet sends them passes every finding; each fault alone (a wrong tool, irregular
// or drifting stamps, an e-stop, a period the loop cannot run, a joint near its limit, quality
// lost) turns its own finding, and only it, to warn or fail. No clock, no network.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "check/connection_check.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "fri/fri_state_map.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

struct Synthetic {
  double period_s = 0.01;
  double seconds = 3;
  JointVector q = named_pose("P3").value();
  const ToolDescription* mounted = builtin_tool("flange");  // what hangs on the flange
  double stamp_jitter_s = 0;                                // ± uniform on each stamp's offset
  double clock_rate = 1;                                    // the controller's stamps per local second
  std::function<void(int, RobotState&)> edit;
};

// A healthy cabinet: quality ramps to GOOD after 10 states and EXCELLENT after 50, the overlay
// starts at 25, τ_ext is exactly the mounted tool's weight.
std::vector<std::pair<RobotState, double>> session(const Synthetic& syn) {
  const RobotDescription& robot = RobotDescription::builtin();
  const KinematicState fk = forward_kinematics(robot, syn.q);
  const ToolCompensation tool(*syn.mounted);
  const Wrench w = tool.gravity_wrench(fk.flange.linear()) + rotate_wrench(fk.flange.linear(), tool.wrench_offset());
  const JointVector tau = flange_jacobian(fk).transpose() * w;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-syn.stamp_jitter_s, syn.stamp_jitter_s);
  std::vector<std::pair<RobotState, double>> out;
  const int n = static_cast<int>(syn.seconds / syn.period_s) + 1;
  for (int k = 0; k < n; ++k) {
    RobotState s;
    s.time_s = k * syn.period_s;
    s.q_rad = s.q_commanded_rad = syn.q;
    s.tau_ext_nm = tau;
    s.quality = k < 10 ? ConnectionQuality::Fair : k < 50 ? ConnectionQuality::Good : ConnectionQuality::Excellent;
    s.session = k < 10 ? SessionState::MonitoringWait : k < 25 ? SessionState::MonitoringReady
                                                                : SessionState::CommandingActive;
    s.drives.fill(DriveState::Active);
    for (int i : {0, 1, 2, 9, 10, 11}) s.io[static_cast<std::size_t>(i)] = true;  // the NC e-stop circuits whole
    s.controller_stamp_s = 1.7e9 + s.time_s * syn.clock_rate + jitter(rng);
    if (syn.edit) syn.edit(k, s);
    out.emplace_back(s, 100 + s.time_s);  // received on time, this PC's clock
  }
  return out;
}

CheckLinkFigures healthy_link(const Synthetic& syn) {
  CheckLinkFigures f;
  f.description = "synthetic";
  f.send_period_ms = static_cast<std::uint32_t>(syn.period_s * 1e3 + 0.5);
  f.receive_multiplier = 1;
  f.received = f.answered = static_cast<std::uint64_t>(syn.seconds / syn.period_s) + 1;
  f.latency_p50_us = 60;
  f.latency_p999_us = 400;
  return f;
}

CheckReport run(const Synthetic& syn, const std::string& tool = "flange",
                const std::function<void(CheckLinkFigures&)>& link_edit = {},
                const ControllerSettings& controller = {}) {
  CheckSettings s;
  s.controller = controller;
  s.seconds = syn.seconds;
  s.tool = *builtin_tool(tool);
  s.tool_label = tool;
  ConnectionCheck check(RobotDescription::builtin(), s);
  for (const auto& [state, local] : session(syn)) check.observe(state, local);
  CheckLinkFigures f = healthy_link(syn);
  if (link_edit) link_edit(f);
  return check.evaluate(f);
}

std::string verdicts(const CheckReport& r) {
  std::string s;
  for (const auto& f : r.findings)
    s += f.key + "=" + to_string(f.verdict) + " (" + to_string(f.figure) + "; " + to_string(f.detail) + ")\n";
  return s;
}

// Every finding passes except those named, which have the verdict given.
void expect_only(const CheckReport& r, const std::map<std::string, Verdict>& changed) {
  for (const auto& f : r.findings) {
    const auto it = changed.find(f.key);
    EXPECT_EQ(f.verdict, it == changed.end() ? Verdict::Pass : it->second) << f.key << "\n" << verdicts(r);
  }
  for (const auto& [key, v] : changed) EXPECT_NE(r.find(key), nullptr) << key;
}

TEST(ConnectionCheck, HealthySessionPassesEveryFinding) {
  const CheckReport r = run({});
  EXPECT_EQ(r.verdict, Verdict::Pass) << verdicts(r);
  expect_only(r, {});
  for (const char* key : {"period", "quality", "latency", "session", "safety", "operation_mode", "drives",
                          "control_mode", "joints", "payload", "estop", "io", "clock"})
    EXPECT_NE(r.find(key), nullptr) << key;
  EXPECT_TRUE(r.commanding_seen);
  EXPECT_NEAR(r.commanding_from_s, 0.25, 1e-9);
  EXPECT_LT(r.find("payload")->values["mismatch_n"].get<double>(), 1e-6);
}

TEST(ConnectionCheck, WrongToolFileWarnsWithTheMismatchInNewtons) {
  Synthetic syn;
  syn.mounted = builtin_tool("brush");  // 2.99 kg on the flange, the file says the flange's 0.35 kg
  const CheckReport r = run(syn, "flange");
  expect_only(r, {{"payload", Verdict::Warn}});
  const CheckFinding& f = *r.find("payload");
  const double expected_n = (builtin_tool("brush")->total_mass() - builtin_tool("flange")->total_mass()) * 9.81;
  EXPECT_NEAR(f.values["mismatch_n"].get<double>(), expected_n, 0.5);
  EXPECT_GT(f.values["mass_mismatch_kg"].get<double>(), 2.5);
  EXPECT_NE(f.hint.find("capek calibrate"), std::string::npos);
  // A small error (0.2 kg, 2 N) stays a pass: below the 3 N threshold.
  ToolDescription heavier = *builtin_tool("flange");
  heavier.parts.push_back({"extra", 0.2, Eigen::Vector3d(0, 0, 0.05)});
  Synthetic small;
  small.mounted = &heavier;
  expect_only(run(small, "flange"), {});
}

TEST(ConnectionCheck, IrregularOrDriftingStampsWarnOnTheClockOnly) {
  Synthetic jitter;
  jitter.stamp_jitter_s = 0.007;  // capek-sim --jitter-timestamps-ms 7: 10 ± 14 ms apart
  const CheckReport r = run(jitter);
  expect_only(r, {{"clock", Verdict::Warn}});
  EXPECT_GT(r.find("clock")->values["spacing_max_ms"].get<double>(), 15);
  EXPECT_LT(r.find("clock")->values["spacing_min_ms"].get<double>(), 5);
  // A few hundred µs of jitter is a cabinet's normal: a pass.
  Synthetic slight;
  slight.stamp_jitter_s = 0.0002;
  expect_only(run(slight), {});
  // Regular stamps from a clock 1 % fast against this PC's.
  Synthetic drift;
  drift.clock_rate = 1.01;
  const CheckReport d = run(drift);
  expect_only(d, {{"clock", Verdict::Warn}});
  EXPECT_NEAR(d.find("clock")->values["drift_ppm"].get<double>(), 10000, 100);
  // No stamps at all.
  Synthetic none;
  none.edit = [](int, RobotState& s) { s.controller_stamp_s = std::numeric_limits<double>::quiet_NaN(); };
  expect_only(run(none), {{"clock", Verdict::Warn}});
}

TEST(ConnectionCheck, RobotFaultsFailTheirFinding) {
  Synthetic estop;
  estop.edit = [](int k, RobotState& s) {
    if (k == 100) {
      s.estop.external_channel_a = true;
      s.io[0] = s.io[1] = false;
    }
  };
  expect_only(run(estop), {{"estop", Verdict::Fail}});
  Synthetic safety;
  safety.edit = [](int k, RobotState& s) {
    if (k > 200) s.safety = SafetyState::StopLevel1;
  };
  expect_only(run(safety), {{"safety", Verdict::Fail}});
  Synthetic drives;
  drives.edit = [](int, RobotState& s) { s.drives[3] = DriveState::Off; };
  expect_only(run(drives), {{"drives", Verdict::Fail}});
  Synthetic t1;
  t1.edit = [](int, RobotState& s) { s.operation_mode = OperationMode::Test1; };
  expect_only(run(t1), {{"operation_mode", Verdict::Warn}});
  Synthetic impedance;
  impedance.edit = [](int, RobotState& s) { s.control_mode = ControlMode::JointImpedance; };
  expect_only(run(impedance), {});
  Synthetic cartesian;
  cartesian.edit = [](int, RobotState& s) { s.control_mode = ControlMode::CartesianImpedance; };
  expect_only(run(cartesian), {{"control_mode", Verdict::Warn}});
  Synthetic wiring;  // the terminals say circuit B is open, the named circuit says released
  wiring.edit = [](int, RobotState& s) { s.io[9] = false; };
  expect_only(run(wiring), {{"io", Verdict::Warn}});
  Synthetic unreported;
  unreported.edit = [](int, RobotState& s) { s.reported.estop = false; };
  expect_only(run(unreported), {{"estop", Verdict::Warn}});
}

TEST(ConnectionCheck, JointMarginsWarnThenFail) {
  const RobotDescription& robot = RobotDescription::builtin();
  Synthetic near;
  near.q[5] = robot.joints[5].position_max_rad - deg_to_rad(5);  // A6 5° from its limit
  const CheckReport r = run(near);
  EXPECT_EQ(r.find("joints")->verdict, Verdict::Warn) << verdicts(r);
  EXPECT_EQ(r.find("joints")->values["worst_joint"].get<int>(), 6);
  Synthetic inside;
  inside.q[0] = robot.joints[0].position_min_rad + deg_to_rad(1);  // A1 inside the supervisor's 2°
  EXPECT_EQ(run(inside).find("joints")->verdict, Verdict::Fail);
}

TEST(ConnectionCheck, LinkFiguresJudgePeriodQualityAndLatency) {
  // 5 ms against the settings' 10 ms: the loop follows it, which the finding says.
  Synthetic fast;
  fast.period_s = 0.005;
  const CheckReport followed = run(fast);
  expect_only(followed, {});
  EXPECT_NE(to_string(followed.find("period")->detail).find("follows the session's period"), std::string::npos);
  // Settings not valid at the session's period (a 300 Hz low-pass above 10 ms's Nyquist): fail.
  ControllerSettings sharp;
  sharp.period_s = 0.001;
  sharp.lowpass_hz = 300;
  Synthetic slow;
  slow.period_s = 0.01;
  const CheckReport refused = run(slow, "flange", {}, sharp);
  expect_only(refused, {{"period", Verdict::Fail}});
  EXPECT_NE(to_string(refused.find("period")->detail).find("lowpass_hz"), std::string::npos);
  // 5 ms × receive multiplier 2 is the loop's 10 ms.
  Synthetic doubled;
  doubled.period_s = 0.01;
  expect_only(run(doubled, "flange",
                  [](CheckLinkFigures& f) {
                    f.send_period_ms = 5;
                    f.receive_multiplier = 2;
                  }),
              {});
  expect_only(run({}, "flange", [](CheckLinkFigures& f) { f.late_replies = 3; }), {{"latency", Verdict::Warn}});
  Synthetic lost;  // two messages lost: the controller's time (and its stamps) skip three periods
  lost.edit = [](int k, RobotState& st) {
    if (k >= 150) {
      st.time_s += 0.02;
      st.controller_stamp_s += 0.02;
    }
  };
  expect_only(run(lost), {{"latency", Verdict::Warn}});
  Synthetic fair;
  fair.edit = [](int k, RobotState& st) {
    if (k == 120 || k == 121) st.quality = ConnectionQuality::Fair;
  };
  expect_only(run(fair), {{"quality", Verdict::Warn}});
  expect_only(run({}, "flange",
                  [](CheckLinkFigures& f) {
                    f.ended_early = true;
                    f.end_reason = "FRI: the controller ended the session (IDLE)";
                  }),
              {{"quality", Verdict::Fail}});
  Synthetic moving;  // the application moves the robot: the session warns, the payload is not judged
  moving.edit = [](int k, RobotState& st) { st.q_rad[0] += 1e-4 * k; };
  expect_only(run(moving), {{"session", Verdict::Warn}, {"payload", Verdict::Warn}});
}

TEST(ConnectionCheck, NothingReceivedFailsWithTheLinkError) {
  CheckSettings s;
  ConnectionCheck check(RobotDescription::builtin(), s);
  CheckLinkFigures f;
  f.ended_early = true;
  f.end_reason = "FRI: no monitoring message within 30 s";
  const CheckReport r = check.evaluate(f);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(to_string(r.findings[0].detail), f.end_reason);
}

TEST(ConnectionCheck, ReportAndSummaryCarryEveryFinding) {
  Synthetic syn;
  syn.mounted = builtin_tool("brush");
  CheckSettings s;
  const CheckReport r = run(syn, "flange");
  const std::string md = check_report_md(r, s);
  EXPECT_EQ(md.rfind("# Connection check: warn\n", 0), 0u) << md;
  EXPECT_NE(md.find("| Payload (τ_ext at rest against the tool file) | **warn** |"), std::string::npos) << md;
  EXPECT_NE(md.find("answered with its held position"), std::string::npos) << md;
  const auto j = check_summary_json(r, s);
  EXPECT_EQ(j["verdict"], "warn");
  EXPECT_EQ(j["commanded_motion"], false);
  EXPECT_EQ(j["findings"].size(), r.findings.size());
}

// What the check reads of a monitoring message: its timestamp, and which optional fields it
// carried (a default left in the state is not a value the controller sent).
TEST(ConnectionCheck, StateMapCarriesTheStampAndWhatWasReported) {
  RobotState cell;
  cell.drives.fill(DriveState::Active);
  fri::MonitorMessage m;
  m.has_connection = true;
  fri::monitor_from_state(cell, fri::Version::V1_15, m);
  m.has_timestamp = true;
  m.timestamp_sec = 1700000000;
  m.timestamp_nanosec = 250000000;
  RobotState s;
  fri::state_from_monitor(m, s);
  EXPECT_DOUBLE_EQ(s.controller_stamp_s, 1700000000.25);
  EXPECT_TRUE(s.reported.safety && s.reported.operation_mode && s.reported.control_mode && s.reported.drives &&
              s.reported.tau_ext && s.reported.estop && s.reported.io);
  fri::MonitorMessage bare;
  bare.has_connection = true;
  fri::state_from_monitor(bare, s);
  EXPECT_TRUE(std::isnan(s.controller_stamp_s));
  EXPECT_FALSE(s.reported.safety || s.reported.operation_mode || s.reported.control_mode || s.reported.drives ||
               s.reported.tau_ext || s.reported.estop || s.reported.io);
}

}  // namespace
}  // namespace capek
