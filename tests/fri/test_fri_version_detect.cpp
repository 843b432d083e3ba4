// --fri auto and the diagnosis of what arrived (issue 15, "a version mismatch is reported as
// silence"): FriLink against a scripted controller on 127.0.0.1 that speaks one version, with the
// client configured for the other one or detecting it. (Against capek-sim: test_fri_process.cpp.)
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_session.hpp"
#include "fri/fri_state_map.hpp"

namespace capek::fri {
namespace {

constexpr std::uint32_t kLoopback = 0x0100007f;  // 127.0.0.1, network order

Version other(Version v) {
  return v == Version::V2_7 ? Version::V1_15 : Version::V2_7;
}

// A controller of one version: monitoring messages to the client, its replies read back.
struct Controller {
  Version v;
  UdpSocket sock;
  std::uint16_t client_port;
  std::uint32_t seq = 0;
  Controller(Version version, std::uint16_t port) : v(version), client_port(port) {
    std::string error;
    EXPECT_TRUE(sock.open({kLoopback, 0}, &error)) << error;
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(sock.local_port()); }
  void send(SessionState s, std::uint32_t period_ms = 5) {
    MonitorMessage m;
    m.header = {kMonitorMessageId, seq++, 0};
    m.has_connection = m.has_send_period = m.has_receive_multiplier = true;
    m.session = s;
    m.quality = ConnectionQuality::Excellent;
    m.send_period_ms = period_ms;
    m.receive_multiplier = 1;
    RobotState st;
    st.q_commanded_rad = JointVector::Constant(0.25);
    st.drives.fill(DriveState::Active);
    monitor_from_state(st, v, m);
    send_bytes(m);
  }
  void send_bytes(const MonitorMessage& m) {
    std::array<std::uint8_t, kMaxDatagram> b{};
    const std::size_t n = encode(v, m, b);
    ASSERT_GT(n, 0u);
    ASSERT_TRUE(sock.send({b.data(), n}, {kLoopback, client_port}));
  }
  // The reply decodes in `as` (this controller's version unless said).
  bool reply(CommandMessage& c, std::optional<Version> as = std::nullopt, long timeout_us = 1000000) {
    std::array<std::uint8_t, kMaxDatagram + 1> b{};
    Endpoint from;
    const long n = sock.receive(b, from, timeout_us);
    if (n <= 0) return false;
    return decode(as.value_or(v), {b.data(), static_cast<std::size_t>(n)}, c);
  }
};

FriLinkSettings settings(std::optional<Version> v, double await_s = 0.4) {
  FriLinkSettings s;
  Phrase why;
  EXPECT_TRUE(robot_link_settings("127.0.0.1", v, s, &why)) << to_string(why);
  s.controller_address = 0;  // the scripted controller's own, unconfigured
  s.bind_address = kLoopback;
  s.port = 0;
  s.await_s = await_s;
  s.receive_timeout_periods = 20;
  return s;
}

class FriVersionTest : public ::testing::TestWithParam<Version> {};

// The client is set to one version, the controller speaks the other: the await ends saying how many
// datagrams came from where, why they were refused and which version they look like.
TEST_P(FriVersionTest, AMismatchIsReportedWithTheVersionTheDatagramsLookLike) {
  const Version client = GetParam(), controller = other(client);
  FriLink link(settings(client));
  ASSERT_TRUE(link.start());
  Controller ctl(controller, link.local_port());
  for (int k = 0; k < 12; ++k) ctl.send(SessionState::MonitoringWait);
  RobotState st;
  EXPECT_FALSE(link.receive(st));
  const std::string e = to_string(link.last_error());
  const std::string c = to_string(client), o = to_string(controller);
  const std::string head = "FRI: no monitoring message within 0.4 s: 12 datagrams from " + ctl.address() +
                           ", none an FRI " + c + " monitoring message (";
  EXPECT_EQ(e.rfind(head, 0), 0u) << e;
  const std::string tail = controller == Version::V2_7
                               ? "; they look like FRI 2.7 (length + CRC-32 framing): try --fri 2.7 or --fri auto"
                               : "; they decode as FRI 1.15 (bare protobuf, no framing): try --fri 1.15 or --fri auto";
  ASSERT_GE(e.size(), tail.size());
  EXPECT_EQ(e.substr(e.size() - tail.size()), tail) << e;
  if (client == Version::V2_7) {
    EXPECT_NE(e.find("frame length does not match the datagram"), std::string::npos) << e;
  }
  const FriLinkStats stats = link.stats();
  EXPECT_EQ(stats.dropped_malformed, 12u);
  EXPECT_EQ(stats.dropped_other_version, 12u);
  EXPECT_EQ(stats.received, 0u);
  EXPECT_EQ(link.version(), client);
  EXPECT_EQ(link.version_note(), "");  // configured, not detected
}

// --fri auto: the first message decides, the replies are in that version, and the link says so.
TEST_P(FriVersionTest, AutoDetectsTheControllersVersionAndSaysIt) {
  const Version v = GetParam();
  FriLink link(settings(std::nullopt, 5));
  ASSERT_TRUE(link.start());
  EXPECT_EQ(link.version(), std::nullopt);
  EXPECT_NE(link.description().find("KUKA FRI client (version to be detected) on port"), std::string::npos)
      << link.description();
  Controller ctl(v, link.local_port());
  ctl.send(SessionState::MonitoringReady);
  RobotState st;
  ASSERT_TRUE(link.receive(st)) << to_string(link.last_error());
  link.send(RobotCommand{st.q_commanded_rad, false});
  CommandMessage c;
  ASSERT_TRUE(ctl.reply(c)) << "the reply is not an FRI " << to_string(v) << " command message";
  EXPECT_EQ(c.header.reflected_sequence, 0u);
  // 1.x echoes the commanded position while monitoring, 2.x sends the header only.
  EXPECT_EQ(c.q.present, v == Version::V1_15);
  EXPECT_EQ(link.version(), v);
  EXPECT_EQ(link.version_note(), std::string("FRI: detected ") + to_string(v) + " from " + ctl.address());
  EXPECT_NE(link.description().find(std::string("KUKA FRI ") + to_string(v) + " client (detected from " +
                                    ctl.address() + ") on port"),
            std::string::npos)
      << link.description();
  // Locked for the session: the other version's datagrams are refused (and said to be it).
  ctl.v = other(v);
  ctl.send(SessionState::MonitoringReady);
  ctl.v = v;
  ctl.send(SessionState::MonitoringReady);
  ASSERT_TRUE(link.receive(st)) << to_string(link.last_error());
  link.send(RobotCommand{st.q_commanded_rad, false});
  ASSERT_TRUE(ctl.reply(c));
  EXPECT_EQ(link.version(), v);
  EXPECT_EQ(link.stats().dropped_other_version, 1u);
  link.stop();
}

// Detected once, kept across reopen(); a new session of the other version is detected again.
TEST_P(FriVersionTest, AutoKeepsTheVersionAcrossReopenAndRedetectsANewSessionsOther) {
  const Version v = GetParam();
  FriLink link(settings(std::nullopt, 5));
  ASSERT_TRUE(link.start());
  Controller ctl(v, link.local_port());
  ctl.send(SessionState::MonitoringReady);
  RobotState st;
  ASSERT_TRUE(link.receive(st));
  link.send(RobotCommand{st.q_commanded_rad, false});
  CommandMessage c;
  ASSERT_TRUE(ctl.reply(c));
  ctl.send(SessionState::Idle);
  EXPECT_FALSE(link.receive(st));
  EXPECT_NE(to_string(link.last_error()).find("IDLE"), std::string::npos) << to_string(link.last_error());
  link.reopen();
  EXPECT_EQ(link.version(), v);  // kept
  ctl.v = other(v);
  ctl.send(SessionState::MonitoringWait);
  ASSERT_TRUE(link.receive(st)) << to_string(link.last_error());
  link.send(RobotCommand{st.q_commanded_rad, false});
  ASSERT_TRUE(ctl.reply(c)) << "the reply is not an FRI " << to_string(other(v)) << " command message";
  EXPECT_EQ(link.version(), other(v));
  EXPECT_EQ(link.version_note(), std::string("FRI: detected ") + to_string(other(v)) + " from " + ctl.address() +
                                     ", before " + to_string(v));
  link.stop();
}

INSTANTIATE_TEST_SUITE_P(Versions, FriVersionTest, ::testing::Values(Version::V1_15, Version::V2_7),
                         [](const auto& info) { return info.param == Version::V2_7 ? "v2_7" : "v1_15"; });

TEST(FriVersionDiagnosis, AutoWithDatagramsOfNeitherVersionGivesBothReasons) {
  FriLink link(settings(std::nullopt));
  ASSERT_TRUE(link.start());
  Controller ctl(Version::V1_15, link.local_port());
  const std::uint8_t junk[] = {0x0a, 0x05, 0x08, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06};
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(ctl.sock.send(junk, {kLoopback, link.local_port()}));
  RobotState st;
  EXPECT_FALSE(link.receive(st));
  const std::string e = to_string(link.last_error());
  EXPECT_TRUE(std::regex_match(e, std::regex("FRI: no monitoring message within 0\\.4 s: 3 datagrams from "
                                             "127\\.0\\.0\\.1:[0-9]+, none an FRI 1\\.15 or 2\\.7 monitoring message "
                                             "\\(1\\.15: [^;]+; 2\\.7: frame length does not match the datagram\\)")))
      << e;
  EXPECT_EQ(link.version(), std::nullopt);
  EXPECT_EQ(link.version_note(), "");
}

TEST(FriVersionDiagnosis, IdleMessagesWithoutConnectionInfoAndForeignSendersAreNamed) {
  FriLinkSettings s = settings(Version::V1_15);
  s.controller_address = kLoopback;
  FriLink link(s);
  ASSERT_TRUE(link.start());
  Controller ctl(Version::V1_15, link.local_port());
  ctl.send(SessionState::Idle);
  ctl.send(SessionState::Idle);
  MonitorMessage bare;  // a header only: no connectionInfo
  ctl.send_bytes(bare);
  RobotState st;
  EXPECT_FALSE(link.receive(st));
  EXPECT_EQ(to_string(link.last_error()), "FRI: no monitoring message within 0.4 s: 3 datagrams from " + ctl.address() +
                                              ", 1 without connectionInfo, 2 IDLE before a session")
      << to_string(link.last_error());

  FriLinkSettings elsewhere = settings(Version::V1_15);
  elsewhere.controller_address = 0x0200007f;  // 127.0.0.2
  FriLink link2(elsewhere);
  ASSERT_TRUE(link2.start());
  Controller ctl2(Version::V1_15, link2.local_port());
  ctl2.send(SessionState::MonitoringWait);
  EXPECT_FALSE(link2.receive(st));
  EXPECT_EQ(to_string(link2.last_error()), "FRI: no monitoring message within 0.4 s: 1 datagram from " +
                                               ctl2.address() + " refused: not the controller 127.0.0.2")
      << to_string(link2.last_error());
}

TEST(FriVersionDiagnosis, NothingAtAllIsSaidAsSuch) {
  FriLink link(settings(std::nullopt, 0.1));
  ASSERT_TRUE(link.start());
  RobotState st;
  EXPECT_FALSE(link.receive(st));
  EXPECT_EQ(to_string(link.last_error()),
            "FRI: no monitoring message within 0.1 s: nothing arrived on port " + std::to_string(link.local_port()));
}

// A session whose controller goes on sending, but nothing decodable: the loss says what came.
TEST(FriVersionDiagnosis, ALinkLostToUndecodableDatagramsSaysWhatCame) {
  FriLinkSettings s = settings(Version::V2_7);
  s.receive_timeout_periods = 4;
  FriLink link(s);
  ASSERT_TRUE(link.start());
  Controller ctl(Version::V2_7, link.local_port());
  ctl.send(SessionState::MonitoringReady, 20);
  RobotState st;
  ASSERT_TRUE(link.receive(st));
  link.send(RobotCommand{st.q_commanded_rad, false});
  ctl.v = Version::V1_15;
  for (int k = 0; k < 3; ++k) ctl.send(SessionState::MonitoringReady, 20);
  EXPECT_FALSE(link.receive(st));
  const std::string e = to_string(link.last_error());
  const std::string head = "FRI: no monitoring message for 4 periods (link lost); since the last one: 3 datagrams from " +
                           ctl.address() + ", none an FRI 2.7 monitoring message (";
  EXPECT_EQ(e.rfind(head, 0), 0u) << e;
  EXPECT_NE(e.find("they decode as FRI 1.15"), std::string::npos) << e;
}

TEST(FriVersionOption, AutoAndTheVersionsParseAndAnythingElseIsRefused) {
  std::optional<Version> v = Version::V1_15;
  Phrase error;
  EXPECT_TRUE(parse_client_version("auto", v, &error));
  EXPECT_EQ(v, std::nullopt);
  for (const char* text : {"1.14", "1.15", "1.16"}) {
    EXPECT_TRUE(parse_client_version(text, v, &error)) << text;
    EXPECT_EQ(v, Version::V1_15);
  }
  EXPECT_TRUE(parse_client_version("2.7", v, &error));
  EXPECT_EQ(v, Version::V2_7);
  for (const char* text : {"3.0", "", "Auto", "auto ", "2.5"}) {
    EXPECT_FALSE(parse_client_version(text, v, &error)) << text;
    EXPECT_EQ(v, Version::V2_7) << "unchanged when refused";
    EXPECT_EQ(to_string(error), std::string("expected auto, 1.14, 1.15, 1.16 or 2.7, got '") + text + "'");
  }
  // capek-sim, the controller, keeps an explicit version: "auto" is not one.
  Version explicit_v = Version::V1_15;
  std::string version_error;
  EXPECT_FALSE(parse_version("auto", explicit_v, &version_error));
  FriLinkSettings s;
  ASSERT_TRUE(robot_link_settings("127.0.0.1", std::nullopt, s, &error));
  EXPECT_TRUE(s.detect_version);
  ASSERT_TRUE(robot_link_settings("127.0.0.1", Version::V2_7, s, &error));
  EXPECT_FALSE(s.detect_version);
  EXPECT_EQ(s.version, Version::V2_7);
}

}  // namespace
}  // namespace capek::fri
