// FriLink against a scripted controller: a test socket speaking FRI through the codec, so every
// rule of the client side (fri-protocol.md §3–4) is checked on real UDP datagrams on 127.0.0.1.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_state_map.hpp"

namespace capek::fri {
namespace {

constexpr std::uint32_t kLoopback = 0x0100007f;  // 127.0.0.1, network order

// The loop side: takes every state and answers with its measured position plus an offset,
// recording what it saw, until the link ends.
struct LoopThread {
  FriLink& link;
  std::atomic<int> states{0};
  std::vector<SessionState> sessions;
  std::mutex m;
  std::thread t;
  explicit LoopThread(FriLink& l) : link(l) {
    t = std::thread([this] {
      RobotState s;
      while (link.receive(s)) {
        {
          std::lock_guard lock(m);
          sessions.push_back(s.session);
        }
        RobotCommand c;
        c.q_rad = s.q_rad + JointVector::Constant(0.001);
        c.brush_on = true;
        link.send(c);
        ++states;
      }
    });
  }
  ~LoopThread() {
    link.stop();
    t.join();
  }
};

struct ScriptedController {
  Version v;
  UdpSocket sock;
  std::uint16_t client_port;
  std::uint32_t seq = 0;
  explicit ScriptedController(Version version, std::uint16_t port) : v(version), client_port(port) {
    std::string error;
    EXPECT_TRUE(sock.open({kLoopback, 0}, &error)) << error;
  }
  MonitorMessage message(SessionState s, std::uint32_t rm = 1, std::uint32_t period_ms = 100, bool drives_on = true) {
    MonitorMessage m;
    m.header = {kMonitorMessageId, seq++, 0};
    m.has_connection = m.has_send_period = m.has_receive_multiplier = true;
    m.session = s;
    m.quality = ConnectionQuality::Excellent;
    m.send_period_ms = period_ms;
    m.receive_multiplier = rm;
    RobotState st;
    st.q_rad = JointVector::Constant(0.2);
    st.q_commanded_rad = JointVector::Constant(0.25);
    st.drives.fill(drives_on ? DriveState::Active : DriveState::Off);
    monitor_from_state(st, v, m);
    if (s == SessionState::CommandingWait || s == SessionState::CommandingActive) {
      m.has_ipo = m.has_command_mode = true;
      m.ipo_q.present = true;
      m.ipo_q.value.fill(0.3);
      m.command_mode = ClientCommandMode::JointPosition;
    }
    return m;
  }
  void send(const MonitorMessage& m) {
    std::array<std::uint8_t, kMaxDatagram> b{};
    const std::size_t n = encode(v, m, b);
    ASSERT_GT(n, 0u);
    ASSERT_TRUE(sock.send({b.data(), n}, {kLoopback, client_port}));
  }
  // The reply, if one comes within `timeout_us`.
  bool reply(CommandMessage& c, long timeout_us = 1000000, std::size_t* size = nullptr) {
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = sock.receive(b, from, timeout_us);
    if (n <= 0) return false;
    if (size) *size = static_cast<std::size_t>(n);
    EXPECT_EQ(from.port, client_port);
    return decode(v, {b.data(), static_cast<std::size_t>(n)}, c);
  }
};

FriLinkSettings loopback_settings(Version v) {
  FriLinkSettings s;
  s.version = v;
  s.bind_address = kLoopback;
  s.port = 0;
  s.await_s = 5;
  s.receive_timeout_periods = 20;
  return s;
}

class FriLinkTest : public ::testing::TestWithParam<Version> {};

TEST_P(FriLinkTest, AnswersEveryMultiplierthMessageWithReflectedCounters) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  std::vector<std::uint32_t> reflected, own;
  for (int k = 0; k < 10; ++k) {
    ctl.send(ctl.message(SessionState::MonitoringReady, 2));
    CommandMessage c;
    const bool answered = ctl.reply(c, k % 2 ? 1000000 : 30000);
    EXPECT_EQ(answered, k % 2 == 1) << "message " << k;
    if (answered) {
      reflected.push_back(c.header.reflected_sequence);
      own.push_back(c.header.sequence);
      EXPECT_EQ(c.header.message_id, kCommandMessageId);
    }
  }
  EXPECT_EQ(reflected, (std::vector<std::uint32_t>{1, 3, 5, 7, 9}));
  EXPECT_EQ(own, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(link.period_s(), 0.2);  // sendPeriod × receiveMultiplier: one loop cycle
  EXPECT_EQ(link.stats().answered, 5u);
  EXPECT_EQ(link.stats().received, 10u);
}

TEST_P(FriLinkTest, MonitoringReplyIsTheVersionsOwn) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  ctl.send(ctl.message(SessionState::MonitoringWait));
  CommandMessage c;
  std::size_t size = 0;
  ASSERT_TRUE(ctl.reply(c, 1000000, &size));
  if (GetParam() == Version::V1_15) {
    // 1.x echoes commandedJointPosition: 77 bytes, as the SDK's reply.
    EXPECT_EQ(size, 77u);
    ASSERT_TRUE(c.q.present);
    EXPECT_DOUBLE_EQ(c.q.value[3], 0.25);
  } else {
    EXPECT_EQ(size, 18u);  // header only
    EXPECT_FALSE(c.has_command_data);
  }
  EXPECT_EQ(c.io_count, 0);  // no I/O writes outside commanding
}

TEST_P(FriLinkTest, CommandingStartsFromTheInterpolatorThenSendsTheLoopsCommand) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  CommandMessage c;
  ctl.send(ctl.message(SessionState::MonitoringReady));
  ASSERT_TRUE(ctl.reply(c));
  ctl.send(ctl.message(SessionState::CommandingWait));
  ASSERT_TRUE(ctl.reply(c));
  ASSERT_TRUE(c.q.present);
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.3);  // ipo position, not the loop's 0.201
  ctl.send(ctl.message(SessionState::CommandingActive));
  ASSERT_TRUE(ctl.reply(c));
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.201);  // the loop's command
  EXPECT_FALSE(c.tau.present);
  EXPECT_FALSE(c.has_wrench);
  bool brush = false;
  ASSERT_TRUE(brush_write(c, brush));  // offered as an OUTPUT, so written
  EXPECT_TRUE(brush);

  link.set_torque_overlay(JointVector::Constant(1.5));
  MonitorMessage torque = ctl.message(SessionState::CommandingActive);
  torque.command_mode = ClientCommandMode::Torque;
  ctl.send(torque);
  ASSERT_TRUE(ctl.reply(c));
  ASSERT_TRUE(c.tau.present);
  EXPECT_DOUBLE_EQ(c.tau.value[6], 1.5);
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.201);  // with the position, as TORQUE mode requires

  Wrench w;
  w << 1, 2, 3, 0.1, 0.2, 0.3;
  link.set_wrench_overlay(w);
  MonitorMessage wrench = ctl.message(SessionState::CommandingActive);
  wrench.command_mode = ClientCommandMode::Wrench;
  ctl.send(wrench);
  ASSERT_TRUE(ctl.reply(c));
  ASSERT_TRUE(c.has_wrench);
  EXPECT_DOUBLE_EQ(c.wrench[2], 3);
  EXPECT_FALSE(c.tau.present);
  EXPECT_TRUE(c.q.present);
}

TEST_P(FriLinkTest, IdleIsNeverAnsweredAndEndsTheSession) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  std::atomic<bool> ended{false};
  std::string error;
  RobotState last;
  std::vector<SessionState> seen;
  std::thread loop([&] {
    RobotState s;
    while (link.receive(s)) {
      seen.push_back(s.session);
      link.send(RobotCommand{s.q_rad, false});
    }
    last = s;
    error = to_string(link.last_error());
    ended = true;
  });
  CommandMessage c;
  ctl.send(ctl.message(SessionState::Idle));  // before a session: ignored, not answered
  EXPECT_FALSE(ctl.reply(c, 50000));
  ctl.send(ctl.message(SessionState::MonitoringWait));
  EXPECT_TRUE(ctl.reply(c));
  ctl.send(ctl.message(SessionState::Idle));
  EXPECT_FALSE(ctl.reply(c, 100000));
  loop.join();
  EXPECT_TRUE(ended);
  EXPECT_NE(error.find("IDLE"), std::string::npos) << error;
  EXPECT_EQ(seen, (std::vector<SessionState>{SessionState::MonitoringWait}));
  // A message after the end is not answered either, until reopen().
  ctl.send(ctl.message(SessionState::MonitoringWait));
  EXPECT_FALSE(ctl.reply(c, 50000));
  link.stop();
}

TEST_P(FriLinkTest, ForeignAndMalformedDatagramsAreDroppedAndCounted) {
  FriLinkSettings s = loopback_settings(GetParam());
  FriLink link(s);
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  ScriptedController intruder(GetParam(), link.local_port());
  CommandMessage c;
  ctl.send(ctl.message(SessionState::MonitoringReady));
  ASSERT_TRUE(ctl.reply(c));
  intruder.send(intruder.message(SessionState::MonitoringReady));  // another port, same host
  EXPECT_FALSE(intruder.reply(c, 50000));
  const std::uint8_t junk[] = {0x0a, 0x05, 0x08, 0x01};
  ASSERT_TRUE(ctl.sock.send(junk, {kLoopback, link.local_port()}));
  EXPECT_FALSE(ctl.reply(c, 50000));
  ctl.send(ctl.message(SessionState::MonitoringReady));
  EXPECT_TRUE(ctl.reply(c));
  const FriLinkStats st = link.stats();
  EXPECT_EQ(st.dropped_foreign, 1u);
  EXPECT_EQ(st.dropped_malformed, 1u);
  EXPECT_EQ(st.answered, 2u);
}

TEST_P(FriLinkTest, ConfiguredControllerAddressFiltersEveryoneElse) {
  FriLinkSettings s = loopback_settings(GetParam());
  s.controller_address = 0x0200007f;  // 127.0.0.2: the scripted controller sends from 127.0.0.1
  FriLink link(s);
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  ctl.send(ctl.message(SessionState::MonitoringReady));
  CommandMessage c;
  EXPECT_FALSE(ctl.reply(c, 50000));
  EXPECT_EQ(link.stats().dropped_foreign, 1u);
}

TEST_P(FriLinkTest, SilenceInASessionEndsTheLink) {
  FriLinkSettings s = loopback_settings(GetParam());
  s.receive_timeout_periods = 3;
  FriLink link(s);
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  ctl.send(ctl.message(SessionState::MonitoringReady, 1, 5));
  RobotState st;
  ASSERT_TRUE(link.receive(st));
  link.send(RobotCommand{st.q_rad, false});
  EXPECT_FALSE(link.receive(st));  // nothing more comes: 3 × 5 ms later the link is lost
  EXPECT_NE(to_string(link.last_error()).find("no monitoring message"), std::string::npos)
      << to_string(link.last_error());
  // After acknowledge the caller reopens, and a new session is served.
  link.reopen();
  ctl.send(ctl.message(SessionState::MonitoringWait, 1, 5));
  ASSERT_TRUE(link.receive(st));
  EXPECT_EQ(st.session, SessionState::MonitoringWait);
  link.stop();
}

// The loop misses the reply deadline (0.8 of the period): the keeper answers with the hold, and
// the late command is not carried over to the next message.
TEST_P(FriLinkTest, ALateLoopGetsTheHoldSent) {
  FriLinkSettings s = loopback_settings(GetParam());
  FriLink link(s);
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  RobotState st;
  CommandMessage c;
  // 100 ms periods where the test answers (no deadline it could miss), 5 ms where it must not.
  ctl.send(ctl.message(SessionState::CommandingWait, 1, 100));
  ASSERT_TRUE(link.receive(st));
  link.send(RobotCommand{JointVector::Constant(0.301), false});
  ASSERT_TRUE(ctl.reply(c));
  ctl.send(ctl.message(SessionState::CommandingActive, 1, 5));
  ASSERT_TRUE(link.receive(st));
  ASSERT_TRUE(ctl.reply(c));            // no send(): the hold goes out by itself
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.3);  // the last command sent: the first commanding reply's ipo
  EXPECT_EQ(link.stats().late_commands, 1u);
  link.send(RobotCommand{JointVector::Constant(0.5), false});  // too late for anything
  ctl.send(ctl.message(SessionState::CommandingActive, 1, 100));
  ASSERT_TRUE(link.receive(st));
  link.send(RobotCommand{JointVector::Constant(0.302), false});
  ASSERT_TRUE(ctl.reply(c));
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.302);
  link.stop();
}

// No hand-off: the message the loop's cycle answers was received and decoded on the loop's own
// thread, and its reply leaves from there. A receive() on one thread and send() on another is
// answered too, but not counted so: the count tells the two apart.
TEST_P(FriLinkTest, TheLoopsCycleRunsOnTheThreadThatReceived) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  CommandMessage c;
  {
    LoopThread loop(link);
    for (int k = 0; k < 10; ++k) {
      ctl.send(ctl.message(SessionState::MonitoringReady));
      ASSERT_TRUE(ctl.reply(c)) << "message " << k;
    }
    const FriLinkStats st = link.stats();
    EXPECT_EQ(st.answered, 10u);
    EXPECT_EQ(st.answered_on_receiving_thread, 10u);
    EXPECT_EQ(st.late_commands, 0u);
    EXPECT_EQ(st.cycle.count, 10u);  // the loop's share of each reply, measured
  }
  FriLink other(loopback_settings(GetParam()));
  ASSERT_TRUE(other.start());
  ScriptedController ctl2(GetParam(), other.local_port());
  ctl2.send(ctl2.message(SessionState::MonitoringReady));
  RobotState st;
  ASSERT_TRUE(other.receive(st));
  std::thread([&] { other.send(RobotCommand{st.q_rad, false}); }).join();
  ASSERT_TRUE(ctl2.reply(c));
  EXPECT_EQ(other.stats().answered, 1u);
  EXPECT_EQ(other.stats().answered_on_receiving_thread, 0u);
  other.stop();
}

// Busy-polling before a message is due changes when the loop's thread looks, not what it answers:
// the loop's own command, before the deadline. The link counts each reply as on time (sent by the
// loop's thread that received the message) or late (the hold). A loaded machine may make the loop
// late now and then; a busy-poll that kept the loop's thread from its messages makes every reply late.
TEST_P(FriLinkTest, BusyPollingAnswersEveryMessageTheSame) {
  FriLinkSettings s = loopback_settings(GetParam());
  s.busy_poll_us = 500;
  FriLink link(s);
  ASSERT_TRUE(link.start());
  LoopThread loop(link);
  ScriptedController ctl(GetParam(), link.local_port());
  CommandMessage c;
  std::uint64_t late = 0;
  double previous = 0;
  for (int k = 0; k < 10; ++k) {
    // At the period the messages claim, so the loop's thread polls for them when they are due.
    if (k > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ctl.send(ctl.message(k < 2 ? SessionState::CommandingWait : SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(ctl.reply(c)) << "message " << k;
    EXPECT_EQ(c.header.reflected_sequence, static_cast<std::uint32_t>(k));
    // Counted before the reply left: this reply is in the counts, as one or the other.
    const FriLinkStats st = link.stats();
    EXPECT_EQ(st.answered, static_cast<std::uint64_t>(k + 1));
    EXPECT_EQ(st.answered_on_receiving_thread + st.late_commands, st.answered) << "message " << k;
    const bool held = st.late_commands > late;
    late = st.late_commands;
    // The first commanding reply is the interpolator's (0.3) whoever sends it; each other one is
    // the loop's command (0.2 + 0.001) when on time and the hold (the last reply's position) when late.
    EXPECT_DOUBLE_EQ(c.q.value[0], k == 0 ? 0.3 : held ? previous : 0.201)
        << "message " << k << (held ? ", late" : ", on time");
    previous = c.q.value[0];
  }
  const FriLinkStats st = link.stats();
  EXPECT_EQ(st.answered, 10u);
  EXPECT_GT(st.answered_on_receiving_thread, st.late_commands)
      << st.answered_on_receiving_thread << " replies on time, " << st.late_commands << " late";
}

// The loop away for a while (the console's worker waiting for the operator's answer): the keeper
// reads the controller's messages and answers each with the hold, and gives the socket back when
// the loop returns to receive().
TEST_P(FriLinkTest, AnAwayLoopIsCoveredByHolds) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  RobotState st;
  CommandMessage c;
  for (const double q : {0.301, 0.302}) {
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(link.receive(st));
    link.send(RobotCommand{JointVector::Constant(q), false});
    ASSERT_TRUE(ctl.reply(c));
  }
  EXPECT_DOUBLE_EQ(c.q.value[0], 0.302);
  for (int k = 0; k < 5; ++k) {
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(ctl.reply(c)) << "message " << k << " while the loop is away";
    // The hold, at the last command: not at ipo (0.3), the application's held pose, which the
    // robot has left under the overlay (holding there would be a jump back).
    EXPECT_DOUBLE_EQ(c.q.value[0], 0.302);
  }
  EXPECT_EQ(link.stats().late_commands, 5u);
  // Back: the keeper may hold one more message while it gives the socket back. The messages come
  // at their period, as a controller's do, so a slow start of the thread only costs messages.
  std::atomic<bool> entering{false}, back{false};
  std::thread loop([&] {
    RobotState s;
    entering = true;
    if (!link.receive(s)) return;
    link.send(RobotCommand{JointVector::Constant(0.303), false});
    back = true;
  });
  while (!entering) std::this_thread::yield();
  bool loops_command = false;
  for (int k = 0; k < 20 && !loops_command; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(ctl.reply(c)) << "message " << k << " after the loop's return";
    loops_command = c.q.value[0] == 0.303;
  }
  loop.join();
  EXPECT_TRUE(loops_command);
  EXPECT_TRUE(back);
  EXPECT_EQ(link.stats().answered_on_receiving_thread, 3u);
  link.stop();
}

// The keeper's hole (issue 15): a loop thread in receive() that is not running when its message
// comes (woken and not scheduled, or descheduled with the message read). The test hook stalls the
// loop's thread there for longer than the reply deadline, as a loaded machine would; the keeper
// must answer each of those messages with the hold before the controller's next message, and the
// loop, back, answers the next one itself. The controller counts the messages not answered before
// its next one, as capek-sim does.
TEST_P(FriLinkTest, ALoopStalledInReceiveIsCoveredByTheKeeper) {
  constexpr int kPeriodMs = 50, kMessages = 24, kStallMs = 65;  // the deadline: 40 ms
  FriLink link(loopback_settings(GetParam()));
  std::atomic<int> waiting{0}, read{0}, stalls{0};
  link.set_stall_hook_for_test([&](FriLink::StallPoint where) {
    // A few of each kind, apart, so the loop answers the messages between them itself.
    const int k = where == FriLink::StallPoint::Waiting ? ++waiting : ++read;
    const bool stall = where == FriLink::StallPoint::Waiting ? (k == 5 || k == 13) : (k == 9 || k == 17);
    if (!stall) return;
    ++stalls;
    std::this_thread::sleep_for(std::chrono::milliseconds(kStallMs));
  });
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  std::vector<int> unanswered;
  {
    LoopThread loop(link);
    auto tick = std::chrono::steady_clock::now();
    for (int k = 0; k < kMessages; ++k) {
      ctl.send(ctl.message(k < 3 ? SessionState::CommandingWait : SessionState::CommandingActive, 1, kPeriodMs));
      tick += std::chrono::milliseconds(kPeriodMs);
      bool answered = false;
      CommandMessage c;
      for (auto now = std::chrono::steady_clock::now(); now < tick; now = std::chrono::steady_clock::now()) {
        const auto left = std::chrono::duration_cast<std::chrono::microseconds>(tick - now).count();
        if (ctl.reply(c, std::max<long>(1, left)) && c.header.reflected_sequence == static_cast<std::uint32_t>(k))
          answered = true;
      }
      if (!answered) unanswered.push_back(k);
    }
  }
  EXPECT_EQ(stalls.load(), 4);
  EXPECT_TRUE(unanswered.empty()) << unanswered.size() << " of " << kMessages
                                  << " messages not answered before the next one, the first: message "
                                  << (unanswered.empty() ? -1 : unanswered.front());
  const FriLinkStats st = link.stats();
  EXPECT_GE(st.held_for_stalled_loop, 4u);
  EXPECT_EQ(st.answered, static_cast<std::uint64_t>(kMessages));  // each once: never both
  EXPECT_GE(st.answered_on_receiving_thread, static_cast<std::uint64_t>(kMessages - 8));
}

// The hold cannot ask the loop's rule (requested, drives on, no stop), so it keeps a running brush
// only over two late replies in a row with the robot healthy: a loop that stays away, or a robot
// that reports its drives off, gets the brush switched off in the hold itself.
TEST_P(FriLinkTest, TheHoldSwitchesTheBrushOffForALoopThatStaysAwayOrAStoppedRobot) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  RobotState st;
  CommandMessage c;
  bool brush = false;
  auto loop_answers = [&] {
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(link.receive(st));
    link.send(RobotCommand{JointVector::Constant(0.3), true});
    ASSERT_TRUE(ctl.reply(c));
    ASSERT_TRUE(brush_write(c, brush));
    EXPECT_TRUE(brush);
  };
  loop_answers();
  loop_answers();
  std::vector<bool> held;
  for (int k = 0; k < 4; ++k) {  // the loop away: the keeper holds
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(ctl.reply(c)) << "message " << k;
    ASSERT_TRUE(brush_write(c, brush));
    held.push_back(brush);
  }
  EXPECT_EQ(held, (std::vector<bool>{true, true, false, false}));
  // Back, brush on; then away while the robot reports its drives off: off in the first hold.
  std::thread back([&] {
    RobotState s;
    if (link.receive(s)) link.send(RobotCommand{JointVector::Constant(0.3), true});
  });
  bool loops_command = false;
  for (int k = 0; k < 20 && !loops_command; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ctl.send(ctl.message(SessionState::CommandingActive, 1, 20));
    ASSERT_TRUE(ctl.reply(c));
    loops_command = brush_write(c, brush) && brush;
  }
  back.join();
  ASSERT_TRUE(loops_command);
  ctl.send(ctl.message(SessionState::CommandingActive, 1, 20, false));
  ASSERT_TRUE(ctl.reply(c));
  ASSERT_TRUE(brush_write(c, brush));
  EXPECT_FALSE(brush);
  link.stop();
}

TEST_P(FriLinkTest, StateCarriesWhatTheControllerReports) {
  FriLink link(loopback_settings(GetParam()));
  ASSERT_TRUE(link.start());
  ScriptedController ctl(GetParam(), link.local_port());
  MonitorMessage m = ctl.message(SessionState::CommandingActive);
  RobotState src;
  src.q_rad = JointVector::Constant(0.2);
  src.tau_measured_nm = JointVector::Constant(3);
  src.tau_commanded_nm = JointVector::Constant(2);
  src.tau_ext_nm = JointVector::Constant(1);
  src.safety = SafetyState::StopLevel2;
  src.operation_mode = OperationMode::Test2;
  src.control_mode = ControlMode::JointImpedance;
  src.drives.fill(DriveState::Transitioning);
  src.estop.external_channel_b = true;
  src.io[9] = src.io[20] = true;
  src.brush_output = true;
  monitor_from_state(src, GetParam(), m);
  m.quality = ConnectionQuality::Fair;
  ctl.send(m);
  RobotState st;
  ASSERT_TRUE(link.receive(st));
  EXPECT_EQ(st.session, SessionState::CommandingActive);
  EXPECT_EQ(st.quality, ConnectionQuality::Fair);
  EXPECT_EQ(st.safety, SafetyState::StopLevel2);
  EXPECT_EQ(st.operation_mode, OperationMode::Test2);
  EXPECT_EQ(st.control_mode, ControlMode::JointImpedance);
  EXPECT_EQ(st.drives[4], DriveState::Transitioning);
  EXPECT_EQ(st.command_mode, ClientCommandMode::JointPosition);
  EXPECT_DOUBLE_EQ(st.q_rad[0], 0.2);
  EXPECT_DOUBLE_EQ(st.q_commanded_rad[0], 0.3);  // the interpolator's position
  EXPECT_DOUBLE_EQ(st.tau_measured_nm[6], 3);
  EXPECT_DOUBLE_EQ(st.tau_commanded_nm[6], 2);
  EXPECT_DOUBLE_EQ(st.tau_ext_nm[6], 1);
  EXPECT_TRUE(st.estop.external_channel_b);
  EXPECT_FALSE(st.estop.external_channel_a);
  EXPECT_TRUE(st.io[9]);
  EXPECT_TRUE(st.io[20]);
  EXPECT_FALSE(st.io[0]);
  EXPECT_TRUE(st.brush_output);
  link.send(RobotCommand{st.q_rad, false});
  link.stop();
}

INSTANTIATE_TEST_SUITE_P(Versions, FriLinkTest, ::testing::Values(Version::V1_15, Version::V2_7),
                         [](const auto& info) { return info.param == Version::V2_7 ? "v2_7" : "v1_15"; });

}  // namespace
}  // namespace capek::fri
