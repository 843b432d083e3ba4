// The FRI codec against hand-checked encodings (shared/docs/fri-protocol.md §1–3).
#include <gtest/gtest.h>

#include <string>

#include "fri/fri_codec.hpp"
#include "fri_bytes.hpp"

namespace capek::fri {
namespace {

using namespace capek::fri::testing;

Bytes encoded(Version v, const CommandMessage& m) {
  Bytes buf(kMaxDatagram);
  const std::size_t n = encode(v, m, buf);
  buf.resize(n);
  return buf;
}
Bytes encoded(Version v, const MonitorMessage& m) {
  Bytes buf(kMaxDatagram);
  const std::size_t n = encode(v, m, buf);
  buf.resize(n);
  return buf;
}

CommandMessage position_command() {
  CommandMessage c;
  c.header = {kCommandMessageId, 5, 3};
  c.has_command_data = true;
  c.q.present = true;
  c.q.value = {0, 1, -2, 0.5, 0, 0, 0};
  return c;
}

TEST(FriCodec, Crc32IsZlibsStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
  EXPECT_EQ(crc32({}), 0u);
}

TEST(FriCodec, CommandHeaderStartsAsTheSdksDoes) {
  CommandMessage c;  // identifier 0x34001, counters 0
  const Bytes b = encoded(Version::V1_15, c);
  const Bytes expected = {0x0a, 0x08, 0x08, 0x81, 0x80, 0x0d, 0x10, 0x00, 0x18, 0x00};
  EXPECT_EQ(b, expected);
  EXPECT_EQ(encoded(Version::V2_7, c).size(), 18u);  // "18 B header-only (2.7)"
}

TEST(FriCodec, PositionCommandIs77BytesWithSevenUnpackedDoubles) {
  const Bytes b = encoded(Version::V1_15, position_command());
  // Hand-checked: header (ID 81 80 0d, seq 5, reflected 3), commandData { jointPosition { 7 × (09, LE double) } }.
  const Bytes expected = {
      0x0a, 0x08, 0x08, 0x81, 0x80, 0x0d, 0x10, 0x05, 0x18, 0x03,  // header
      0x12, 0x41, 0x0a, 0x3f,                                      // commandData(65) jointPosition(63)
      0x09, 0,    0,    0,    0,    0,    0,    0,    0,           // 0
      0x09, 0,    0,    0,    0,    0,    0,    0xf0, 0x3f,        // 1
      0x09, 0,    0,    0,    0,    0,    0,    0,    0xc0,        // -2
      0x09, 0,    0,    0,    0,    0,    0,    0xe0, 0x3f,        // 0.5
      0x09, 0,    0,    0,    0,    0,    0,    0,    0,           // 0
      0x09, 0,    0,    0,    0,    0,    0,    0,    0,           // 0
      0x09, 0,    0,    0,    0,    0,    0,    0,    0,           // 0
  };
  EXPECT_EQ(b.size(), 77u);
  EXPECT_EQ(b, expected);
}

TEST(FriCodec, Version27FramesWithLengthAndCrc) {
  const Bytes bare = encoded(Version::V1_15, position_command());
  const Bytes framed = encoded(Version::V2_7, position_command());
  ASSERT_EQ(framed.size(), 85u);  // "85–87 B with positions (2.7, framing included)"
  EXPECT_EQ(Bytes(framed.begin(), framed.begin() + 4), (Bytes{77, 0, 0, 0}));
  EXPECT_EQ(Bytes(framed.begin() + 4, framed.end() - 4), bare);
  // zlib.crc32 of the 77 bytes above, computed once by hand with Python's zlib.
  EXPECT_EQ(Bytes(framed.end() - 4, framed.end()), le32(0xf9cd312a));
}

TEST(FriCodec, TorqueAndWrenchModesCarryTheirFieldsWithPositions) {
  CommandMessage c = position_command();
  c.tau.present = true;
  c.tau.value = {1, 2, 3, 4, 5, 6, 7};
  c.has_wrench = true;
  c.wrench = {10, 0, -5, 0, 0, 1};
  const Bytes b = encoded(Version::V1_15, c);
  const Bytes body =
      cat({field_bytes(1, unpacked_doubles(1, {0, 1, -2, 0.5, 0, 0, 0})),
           field_bytes(2, packed_doubles(1, {10, 0, -5, 0, 0, 1})),  // static arrays packed, as nanopb does
           field_bytes(3, unpacked_doubles(1, {1, 2, 3, 4, 5, 6, 7}))});
  EXPECT_EQ(b, cat({header(kCommandMessageId, 5, 3), field_bytes(2, body)}));
  CommandMessage back;
  ASSERT_TRUE(decode(Version::V1_15, b, back));
  EXPECT_TRUE(back.tau.present);
  EXPECT_EQ(back.tau.value[6], 7);
  EXPECT_TRUE(back.has_wrench);
  EXPECT_EQ(back.wrench[2], -5);
}

// A monitoring message as a controller might write it, joint arrays and drive states in either form.
Bytes monitor_bytes(bool packed, std::uint32_t id = kMonitorMessageId) {
  const auto joints = [&](int field, std::initializer_list<double> v) {
    return field_bytes(field, packed ? packed_doubles(1, v) : unpacked_doubles(1, v));
  };
  Bytes drives;
  if (packed) {
    drives = field_bytes(5, Bytes(7, 2));
  } else {
    for (int i = 0; i < 7; ++i) drives = cat({drives, field_varint(5, 2)});
  }
  const Bytes robot_info =
      cat({field_varint(1, 7), field_varint(2, 0), drives, field_varint(6, 2), field_varint(7, 0)});
  const Bytes monitor_data = cat({joints(1, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}), joints(5, {1, 1, 1, 1, 1, 1, -1})});
  const Bytes connection = cat({field_varint(1, 4), field_varint(2, 3), field_varint(3, 10), field_varint(4, 1)});
  const Bytes ipo = cat({joints(1, {0, 0, 0, 0, 0, 0, 0.25}), field_varint(10, 1), field_varint(11, 1)});
  return cat({header(id, 42, 41), field_bytes(2, robot_info), field_bytes(3, monitor_data), field_bytes(4, connection),
              field_bytes(5, ipo)});
}

TEST(FriCodec, MonitorDecodesUnpackedAndPackedAlike) {
  const Bytes unpacked = monitor_bytes(false);
  EXPECT_EQ(Bytes(unpacked.begin(), unpacked.begin() + 7),
            (Bytes{0x0a, 0x09, 0x08, 0xc2, 0xa2, 0x91, 0x01}));  // header(9): 0x245142 as a varint
  for (bool packed : {false, true}) {
    SCOPED_TRACE(packed ? "packed" : "unpacked");
    MonitorMessage m;
    const char* error = nullptr;
    ASSERT_TRUE(decode(Version::V1_15, monitor_bytes(packed), m, &error)) << error;
    EXPECT_EQ(m.header.sequence, 42u);
    EXPECT_EQ(m.header.reflected_sequence, 41u);
    EXPECT_EQ(m.session, SessionState::CommandingActive);
    EXPECT_EQ(m.quality, ConnectionQuality::Excellent);
    EXPECT_EQ(m.send_period_ms, 10u);
    EXPECT_EQ(m.receive_multiplier, 1u);
    EXPECT_EQ(m.drive_count, 7);
    EXPECT_EQ(m.drives[6], DriveState::Active);
    EXPECT_EQ(m.operation_mode, OperationMode::Automatic);
    ASSERT_TRUE(m.measured_q.present);
    EXPECT_EQ(m.measured_q.value[6], 0.7);
    EXPECT_EQ(m.external_tau.value[6], -1);
    EXPECT_FALSE(m.measured_tau.present);
    ASSERT_TRUE(m.ipo_q.present);
    EXPECT_EQ(m.ipo_q.value[6], 0.25);
    EXPECT_EQ(m.command_mode, ClientCommandMode::JointPosition);
    EXPECT_EQ(m.overlay, OverlayType::Joint);
  }
}

TEST(FriCodec, WrongIdentifierIsRejectedBothWays) {
  MonitorMessage m;
  EXPECT_FALSE(decode(Version::V1_15, monitor_bytes(false, kCommandMessageId), m));
  CommandMessage c;
  EXPECT_FALSE(decode(Version::V1_15, monitor_bytes(false), c));  // a monitoring message is no command
  EXPECT_FALSE(decode(Version::V1_15, encoded(Version::V1_15, position_command()), m));
}

TEST(FriCodec, JointArraysMustHoldExactlySeven) {
  for (bool packed : {false, true}) {
    const auto arr = [&](std::initializer_list<double> v) {
      return packed ? packed_doubles(1, v) : unpacked_doubles(1, v);
    };
    const Bytes six = cat({header(kCommandMessageId, 0, 0), field_bytes(2, field_bytes(1, arr({1, 2, 3, 4, 5, 6})))});
    const Bytes eight =
        cat({header(kCommandMessageId, 0, 0), field_bytes(2, field_bytes(1, arr({1, 2, 3, 4, 5, 6, 7, 8})))});
    const Bytes seven =
        cat({header(kCommandMessageId, 0, 0), field_bytes(2, field_bytes(1, arr({1, 2, 3, 4, 5, 6, 7})))});
    CommandMessage c;
    EXPECT_FALSE(decode(Version::V1_15, six, c));
    EXPECT_FALSE(decode(Version::V1_15, eight, c));
    EXPECT_TRUE(decode(Version::V1_15, seven, c));
    EXPECT_EQ(c.q.value[6], 7);
  }
}

TEST(FriCodec, MissingRequiredFieldsAndEnumsOutOfRangeAreRejected) {
  MonitorMessage m;
  // Header without reflectedSequenceCounter.
  EXPECT_FALSE(
      decode(Version::V1_15, field_bytes(1, cat({field_varint(1, kMonitorMessageId), field_varint(2, 0)})), m));
  // No header at all.
  EXPECT_FALSE(decode(Version::V1_15, field_bytes(4, cat({field_varint(1, 1), field_varint(2, 1)})), m));
  // Session state 5 does not exist.
  EXPECT_FALSE(
      decode(Version::V1_15,
             cat({header(kMonitorMessageId, 0, 0), field_bytes(4, cat({field_varint(1, 5), field_varint(2, 1)}))}), m));
  // A drive state 3 does not exist.
  Bytes drives;
  for (int i = 0; i < 7; ++i) drives = cat({drives, field_varint(5, i == 3 ? 3 : 2)});
  EXPECT_FALSE(decode(Version::V1_15, cat({header(kMonitorMessageId, 0, 0), field_bytes(2, drives)}), m));
  // CARTESIAN_POSE (4) is a 2.x command mode only.
  const Bytes pose_mode = cat({header(kMonitorMessageId, 0, 0), field_bytes(5, field_varint(10, 4))});
  EXPECT_FALSE(decode(Version::V1_15, pose_mode, m));
  Bytes framed = cat({le32(static_cast<std::uint32_t>(pose_mode.size())), pose_mode, le32(crc32(pose_mode))});
  EXPECT_TRUE(decode(Version::V2_7, framed, m));
  EXPECT_EQ(m.command_mode, ClientCommandMode::CartesianPose);
}

Bytes io_monitor(std::size_t name_length) {
  const Bytes io =
      cat({field_bytes(1, Bytes(name_length, 'a')), field_varint(2, 0), field_varint(3, 1), field_varint(4, 1)});
  return cat({header(kMonitorMessageId, 0, 0), field_bytes(3, field_bytes(8, io))});
}

TEST(FriCodec, StringsHoldAtMost63Characters) {
  MonitorMessage m;
  ASSERT_TRUE(decode(Version::V1_15, io_monitor(63), m));
  ASSERT_EQ(m.io_count, 1);
  EXPECT_EQ(m.io[0].name_view(), std::string(63, 'a'));
  EXPECT_EQ(m.io[0].direction, IoDirection::Output);
  EXPECT_FALSE(decode(Version::V1_15, io_monitor(64), m));

  IoValue v;
  EXPECT_TRUE(v.set_name(std::string(63, 'b')));
  EXPECT_FALSE(v.set_name(std::string(64, 'b')));
  EXPECT_EQ(v.name_view().size(), 63u);  // the refused name left it as it was
  CommandMessage c;
  c.has_command_data = true;
  c.io_count = 1;
  c.io[0] = v;
  const Bytes b = encoded(Version::V1_15, c);
  CommandMessage back;
  ASSERT_TRUE(decode(Version::V1_15, b, back));
  EXPECT_EQ(back.io[0].name_view(), std::string(63, 'b'));
}

// A valid monitoring message padded with an unknown field (skipped by decoders) to `total` bytes.
Bytes padded_monitor(Version v, std::size_t total) {
  const Bytes head = header(kMonitorMessageId, 1, 0);
  const std::size_t overhead = v == Version::V2_7 ? 8 : 0;
  // field 14, wire type 2 (1 byte tag), a 2-byte length: 3 bytes before the padding.
  const Bytes body = cat({head, field_bytes(14, Bytes(total - overhead - head.size() - 3, 0x55))});
  if (v == Version::V1_15) return body;
  return cat({le32(static_cast<std::uint32_t>(body.size())), body, le32(crc32(body))});
}

TEST(FriCodec, AtMost1500BytesEitherWay) {
  for (Version v : {Version::V1_15, Version::V2_7}) {
    SCOPED_TRACE(to_string(v));
    MonitorMessage m;
    const Bytes fits = padded_monitor(v, 1500), too_long = padded_monitor(v, 1501);
    ASSERT_EQ(fits.size(), 1500u);
    ASSERT_EQ(too_long.size(), 1501u);
    EXPECT_TRUE(decode(v, fits, m));
    EXPECT_FALSE(decode(v, too_long, m));
    // Encoding never writes past the buffer nor 1500 bytes: a full monitoring message with
    // ten I/O values of 63-character names fits; into 100 bytes it is refused.
    MonitorMessage full;
    full.has_monitor_data = full.measured_q.present = full.measured_tau.present = full.external_tau.present = true;
    full.io_count = 10;
    for (auto& io : full.io) io.set_name(std::string(63, 'x'));
    Bytes buf(4000);
    const std::size_t n = encode(v, full, buf);
    EXPECT_GT(n, 0u);
    EXPECT_LE(n, kMaxDatagram);
    Bytes small(100, 0xee);
    const char* error = nullptr;
    EXPECT_EQ(encode(v, full, small, &error), 0u);
    EXPECT_NE(error, nullptr);
  }
}

TEST(FriCodec, FramingErrorsAreRejected) {
  const Bytes good = encoded(Version::V2_7, position_command());
  CommandMessage c;
  ASSERT_TRUE(decode(Version::V2_7, good, c));
  Bytes bad_crc = good;
  bad_crc.back() ^= 0x01;
  EXPECT_FALSE(decode(Version::V2_7, bad_crc, c));
  Bytes bad_body = good;
  bad_body[20] ^= 0x10;
  EXPECT_FALSE(decode(Version::V2_7, bad_body, c));
  Bytes bad_length = good;
  bad_length[0] = 76;
  EXPECT_FALSE(decode(Version::V2_7, bad_length, c));
  EXPECT_FALSE(decode(Version::V2_7, Bytes(good.begin(), good.end() - 1), c));
  EXPECT_FALSE(decode(Version::V2_7, Bytes(good.begin(), good.begin() + 7), c));
  // The versions do not mix: a 1.15 decoder fed a frame fails (as KUKA's 1.15 client does), and back.
  EXPECT_FALSE(decode(Version::V1_15, good, c));
  EXPECT_FALSE(decode(Version::V2_7, encoded(Version::V1_15, position_command()), c));
}

TEST(FriCodec, FullMonitorRoundTripsInBothVersions) {
  MonitorMessage m;
  m.header = {kMonitorMessageId, 7, 6};
  m.has_connection = true;
  m.session = SessionState::CommandingWait;
  m.quality = ConnectionQuality::Good;
  m.has_send_period = m.has_receive_multiplier = true;
  m.send_period_ms = 2;
  m.receive_multiplier = 2;
  m.has_robot_info = m.has_number_of_joints = m.has_safety = m.has_operation_mode = m.has_control_mode = true;
  m.number_of_joints = 7;
  m.safety = SafetyState::StopLevel1;
  m.drive_count = 7;
  m.drives.fill(DriveState::Transitioning);
  m.control_mode = ControlMode::JointImpedance;
  m.has_monitor_data = true;
  for (Joints* j : {&m.measured_q, &m.measured_tau, &m.commanded_tau, &m.external_tau, &m.commanded_q}) {
    j->present = true;
    for (int i = 0; i < 7; ++i) j->value[i] = 0.01 * i - 0.02;
  }
  m.io_count = 2;
  m.io[0].set_name("Ethercat.Estop1");
  m.io[0].has_digital = true;
  m.io[0].digital = 1;
  m.io[1].set_name("Ethercat.Brush");
  m.io[1].direction = IoDirection::Output;
  m.has_timestamp = true;
  m.timestamp_sec = 1700000000;
  m.timestamp_nanosec = 123456789;
  m.has_ipo = m.has_command_mode = m.has_overlay = m.has_tracking = true;
  m.ipo_q = m.measured_q;
  m.command_mode = ClientCommandMode::Torque;
  m.overlay = OverlayType::Joint;
  m.tracking_performance = 0.75;
  for (Version v : {Version::V1_15, Version::V2_7}) {
    SCOPED_TRACE(to_string(v));
    MonitorMessage src = m;
    src.has_external_force = v == Version::V2_7;
    src.external_force = {1, 2, 3, 4, 5, 6};
    if (v == Version::V2_7) src.commanded_q.present = false;  // no tag 3 in 2.x
    const Bytes b = encoded(v, src);
    ASSERT_GT(b.size(), 400u);  // "about 471 B" for a full 1.x message
    MonitorMessage back;
    const char* error = nullptr;
    ASSERT_TRUE(decode(v, b, back, &error)) << error;
    EXPECT_EQ(encoded(v, back), b);  // nothing lost on the way
    EXPECT_EQ(back.safety, SafetyState::StopLevel1);
    EXPECT_EQ(back.io[1].name_view(), "Ethercat.Brush");
    EXPECT_EQ(back.tracking_performance, 0.75);
    EXPECT_EQ(back.has_external_force, v == Version::V2_7);
    EXPECT_EQ(back.commanded_q.present, v == Version::V1_15);
  }
}

}  // namespace
}  // namespace capek::fri
