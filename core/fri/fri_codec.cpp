#include "fri/fri_codec.hpp"

#include <pb_decode.h>
#include <pb_encode.h>

#include <cstring>
#include <type_traits>

#include "fri1.pb.h"
#include "fri2.pb.h"

// nanopb calls these for JointValues.value and RobotInfo.driveState (fri*.options). They encode
// unpacked — 7 × (tag, value), the form KUKA's SDK writes — and accept both forms on decode:
// nanopb calls the decoder once per element, for packed input from inside the packed block.
extern "C" bool capek_fri_joint_values_cb(pb_istream_t* in, pb_ostream_t* out, const pb_field_t* field) {
  auto* j = static_cast<capek_fri_joints_t*>(field->pData);
  if (in) {
    if (j->count >= CAPEK_FRI_JOINTS) PB_RETURN_ERROR(in, "more than 7 joint values");
    std::uint64_t bits = 0;
    if (!pb_decode_fixed64(in, &bits)) return false;
    std::memcpy(&j->value[j->count++], &bits, sizeof bits);
    return true;
  }
  for (int i = 0; i < j->count; ++i)
    if (!pb_encode_tag(out, PB_WT_64BIT, field->tag) || !pb_encode_fixed64(out, &j->value[i])) return false;
  return true;
}

extern "C" bool capek_fri_drive_states_cb(pb_istream_t* in, pb_ostream_t* out, const pb_field_t* field) {
  auto* d = static_cast<capek_fri_drives_t*>(field->pData);
  if (in) {
    if (d->count >= CAPEK_FRI_JOINTS) PB_RETURN_ERROR(in, "more than 7 drive states");
    std::uint64_t raw = 0;
    if (!pb_decode_varint(in, &raw)) return false;
    // An enum is an int32 on the wire; anything else is out of range (rejected when mapped).
    const auto v = static_cast<std::int64_t>(raw);
    d->value[d->count++] = (v < INT32_MIN || v > INT32_MAX) ? -1 : static_cast<std::int32_t>(v);
    return true;
  }
  for (int i = 0; i < d->count; ++i)
    if (!pb_encode_tag(out, PB_WT_VARINT, field->tag) ||
        !pb_encode_varint(out, static_cast<std::uint64_t>(static_cast<std::int64_t>(d->value[i]))))
      return false;
  return true;
}

namespace capek::fri {
namespace {

// The generated types of each version, so one template serves both.
struct V1 {
  using Monitor = capek_fri1_FRIMonitoringMessage;
  using Command = capek_fri1_FRICommandMessage;
  static const pb_msgdesc_t* monitor_fields() { return capek_fri1_FRIMonitoringMessage_fields; }
  static const pb_msgdesc_t* command_fields() { return capek_fri1_FRICommandMessage_fields; }
  static constexpr int kMaxCommandMode = 3;  // 1.x has no CARTESIAN_POSE
};
struct V2 {
  using Monitor = capek_fri2_FRIMonitoringMessage;
  using Command = capek_fri2_FRICommandMessage;
  static const pb_msgdesc_t* monitor_fields() { return capek_fri2_FRIMonitoringMessage_fields; }
  static const pb_msgdesc_t* command_fields() { return capek_fri2_FRICommandMessage_fields; }
  static constexpr int kMaxCommandMode = 4;
};

constexpr std::size_t kFrameOverhead = 8;  // 2.7: uint32 length before, uint32 CRC-32 after

// The value nanopb stored in a C enum field, read as its integer: the wire may carry values the
// enum does not name, and loading those through the enum type is undefined behaviour in C++.
template <class E>
int raw(const E& e) {
  std::underlying_type_t<E> v;
  std::memcpy(&v, &e, sizeof v);
  return static_cast<int>(v);
}

void fail(const char** error, const char* why) {
  if (error) *error = why;
}

bool in_range(int v, int lo, int hi) {
  return v >= lo && v <= hi;
}

// --- to nanopb -------------------------------------------------------------------------------

template <class PbJoints>
void put(const Joints& j, bool& has, PbJoints& out) {
  has = j.present;
  if (!j.present) return;
  out.value.count = kJointCount;
  for (int i = 0; i < kJointCount; ++i) out.value.value[i] = j.value[i];
}

template <class PbIo>
bool put_io(const IoValue& v, PbIo& out) {
  const std::string_view n = v.name_view();
  if (n.size() > kMaxName) return false;
  std::memcpy(out.name, n.data(), n.size());
  out.name[n.size()] = '\0';
  out.type = static_cast<decltype(out.type)>(v.type);
  out.direction = static_cast<decltype(out.direction)>(v.direction);
  out.has_digitalValue = v.has_digital;
  out.digitalValue = v.digital;
  out.has_analogValue = v.has_analog;
  out.analogValue = v.analog;
  return true;
}

template <class Pb>
const char* to_pb(const MonitorMessage& m, Pb& pb) {
  pb.header.messageIdentifier = m.header.message_id;
  pb.header.sequenceCounter = m.header.sequence;
  pb.header.reflectedSequenceCounter = m.header.reflected_sequence;

  pb.has_connectionInfo = m.has_connection;
  auto& c = pb.connectionInfo;
  c.sessionState = static_cast<decltype(c.sessionState)>(m.session);
  c.quality = static_cast<decltype(c.quality)>(m.quality);
  c.has_sendPeriod = m.has_send_period;
  c.sendPeriod = m.send_period_ms;
  c.has_receiveMultiplier = m.has_receive_multiplier;
  c.receiveMultiplier = m.receive_multiplier;

  pb.has_robotInfo = m.has_robot_info;
  auto& r = pb.robotInfo;
  r.has_numberOfJoints = m.has_number_of_joints;
  r.numberOfJoints = m.number_of_joints;
  r.has_safetyState = m.has_safety;
  r.safetyState = static_cast<decltype(r.safetyState)>(m.safety);
  if (m.drive_count != 0 && m.drive_count != kJointCount) return "drive states: exactly 7 or none";
  r.driveState.count = m.drive_count;
  for (int i = 0; i < m.drive_count; ++i) r.driveState.value[i] = static_cast<std::int32_t>(m.drives[i]);
  r.has_operationMode = m.has_operation_mode;
  r.operationMode = static_cast<decltype(r.operationMode)>(m.operation_mode);
  r.has_controlMode = m.has_control_mode;
  r.controlMode = static_cast<decltype(r.controlMode)>(m.control_mode);

  pb.has_monitorData = m.has_monitor_data;
  auto& d = pb.monitorData;
  put(m.measured_q, d.has_measuredJointPosition, d.measuredJointPosition);
  put(m.measured_tau, d.has_measuredTorque, d.measuredTorque);
  put(m.commanded_tau, d.has_commandedTorque, d.commandedTorque);
  put(m.external_tau, d.has_externalTorque, d.externalTorque);
  if constexpr (requires { d.has_commandedJointPosition; }) {
    put(m.commanded_q, d.has_commandedJointPosition, d.commandedJointPosition);
  }
  if constexpr (requires { d.has_externalForce; }) {
    d.has_externalForce = m.has_external_force;
    d.externalForce.element_count = 6;
    for (int i = 0; i < 6; ++i) d.externalForce.element[i] = m.external_force[i];
  }
  if (m.io_count > kMaxIo) return "more than 10 I/O values";
  d.readIORequest_count = m.io_count;
  for (int i = 0; i < m.io_count; ++i)
    if (!put_io(m.io[i], d.readIORequest[i])) return "I/O name longer than 63 characters";
  d.has_timestamp = m.has_timestamp;
  d.timestamp.sec = m.timestamp_sec;
  d.timestamp.nanosec = m.timestamp_nanosec;

  pb.has_ipoData = m.has_ipo;
  auto& ipo = pb.ipoData;
  put(m.ipo_q, ipo.has_jointPosition, ipo.jointPosition);
  ipo.has_clientCommandMode = m.has_command_mode;
  ipo.clientCommandMode = static_cast<decltype(ipo.clientCommandMode)>(m.command_mode);
  ipo.has_overlayType = m.has_overlay;
  ipo.overlayType = static_cast<decltype(ipo.overlayType)>(m.overlay);
  ipo.has_trackingPerformance = m.has_tracking;
  ipo.trackingPerformance = m.tracking_performance;
  return nullptr;
}

template <class Pb>
const char* to_pb(const CommandMessage& m, Pb& pb) {
  pb.header.messageIdentifier = m.header.message_id;
  pb.header.sequenceCounter = m.header.sequence;
  pb.header.reflectedSequenceCounter = m.header.reflected_sequence;
  pb.has_commandData = m.has_command_data;
  auto& d = pb.commandData;
  put(m.q, d.has_jointPosition, d.jointPosition);
  put(m.tau, d.has_jointTorque, d.jointTorque);
  d.has_cartesianWrenchFeedForward = m.has_wrench;
  d.cartesianWrenchFeedForward.element_count = 6;
  for (int i = 0; i < 6; ++i) d.cartesianWrenchFeedForward.element[i] = m.wrench[i];
  if (m.io_count > kMaxIo) return "more than 10 I/O values";
  d.writeIORequest_count = m.io_count;
  for (int i = 0; i < m.io_count; ++i)
    if (!put_io(m.io[i], d.writeIORequest[i])) return "I/O name longer than 63 characters";
  return nullptr;
}

// --- from nanopb -----------------------------------------------------------------------------

template <class PbJoints>
bool get(bool has, const PbJoints& in, Joints& out) {
  out.present = has;
  if (!has) return true;
  if (in.value.count != kJointCount) return false;
  for (int i = 0; i < kJointCount; ++i) out.value[i] = in.value.value[i];
  return true;
}

template <class PbIo>
bool get_io(const PbIo& in, IoValue& out) {
  const int type = raw(in.type), dir = raw(in.direction);
  if (!in_range(type, 0, 2) || !in_range(dir, 0, 1)) return false;
  if (!out.set_name(std::string_view(in.name, strnlen(in.name, sizeof in.name)))) return false;
  out.type = static_cast<IoType>(type);
  out.direction = static_cast<IoDirection>(dir);
  out.has_digital = in.has_digitalValue;
  out.digital = in.digitalValue;
  out.has_analog = in.has_analogValue;
  out.analog = in.analogValue;
  return true;
}

template <class Traits, class Pb>
const char* from_pb(const Pb& pb, MonitorMessage& m) {
  if (pb.header.messageIdentifier != kMonitorMessageId) return "not a monitoring message (identifier)";
  m.header = {pb.header.messageIdentifier, pb.header.sequenceCounter, pb.header.reflectedSequenceCounter};

  m.has_connection = pb.has_connectionInfo;
  if (pb.has_connectionInfo) {
    const auto& c = pb.connectionInfo;
    const int s = raw(c.sessionState), q = raw(c.quality);
    if (!in_range(s, 0, 4) || !in_range(q, 0, 3)) return "session state or quality out of range";
    m.session = static_cast<SessionState>(s);
    m.quality = static_cast<ConnectionQuality>(q);
    m.has_send_period = c.has_sendPeriod;
    m.send_period_ms = c.sendPeriod;
    m.has_receive_multiplier = c.has_receiveMultiplier;
    m.receive_multiplier = c.receiveMultiplier;
  }

  m.has_robot_info = pb.has_robotInfo;
  if (pb.has_robotInfo) {
    const auto& r = pb.robotInfo;
    m.has_number_of_joints = r.has_numberOfJoints;
    m.number_of_joints = r.numberOfJoints;
    m.has_safety = r.has_safetyState;
    if (!in_range(raw(r.safetyState), 0, 3)) return "safety state out of range";
    m.safety = static_cast<SafetyState>(raw(r.safetyState));
    if (r.driveState.count != 0 && r.driveState.count != kJointCount) return "drive states: not 7";
    m.drive_count = r.driveState.count;
    for (int i = 0; i < r.driveState.count; ++i) {
      if (!in_range(r.driveState.value[i], 0, 2)) return "drive state out of range";
      m.drives[i] = static_cast<DriveState>(r.driveState.value[i]);
    }
    m.has_operation_mode = r.has_operationMode;
    if (!in_range(raw(r.operationMode), 0, 2)) return "operation mode out of range";
    m.operation_mode = static_cast<OperationMode>(raw(r.operationMode));
    m.has_control_mode = r.has_controlMode;
    if (!in_range(raw(r.controlMode), 0, 3)) return "control mode out of range";
    m.control_mode = static_cast<ControlMode>(raw(r.controlMode));
  }

  m.has_monitor_data = pb.has_monitorData;
  const auto& d = pb.monitorData;
  if (!get(d.has_measuredJointPosition, d.measuredJointPosition, m.measured_q) ||
      !get(d.has_measuredTorque, d.measuredTorque, m.measured_tau) ||
      !get(d.has_commandedTorque, d.commandedTorque, m.commanded_tau) ||
      !get(d.has_externalTorque, d.externalTorque, m.external_tau))
    return "joint values: not 7";
  if constexpr (requires { d.has_commandedJointPosition; }) {
    if (!get(d.has_commandedJointPosition, d.commandedJointPosition, m.commanded_q)) return "joint values: not 7";
  }
  if constexpr (requires { d.has_externalForce; }) {
    m.has_external_force = d.has_externalForce;
    if (d.has_externalForce) {
      if (d.externalForce.element_count != 6) return "external force: not 6 values";
      for (int i = 0; i < 6; ++i) m.external_force[i] = d.externalForce.element[i];
    }
  }
  m.io_count = static_cast<std::uint8_t>(d.readIORequest_count);
  for (int i = 0; i < m.io_count; ++i)
    if (!get_io(d.readIORequest[i], m.io[i])) return "I/O value malformed";
  m.has_timestamp = d.has_timestamp;
  m.timestamp_sec = d.timestamp.sec;
  m.timestamp_nanosec = d.timestamp.nanosec;

  m.has_ipo = pb.has_ipoData;
  const auto& ipo = pb.ipoData;
  if (!get(ipo.has_jointPosition, ipo.jointPosition, m.ipo_q)) return "joint values: not 7";
  m.has_command_mode = ipo.has_clientCommandMode;
  if (!in_range(raw(ipo.clientCommandMode), 0, Traits::kMaxCommandMode)) return "client command mode out of range";
  m.command_mode = static_cast<ClientCommandMode>(raw(ipo.clientCommandMode));
  m.has_overlay = ipo.has_overlayType;
  if (!in_range(raw(ipo.overlayType), 0, 2)) return "overlay type out of range";
  m.overlay = static_cast<OverlayType>(raw(ipo.overlayType));
  m.has_tracking = ipo.has_trackingPerformance;
  m.tracking_performance = ipo.trackingPerformance;
  return nullptr;
}

template <class Traits, class Pb>
const char* from_pb(const Pb& pb, CommandMessage& m) {
  if (pb.header.messageIdentifier != kCommandMessageId) return "not a command message (identifier)";
  m.header = {pb.header.messageIdentifier, pb.header.sequenceCounter, pb.header.reflectedSequenceCounter};
  m.has_command_data = pb.has_commandData;
  const auto& d = pb.commandData;
  if (!get(d.has_jointPosition, d.jointPosition, m.q) || !get(d.has_jointTorque, d.jointTorque, m.tau))
    return "joint values: not 7";
  m.has_wrench = d.has_cartesianWrenchFeedForward;
  if (m.has_wrench) {
    if (d.cartesianWrenchFeedForward.element_count != 6) return "wrench: not 6 values";
    for (int i = 0; i < 6; ++i) m.wrench[i] = d.cartesianWrenchFeedForward.element[i];
  }
  m.io_count = static_cast<std::uint8_t>(d.writeIORequest_count);
  for (int i = 0; i < m.io_count; ++i)
    if (!get_io(d.writeIORequest[i], m.io[i])) return "I/O value malformed";
  return nullptr;
}

// --- framing ---------------------------------------------------------------------------------

void put_le32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t get_le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

template <class Pb, class Msg>
std::size_t encode_any(Version v, const Msg& m, const pb_msgdesc_t* fields, std::span<std::uint8_t> out,
                       const char** error) {
  Pb pb{};
  if (const char* why = to_pb(m, pb)) {
    fail(error, why);
    return 0;
  }
  const std::size_t cap = std::min(out.size(), kMaxDatagram);
  const std::size_t overhead = v == Version::V2_7 ? kFrameOverhead : 0;
  if (cap < overhead) {
    fail(error, "buffer too small");
    return 0;
  }
  std::uint8_t* body = out.data() + (v == Version::V2_7 ? 4 : 0);
  pb_ostream_t os = pb_ostream_from_buffer(body, cap - overhead);
  if (!pb_encode(&os, fields, &pb)) {
    fail(error, PB_GET_ERROR(&os));
    return 0;
  }
  if (v == Version::V2_7) {
    put_le32(out.data(), static_cast<std::uint32_t>(os.bytes_written));
    put_le32(body + os.bytes_written, crc32({body, os.bytes_written}));
  }
  return os.bytes_written + overhead;
}

template <class Traits, class Pb, class Msg>
bool decode_any(Version v, std::span<const std::uint8_t> in, const pb_msgdesc_t* fields, Msg& out, const char** error) {
  if (in.size() > kMaxDatagram) {
    fail(error, "datagram longer than 1500 bytes");
    return false;
  }
  std::span<const std::uint8_t> body = in;
  if (v == Version::V2_7) {
    if (in.size() < kFrameOverhead) {
      fail(error, "frame shorter than its length and CRC");
      return false;
    }
    const std::uint32_t length = get_le32(in.data());
    if (length != in.size() - kFrameOverhead) {
      fail(error, "frame length does not match the datagram");
      return false;
    }
    body = in.subspan(4, length);
    if (get_le32(in.data() + 4 + length) != crc32(body)) {
      fail(error, "CRC-32 mismatch");
      return false;
    }
  }
  // Zeroed first: nanopb leaves callback buffers alone, and a stale count would leak a previous
  // message's joints into this one.
  Pb pb{};
  pb_istream_t is = pb_istream_from_buffer(body.data(), body.size());
  if (!pb_decode(&is, fields, &pb)) {
    fail(error, PB_GET_ERROR(&is));
    return false;
  }
  Msg decoded{};
  if (const char* why = from_pb<Traits>(pb, decoded)) {
    fail(error, why);
    return false;
  }
  out = decoded;
  return true;
}

}  // namespace

const char* to_string(Version v) {
  return v == Version::V2_7 ? "2.7" : "1.15";
}

bool parse_version(std::string_view text, Version& out, std::string* error) {
  if (text == "1.14" || text == "1.15" || text == "1.16") {
    out = Version::V1_15;
    return true;
  }
  if (text == "2.7") {
    out = Version::V2_7;
    return true;
  }
  if (error) *error = "expected 1.14, 1.15, 1.16 or 2.7, got '" + std::string(text) + "'";
  return false;
}

bool parse_client_version(std::string_view text, std::optional<Version>& out, Phrase* error) {
  if (text == "auto") {
    out.reset();
    return true;
  }
  Version v{};
  if (!parse_version(text, v, nullptr)) {
    if (error)
      *error = Phrase(CAPEK_PHRASE("link", "expected auto, 1.14, 1.15, 1.16 or 2.7, got '%1'"), {std::string(text)});
    return false;
  }
  out = v;
  return true;
}

std::string_view IoValue::name_view() const {
  return {name.data(), strnlen(name.data(), name.size())};
}

bool IoValue::set_name(std::string_view n) {
  if (n.size() > kMaxName) return false;
  name.fill('\0');
  std::memcpy(name.data(), n.data(), n.size());
  return true;
}

std::size_t encode(Version v, const MonitorMessage& m, std::span<std::uint8_t> out, const char** error) {
  return v == Version::V2_7 ? encode_any<V2::Monitor>(v, m, V2::monitor_fields(), out, error)
                            : encode_any<V1::Monitor>(v, m, V1::monitor_fields(), out, error);
}
std::size_t encode(Version v, const CommandMessage& m, std::span<std::uint8_t> out, const char** error) {
  return v == Version::V2_7 ? encode_any<V2::Command>(v, m, V2::command_fields(), out, error)
                            : encode_any<V1::Command>(v, m, V1::command_fields(), out, error);
}
bool decode(Version v, std::span<const std::uint8_t> in, MonitorMessage& out, const char** error) {
  return v == Version::V2_7 ? decode_any<V2, V2::Monitor>(v, in, V2::monitor_fields(), out, error)
                            : decode_any<V1, V1::Monitor>(v, in, V1::monitor_fields(), out, error);
}
bool decode(Version v, std::span<const std::uint8_t> in, CommandMessage& out, const char** error) {
  return v == Version::V2_7 ? decode_any<V2, V2::Command>(v, in, V2::command_fields(), out, error)
                            : decode_any<V1, V1::Command>(v, in, V1::command_fields(), out, error);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  // Table-driven, reflected polynomial 0xEDB88320; the table is built once at compile time.
  static constexpr auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

}  // namespace capek::fri
