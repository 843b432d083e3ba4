#pragma once
// RobotState ↔ FRI monitoring message, one place for both sides: FriLink reads a controller's
// message into the state the loop sees; capek-sim writes the simulated cell's state into one.
//
// I/O: a message carries at most 10 I/O values, the cell has 40 terminals, so the terminals
// travel as one DIGITAL value (bit i = terminal i+1) beside named e-stop circuits and the brush
// output — the names a cabinet's FRI I/O configuration would give them (kIo* below).
#include "fri/fri_messages.hpp"
#include "link/robot_state.hpp"

namespace capek::fri {

inline constexpr const char* kIoTerminals = "IOBox.Terminals";     // DIGITAL INPUT, 40-bit mask
inline constexpr const char* kIoEStopSmartPad = "EStop.SmartPad";  // BOOLEAN INPUT, 1 = active
inline constexpr const char* kIoEStopExternalA = "EStop.ExternalA";
inline constexpr const char* kIoEStopExternalB = "EStop.ExternalB";
inline constexpr const char* kIoEStopPartner = "EStop.Partner";
inline constexpr const char* kIoBrush = "IOBox.Brush";  // BOOLEAN OUTPUT: the brush motor relay

// Fills `state` from the fields the message has; fields it lacks keep their values (so a
// partial message never zeroes a joint array). time_s and cycle are the caller's.
void state_from_monitor(const MonitorMessage& m, RobotState& state);

// The controller's side: everything in the state, as a cabinet with a joint overlay sends it.
// Session, quality, counters, ipo data and timestamp are the caller's.
void monitor_from_state(const RobotState& state, Version v, MonitorMessage& m);

// The brush output write of a command, when the controller offered it as an OUTPUT.
bool add_brush_write(const MonitorMessage& offered, bool brush_on, CommandMessage& c);
// The brush output a command asks for, if it has one.
bool brush_write(const CommandMessage& c, bool& brush_on);

}  // namespace capek::fri
