// FriLink against the simulated controller in one process, over UDP on 127.0.0.1 with
// ephemeral ports: whole sessions, both protocol versions, receiveMultiplier 1 and 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "config/named_poses.hpp"
#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "fri/simulated_controller.hpp"
#include "safety/supervisor.hpp"

namespace capek::fri {
namespace {

constexpr std::uint32_t kLoopback = 0x0100007f;

// The cell as capek-sim serves it by default: the flange tool at P3, stepping every period_s.
std::unique_ptr<SimulatedCell> flange_cell(double period_s) {
  CellSettings cs = CellSettings::builtin();
  cs.period_s = period_s;
  cs.tool = ToolMount::Flange;
  std::string error;
  auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, named_pose("P3").value(), &error);
  EXPECT_TRUE(cell) << error;
  return cell;
}

struct Session {
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<FriLink> link;
  std::unique_ptr<SimulatedController> controller;
  std::atomic<bool> stop{false};
  SimSessionSummary summary;
  std::thread controller_thread;

  Session(Version v, int rm, int period_ms, double session_s, double drop_after_s = -1) {
    cell = flange_cell(period_ms * 1e-3);
    std::string error;
    FriLinkSettings ls;
    ls.version = v;
    ls.bind_address = kLoopback;
    ls.port = 0;
    ls.controller_address = kLoopback;
    ls.await_s = 5;
    ls.receive_timeout_periods = 500;  // 1 s: a loaded 2-core test machine; losing the link is tested on purpose
    link = std::make_unique<FriLink>(ls);
    EXPECT_TRUE(link->start(&error)) << error;
    SimControllerSettings ss;
    ss.version = v;
    ss.local = {kLoopback, 0};
    ss.client = {kLoopback, link->local_port()};
    ss.send_period_ms = period_ms;
    ss.receive_multiplier = rm;
    ss.ready_after = 5;
    ss.excellent_after = 20;
    ss.commanding_after = 5;
    ss.active_after = 3;
    ss.idle_after_missed = drop_after_s >= 0 ? 10 : 100000;  // only lost on purpose
    ss.session_s = session_s;
    ss.drop_replies_after_s = drop_after_s;
    controller = std::make_unique<SimulatedController>(*cell, ss);
    EXPECT_TRUE(controller->open(&error)) << error;
    controller_thread = std::thread([this] { summary = controller->run(stop); });
  }
  ~Session() {
    stop = true;
    if (controller_thread.joinable()) controller_thread.join();
    link->stop();
  }
  void join() { controller_thread.join(); }
};

struct Param {
  Version v;
  int rm;
};

class FriSessionTest : public ::testing::TestWithParam<Param> {};

TEST_P(FriSessionTest, WalksAllStatesAndEndsWithIdle) {
  const Param p = GetParam();
  Session s(p.v, p.rm, 2, 1.0);
  RobotState st;
  std::vector<SessionState> order;
  JointVector first_q = JointVector::Zero();
  bool have_first = false;
  int commands = 0;
  double max_step = 0;
  JointVector previous = JointVector::Zero();
  while (s.link->receive(st)) {
    if (order.empty() || order.back() != st.session) order.push_back(st.session);
    if (!have_first) {
      first_q = st.q_rad;
      have_first = true;
      previous = st.q_commanded_rad;
    }
    // A slow move on joint 1 while commanding: 0.05 rad/s, well inside v_max.
    RobotCommand c;
    c.q_rad = previous;
    if (st.session == SessionState::CommandingActive) c.q_rad[0] += 0.05 * s.link->period_s();
    max_step = std::max(max_step, (c.q_rad - previous).cwiseAbs().maxCoeff());
    previous = c.q_rad;
    s.link->send(c);
    ++commands;
  }
  s.join();
  EXPECT_NE(to_string(s.link->last_error()).find("IDLE"), std::string::npos) << to_string(s.link->last_error());
  const std::vector<SessionState> expected = {SessionState::MonitoringWait, SessionState::MonitoringReady,
                                              SessionState::CommandingWait, SessionState::CommandingActive};
  // The states in the order they first appeared (a reply late on a loaded machine may send
  // MONITORING_READY back to WAIT for a moment), and commanding held to the end.
  std::vector<SessionState> first;
  for (SessionState x : order)
    if (std::find(first.begin(), first.end(), x) == first.end()) first.push_back(x);
  EXPECT_EQ(first, expected);
  EXPECT_EQ(order.back(), SessionState::CommandingActive);
  EXPECT_EQ(s.summary.end, "duration");
  EXPECT_TRUE(s.summary.cell_stop.empty()) << s.summary.cell_stop;  // no command refused
  // The multiplier: the link answered one message in rm.
  const FriLinkStats stats = s.link->stats();
  EXPECT_NEAR(static_cast<double>(stats.answered), static_cast<double>(stats.received) / p.rm, 1.0);
  EXPECT_DOUBLE_EQ(s.link->period_s(), 0.002 * p.rm);
  // The arm moved joint 1 as commanded, through FRI.
  EXPECT_GT(st.q_rad[0] - first_q[0], 0.005);
  EXPECT_EQ(stats.dropped_malformed, 0u);
}

TEST_P(FriSessionTest, RepliesLostOnPurposeEndTheSessionAndLatchLinkLost) {
  const Param p = GetParam();
  Session s(p.v, p.rm, 2, 0, 1.5);  // time enough to reach COMMANDING_ACTIVE on a loaded machine first
  Supervisor supervisor(RobotDescription::builtin(), SupervisorSettings{});
  RobotState st;
  bool commanding_reached = false;
  while (s.link->receive(st)) {
    commanding_reached |= st.session == SessionState::CommandingActive;
    supervisor.check_state(st, Wrench::Zero());
    s.link->send(RobotCommand{st.q_commanded_rad, false});
  }
  supervisor.link_lost();  // what the caller does with receive() == false
  s.join();
  EXPECT_TRUE(commanding_reached);
  EXPECT_EQ(s.summary.end, "replies missing");
  EXPECT_GT(s.summary.replies_ignored, 0u);
  EXPECT_NE(to_string(s.link->last_error()).find("IDLE"), std::string::npos) << to_string(s.link->last_error());
  // The quality fell before the end: the last state the loop saw was no longer EXCELLENT.
  EXPECT_LT(static_cast<int>(st.quality), static_cast<int>(ConnectionQuality::Excellent));
  EXPECT_TRUE(supervisor.stopped());
  EXPECT_TRUE(supervisor.reason() == StopReason::LinkLost || supervisor.reason() == StopReason::ConnectionQuality)
      << code_name(supervisor.reason());
  // No acknowledge while the link is gone.
  std::string why;
  EXPECT_FALSE(supervisor.acknowledge(st, &why));
}

// The cabinet's own check: a command jumping more than v_max·T is refused, the cell stops (drives
// off, latched) and the client sees it in the state it receives.
TEST_P(FriSessionTest, ACommandBeyondVmaxTimesTIsRefusedByTheController) {
  const Param p = GetParam();
  Session s(p.v, p.rm, 2, 1.0);
  RobotState st;
  bool jumped = false, seen_stop = false;
  JointVector jump = JointVector::Zero();
  while (s.link->receive(st)) {
    RobotCommand c{st.q_commanded_rad, false};
    if (st.session == SessionState::CommandingActive && !jumped) {
      jump = st.q_commanded_rad;
      jump[0] += 0.3;  // v_max·T is a few milliradians at 2 ms
      jumped = true;
    }
    // Held from then on: a cycle the loop answers late sends the hold instead, the next one the jump.
    if (jumped) c.q_rad = jump;
    if (jumped && !st.drives_active()) seen_stop = true;
    s.link->send(c);
  }
  s.join();
  EXPECT_TRUE(jumped);
  EXPECT_FALSE(s.summary.cell_stop.empty());
  EXPECT_TRUE(seen_stop);
}

// A cabinet commands only at GOOD quality or better. A client that misses replies while the
// session is in COMMANDING_WAIT (the quality falls to FAIR) sends it back to MONITORING_WAIT; no
// commanding message is ever sent at a quality below GOOD before COMMANDING_ACTIVE has begun, and
// the session commands once the quality is back. The client here is raw UDP, so it can miss
// replies exactly where it means to.
TEST(FriSimulatedController, CommandsOnlyAtGoodQuality) {
  auto cell = flange_cell(0.005);
  ASSERT_TRUE(cell);
  std::string error;
  UdpSocket client;
  ASSERT_TRUE(client.open({kLoopback, 0}, &error)) << error;
  SimControllerSettings ss;
  ss.local = {kLoopback, 0};
  ss.client = {kLoopback, client.local_port()};
  ss.send_period_ms = 5;
  ss.ready_after = 5;
  ss.excellent_after = 20;
  ss.commanding_after = 5;
  ss.active_after = 10;
  ss.idle_after_missed = 100000;  // the misses here are on purpose and few
  ss.session_s = 5;
  SimulatedController controller(*cell, ss);
  ASSERT_TRUE(controller.open(&error)) << error;
  std::atomic<bool> stop{false};
  SimSessionSummary summary;
  std::thread t([&] { summary = controller.run(stop); });

  std::vector<std::pair<SessionState, ConnectionQuality>> seen;
  int skip = -1;  // replies still to miss; -1 until the first COMMANDING_WAIT
  std::uint32_t sequence = 0;
  while (true) {
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = client.receive(b, from, 2000000);
    if (n <= 0) break;
    MonitorMessage m;
    ASSERT_TRUE(decode(Version::V1_15, {b.data(), static_cast<std::size_t>(n)}, m));
    seen.emplace_back(m.session, m.quality);
    if (m.session == SessionState::Idle) break;
    if (m.session == SessionState::CommandingWait && skip < 0) skip = 4;  // more than fair_after_missed
    if (skip > 0) {
      --skip;
      continue;
    }
    CommandMessage c;
    c.header = {kCommandMessageId, sequence++, m.header.sequence};
    c.has_command_data = true;
    c.q = m.session == SessionState::CommandingWait || m.session == SessionState::CommandingActive ? m.ipo_q
                                                                                                   : m.commanded_q;
    c.q.present = true;
    std::array<std::uint8_t, kMaxDatagram> out{};
    const std::size_t size = encode(Version::V1_15, c, out);
    ASSERT_GT(size, 0u);
    ASSERT_TRUE(client.send({out.data(), size}, from));
  }
  stop = true;
  t.join();
  ASSERT_EQ(skip, 0);  // the misses happened, in COMMANDING_WAIT
  bool fair_seen = false, back_to_wait = false, active = false;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const auto [session, quality] = seen[i];
    const bool was_active = i > 0 && seen[i - 1].first == SessionState::CommandingActive;
    if (session == SessionState::CommandingWait || (session == SessionState::CommandingActive && !was_active)) {
      EXPECT_GE(static_cast<int>(quality), static_cast<int>(ConnectionQuality::Good)) << "message " << i;
    }
    fair_seen |= quality == ConnectionQuality::Fair && i > 0 && seen[i - 1].first == SessionState::CommandingWait;
    back_to_wait |=
        session == SessionState::MonitoringWait && i > 0 && seen[i - 1].first == SessionState::CommandingWait;
    active |= session == SessionState::CommandingActive;
  }
  EXPECT_TRUE(fair_seen);     // the misses lowered the quality …
  EXPECT_TRUE(back_to_wait);  // … and the session went back to wait for it
  EXPECT_TRUE(active);        // then commanded at GOOD
  EXPECT_TRUE(summary.cell_stop.empty()) << summary.cell_stop;
}

INSTANTIATE_TEST_SUITE_P(VersionsAndMultipliers, FriSessionTest,
                         ::testing::Values(Param{Version::V1_15, 1}, Param{Version::V1_15, 2}, Param{Version::V2_7, 1},
                                           Param{Version::V2_7, 2}),
                         [](const auto& info) {
                           return std::string(info.param.v == Version::V2_7 ? "v2_7" : "v1_15") + "_rm" +
                                  std::to_string(info.param.rm);
                         });

// The simulated controller steps its cell once per message: a cell at another period than the
// send period is refused (fri::session_period_matches) before any socket is opened.
TEST(FriSimulatedController, RefusesACellAtAnotherPeriod) {
  auto cell = flange_cell(0.005);
  ASSERT_TRUE(cell);
  SimControllerSettings ss;
  ss.local = {kLoopback, 0};
  ss.send_period_ms = 10;
  SimulatedController refused(*cell, ss);
  std::string error;
  EXPECT_FALSE(refused.open(&error));
  EXPECT_EQ(error, "the simulated cell: the robot's FRI period is 10 ms, the loop's 5 ms");
  EXPECT_EQ(refused.local_port(), 0) << "no socket opened";
  ss.send_period_ms = 5;
  SimulatedController matching(*cell, ss);
  EXPECT_TRUE(matching.open(&error)) << error;
  EXPECT_NE(matching.local_port(), 0);
}

}  // namespace
}  // namespace capek::fri
