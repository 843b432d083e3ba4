#pragma once
// The FRI messages as the project uses them, independent of the protocol version: what
// fri_codec turns into bytes and back (shared/docs/fri-protocol.md §2). Plain data, fixed size,
// no heap, so a message can be encoded or decoded inside the control cycle.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "link/robot_state.hpp"
#include "util/phrase.hpp"

namespace capek::fri {

// 1.14, 1.15 and 1.16 share one schema and bare datagrams; 2.7 adds length + CRC-32 framing.
enum class Version : std::uint8_t { V1_15, V2_7 };
const char* to_string(Version v);  // "1.15", "2.7"
// The versions as the command lines spell them (--fri): "1.14", "1.15" and "1.16" are V1_15,
// "2.7" is V2_7. False otherwise, with "expected 1.14, 1.15, 1.16 or 2.7, got 'TEXT'" in *error.
bool parse_version(std::string_view text, Version& out, std::string* error);
// The client's --fri (capek, capek-console): "auto" (nullopt: detected from the controller's first
// datagrams, FriLinkSettings::detect_version) or a version as parse_version spells it. False
// otherwise, with "expected auto, 1.14, 1.15, 1.16 or 2.7, got 'TEXT'" in *error.
bool parse_client_version(std::string_view text, std::optional<Version>& out, Phrase* error);

inline constexpr std::uint32_t kMonitorMessageId = 0x245142;  // LBRMONITORMESSAGEID
inline constexpr std::uint32_t kCommandMessageId = 0x34001;   // LBRCOMMANDMESSAGEID
inline constexpr std::size_t kMaxDatagram = 1500;             // FRI_*_MSG_MAX_SIZE, both directions
inline constexpr int kJointCount = 7;                         // NUMBER_OF_JOINTS
inline constexpr std::size_t kMaxIo = 10;                     // readIORequest / writeIORequest
inline constexpr std::size_t kMaxName = 63;                   // a 64-byte buffer with its NUL

enum class OverlayType : std::uint8_t { None = 0, Joint = 1, Cartesian = 2 };
enum class IoType : std::uint8_t { Boolean = 0, Digital = 1, Analog = 2 };
enum class IoDirection : std::uint8_t { Input = 0, Output = 1 };

// An optional JointValues: when present, exactly 7 values (the SDK's slots wrap otherwise).
struct Joints {
  bool present = false;
  std::array<double, kJointCount> value{};
};

struct IoValue {
  std::array<char, kMaxName + 1> name{};  // "IOGroupName.IOName", NUL-terminated
  IoType type = IoType::Boolean;
  IoDirection direction = IoDirection::Input;
  bool has_digital = false;
  std::uint64_t digital = 0;
  bool has_analog = false;
  double analog = 0;

  std::string_view name_view() const;
  // False when the name does not fit (more than 63 characters).
  bool set_name(std::string_view n);
};

struct Header {
  std::uint32_t message_id = 0;
  std::uint32_t sequence = 0;
  std::uint32_t reflected_sequence = 0;
};

// Controller → client.
struct MonitorMessage {
  Header header{kMonitorMessageId, 0, 0};

  bool has_connection = false;
  SessionState session = SessionState::Idle;
  ConnectionQuality quality = ConnectionQuality::Poor;
  bool has_send_period = false;
  std::uint32_t send_period_ms = 0;
  bool has_receive_multiplier = false;
  std::uint32_t receive_multiplier = 0;

  bool has_robot_info = false;
  bool has_number_of_joints = false;
  std::int32_t number_of_joints = 0;
  bool has_safety = false;
  SafetyState safety = SafetyState::Normal;
  std::uint8_t drive_count = 0;  // 0 or 7
  std::array<DriveState, kJointCount> drives{};
  bool has_operation_mode = false;
  OperationMode operation_mode = OperationMode::Test1;
  bool has_control_mode = false;
  ControlMode control_mode = ControlMode::Position;

  bool has_monitor_data = false;
  Joints measured_q, measured_tau, commanded_tau, external_tau;
  Joints commanded_q;               // 1.x only (monitor tag 3)
  bool has_external_force = false;  // 2.7 only (monitor tag 6)
  std::array<double, 6> external_force{};
  std::uint8_t io_count = 0;
  std::array<IoValue, kMaxIo> io{};
  bool has_timestamp = false;
  std::uint32_t timestamp_sec = 0, timestamp_nanosec = 0;

  bool has_ipo = false;
  Joints ipo_q;
  bool has_command_mode = false;
  ClientCommandMode command_mode = ClientCommandMode::None;
  bool has_overlay = false;
  OverlayType overlay = OverlayType::None;
  bool has_tracking = false;
  double tracking_performance = 0;
};

// Client → controller.
struct CommandMessage {
  Header header{kCommandMessageId, 0, 0};
  bool has_command_data = false;
  Joints q;                 // jointPosition [rad]
  Joints tau;               // jointTorque [Nm] (TORQUE mode, with q)
  bool has_wrench = false;  // cartesianWrenchFeedForward [Fx Fy Fz N, τA τB τC Nm] (WRENCH mode, with q)
  std::array<double, 6> wrench{};
  std::uint8_t io_count = 0;
  std::array<IoValue, kMaxIo> io{};
};

}  // namespace capek::fri
