#pragma once
// The simulated cell as a KUKA controller running an FRI joint-overlay application
// (shared/docs/fri-protocol.md §4): every sendPeriod it steps the cell one period and sends a
// monitoring message from its own port to the client; the session walks MONITORING_WAIT →
// MONITORING_READY → COMMANDING_WAIT → COMMANDING_ACTIVE while the client keeps answering (at
// GOOD quality or better: below it before commanding, back to MONITORING_WAIT),
// the quality drops when replies go missing and the session ends (IDLE) when too many do. A safety
// stop (drives off) ends commanding: MONITORING_READY, the stop in the safety state and drives.
// KUKA's own rules for these are not public: every threshold is a setting.
#include <array>
#include <atomic>
#include <cstdint>
#include <random>
#include <string>

#include "fri/fri_messages.hpp"
#include "fri/udp_socket.hpp"
#include "sim/simulated_cell.hpp"

namespace capek::fri {

struct SimControllerSettings {
  Version version = Version::V1_15;
  Endpoint local{0, 30200};            // the controller's own port (0: ephemeral)
  Endpoint client{0x0100007f, 30200};  // where the FRI client listens (127.0.0.1 in network order)
  int send_period_ms = 10;             // 1–10
  int receive_multiplier = 1;          // the client answers every n-th message
  int ready_after = 10;                // replies on time in a row → GOOD → MONITORING_READY
  int excellent_after = 50;            // … → EXCELLENT
  int commanding_after = 10;           // replies in MONITORING_READY before the overlay starts
  int active_after = 5;                // replies in COMMANDING_WAIT before COMMANDING_ACTIVE
  int fair_after_missed = 2;           // missing replies in a row → FAIR (one late reply is jitter)
  int poor_after_missed = 5;           // → POOR
  int idle_after_missed = 10;          // missing replies in a row → the session ends (IDLE)
  int idle_messages = 3;               // IDLE messages sent at the end of a session
  double await_s = 30;                 // for the client's first reply (missing ones count after it)
  double session_s = 0;                // > 0: the application ends the session after this long
  int realtime_priority = 0;           // > 0: run() asks for SCHED_FIFO at this priority
  int cpu = -1;                        // ≥ 0: run() pins its thread to this CPU (where allowed)
  double drop_replies_after_s = -1;    // test switch: ≥ 0 ignores every reply after this long
  // Test switch: > 0 spaces the messages' timestamps period ± up to this many ms (a cabinet's
  // irregular stamps); the messages still go out once a period. Below the period, so they advance.
  double jitter_timestamps_ms = 0;
  std::uint64_t jitter_seed = 1;

  std::string validate() const;  // the first problem, "" when usable
};

struct SimSessionSummary {
  std::uint64_t messages = 0, replies = 0, replies_ignored = 0, malformed = 0, missed = 0;
  std::uint64_t replies_late = 0;     // replies to an earlier message than the one awaiting: dropped
  std::uint64_t longest_missed_run = 0;  // missing replies in a row, the most (2 make the quality FAIR)
  // Of `malformed`: clean command messages of the other version (a client started with another
  // --fri), the last from `other_version_from`.
  std::uint64_t other_version = 0;
  Endpoint other_version_from{};
  std::uint64_t overruns = 0;         // periods this controller itself started late (its clock slipped)
  std::array<bool, 5> states_seen{};  // by SessionState value
  std::string end;                    // "duration", "replies missing", "no client", "stopped"
  std::string cell_stop;              // the cell's own stop reason, if it stopped (a refused command)
  std::uint64_t motion_aborts = 0;    // commanding left for monitoring by a safety stop
  double stamp_spacing_min_s = 0, stamp_spacing_max_s = 0;  // between the timestamps sent
};

class SimulatedController {
 public:
  // The cell's period must be the send period: open() refuses it otherwise.
  SimulatedController(SimulatedCell& cell, const SimControllerSettings& settings);

  bool open(std::string* error);
  std::uint16_t local_port() const { return socket_.local_port(); }

  // One session, from MONITORING_WAIT to IDLE; returns when it ends or `stop` turns true.
  SimSessionSummary run(const std::atomic<bool>& stop);

 private:
  // `ipo`: the robot application's interpolator position, sent as ipoData while commanding.
  void send_monitor(SessionState session, ConnectionQuality quality, double unix_t0, const JointVector& ipo);

  SimulatedCell& cell_;
  SimControllerSettings settings_;
  UdpSocket socket_;
  std::uint32_t sequence_ = 0, reflected_ = 0;
  std::uint64_t sent_ = 0;
  MonitorMessage last_;  // the last monitoring message sent (its I/O offers the outputs)
  std::mt19937_64 jitter_rng_;
  double stamp_offset_s_ = 0;  // the timestamps' offset from the cell's time, within ± the jitter
  double last_stamp_s_ = -1, spacing_min_s_ = 0, spacing_max_s_ = 0;
};

}  // namespace capek::fri
