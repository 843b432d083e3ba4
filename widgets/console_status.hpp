#pragma once
#include <array>
#include <cstdint>

#include "control/filters.hpp"
#include "link/robot_state.hpp"
#include "safety/supervisor.hpp"

namespace capek::console {

// What the worker publishes each cycle besides the Sample: the robot's and the supervisor's
// state as plain data (no strings: it travels through a lock-free ring), and the loop's timing.
struct CellStatus {
  double time_s = 0;
  std::uint64_t cycle = 0;
  EStopInputs estop;
  SafetyState safety = SafetyState::Normal;
  OperationMode operation_mode = OperationMode::Automatic;
  std::array<DriveState, kJoints> drives{};
  SessionState session = SessionState::Idle;
  ConnectionQuality quality = ConnectionQuality::Poor;
  std::array<bool, kIoSignals> io{};
  bool brush_output = false;     // as the robot reports it
  bool brush_requested = false;  // what the console commands
  bool partner_jumper = true;    // simulated cell: the jumper plug instead of the cross-link
  double brush_speed_hz = 0;     // simulated cell: the rotor's true speed (for comparison only)
  NotchStatus notch;             // the console's loop's brush notch (not running: no loop cycled this state)

  // Over FRI: the robot's session runs at another period than the console's settings: the loop
  // does not run and the robot is answered with its own commanded position (nothing moves).
  bool period_refused = false;
  double robot_period_s = 0;  // the link's period (the robot's, once its session has said it)

  StopReason reason = StopReason::None;
  std::array<char, 160> detail{};         // the supervisor's detail (English, for logs), NUL-terminated
  StopCause latched;                      // the latched cause as figures (Texts::cause words it)
  double stopped_at_s = 0;                // controller time the stop latched (NaN: not known yet)
  StopCauses present;                     // every stop condition holding now (what Acknowledge waits for)
  std::array<char, 96> cabinet_reason{};  // the (simulated) cabinet's own stop, "" when running
  bool trajectory_done = true;

  double cycle_cost_us = 0;  // this cycle's loop.cycle() + publishing
  double jitter_us = 0;      // |interval between states − period|
  double period_s = 0.01;
  double published_s = 0;  // steady clock when the worker published it (display latency)
  bool experiment_running = false;
  double experiment_progress = 0;  // 0…1
  bool calibration_running = false;
  bool cleaning_running = false;
  double tool_mass_kg = 0;  // the tool the loop compensates (changes at a cycle boundary after apply_tool)
};

}  // namespace capek::console
