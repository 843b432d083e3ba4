#pragma once
// The real robot behind the RobotLink contract: a clean-room KUKA FRI client
// (shared/docs/fri-protocol.md). Its own thread receives the controller's monitoring messages,
// hands every receiveMultiplier-th one to the loop as a RobotState and answers it with the
// loop's command, to the address it came from, within the period.
//
//  - IDLE is never answered; IDLE after a session is its end: receive() returns false.
//  - No monitoring message within `receive_timeout_periods` periods (a missed period), or the
//    await time before the first one: receive() returns false, last_error() says why. The
//    caller latches that as "link lost" (Supervisor::link_lost()); reopen() then waits for a
//    new session, after the operator's acknowledge.
//  - MONITORING_WAIT/READY: the monitoring reply of the version (1.x: the commanded position
//    echoed; 2.x: header only). COMMANDING_WAIT/ACTIVE: the loop's joint position (plus the
//    torque or wrench overlay in those modes); the first commanding reply is the
//    interpolator's own position, so entering commanding never jumps.
//  - Datagrams from anyone but the controller (the configured host, then the session's
//    address) are dropped and counted; malformed ones are dropped and counted.
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "fri/fri_messages.hpp"
#include "fri/udp_socket.hpp"
#include "link/robot_link.hpp"

namespace capek::fri {

struct FriLinkSettings {
  Version version = Version::V1_15;
  std::uint32_t bind_address = 0;        // network byte order; 0 = every interface
  std::uint16_t port = 30200;            // 0 = ephemeral (tests)
  std::uint32_t controller_address = 0;  // network byte order; 0 = accept the first sender
  double await_s = 10;                   // for the first monitoring message of a session
  int receive_timeout_periods = 5;       // silence this many periods ends the link (= the watchdog's 5)
  double reply_deadline_fraction = 0.8;  // of the period: the loop's command later than this → hold
  double expected_period_s = 0.01;       // period_s() until the controller has told its own
  int realtime_priority = 0;             // > 0: the thread asks for SCHED_FIFO at this priority
  int cpu = -1;                          // ≥ 0: the thread runs on this CPU only (with the loop's: the
                                         // hand-off then needs no cross-CPU wake-up)
};

// Reply latency: the monitoring message's arrival (the kernel's timestamp, so the wait for the
// thread to run is counted) → reply sent, 1 µs bins to 2 ms.
struct LatencyHistogram {
  static constexpr int kBins = 2000;
  std::array<std::uint64_t, kBins + 1> bins{};  // the last bin: ≥ 2 ms
  std::uint64_t count = 0;
  void add(double us);
  double percentile_us(double p) const;  // upper edge of the bin holding quantile p (0–1)
};

struct FriLinkStats {
  std::uint64_t received = 0;         // monitoring messages accepted
  std::uint64_t answered = 0;         // replies sent
  std::uint64_t dropped_foreign = 0;  // from an unexpected address
  std::uint64_t dropped_malformed = 0;
  std::uint64_t late_commands = 0;  // the loop missed the reply deadline: the hold was sent
  std::uint64_t sessions = 0;       // sessions seen (non-IDLE after IDLE or start)
  bool realtime = false;            // the thread runs at SCHED_FIFO
  SessionState session = SessionState::Idle;
  LatencyHistogram latency;
};

class FriLink : public RobotLink {
 public:
  explicit FriLink(const FriLinkSettings& settings);
  ~FriLink() override;

  // Binds and starts the thread. False with the reason (also in last_error()).
  bool start(std::string* error = nullptr);
  void stop();
  std::uint16_t local_port() const { return socket_.local_port(); }

  bool receive(RobotState& state) override;
  void send(const RobotCommand& command) override;
  double period_s() const override;
  std::string description() const override;
  std::string last_error() const override;

  // Overlays for TORQUE and WRENCH command modes (sent with the joint position); any thread.
  void set_torque_overlay(const JointVector& tau_nm);
  void set_wrench_overlay(const Wrench& wrench);  // [Fx Fy Fz N, τA τB τC Nm], motion-centre axes

  // After a lost link and the operator's acknowledge: waits for a new session.
  void reopen();

  FriLinkStats stats() const;

 private:
  void run();
  void handle(const MonitorMessage& m, const Endpoint& from, std::int64_t received_ns);
  void end(const std::string& why);
  void fill_reply(const MonitorMessage& m, const RobotCommand& cmd, bool first_commanding, CommandMessage& c);
  double period_s_locked() const;

  FriLinkSettings settings_;
  UdpSocket socket_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};

  // Between the thread and the loop.
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  RobotState state_;            // mapped from every message
  bool state_ready_ = false;    // a state for the loop to take
  bool command_ready_ = false;  // the loop's command for the state it took
  RobotCommand command_, last_command_;
  bool ended_ = false;
  bool reopen_requested_ = false;
  std::string error_;
  std::uint32_t period_ms_ = 0, multiplier_ = 1;
  JointVector torque_overlay_ = JointVector::Zero();
  Wrench wrench_overlay_ = Wrench::Zero();
  FriLinkStats stats_;

  // The thread's own.
  bool in_session_ = false;
  Endpoint peer_{};
  std::uint32_t sequence_ = 0, send_counter_ = 0;
  SessionState last_session_ = SessionState::Idle;
  bool commanding_started_ = false;
  std::uint64_t exchanges_ = 0;
  bool have_t0_ = false;
  double t0_ = 0;
};

}  // namespace capek::fri
