#pragma once
#include <array>
#include <cstdint>
#include <limits>

#include "model/types.hpp"

namespace capek {

// Enumerations with FRI's numeric values (shared/docs/fri-protocol.md §2.1), so the FRI link
// can map them one to one and the simulated cell speaks the same language.
enum class SessionState : std::uint8_t {
  Idle = 0,
  MonitoringWait = 1,
  MonitoringReady = 2,
  CommandingWait = 3,
  CommandingActive = 4
};
enum class ConnectionQuality : std::uint8_t { Poor = 0, Fair = 1, Good = 2, Excellent = 3 };
enum class SafetyState : std::uint8_t { Normal = 0, StopLevel0 = 1, StopLevel1 = 2, StopLevel2 = 3 };
enum class OperationMode : std::uint8_t { Test1 = 0, Test2 = 1, Automatic = 2 };
enum class DriveState : std::uint8_t { Off = 0, Transitioning = 1, Active = 2 };
enum class ControlMode : std::uint8_t { Position = 0, CartesianImpedance = 1, JointImpedance = 2, None = 3 };
enum class ClientCommandMode : std::uint8_t { None = 0, JointPosition = 1, Wrench = 2, Torque = 3, CartesianPose = 4 };

const char* to_string(SessionState s);
const char* to_string(ConnectionQuality q);
const char* to_string(SafetyState s);
const char* to_string(OperationMode m);
const char* to_string(DriveState d);

inline constexpr int kIoSignals = 40;  // the I/O box's 40 terminals (thesis 1: I/O box)

// The emergency-stop circuits of the cell (thesis 1). Each is true while that stop is active.
struct EStopInputs {
  bool smartpad = false;            // the smartPAD's own e-stop
  bool external_channel_a = false;  // external button, circuit on signals 1 and 2 (NC: open = active)
  bool external_channel_b = false;  // external button, circuit on signals 10 and 11
  bool partner = false;             // the partner robot's cross-linked circuit (or the jumper plug removed)
  bool any() const { return smartpad || external_channel_a || external_channel_b || partner; }
};

// Everything measured in one cycle (libfranka's discipline: one plain struct, units in names).
// Torque sign convention (KUKA's): external torques are positive along the generalised force
// the environment applies, so a flange force F gives tau_ext = Jᵀ F and the flange wrench
// (Jᵀ)⁺ tau_ext is F itself — a weight hanging on the flange reads as negative f_z.
struct RobotState {
  double time_s = 0;                                   // controller time
  std::uint64_t cycle = 0;                             // count of exchanges since the session began
  JointVector q_rad = JointVector::Zero();             // Θ_m, measured
  JointVector q_commanded_rad = JointVector::Zero();   // Θ_c, as the controller last accepted it
  // The link answered the last message with a command of its own, not the loop's (a late reply's
  // hold, the first commanding reply's ipo): q_commanded_rad is what the robot took instead.
  bool command_replaced = false;
  JointVector tau_measured_nm = JointVector::Zero();   // τ_m
  JointVector tau_commanded_nm = JointVector::Zero();  // τ_c, the controller's model (gravity + dynamics)
  JointVector tau_ext_nm = JointVector::Zero();        // τ_ext = τ_m − τ_c
  SessionState session = SessionState::Idle;
  ConnectionQuality quality = ConnectionQuality::Poor;
  SafetyState safety = SafetyState::Normal;
  OperationMode operation_mode = OperationMode::Automatic;
  std::array<DriveState, kJoints> drives{};
  ControlMode control_mode = ControlMode::Position;
  ClientCommandMode command_mode = ClientCommandMode::JointPosition;
  EStopInputs estop;
  std::array<bool, kIoSignals> io{};  // the I/O box terminals, index = signal number − 1
  bool brush_output = false;          // the brush motor's I/O output as the controller reports it
  // The true brush–shoe normal force [N] from the physics: summed over the brush's contacts with
  // the shoe's parts (not its stand), 0 out of contact. NaN where nobody knows it: the real robot
  // (and anything behind FRI, which does not carry it). Only the simulated cell fills it, for
  // records and tests to hold the controller's estimate against; no control path reads it.
  double contact_n = std::numeric_limits<double>::quiet_NaN();
  // The controller's own clock: the monitoring message's timestamp, Unix time [s]; NaN when it
  // carries none (and on the simulated cell's own link). Not a time base (time_s counts the
  // controller's cycles): only the connection check reads it, for the clock's regularity.
  double controller_stamp_s = std::numeric_limits<double>::quiet_NaN();
  // Which optional fields the last FRI monitoring message carried, so the connection check can
  // tell a value from a default the message left out. The simulated cell's link has them all.
  struct Reported {
    bool safety = true, operation_mode = true, control_mode = true, drives = true, tau_ext = true;
    bool estop = true;  // all four EStop.* circuits
    bool io = true;     // the I/O box terminals
  } reported;

  bool drives_active() const {
    for (auto d : drives)
      if (d != DriveState::Active) return false;
    return true;
  }
};

// One cycle's command to the robot: joint positions (KUKA's joint-position mode) and outputs.
struct RobotCommand {
  JointVector q_rad = JointVector::Zero();
  bool brush_on = false;
};

}  // namespace capek
