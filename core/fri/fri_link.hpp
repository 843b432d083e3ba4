#pragma once
// The real robot behind the RobotLink contract: a clean-room KUKA FRI client
// (shared/docs/fri-protocol.md). The loop's own thread does the exchange: receive() waits on
// the socket, decodes and maps every monitoring message, and returns every receiveMultiplier-th
// one as a RobotState; send() encodes the loop's command and answers it, to the address it came
// from, within the period. No second thread is woken per period (a hand-off cost 60–120 µs).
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
//  - The reply deadline (reply_deadline_fraction of the period after the message's arrival): a
//    command later than that is dropped and the hold is sent instead. A keeper thread sleeps
//    until the deadline of the message the loop holds, and sends the hold if the loop has not
//    answered; while the loop is away (not in receive(), e.g. the console's worker waiting for a
//    dialog) the keeper reads the socket itself and answers every message with the hold, so the
//    session survives. In the normal cycle it wakes once per period, after the loop's reply,
//    and finds nothing to do: it is never between a message and its reply.
//  - A loop in receive() but not running (woken for a message and not scheduled, or stalled
//    with the message read): the loop waits for the socket without io_mutex_, and publishes each
//    datagram it reads (in_hand_) before decoding it. At the message's deadline the keeper answers
//    it with the hold: one still waiting it reads itself (io_mutex_ free while the loop waits), one
//    the loop has read it decodes from in_hand_. Whoever answers does so under mutex_ and marks it,
//    so a message is answered once; the loop then takes its state but does not cycle on it.
//    Left open: the instants between the loop's taking io_mutex_ and publishing what it read.
//  - Datagrams from anyone but the controller (the configured host, then the session's
//    address) are dropped and counted; malformed ones are dropped and counted.
//  - The version (detect_version, `--fri auto`): the first monitoring message from the controller
//    that decodes cleanly (with connectionInfo) as exactly one of 1.15 (bare protobuf) and 2.7
//    (length + CRC-32 framing) sets it; it is locked for the session and kept across reopen().
//    Between sessions, a datagram that the kept version refuses and the other one decodes sets the
//    other (a controller switched to another version is detected again). version_note() says it.
//  - What was refused since the wait began or the last message accepted (how many datagrams, from
//    where, why, and what version they look like) is counted without allocating, and said by
//    refusals() and in the error when the await time or a session's silence ends the link.
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>

#include "fri/fri_messages.hpp"
#include "fri/udp_socket.hpp"
#include "link/robot_link.hpp"

namespace capek::fri {

// What description() says, as data (issue 16), so that the console words it in the operator's
// language: the version (empty while to be detected; `detected_from` the address it was detected
// from, when it was), the local port, and the controller: the session's address, or the one
// configured before any session (`no_session_yet`), or empty.
struct LinkDescription {
  std::string version, detected_from, controller;
  int port = 0;
  bool no_session_yet = false;
};
// "KUKA FRI 1.15 client (detected from 10.0.0.2:30200) on port 30200, controller 10.0.0.2:30200".
std::string to_string(const LinkDescription& d);

// What refusals() says, as data (issue 16), so that the console words it in the operator's
// language: the datagrams from the controller's address that were not accepted and why, by count
// (the codec's last reason per version, `why`, a static English string shown as it is), and those
// from elsewhere. Addresses as text ("10.0.0.2:30200").
struct LinkRefusals {
  std::uint64_t datagrams = 0;
  std::string from;                 // the last sender of those
  bool several_ports = false;
  std::string version;              // "1.15", "2.7", or "" while to be detected
  std::uint64_t undecodable = 0;    // not a monitoring message of the version (either version)
  std::array<const char*, 2> why{};  // by version (1.15, 2.7): the codec's last reason, or null
  std::uint64_t other_version = 0;  // of undecodable: clean monitoring messages of `other`
  std::string other;                // "1.15" or "2.7"
  bool suggest_other = false;       // the version is fixed (no --fri auto): try --fri OTHER
  std::uint64_t ambiguous = 0, no_connection = 0, idle = 0;
  std::uint64_t foreign = 0;
  std::string foreign_from;
  bool foreign_in_session = false;
  std::string expected;             // the session's controller, or the configured one
  bool empty() const { return datagrams == 0 && foreign == 0; }
};
// "312 datagrams from 127.0.0.1:30201, none an FRI 1.15 monitoring message (…); …", "" when empty.
// In words, the console's as well (Texts::phrase).
Phrase phrase(const LinkRefusals& r);
std::string to_string(const LinkRefusals& r);

struct FriLinkSettings {
  Version version = Version::V1_15;
  // --fri auto: `version` is not used; the controller's datagrams tell it (see above).
  bool detect_version = false;
  std::uint32_t bind_address = 0;        // network byte order; 0 = every interface
  std::uint16_t port = 30200;            // 0 = ephemeral (tests)
  std::uint32_t controller_address = 0;  // network byte order; 0 = accept the first sender
  double await_s = 10;                   // for the first monitoring message of a session
  int receive_timeout_periods = 5;       // silence this many periods ends the link (→ LinkLost)
  double reply_deadline_fraction = 0.8;  // of the period: the loop's command later than this → hold
  double expected_period_s = 0.01;       // period_s() until the controller has told its own
  // The keeper thread's scheduling (the loop's thread is its owner's to set): SCHED_FIFO at this
  // priority when > 0 (above the loop's, so it can hold for a loop that overruns), one CPU when ≥ 0.
  int realtime_priority = 0;
  int cpu = -1;
  // > 0: receive() polls the socket without sleeping from this long before the next message is
  // due until it comes (at most twice this long), so no wake-up latency is added. Costs CPU.
  int busy_poll_us = 0;
};

// The one rule for a session's period: the loop answering a robot's FRI session runs at that
// session's period (FriLink::period_s(): sendPeriod × receiveMultiplier), or the session is
// refused. True when they are equal (to 1 ns); false otherwise, with the reason in *why
// ("the robot's FRI period is 5 ms, the loop's 10 ms"). No heap unless refused with a reason.
bool session_period_matches(double robot_period_s, double loop_period_s, Phrase* why = nullptr);

// Reply latency: the monitoring message's arrival (the kernel's timestamp, so the wait for the
// thread to run is counted) → reply sent, 1 µs bins to 2 ms. Also the loop's own share of it.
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
  std::uint64_t dropped_malformed = 0;  // not a monitoring message of the version, or no connectionInfo
  std::uint64_t dropped_other_version = 0;  // of those: a clean monitoring message of the other version
  std::uint64_t late_commands = 0;  // the loop missed the reply deadline, or was away: the hold was sent
  std::uint64_t sessions = 0;       // sessions seen (non-IDLE after IDLE or start)
  // Replies sent by send() on the thread that received and decoded the message: with no
  // hand-off between threads, every reply of the loop's.
  std::uint64_t answered_on_receiving_thread = 0;
  // Of late_commands: held by the keeper for a loop in receive() that was not running (a message
  // waiting unread, or read and not yet handled, at its deadline).
  std::uint64_t held_for_stalled_loop = 0;
  bool realtime = false;  // the keeper thread runs at SCHED_FIFO
  SessionState session = SessionState::Idle;
  // As the controller last said them (0 before it has): sendPeriod [ms] and receiveMultiplier.
  std::uint32_t send_period_ms = 0, receive_multiplier = 0;
  LatencyHistogram latency;  // arrival → reply sent
  LatencyHistogram cycle;    // receive() returned the state → send() called: the loop's cycle
};

class FriLink : public RobotLink {
 public:
  explicit FriLink(const FriLinkSettings& settings);
  ~FriLink() override;

  // Binds and starts the keeper thread. False with the reason (also in last_error()).
  bool start(std::string* error = nullptr);
  void stop();
  std::uint16_t local_port() const { return socket_.local_port(); }

  bool receive(RobotState& state) override;
  void send(const RobotCommand& command) override;
  double period_s() const override;
  std::string description() const override;  // to_string(describe())
  LinkDescription describe() const;
  Phrase last_error() const override;

  // The version replies are sent in: the configured one, the detected one, or nullopt before
  // detection (detect_version).
  std::optional<Version> version() const;
  // With detect_version, once detected: "FRI: detected 2.7 from 127.0.0.1:30201" (", before 1.15"
  // when a later session detected another); "" otherwise.
  std::string version_note() const;
  // What arrived and was refused since the wait began or the last message accepted, "" when
  // nothing was: "312 datagrams from 127.0.0.1:30201, none an FRI 1.15 message (…); they look like
  // FRI 2.7 (length + CRC-32 framing): try --fri 2.7". Any thread.
  std::string refusals() const;  // to_string(refusal_report())
  LinkRefusals refusal_report() const;

  // Overlays for TORQUE and WRENCH command modes (sent with the joint position); any thread.
  void set_torque_overlay(const JointVector& tau_nm);
  void set_wrench_overlay(const Wrench& wrench);  // [Fx Fy Fz N, τA τB τC Nm], motion-centre axes

  // After a lost link and the operator's acknowledge: waits for a new session.
  void reopen();

  FriLinkStats stats() const;

  // Test hook, inert unless set (before start()): called on the loop's thread inside receive()
  // with a datagram waiting unread (Waiting, before the loop takes io_mutex_ to read it) or just
  // read (Read), so a test can stall the loop there as a descheduled thread would be.
  enum class StallPoint { Waiting, Read };
  void set_stall_hook_for_test(std::function<void(StallPoint)> hook) { stall_hook_ = std::move(hook); }

 private:
  enum class Pumped { Cycle, Ended, Stopped, Yield };
  // Reads the socket until a message for the loop's cycle (its reply then pending), the end, or
  // stop. With io_mutex_ held (the loop's waits release it). The keeper (for_loop false) answers
  // each with the hold at once and yields as soon as the loop is back in receive(); rescuing (for a
  // loop in receive() that is not running) it reads only what has waited past its deadline.
  Pumped pump(bool for_loop, bool rescue = false);
  // A datagram from the controller as a monitoring message with connectionInfo in the session's
  // version (detecting it first, where it may); false when refused, counted in refused_. With
  // io_mutex_ held. The accepted datagram in the known version costs one decode, no heap.
  bool decode_datagram(std::span<const std::uint8_t> bytes, const Endpoint& from, MonitorMessage& m);
  void refused_from_locked(const Endpoint& from);
  LinkRefusals refusals_locked() const;
  // A monitoring message from the session's peer; true when it is one the loop must answer.
  bool handle(const MonitorMessage& m, const Endpoint& from, std::int64_t received_ns);
  void end(Phrase why);
  // The pending reply with `cmd`, with mutex_ held.
  void answer_locked(const RobotCommand& cmd);
  void hold_locked();
  void fill_reply(const MonitorMessage& m, const RobotCommand& cmd, bool first_commanding, CommandMessage& c);
  double period_s_locked() const;
  std::int64_t period_ns_locked() const;
  void keep();  // the keeper thread
  // The keeper, with mutex_ held: the hold for the message the loop has read and not yet handled,
  // once it is past its deadline. True when it answered it.
  bool rescue_in_hand_locked(std::int64_t now_ns, std::int64_t deadline_ns);

  FriLinkSettings settings_;
  UdpSocket socket_;
  std::thread keeper_;
  std::atomic<bool> stopping_{false};
  // The loop is in receive(), or when it last left receive() or send() (steady clock, ns).
  std::atomic<bool> loop_in_receive_{false};
  std::atomic<std::int64_t> loop_seen_ns_{0};
  // The loop waits for the socket without io_mutex_: stop() closes it only after that wait.
  std::atomic<bool> loop_waiting_{false};
  std::function<void(StallPoint)> stall_hook_;

  // Whoever reads the socket: the loop in receive(), or the keeper while the loop is away. The
  // session's own state below it is theirs. Taken before mutex_, never after.
  std::mutex io_mutex_;
  bool in_session_ = false;
  Endpoint peer_{};
  std::uint32_t send_counter_ = 0;
  std::int64_t wait_from_ns_ = 0, last_rx_ns_ = 0;
  RobotState state_;  // mapped from every message
  std::uint64_t exchanges_ = 0;
  // The time base (handle()): periods counted by the controller's sequence counter.
  static constexpr std::uint32_t kMaxSequenceGap = 1000;  // more is a restarted counter, not a loss
  bool have_sequence_ = false;
  std::uint32_t last_sequence_ = 0;
  double time_s_ = 0;

  // Shared with send(), the keeper and readers of stats() on any thread.
  mutable std::mutex mutex_;
  // The version datagrams are decoded and replies encoded in: settings_.version, or the detected
  // one. Written by the socket's reader with both mutexes held, so either one suffices to read it.
  Version version_ = Version::V1_15;
  bool version_known_ = true;  // false with detect_version until detected
  Endpoint detected_from_{};
  bool detected_before_ = false;  // a later session detected another version than the first
  Version version_before_ = Version::V1_15;
  // What was refused since the wait began or the last message accepted: counters and the last
  // sender, nothing allocated (the codec's reasons are static strings).
  struct Refused {
    std::uint64_t datagrams = 0;  // from the controller (address), not accepted
    Endpoint from{};
    bool several_ports = false;
    std::uint64_t undecodable = 0;    // not a monitoring message of the version (or either version)
    std::array<const char*, 2> why{};  // by Version: the last reason the codec gave
    std::uint64_t other_version = 0;  // of undecodable: clean monitoring messages of the other version
    Version other = Version::V1_15;
    std::uint64_t ambiguous = 0;      // before detection: both versions decode it
    std::uint64_t no_connection = 0;  // decoded, without connectionInfo
    std::uint64_t idle = 0;           // IDLE before a session
    std::uint64_t foreign = 0;        // from another address (or, in a session, another port)
    Endpoint foreign_from{};
    bool foreign_in_session = false;
  } refused_;
  std::condition_variable keeper_cv_;
  bool ended_ = false;
  bool reopen_requested_ = false;
  Phrase error_;
  std::uint32_t period_ms_ = 0, multiplier_ = 1;
  Endpoint session_peer_{};  // the last session's controller (peer_ is the reader's), for description()
  JointVector torque_overlay_ = JointVector::Zero();
  Wrench wrench_overlay_ = Wrench::Zero();
  FriLinkStats stats_;
  std::int64_t next_deadline_ns_ = 0;  // of the next message expected: the keeper's wake-up
  // The reply the loop owes: the message it answers and what to hold with if it is late.
  bool pending_ = false;
  MonitorMessage pending_m_;
  Endpoint pending_from_{};
  std::int64_t pending_rx_ns_ = 0, pending_deadline_ns_ = 0, handed_ns_ = 0;
  bool pending_first_commanding_ = false;
  std::thread::id pending_reader_;
  JointVector pending_hold_q_ = JointVector::Zero();
  std::int64_t keeper_wake_ns_ = 0;  // when the keeper wakes next (max while awake)
  // The datagram the loop has read and not yet handled (a copy), for the keeper to answer if the
  // loop stalls with it; `claimed` once the keeper has looked at it, `answered` if it sent the hold.
  struct InHand {
    bool valid = false, claimed = false, answered = false;
    std::int64_t rx_ns = 0;
    Endpoint from{};
    std::size_t size = 0;
    std::array<std::uint8_t, kMaxDatagram> bytes{};
  } in_hand_;
  RobotCommand last_command_;
  JointVector last_sent_q_ = JointVector::Zero();  // the joint positions of the last commanding reply
  // Holds sent in a row since the loop last answered; the brush survives only this many.
  int consecutive_holds_ = 0;
  bool last_reply_replaced_ = false;  // the last reply was not the loop's command (RobotState::command_replaced)
  static constexpr int kBrushHolds = 2;
  std::uint32_t sequence_ = 0;
  bool commanding_started_ = false;
};

}  // namespace capek::fri
