// FriLink in this process against capek-sim as a separate process, on 127.0.0.1 with ephemeral
// ports: whole sessions in both versions, the end by signal, replies lost on purpose, bad usage.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <functional>

#include "child_process.hpp"
#include "fri/fri_link.hpp"
#include "process.hpp"
#include "util/json_value.hpp"

namespace capek::fri {
namespace {

using testing::ChildProcess;

constexpr std::uint32_t kLoopback = 0x0100007f;

std::unique_ptr<FriLink> start_link(Version v) {
  FriLinkSettings s;
  s.version = v;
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
  EXPECT_NE(link->last_error().find("IDLE"), std::string::npos) << link->last_error();
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order.front(), SessionState::MonitoringWait);
  EXPECT_EQ(order.back(), SessionState::CommandingActive);
  for (SessionState s : {SessionState::MonitoringReady, SessionState::CommandingWait}) EXPECT_TRUE(contains(order, s));
  const auto summary = JsonValue::parse(sim.out());
  ASSERT_TRUE(summary) << sim.out();
  EXPECT_EQ((*summary)["end"].as_string(), "duration");
  EXPECT_EQ((*summary)["states"].as_array().size(), 4u);
  EXPECT_EQ((*summary)["malformed"].as_number(), 0);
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
  EXPECT_NE(link->last_error().find("IDLE"), std::string::npos) << link->last_error();
  const auto summary = JsonValue::parse(sim.out());
  ASSERT_TRUE(summary) << sim.out();
  EXPECT_EQ((*summary)["end"].as_string(), "stopped");
}

TEST_P(FriProcessTest, RepliesLostOnPurposeEndTheSession) {
  auto link = start_link(GetParam());
  ChildProcess sim(CAPEK_SIM_EXE, sim_args(GetParam(), link->local_port(), {"--drop-replies-after", "1"}));
  const auto order = hold_until_end(*link);
  EXPECT_EQ(sim.wait(), 0) << sim.err();
  EXPECT_NE(link->last_error().find("IDLE"), std::string::npos) << link->last_error();
  const auto summary = JsonValue::parse(sim.out());
  ASSERT_TRUE(summary) << sim.out();
  EXPECT_EQ((*summary)["end"].as_string(), "replies missing");
  EXPECT_GT((*summary)["replies_ignored"].as_number(), 0);
}

INSTANTIATE_TEST_SUITE_P(Versions, FriProcessTest, ::testing::Values(Version::V1_15, Version::V2_7),
                         [](const auto& info) { return info.param == Version::V2_7 ? "v2_7" : "v1_15"; });

TEST(CapekSimCli, BadArgumentsAreOneLineAndExit2) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--period-ms", "0"},
                                               {"--fri", "3.0"},
                                               {"--client", "127.0.0.1:70000"},
                                               {"--port"},
                                               {"--seed", "x"},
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
