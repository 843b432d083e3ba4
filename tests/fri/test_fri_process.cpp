// FriLink in this process against capek-sim as a separate process, on 127.0.0.1 with ephemeral
// ports: whole sessions in both versions, the end by signal, replies lost on purpose, bad usage.
#include <gtest/gtest.h>

#include <signal.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "model/forward_kinematics.hpp"
#include "model/robot_description.hpp"
#include "process.hpp"
#include "record/csv_reader.hpp"
#include "util/json.hpp"

namespace capek::fri {
namespace {

using testing::ChildProcess;

constexpr std::uint32_t kLoopback = 0x0100007f;

// `detect`: --fri auto (the version from capek-sim's first datagrams; `v` unused).
std::unique_ptr<FriLink> start_link(Version v, bool detect = false) {
  FriLinkSettings s;
  s.version = v;
  s.detect_version = detect;
  s.bind_address = kLoopback;
  s.port = 0;
  s.controller_address = kLoopback;
  s.await_s = 20;  // capek-sim's start-up (MuJoCo model) on a loaded machine
  s.receive_timeout_periods = 200;
  auto link = std::make_unique<FriLink>(s);
  std::string error;
  EXPECT_TRUE(link->start(&error)) << error;
  return link;
}

std::vector<std::string> sim_args(Version v, std::uint16_t client_port, std::vector<std::string> more) {
  std::vector<std::string> a = {"--port", "0", "--client", "127.0.0.1:" + std::to_string(client_port), "--period-ms",
                                "2", "--fri", v == Version::V2_7 ? "2.7" : "1.15",
                                // A loaded machine can stall either process for tens of ms: the
                                // session is only lost when a test means it to be (0.5 s of silence).
                                "--idle-after-missed", "250"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// Holds the position it is given until the link ends; returns the session states seen, in order.
std::vector<SessionState> hold_until_end(FriLink& link, const std::function<void(const RobotState&)>& each = {}) {
  std::vector<SessionState> order;
  RobotState st;
  while (link.receive(st)) {
    if (order.empty() || order.back() != st.session) order.push_back(st.session);
    if (each) each(st);
    link.send(RobotCommand{st.q_commanded_rad, false});
  }
  return order;
}

bool contains(const std::vector<SessionState>& v, SessionState s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

class FriProcessTest : public ::testing::TestWithParam<Version> {};

TEST_P(FriProcessTest, FullSessionAgainstCapekSim) {
  auto link = start_link(GetParam());
  ChildProcess sim(CAPEK_SIM_EXE,
                   sim_args(GetParam(), link->local_port(), {"--session-s", "1.5", "--receive-multiplier", "2"}));
  const auto order = hold_until_end(*link);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_NE(to_string(link->last_error()).find("IDLE"), std::string::npos) << to_string(link->last_error());
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order.front(), SessionState::MonitoringWait);
  EXPECT_EQ(order.back(), SessionState::CommandingActive);
  for (SessionState s : {SessionState::MonitoringReady, SessionState::CommandingWait}) EXPECT_TRUE(contains(order, s));
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("end").get<std::string>(), "duration");
  EXPECT_EQ(summary->at("states").size(), 4u);
  EXPECT_EQ(summary->at("malformed").get<double>(), 0);
  ASSERT_EQ(summary->at("q_rad").size(), 7u);
  EXPECT_TRUE(summary->at("q_rad").at(6).is_number_float());
  EXPECT_DOUBLE_EQ(link->period_s(), 0.004);
}

TEST_P(FriProcessTest, SigtermEndsTheSessionWithIdle) {
  auto link = start_link(GetParam());
  ChildProcess sim(CAPEK_SIM_EXE, sim_args(GetParam(), link->local_port(), {}));
  bool signalled = false;
  const auto order = hold_until_end(*link, [&](const RobotState& st) {
    if (!signalled && st.session == SessionState::CommandingActive) {
      sim.signal(SIGTERM);
      signalled = true;
    }
  });
  EXPECT_TRUE(signalled);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_NE(to_string(link->last_error()).find("IDLE"), std::string::npos) << to_string(link->last_error());
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("end").get<std::string>(), "stopped");
}

TEST_P(FriProcessTest, RepliesLostOnPurposeEndTheSession) {
  auto link = start_link(GetParam());
  ChildProcess sim(CAPEK_SIM_EXE, sim_args(GetParam(), link->local_port(), {"--drop-replies-after", "1"}));
  const auto order = hold_until_end(*link);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_NE(to_string(link->last_error()).find("IDLE"), std::string::npos) << to_string(link->last_error());
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("end").get<std::string>(), "replies missing");
  EXPECT_GT(summary->at("replies_ignored").get<double>(), 0);
}

// A joint-overlay client as the SDK's examples write one, in raw UDP (not FriLink): it answers
// each commanding message with ipo + its own offset, a sine of 0.025 rad on A4. ipoData is the
// application's interpolator (the held pose), so the offset must not accumulate: the measured A4
// follows ipo + offset and ends back at ipo. (Before the fix ipo was the last command, and A4 ran
// off by about 1 rad in 1.5 s until the cell refused a jump.)
TEST_P(FriProcessTest, JointOverlayOnIpoFollowsWithoutDrift) {
  const Version v = GetParam();
  UdpSocket client;
  std::string error;
  ASSERT_TRUE(client.open({kLoopback, 0}, &error)) << error;
  auto args = sim_args(v, client.local_port(), {"--session-s", "5"});
  *(std::find(args.begin(), args.end(), "--period-ms") + 1) = "10";  // 3 s of commanding in 300 messages
  ChildProcess sim(CAPEK_SIM_EXE, args);
  constexpr double kAmplitude = 0.025, kHz = 0.5;
  std::uint32_t sequence = 0;
  int active = 0;  // COMMANDING_ACTIVE messages answered so far: the overlay's clock
  bool have_ipo = false;
  JointVector first_ipo = JointVector::Zero();
  double ipo_moved = 0, error_sum = 0, error_max = 0, last_error = 0, last_offset = 0;
  int errors = 0;
  bool idle = false;
  for (long timeout_us = 30000000; !idle;) {  // capek-sim's start-up first, then a period or so
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = client.receive(b, from, timeout_us);
    ASSERT_GT(n, 0) << "no message from capek-sim; " << sim.err();
    timeout_us = 2000000;
    MonitorMessage m;
    ASSERT_TRUE(decode(v, {b.data(), static_cast<std::size_t>(n)}, m));
    if (m.session == SessionState::Idle) {
      idle = true;
      continue;
    }
    CommandMessage c;
    c.header = {kCommandMessageId, sequence++, m.header.sequence};
    const bool cmd = m.session == SessionState::CommandingWait || m.session == SessionState::CommandingActive;
    if (cmd) {
      ASSERT_TRUE(m.ipo_q.present);
      JointVector ipo;
      for (int i = 0; i < kJointCount; ++i) ipo[i] = m.ipo_q.value[i];
      if (!have_ipo) first_ipo = ipo, have_ipo = true;
      ipo_moved = std::max(ipo_moved, (ipo - first_ipo).cwiseAbs().maxCoeff());
      // The measured A4 against the target the previous reply set (ipo + that offset).
      if (m.session == SessionState::CommandingActive && active > 0) {
        last_error = m.measured_q.value[3] - (ipo[3] + last_offset);
        error_sum += std::abs(last_error);
        error_max = std::max(error_max, std::abs(last_error));
        ++errors;
      }
      double offset = 0;
      if (m.session == SessionState::CommandingActive) offset = kAmplitude * std::sin(2 * M_PI * kHz * 0.01 * active++);
      c.has_command_data = true;
      c.q = m.ipo_q;
      c.q.value[3] += offset;
      last_offset = offset;
    } else if (v == Version::V1_15 && m.commanded_q.present) {
      c.has_command_data = true;  // the 1.x SDK's monitoring reply: the commanded position echoed
      c.q = m.commanded_q;
    }
    std::array<std::uint8_t, kMaxDatagram> out{};
    const std::size_t size = encode(v, c, out);
    ASSERT_GT(size, 0u);
    ASSERT_TRUE(client.send({out.data(), size}, from));
  }
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("cell_stop").get<std::string>(), "");  // no jump refused
  ASSERT_GT(active, 150) << "too little of the session was commanding to judge";
  const double mean_error = error_sum / errors;
  std::printf("A4 overlay: %d commanding messages, |measured - (ipo + offset)| mean %.2e max %.2e rad, "
              "last %.2e rad (offset %.4f), ipo moved %.2e rad\n",
              active, mean_error, error_max, last_error, last_offset, ipo_moved);
  EXPECT_LT(ipo_moved, 1e-9);  // a position hold: the interpolator does not follow the client
  // A tracking lag of a period or two on a 0.025 rad sine is ~1 mrad; a drift is orders more.
  EXPECT_LT(mean_error, 0.003);
  EXPECT_LT(error_max, 0.01);
  EXPECT_LT(std::abs(last_error), 0.01);
  const double final_a4 = summary->at("q_rad").at(3).get<double>();
  EXPECT_LT(std::abs(final_a4 - (first_ipo[3] + last_offset)), 0.01) << "A4 ended at " << final_a4;
}

INSTANTIATE_TEST_SUITE_P(Versions, FriProcessTest, ::testing::Values(Version::V1_15, Version::V2_7),
                         [](const auto& info) { return info.param == Version::V2_7 ? "v2_7" : "v1_15"; });

// A UDP port that was free a moment ago, for a process that binds it itself.
std::uint16_t free_udp_port() {
  UdpSocket probe;
  std::string error;
  EXPECT_TRUE(probe.open({kLoopback, 0}, &error)) << error;
  return probe.local_port();
}

std::optional<nlohmann::ordered_json> read_summary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  std::stringstream s;
  s << f.rdbuf();
  std::string why;
  auto doc = parse_json(s.str(), dir + "/summary.json", &why);
  EXPECT_TRUE(doc) << why;
  return doc;
}

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("capek-fri-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

// A safety stop ends commanding, as a cabinet aborts the application's motion and the overlay's
// position hold with it: a jump beyond v_max·T stops capek-sim's drives; the session goes back to
// MONITORING_READY at the quality it had, reports the stop (safety state, drives), and does not
// command again. Before, it stayed COMMANDING_ACTIVE at EXCELLENT with the drives off.
TEST_P(FriProcessTest, SafetyStopEndsCommanding) {
  const Version v = GetParam();
  UdpSocket client;
  std::string error;
  ASSERT_TRUE(client.open({kLoopback, 0}, &error)) << error;
  auto args = sim_args(v, client.local_port(), {"--session-s", "4"});
  *(std::find(args.begin(), args.end(), "--period-ms") + 1) = "10";
  ChildProcess sim(CAPEK_SIM_EXE, args);
  std::uint32_t sequence = 0;
  int active = 0, after = 0, commanding_after = 0, ready_after = 0, stopped_after = 0;
  bool jumped = false, idle = false;
  ConnectionQuality worst_after = ConnectionQuality::Excellent;
  for (long timeout_us = 30000000; !idle;) {
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = client.receive(b, from, timeout_us);
    ASSERT_GT(n, 0) << "no message from capek-sim; " << sim.err();
    timeout_us = 2000000;
    MonitorMessage m;
    ASSERT_TRUE(decode(v, {b.data(), static_cast<std::size_t>(n)}, m));
    if (m.session == SessionState::Idle) {
      idle = true;
      continue;
    }
    const bool cmd = m.session == SessionState::CommandingWait || m.session == SessionState::CommandingActive;
    if (jumped && ++after > 2) {  // the stop is seen in the message after the jump's period
      commanding_after += cmd;
      ready_after += m.session == SessionState::MonitoringReady;
      const bool drives_off = m.drive_count == kJointCount && m.drives[0] != DriveState::Active;
      stopped_after += m.has_safety && m.safety != SafetyState::Normal && drives_off;
      worst_after = std::min(worst_after, m.quality);
    }
    CommandMessage c;
    c.header = {kCommandMessageId, sequence++, m.header.sequence};
    if (cmd) {
      ASSERT_TRUE(m.ipo_q.present);
      c.has_command_data = true;
      c.q = m.ipo_q;
      if (m.session == SessionState::CommandingActive && ++active == 20) {
        c.q.value[0] += 0.5;  // 50 rad/s for one period: the cabinet refuses it and stops
        jumped = true;
      }
    } else if (v == Version::V1_15 && m.commanded_q.present) {
      c.has_command_data = true;
      c.q = m.commanded_q;
    }
    std::array<std::uint8_t, kMaxDatagram> out{};
    const std::size_t size = encode(v, c, out);
    ASSERT_GT(size, 0u);
    ASSERT_TRUE(client.send({out.data(), size}, from));
  }
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  ASSERT_TRUE(jumped);
  EXPECT_GT(after, 50);
  EXPECT_EQ(commanding_after, 0);
  EXPECT_EQ(ready_after, after - 2);
  EXPECT_EQ(stopped_after, after - 2);
  EXPECT_GE(worst_after, ConnectionQuality::Good);
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("motion_aborts").get<int>(), 1);
  EXPECT_NE(summary->at("cell_stop").get<std::string>(), "");
}

Version other(Version v) {
  return v == Version::V2_7 ? Version::V1_15 : Version::V2_7;
}

// --fri auto against capek-sim of either version: a whole session, the version detected and said.
TEST_P(FriProcessTest, AutoDetectsCapekSimsVersion) {
  auto link = start_link(other(GetParam()), true);  // the configured version is not used
  EXPECT_EQ(link->version(), std::nullopt);
  ChildProcess sim(CAPEK_SIM_EXE, sim_args(GetParam(), link->local_port(), {"--session-s", "1.5"}));
  const auto order = hold_until_end(*link);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_NE(to_string(link->last_error()).find("IDLE"), std::string::npos) << to_string(link->last_error());
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order.back(), SessionState::CommandingActive);
  EXPECT_EQ(link->version(), GetParam());
  const std::string v = to_string(GetParam());
  EXPECT_TRUE(std::regex_match(link->version_note(),
                               std::regex("FRI: detected " + std::regex_replace(v, std::regex("\\."), "\\.") +
                                          " from 127\\.0\\.0\\.1:[0-9]+")))
      << link->version_note();
  EXPECT_NE(link->description().find("KUKA FRI " + v + " client (detected from 127.0.0.1:"), std::string::npos)
      << link->description();
  std::printf("%s; %s\n", link->version_note().c_str(), link->description().c_str());
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("end").get<std::string>(), "duration");
  EXPECT_EQ(summary->at("malformed").get<double>(), 0);  // every reply in capek-sim's version
  EXPECT_EQ(summary->at("other_version").get<double>(), 0);
}

// capek-sim's own port, from its first line on stderr ("… controller on port N, …"); 0 if it does
// not say so within 30 s (its start-up loads the MuJoCo model).
std::uint16_t sim_port(const ChildProcess& sim) {
  static const std::regex re("controller on port ([0-9]+)");
  for (int k = 0; k < 600; ++k) {
    std::smatch m;
    const std::string err = sim.err();
    if (std::regex_search(err, m, re)) return static_cast<std::uint16_t>(std::stoi(m[1]));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

// capek with an explicit --fri of the other version than capek-sim's (1.15 against 2.7 and the
// reverse): not "no monitoring message" alone, but what arrived, from where, why it was refused,
// and the version it looks like.
TEST_P(FriProcessTest, CapekWithTheOtherVersionSaysWhatArrivedAndWhichVersionItLooksLike) {
  const Version controller = GetParam(), client = other(controller);
  const std::uint16_t port = free_udp_port();
  ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms", "10",
                                   "--fri", to_string(controller), "--tool", "flange", "--await-s", "120"});
  const std::uint16_t from = sim_port(sim);
  ASSERT_NE(from, 0) << sim.err();
  const std::string dir = temp_dir("mismatch");
  const auto f = capek::testing::run_process(
      CAPEK_EXE, {"experiment", "simulated-force", "--param", "axes=x", "--no-pin", "--robot", "127.0.0.1:" + std::to_string(port),
                  "--fri", to_string(client), "--out", dir});
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_EQ(f.exit_code, 1) << f.err;
  std::printf("%s", f.err.c_str());
  const auto esc = [](const std::string& t) { return std::regex_replace(t, std::regex("\\."), "\\."); };
  const std::string c = esc(to_string(client)), o = esc(to_string(controller));
  const std::string looks = controller == Version::V2_7 ? "they look like FRI 2\\.7 \\(length \\+ CRC-32 framing\\)"
                                                        : "they decode as FRI 1\\.15 \\(bare protobuf, no framing\\)";
  const std::regex expected("capek: experiment: FRI: no monitoring message within 10 s: ([0-9]+) datagrams from "
                            "127\\.0\\.0\\.1:" +
                            std::to_string(from) + ", none an FRI " + c + " monitoring message \\([^)]+\\); " + looks +
                            ": try --fri " + o + " or --fri auto\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(f.err, m, expected)) << f.err;
  EXPECT_GT(std::stoi(m[1]), 300) << "10 s at 10 ms, less capek's start-up";
  EXPECT_FALSE(std::filesystem::exists(dir + "/samples.csv"));
  std::filesystem::remove_all(dir);
}

// The reverse side: capek-sim answered in the other version (a raw client, since FriLink never
// answers what it cannot decode) counts the replies and says which version they are.
TEST_P(FriProcessTest, CapekSimCountsRepliesOfTheOtherVersion) {
  const Version v = GetParam();
  UdpSocket client;
  std::string error;
  ASSERT_TRUE(client.open({kLoopback, 0}, &error)) << error;
  auto args = sim_args(v, client.local_port(), {"--await-s", "0.5"});
  ChildProcess sim(CAPEK_SIM_EXE, args);
  int answered = 0;
  for (long timeout_us = 30000000;;) {
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = client.receive(b, from, timeout_us);
    if (n <= 0) break;
    timeout_us = 2000000;
    MonitorMessage m;
    ASSERT_TRUE(decode(v, {b.data(), static_cast<std::size_t>(n)}, m));
    if (m.session == SessionState::Idle) break;
    CommandMessage c;
    c.header = {kCommandMessageId, static_cast<std::uint32_t>(answered), m.header.sequence};
    std::array<std::uint8_t, kMaxDatagram> out{};
    const std::size_t size = encode(other(v), c, out);
    ASSERT_GT(size, 0u);
    ASSERT_TRUE(client.send({out.data(), size}, from));
    ++answered;
  }
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  ASSERT_GT(answered, 0);
  std::string why;
  const auto summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(summary) << why;
  EXPECT_EQ(summary->at("end").get<std::string>(), "no client");
  EXPECT_EQ(summary->at("replies").get<double>(), 0);
  EXPECT_GT(summary->at("other_version").get<double>(), 0);
  EXPECT_EQ(summary->at("other_version").get<double>(), summary->at("malformed").get<double>());
  const std::string line = std::string("FRI ") + to_string(other(v)) + " command messages, not " + to_string(v) +
                           ": start the client with --fri " + to_string(v) + " or --fri auto\n";
  EXPECT_NE(sim.err().find(" replies from 127.0.0.1:" + std::to_string(client.local_port()) + " refused: " + line),
            std::string::npos)
      << sim.err();
}

// thesis 9.4 over FRI (capek-sim ↔ capek --robot) against the embedded cell: the same
// deflections and time constants within the cell's noise.
TEST_P(FriProcessTest, SimulatedForceOverFriMatchesTheEmbeddedCell) {
  const std::string embedded = temp_dir("embedded"), over_fri = temp_dir("fri");
  const std::vector<std::string> common = {"experiment", "simulated-force", "--param",           "axes=y", "--param",
                                           "hold_s=1.5", "--param",         "cases=robust-1000", "--seed", "5"};
  auto args = common;
  args.insert(args.end(), {"--out", embedded});
  const auto e = capek::testing::run_process(CAPEK_EXE, args);
  ASSERT_EQ(e.exit_code, 0) << e.err;

  const std::uint16_t port = free_udp_port();
  const std::string fri = GetParam() == Version::V2_7 ? "2.7" : "1.15";
  ChildProcess sim(CAPEK_SIM_EXE,
                   {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms", "10", "--fri", fri,
                    "--seed", "5", "--tool", "flange", "--pose", "P3", "--idle-after-missed", "100",
                    // What is compared here is the experiment, not the link's timing: a machine
                    // loaded by other tests can starve both processes for two periods, which a
                    // cabinet's default would call FAIR and the supervisor stop on.
                    "--fair-after-missed", "20"});
  args = common;
  // 1 s of silence before the link counts as lost: other tests and builds share this machine.
  args.insert(args.end(), {"--no-pin", "--robot", "127.0.0.1:" + std::to_string(port), "--fri", fri, "--fri-timeout-periods", "100",
                           "--out", over_fri});
  const auto f = capek::testing::run_process(CAPEK_EXE, args);
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(sim.wait(), 0) << sim.err();  // the client gone, the session ends by itself
  // meta.json names the controller the session came from, port included (was "127.0.0.1:0").
  const std::string said = "controller on port ";
  const std::size_t at = sim.err().find(said);
  ASSERT_NE(at, std::string::npos) << sim.err();
  const std::string sim_port = std::to_string(std::stoi(sim.err().substr(at + said.size())));
  std::ifstream meta_file(over_fri + "/meta.json");
  const std::string meta_text((std::istreambuf_iterator<char>(meta_file)), std::istreambuf_iterator<char>());
  std::string why;
  const auto meta = parse_json(meta_text, "meta.json", &why);
  ASSERT_TRUE(meta) << why;
  const std::string link = meta->at("robot_link").get<std::string>();
  EXPECT_NE(link.find(", controller 127.0.0.1:" + sim_port), std::string::npos) << link;

  const auto se = read_summary(embedded), sf = read_summary(over_fri);
  ASSERT_TRUE(se && sf);
  ASSERT_TRUE(sf->at("completed").get<bool>()) << f.out;
  const nlohmann::ordered_json& steps_e = se->at("metrics").at("cases").at(0).at("steps");
  const nlohmann::ordered_json& steps_f = sf->at("metrics").at("cases").at(0).at("steps");
  ASSERT_EQ(steps_e.size(), 4u);
  ASSERT_EQ(steps_f.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(steps_e.at(k).at("step").get<std::string>());
    // 25 N on 1000 N/m is 25 mm; the sensor noise moves the settled value by a few tenths.
    EXPECT_NEAR(steps_f.at(k).at("deflection_m").get<double>(), steps_e.at(k).at("deflection_m").get<double>(), 1e-3);
    if (k % 2 == 0) {
      const double te = steps_e.at(k).at("time_constant_s").get<double>();
      EXPECT_NEAR(steps_f.at(k).at("time_constant_s").get<double>(), te, 0.2 * te);
    }
  }
  std::filesystem::remove_all(embedded);
  std::filesystem::remove_all(over_fri);
}

// The controller's timestamps spaced irregularly (period 10 ms ± 7: 3–17 ms apart) while it still
// sends once a period: the experiment runs on the controller's cycles, so every step of the case
// is recorded and evaluated. (On the timestamps' time base the last step, "−F→0", went missing.)
// Its early aborts on "quality FAIR" (2 of 9 runs) were the loaded machine's, not the jitter's: the
// test without jitter above aborted the same way beside 3 builds; both now allow 20 missed replies.
TEST_P(FriProcessTest, SimulatedForceOverFriWithJitteredTimestampsReportsEveryStep) {
  const std::string dir = temp_dir("jitter");
  const std::uint16_t port = free_udp_port();
  const std::string fri = GetParam() == Version::V2_7 ? "2.7" : "1.15";
  ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms", "10",
                                   "--fri", fri, "--seed", "5", "--tool", "flange", "--pose", "P3",
                                   "--idle-after-missed", "100", "--fair-after-missed", "20",
                                   "--jitter-timestamps-ms", "7"});
  const auto f = capek::testing::run_process(
      CAPEK_EXE, {"experiment", "simulated-force", "--param", "axes=y", "--param", "hold_s=1.5", "--param",
                  "cases=robust-1000", "--seed", "5", "--no-pin", "--robot", "127.0.0.1:" + std::to_string(port), "--fri", fri,
                  "--fri-timeout-periods", "100", "--out", dir});
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  std::string why;
  const auto sim_summary = parse_json(sim.out(), "capek-sim's stdout", &why);
  ASSERT_TRUE(sim_summary) << why;
  // The stamps were jittered as asked: spacings near both ends of 3–17 ms.
  const double spacing_min = sim_summary->at("timestamp_spacing_ms").at(0).get<double>();
  const double spacing_max = sim_summary->at("timestamp_spacing_ms").at(1).get<double>();
  std::printf("timestamp spacing %.2f–%.2f ms\n", spacing_min, spacing_max);
  EXPECT_LT(spacing_min, 5);
  EXPECT_GT(spacing_max, 15);
  EXPECT_GE(spacing_min, 3 - 1e-6);
  EXPECT_LE(spacing_max, 17 + 1e-6);

  const auto s = read_summary(dir);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->at("completed").get<bool>()) << f.out;
  const nlohmann::ordered_json& steps = s->at("metrics").at("cases").at(0).at("steps");
  ASSERT_EQ(steps.size(), 4u);
  const char* names[4] = {"0→+F", "+F→0", "0→−F", "−F→0"};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(names[k]);
    EXPECT_EQ(steps.at(k).at("step").get<std::string>(), names[k]);
    EXPECT_TRUE(steps.at(k).at("evaluable").get<bool>());
    EXPECT_TRUE(steps.at(k).at("settled").get<bool>());
    // 25 N on 1000 N/m: ±25 mm, then back to 0.
    EXPECT_NEAR(steps.at(k).at("deflection_m").get<double>(), steps.at(k).at("expected_m").get<double>(), 1.5e-3);
  }
  // The record's clock is the controller's cycles: every row a whole number of periods after the
  // one before (a datagram lost on the way counts its period), most of them exactly one. On the
  // timestamps' time base the spacings were the stamps' own, 3–17 ms.
  const CsvTable t = read_csv_file(dir + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  const std::vector<double>& ts = *t.column("t_s");
  ASSERT_GT(ts.size(), 500u);
  std::size_t one_period = 0;
  for (std::size_t i = 1; i < ts.size(); ++i) {
    const double periods = (ts[i] - ts[i - 1]) / 0.01;
    EXPECT_GE(periods, 1 - 1e-6) << "row " << i;
    EXPECT_NEAR(periods, std::round(periods), 1e-6) << "row " << i;
    if (std::abs(periods - 1) < 1e-6) ++one_period;
  }
  EXPECT_GE(one_period, (ts.size() - 1) * 99 / 100);
  std::filesystem::remove_all(dir);
}

// Replies lost on purpose while the experiment runs: the loop stops (quality, then the session's
// end) and the experiment ends aborted, saying why.
TEST_P(FriProcessTest, ExperimentStopsWhenRepliesAreLost) {
  const std::string dir = temp_dir("lost");
  const std::uint16_t port = free_udp_port();
  const std::string fri = GetParam() == Version::V2_7 ? "2.7" : "1.15";
  ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms", "10",
                                   "--fri", fri, "--tool", "flange", "--drop-replies-after", "2.5"});
  const auto f = capek::testing::run_process(
      CAPEK_EXE,
      {"experiment", "simulated-force", "--param", "axes=x", "--param", "hold_s=2", "--param", "cases=robust-1000",
       "--no-pin", "--robot", "127.0.0.1:" + std::to_string(port), "--fri", fri, "--fri-timeout-periods", "100", "--out", dir});
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  const auto s = read_summary(dir);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->at("completed").get<bool>());
  EXPECT_TRUE(s->at("aborted").get<bool>());
  const std::string why = s->at("abort_reason").get<std::string>();
  EXPECT_TRUE(why.find("quality") != std::string::npos || why.find("IDLE") != std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

// The loop follows the robot's FRI period (1, 2, 5, 10 ms) whatever its settings say (10 ms): the
// record at the robot's period, meta.json saying it, and the experiment's figures right at it (the
// filters sized for it). A line on stderr says it follows.
class RobotPeriodTest : public ::testing::TestWithParam<int> {};

TEST_P(RobotPeriodTest, TheLoopFollowsTheRobotsPeriod) {
  const int period_ms = GetParam();
  const std::string dir = temp_dir("period-" + std::to_string(period_ms));
  const std::uint16_t port = free_udp_port();
  // 0.2 s of missed replies before FAIR, 0.5 s before the link counts as lost: what is tested is
  // the period, on a machine that other tests load. 5 N rather than 25: a reply that reaches the
// controller after its period is dropped there, and the next one is two steps on; at 25 N the
// step response is fast enough for two steps to pass v_max·T, and the cell stops (1 run in ~8
// beside other tests at 1–2 ms). At 5 N two steps stay well inside it.
  const int fair = 200 / period_ms, idle = 500 / period_ms;
  ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms",
                                   std::to_string(period_ms), "--tool", "flange", "--seed", "5", "--idle-after-missed",
                                   std::to_string(idle), "--fair-after-missed", std::to_string(fair)});
  const auto f = capek::testing::run_process(
      CAPEK_EXE, {"experiment", "simulated-force", "--param", "axes=x", "--param", "hold_s=0.8", "--param",
                  "cases=robust-1000", "--param", "force_n=5", "--seed", "5", "--no-pin",
                  "--robot", "127.0.0.1:" + std::to_string(port), "--fri-timeout-periods", std::to_string(idle), "--out", dir});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  const bool differs = period_ms != 10;
  EXPECT_EQ(f.err.find("capek: the loop follows the robot's FRI period, " + std::to_string(period_ms) +
                       " ms (the controller settings said 10 ms)\n") != std::string::npos,
            differs)
      << f.err;
  std::ifstream meta_file(dir + "/meta.json");
  const std::string meta_text((std::istreambuf_iterator<char>(meta_file)), std::istreambuf_iterator<char>());
  std::string why;
  const auto meta = parse_json(meta_text, "meta.json", &why);
  ASSERT_TRUE(meta) << why;
  EXPECT_DOUBLE_EQ(meta->at("period_s").get<double>(), period_ms * 1e-3);
  const CsvTable t = read_csv_file(dir + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  std::vector<double> spacing;
  const std::vector<double>& ts = *t.column("t_s");
  for (std::size_t i = 1; i < ts.size(); ++i) spacing.push_back(ts[i] - ts[i - 1]);
  ASSERT_GT(spacing.size(), 100u);
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  EXPECT_NEAR(spacing[spacing.size() / 2], period_ms * 1e-3, 1e-9);
  const auto s = read_summary(dir);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->at("completed").get<bool>()) << f.out;
  const nlohmann::ordered_json& steps = s->at("metrics").at("cases").at(0).at("steps");
  ASSERT_EQ(steps.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(steps.at(k).at("step").get<std::string>());
    ASSERT_TRUE(steps.at(k).at("evaluable").get<bool>());
    EXPECT_TRUE(steps.at(k).at("settled").get<bool>());
    EXPECT_NEAR(steps.at(k).at("deflection_m").get<double>(), steps.at(k).at("expected_m").get<double>(), 0.5e-3);
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Periods, RobotPeriodTest, ::testing::Values(1, 2, 5, 10),
                         [](const ::testing::TestParamInfo<int>& p) { return std::to_string(p.param) + "ms"; });

// The robot in T1 (capek-sim --operation-mode T1): every command keeps the flange within 250 mm/s
// (computed from the record's commanded joints). The same experiment in AUT commands the flange
// faster than that in its 25 N steps, so the limit is what holds it; the experiment still completes.
TEST(CapekCli, InT1TheCommandedFlangeStaysBelow250MillimetresPerSecond) {
  double fastest[2] = {0, 0};
  const char* modes[2] = {"AUT", "T1"};
  for (int m = 0; m < 2; ++m) {
    SCOPED_TRACE(modes[m]);
    const std::string dir = temp_dir(std::string("t1-") + modes[m]);
    const std::uint16_t port = free_udp_port();
    ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--tool",
                                     "flange", "--seed", "5", "--idle-after-missed", "100", "--fair-after-missed", "20",
                                     "--operation-mode", modes[m]});
    const auto f = capek::testing::run_process(
        CAPEK_EXE, {"experiment", "simulated-force", "--param", "axes=x", "--param", "hold_s=0.6", "--param",
                    "cases=robust-1000", "--seed", "5", "--no-pin", "--robot", "127.0.0.1:" + std::to_string(port),
                    "--fri-timeout-periods", "100", "--out", dir});
    ASSERT_EQ(f.exit_code, 0) << f.err;
    EXPECT_EQ(sim.wait(), 0) << sim.err();
    const CsvTable t = read_csv_file(dir + "/samples.csv");
    ASSERT_TRUE(t.ok()) << t.error;
    ASSERT_GT(t.rows(), 100u);
    const capek::RobotDescription& robot = capek::RobotDescription::builtin();
    Eigen::Vector3d before = Eigen::Vector3d::Zero();
    for (std::size_t r = 0; r < t.rows(); ++r) {
      capek::JointVector qc;
      for (int i = 0; i < 7; ++i) qc[i] = t.column("qc" + std::to_string(i + 1) + "_rad")->at(r);
      const Eigen::Vector3d flange = capek::forward_kinematics(robot, qc).F;
      if (r > 0) {
        const double dt = t.column("t_s")->at(r) - t.column("t_s")->at(r - 1);
        fastest[m] = std::max(fastest[m], (flange - before).norm() / dt);
      }
      before = flange;
    }
    std::filesystem::remove_all(dir);
  }
  std::printf("commanded flange speed at most: AUT %.3f m/s, T1 %.3f m/s\n", fastest[0], fastest[1]);
  EXPECT_GT(fastest[0], 0.3);
  EXPECT_LE(fastest[1], 0.25 + 1e-9);
}

// A robot period at which the controller settings are not valid is refused, with the reason: a
// 300 Hz low-pass is valid at 1 ms (Nyquist 500 Hz), not at the robot's 2 ms (250 Hz). Nothing is
// recorded.
TEST(CapekCli, RobotPeriodTheSettingsDoNotAllowIsRefused) {
  const std::string dir = temp_dir("period-refused");
  const std::string yaml = dir + ".yaml";
  {
    std::ofstream y(yaml);
    y << "controller:\n  period_s: 0.001\n  lowpass_hz: 300\n";
  }
  const std::uint16_t port = free_udp_port();
  ChildProcess sim(CAPEK_SIM_EXE, {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms", "2",
                                   "--tool", "flange", "--idle-after-missed", "250", "--fair-after-missed", "100"});
  const auto f = capek::testing::run_process(
      CAPEK_EXE, {"experiment", "simulated-force", "--param", "axes=x", "--settings", yaml, "--robot",
                  "127.0.0.1:" + std::to_string(port), "--fri-timeout-periods", "250", "--out", dir});
  EXPECT_EQ(f.exit_code, 1) << f.err;
  // --fri auto (the default) says what it detected first.
  EXPECT_TRUE(std::regex_match(f.err, std::regex("capek: FRI: detected 1\\.15 from 127\\.0\\.0\\.1:[0-9]+\n"
                                                 "capek: experiment: refused: the robot's FRI period is 2 ms, at "
                                                 "which the controller settings are not valid: lowpass_hz: must lie "
                                                 "in \\[0, 250\\], got 300\n")))
      << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/samples.csv"));
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  std::filesystem::remove(yaml);
  std::filesystem::remove_all(dir);
}

TEST(CapekCli, RobotArgumentErrorsNameTheArgument) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--robot", "127.0.0.1:0"}, "--robot"},
      {{"--robot", ""}, "--robot"},
      {{"--fri", "2.7"}, "--fri"},  // only with --robot
      {{"--robot", "127.0.0.1", "--fri", "9"}, "--fri"},
      {{"--robot", "127.0.0.1", "--fri", "3.0"}, "--fri"},
      {{"--fri-timeout-periods", "10"}, "--fri-timeout-periods"},
      {{"--robot", "127.0.0.1", "--fri-timeout-periods", "0"}, "--fri-timeout-periods"},
      {{"--no-pin"}, "--no-pin"},  // only with --robot
  };
  for (const auto& [extra, named] : cases) {
    std::vector<std::string> args = {"experiment", "simulated-force", "--out", "/nonexistent/x"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = capek::testing::run_process(CAPEK_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("capek: experiment: " + named + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto r = capek::testing::run_process(CAPEK_EXE, {"experiment", "simulated-force", "--out", "/nonexistent/x",
                                                         "--robot", "127.0.0.1", "--fri", "3.0"});
  EXPECT_EQ(r.err, "capek: experiment: --fri: expected auto, 1.14, 1.15, 1.16 or 2.7, got '3.0'\n");
}

// capek check (issue 15) against capek-sim: a monitor-only session of 3 s at the cell's 10 ms,
// report.md and summary.json in DIR. The sim walks its session into COMMANDING_ACTIVE meanwhile,
// which the check answers with the held position.
struct CheckRun {
  int exit_code = -1;
  std::string out, err, report;
  std::optional<nlohmann::ordered_json> summary;
  std::string verdicts;  // "key=verdict (figure)" per line, for failure messages
  std::string verdict(const std::string& key) const {
    if (!summary) return "";
    for (const auto& f : summary->at("findings"))
      if (f.at("key").get<std::string>() == key) return f.at("verdict").get<std::string>();
    return "";
  }
  double value(const std::string& key, const std::string& name) const {
    for (const auto& f : summary->at("findings"))
      if (f.at("key").get<std::string>() == key) return f.at("values").at(name).get<double>();
    return NAN;
  }
};

CheckRun run_check(const std::string& name, Version v, const std::string& sim_tool, const std::string& check_tool,
                   const std::vector<std::string>& sim_extra = {}) {
  const std::string dir = temp_dir("check-" + name);
  const std::uint16_t port = free_udp_port();
  const std::string fri = v == Version::V2_7 ? "2.7" : "1.15";
  std::vector<std::string> sim_args = {"--port", "0", "--client", "127.0.0.1:" + std::to_string(port), "--period-ms",
                                       "10", "--fri", fri, "--seed", "5", "--tool", sim_tool, "--pose", "P3",
                                       "--idle-after-missed", "100"};
  sim_args.insert(sim_args.end(), sim_extra.begin(), sim_extra.end());
  ChildProcess sim(CAPEK_SIM_EXE, sim_args);
  const auto r = capek::testing::run_process(
      CAPEK_EXE, {"check", "--no-pin", "--robot", "127.0.0.1:" + std::to_string(port), "--fri", fri, "--fri-timeout-periods", "100",
                  "--seconds", "3", "--tool", check_tool, "--out", dir});
  CheckRun c;
  c.exit_code = r.exit_code;
  c.out = r.out;
  c.err = r.err;
  EXPECT_EQ(sim.wait(), 0) << sim.err();  // the client gone, the session ends by itself
  c.summary = read_summary(dir);
  std::ifstream f(dir + "/report.md");
  std::stringstream text;
  text << f.rdbuf();
  c.report = text.str();
  if (c.summary)
    for (const auto& x : c.summary->at("findings"))
      c.verdicts += x.at("key").get<std::string>() + "=" + x.at("verdict").get<std::string>() + " (" +
                    x.at("figure").get<std::string>() + "; " + x.at("detail").get<std::string>() + ")\n";
  std::printf("%s", c.report.c_str());
  std::filesystem::remove_all(dir);
  return c;
}

// The figures of timing (quality, latency, the stamps against this PC's clock) are this machine's
// as much as capek-sim's: when other builds stall either process for tens of milliseconds the
// check rightly warns on them. So up to three runs, each with every other finding a pass; the last
// must pass whole.
TEST_P(FriProcessTest, CheckPassesOnCapekSim) {
  CheckRun c;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    c = run_check("pass", GetParam(), "flange", "flange");
    ASSERT_TRUE(c.summary) << c.err;
    for (const auto& f : c.summary->at("findings")) {
      const std::string key = f.at("key").get<std::string>();
      if (key != "quality" && key != "latency" && key != "clock") {
        EXPECT_EQ(f.at("verdict").get<std::string>(), "pass") << key << "\n" << c.verdicts;
      }
    }
    if (c.summary->at("verdict").get<std::string>() == "pass") break;
    std::printf("attempt %d: %s (this machine's load), again\n%s", attempt,
                c.summary->at("verdict").get<std::string>().c_str(), c.verdicts.c_str());
  }
  EXPECT_EQ(c.exit_code, 0) << c.err;
  ASSERT_TRUE(c.summary) << c.err;
  EXPECT_EQ(c.summary->at("verdict").get<std::string>(), "pass") << c.verdicts;
  EXPECT_EQ(c.summary->at("findings").size(), 13u);
  EXPECT_TRUE(c.summary->at("commanding_seen").get<bool>());
  EXPECT_FALSE(c.summary->at("commanded_motion").get<bool>());
  // Nothing moved: the measured joints within the sensor noise.
  EXPECT_LT(c.value("session", "max_joint_motion_deg"), 0.05);
  EXPECT_LT(c.value("payload", "mismatch_n"), 3);
  EXPECT_NE(c.report.find("# Connection check: pass"), std::string::npos);
  EXPECT_NE(c.out.find("\"verdict\":\"pass\""), std::string::npos) << c.out;
}

// The brush mounted, the flange's tool file: the weight of the brush motor (2.6 kg, 26 N) is the
// mismatch, and the check says to calibrate.
TEST(CapekCheck, WarnsWithAWrongToolFile) {
  const CheckRun c = run_check("tool", Version::V1_15, "brush", "flange");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  ASSERT_TRUE(c.summary) << c.err;
  EXPECT_EQ(c.summary->at("verdict").get<std::string>(), "warn") << c.verdicts;
  EXPECT_EQ(c.verdict("payload"), "warn") << c.verdicts;
  EXPECT_GT(c.value("payload", "mismatch_n"), 20);
  EXPECT_LT(c.value("payload", "mismatch_n"), 32);
  EXPECT_NE(c.report.find("capek calibrate"), std::string::npos);
}

// The controller's timestamps spaced 10 ± 7 ms while it sends once a period: the clock warns.
TEST(CapekCheck, WarnsWithAJitteryClock) {
  const CheckRun c = run_check("jitter", Version::V1_15, "flange", "flange", {"--jitter-timestamps-ms", "7"});
  EXPECT_EQ(c.exit_code, 0) << c.err;
  ASSERT_TRUE(c.summary) << c.err;
  EXPECT_EQ(c.summary->at("verdict").get<std::string>(), "warn") << c.verdicts;
  EXPECT_EQ(c.verdict("clock"), "warn") << c.verdicts;
  EXPECT_GT(c.value("clock", "spacing_max_ms"), 14);
  EXPECT_LT(c.value("clock", "spacing_min_ms"), 6);
  EXPECT_EQ(c.verdict("payload"), "pass") << c.verdicts;
}

// Bad usage: one line naming the argument, exit 2, nothing written (the link never opens).
TEST(CapekCheck, BadArgumentsNameTheArgumentAndWriteNothing) {
  const std::string dir = temp_dir("check-bad");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--robot", "127.0.0.1:30299", "--seconds", "-1", "--out", dir}, "--seconds"},
      {{"--robot", "127.0.0.1:30299", "--seconds", "x", "--out", dir}, "--seconds"},
      {{"--robot", "127.0.0.1:30299"}, "--out"},
      {{"--robot", "127.0.0.1:30299", "--tool", "anvil", "--out", dir}, "--tool"},
      {{"--out", dir}, "--robot"},
      {{"--robot", "127.0.0.1:0", "--out", dir}, "--robot"},
      {{"--robot", "127.0.0.1", "--fri", "9", "--out", dir}, "--fri"},
      {{"--robot", "127.0.0.1", "--out", dir, "--frobnicate"}, "--frobnicate"},
  };
  for (const auto& [extra, named] : cases) {
    std::vector<std::string> args = {"check"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = capek::testing::run_process(CAPEK_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << named << ": " << r.err;
    EXPECT_EQ(r.err.rfind("capek: check: " + named, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir)) << named;
  }
}

TEST(CapekSimCli, BadArgumentsAreOneLineAndExit2) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--period-ms", "0"},
                                               {"--fri", "3.0"},
                                               {"--client", "127.0.0.1:70000"},
                                               {"--port"},
                                               {"--seed", "x"},
                                               {"--jitter-timestamps-ms", "-1"},
                                               {"--jitter-timestamps-ms", "10"},  // the period: stamps could stand
                                               {"--cpu", "-1"},
                                               {"--cpu", "1.5"},
                                               {"--cpu", "4096"},
                                               {"--frobnicate", "1"}}) {
    const auto r = capek::testing::run_process(CAPEK_SIM_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_EQ(r.err.rfind("capek-sim: " + args[0] + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace capek::fri
