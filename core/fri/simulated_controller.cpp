#include "fri/simulated_controller.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_state_map.hpp"
#include "fri/realtime.hpp"

namespace capek::fri {
namespace {

using Clock = std::chrono::steady_clock;

bool commanding(SessionState s) {
  return s == SessionState::CommandingWait || s == SessionState::CommandingActive;
}

}  // namespace

std::string SimControllerSettings::validate() const {
  if (send_period_ms < 1 || send_period_ms > 10) return "send period must be 1–10 ms";
  if (receive_multiplier < 1 || receive_multiplier > 100) return "receive multiplier must be 1–100";
  if (ready_after < 1 || excellent_after < ready_after || commanding_after < 0 || active_after < 0)
    return "session thresholds must be ready ≥ 1, excellent ≥ ready, commanding and active ≥ 0";
  if (fair_after_missed < 1 || poor_after_missed < fair_after_missed || idle_after_missed < poor_after_missed)
    return "missed-reply thresholds must be 1 ≤ fair ≤ poor ≤ idle";
  if (!(await_s > 0)) return "the await time must be positive";
  if (idle_messages < 1) return "at least one IDLE message ends a session";
  if (!(jitter_timestamps_ms >= 0 && jitter_timestamps_ms < send_period_ms))
    return "the timestamp jitter must be at least 0 and below the send period";
  return {};
}

SimulatedController::SimulatedController(SimulatedCell& cell, const SimControllerSettings& settings)
    : cell_(cell), settings_(settings), jitter_rng_(settings.jitter_seed) {}

bool SimulatedController::open(std::string* error) {
  // The cell is this controller's loop: it steps one period per message sent.
  Phrase why;
  if (!session_period_matches(settings_.send_period_ms * 1e-3, cell_.settings().period_s, &why)) {
    if (error) *error = "the simulated cell: " + to_string(why);
    return false;
  }
  return socket_.open(settings_.local, error);
}

void SimulatedController::send_monitor(SessionState session, ConnectionQuality quality, double unix_t0,
                                       const JointVector& ipo) {
  const RobotState& s = cell_.state();
  MonitorMessage m;
  m.header = {kMonitorMessageId, sequence_++, reflected_};
  m.has_connection = m.has_send_period = m.has_receive_multiplier = true;
  m.session = session;
  m.quality = quality;
  m.send_period_ms = static_cast<std::uint32_t>(settings_.send_period_ms);
  m.receive_multiplier = static_cast<std::uint32_t>(settings_.receive_multiplier);
  monitor_from_state(s, settings_.version, m);
  m.has_timestamp = true;
  if (settings_.jitter_timestamps_ms > 0) {
    // Each spacing is the period ± up to the jitter, drawn so the offset from the cell's time stays
    // within ± the jitter too: irregular stamps that do not drift from the controller's cycles.
    const double a = settings_.jitter_timestamps_ms * 1e-3;
    std::uniform_real_distribution<double> d(std::max(-a, -a - stamp_offset_s_), std::min(a, a - stamp_offset_s_));
    stamp_offset_s_ += d(jitter_rng_);
  }
  const double t = unix_t0 + s.time_s + stamp_offset_s_;
  if (last_stamp_s_ >= 0) {
    const double spacing = t - last_stamp_s_;
    spacing_min_s_ = sent_ > 1 ? std::min(spacing_min_s_, spacing) : spacing;
    spacing_max_s_ = sent_ > 1 ? std::max(spacing_max_s_, spacing) : spacing;
  }
  last_stamp_s_ = t;
  m.timestamp_sec = static_cast<std::uint32_t>(t);
  m.timestamp_nanosec = static_cast<std::uint32_t>((t - static_cast<double>(m.timestamp_sec)) * 1e9);
  m.has_ipo = true;
  m.has_overlay = m.has_tracking = true;
  m.overlay = OverlayType::Joint;
  m.tracking_performance = session == SessionState::CommandingActive ? 1.0 : 0.0;
  if (commanding(session)) {
    m.ipo_q.present = true;
    for (int i = 0; i < kJointCount; ++i) m.ipo_q.value[i] = ipo[i];
    m.has_command_mode = true;
    m.command_mode = ClientCommandMode::JointPosition;
  }
  std::array<std::uint8_t, kMaxDatagram> out{};
  const std::size_t n = encode(settings_.version, m, out);
  if (n > 0) socket_.send({out.data(), n}, settings_.client);
  last_ = m;
  ++sent_;
}

SimSessionSummary SimulatedController::run(const std::atomic<bool>& stop) {
  SimSessionSummary sum;
  if (settings_.cpu >= 0) try_pin_to_cpu(settings_.cpu);
  if (settings_.realtime_priority > 0) try_realtime_priority(settings_.realtime_priority);
  const double period_s = settings_.send_period_ms * 1e-3;
  const int rm = settings_.receive_multiplier;
  const double unix_t0 =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() - cell_.time_s();
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));

  SessionState session = SessionState::MonitoringWait;
  ConnectionQuality quality = ConnectionQuality::Poor;
  int good = 0, missed = 0, in_state = 0;
  bool awaiting = false, got = false;
  std::uint32_t awaiting_sequence = 0;
  // The command as the cell follows it: with a multiplier the client's command is reached over
  // rm periods, as the cabinet's interpolator would, so each period's step stays within v_max·T.
  RobotCommand cmd;
  cmd.q_rad = cell_.state().q_commanded_rad;
  cmd.brush_on = cell_.state().brush_output;
  JointVector ramp_from = cmd.q_rad, target = cmd.q_rad;
  int ramp_k = rm;
  // The application's own motion under the overlay is a position hold: its interpolator commands
  // the pose held from the overlay's start, whatever the client commands (fri-protocol.md §4).
  // A client's overlay is its command minus this; reporting the last command here instead made an
  // overlay client's ipo + offset accumulate (issue 15).
  JointVector ipo = cmd.q_rad;

  // One datagram from the client, if one comes within timeout_us; false when none did.
  const auto receive_one = [&](long timeout_us) {
    std::array<std::uint8_t, kMaxDatagram + 1> buf{};
    Endpoint from;
    const long n = socket_.receive(buf, from, timeout_us);
    if (n <= 0) return false;
    if (from.address != settings_.client.address) return true;  // only the configured client is heard
    CommandMessage c;
    const std::span<const std::uint8_t> bytes{buf.data(), static_cast<std::size_t>(std::min<long>(n, buf.size()))};
    if (!decode(settings_.version, bytes, c)) {
      ++sum.malformed;
      // A client of the other version is not silence: counted, so the summary can say so.
      const Version other = settings_.version == Version::V2_7 ? Version::V1_15 : Version::V2_7;
      if (decode(other, bytes, c)) {
        ++sum.other_version;
        sum.other_version_from = from;
      }
      return true;
    }
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (settings_.drop_replies_after_s >= 0 && t >= settings_.drop_replies_after_s) {
      ++sum.replies_ignored;
      return true;
    }
    ++sum.replies;
    reflected_ = c.header.sequence;
    // Only the answer to the message that asked for it counts, for the quality and for the robot:
    // a reply to an earlier message came after its period and is dropped, as a cabinet drops it.
    // Taken, it made two of the client's steps one (both replies read in one period of a starved
    // controller), beyond v_max·T, and the cell stopped for it (issue 15, 1 ms on a loaded machine).
    if (!awaiting || c.header.reflected_sequence != awaiting_sequence) {
      ++sum.replies_late;
      return true;
    }
    got = true;
    if (commanding(session) && c.has_command_data && c.q.present) {
      ramp_from = cmd.q_rad;
      for (int i = 0; i < kJointCount; ++i) target[i] = c.q.value[i];
      ramp_k = 0;
      if (rm == 1) {
        ramp_k = 1;
        cmd.q_rad = target;
      }
    }
    bool brush = false;
    if (commanding(session) && brush_write(c, brush)) cmd.brush_on = brush;
    return true;
  };

  auto tick = start;
  while (true) {
    if (awaiting) {
      if (got) {
        ++good;
        missed = 0;
      } else if (sum.replies > 0) {  // before the client's first reply there is no session to lose
        ++missed;
        ++sum.missed;
        sum.longest_missed_run = std::max<std::uint64_t>(sum.longest_missed_run, static_cast<std::uint64_t>(missed));
        if (missed >= settings_.fair_after_missed) good = 0;
      }
      awaiting = false;
      ++in_state;
    }
    // Quality from the recent replies; the session from the quality and the application.
    // `good` counts replies in a row; a single late one (missed < fair_after) keeps the quality.
    if (missed >= settings_.poor_after_missed)
      quality = ConnectionQuality::Poor;
    else if (missed >= settings_.fair_after_missed)
      quality = ConnectionQuality::Fair;
    else if (missed == 0)
      quality = good >= settings_.excellent_after ? ConnectionQuality::Excellent
                : good >= settings_.ready_after   ? ConnectionQuality::Good
                                                  : ConnectionQuality::Fair;
    // A cabinet lets a session command only at GOOD quality or better (fri-protocol.md §4: FAIR is
    // "insufficient for command mode"): a quality that falls before the overlay has started sends
    // the session back to MONITORING_WAIT, so COMMANDING_WAIT and the entry into COMMANDING_ACTIVE
    // are always at GOOD or better. Once commanding, a falling quality is reported, and the
    // session ends when replies stay missing (the client's supervisor stops on it first).
    const bool good_enough = quality >= ConnectionQuality::Good;
    // A safety stop (the drives off: a refused command, an e-stop) aborts the robot application's
    // motion, and the position hold that carries the overlay with it: the session leaves
    // commanding for MONITORING_READY (the connection itself is as good as it was) and reports the
    // stop in its safety state and drives. This application does not start its motion again while
    // the stop lasts; capek-sim has no reset input, so the rest of the session is monitoring.
    // Before (issue 15) it stayed COMMANDING_ACTIVE at EXCELLENT with the drives off.
    const RobotState& robot = cell_.state();
    const bool robot_ready = robot.safety == SafetyState::Normal && robot.drives_active();
    const SessionState before = session;
    if (commanding(session) && !robot_ready) {
      session = good_enough ? SessionState::MonitoringReady : SessionState::MonitoringWait;
      ++sum.motion_aborts;
    } else if (session == SessionState::MonitoringWait && good_enough) {
      session = SessionState::MonitoringReady;
    } else if ((session == SessionState::MonitoringReady || session == SessionState::CommandingWait) && !good_enough) {
      session = SessionState::MonitoringWait;
    } else if (session == SessionState::MonitoringReady && in_state >= settings_.commanding_after && robot_ready) {
      session = SessionState::CommandingWait;
    } else if (session == SessionState::CommandingWait && in_state >= settings_.active_after) {
      session = SessionState::CommandingActive;
    }
    if (session != before) in_state = 0;
    if (session == SessionState::CommandingWait && before != SessionState::CommandingWait) {
      // The overlay starts where the robot stands, and the position hold holds that pose.
      target = ramp_from = ipo = cmd.q_rad;
      ramp_k = rm;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (stop.load()) sum.end = "stopped";
    if (missed >= settings_.idle_after_missed) sum.end = "replies missing";
    if (sum.replies == 0 && elapsed >= settings_.await_s) sum.end = "no client";
    if (settings_.session_s > 0 && elapsed >= settings_.session_s) sum.end = "duration";
    if (!sum.end.empty()) break;

    if (commanding(session) && ramp_k < rm) {
      ++ramp_k;
      cmd.q_rad = ramp_from + (target - ramp_from) * (static_cast<double>(ramp_k) / rm);
    }
    cell_.step(cmd);
    sum.states_seen[static_cast<int>(session)] = true;
    send_monitor(session, quality, unix_t0, ipo);
    ++sum.messages;
    if (sent_ % static_cast<std::uint64_t>(rm) == 0) {
      awaiting = true;
      got = false;
      awaiting_sequence = sequence_ - 1;
    }

    // Replies until the next period. A controller that was itself held up (a stall of this
    // process or of the machine) slips its clock rather than sending a burst the client could
    // not have answered in time: that is its overrun, not a missed reply.
    tick += period;
    if (Clock::now() >= tick) {
      ++sum.overruns;
      tick = Clock::now() + period;
    }
    while (true) {
      const auto now = Clock::now();
      if (now >= tick) break;
      receive_one(std::chrono::duration_cast<std::chrono::microseconds>(tick - now).count());
    }
    // What arrived while this thread was late for its tick still arrived in time.
    while (receive_one(0)) {
    }
  }
  // The end of the session: IDLE, a few times (the client never answers it).
  for (int k = 0; k < settings_.idle_messages; ++k) {
    cell_.step(cmd);
    send_monitor(SessionState::Idle, ConnectionQuality::Poor, unix_t0, ipo);
    sum.states_seen[0] = true;
    std::this_thread::sleep_for(period);
  }
  sum.cell_stop = cell_.stop_reason();
  sum.stamp_spacing_min_s = spacing_min_s_;
  sum.stamp_spacing_max_s = spacing_max_s_;
  return sum;
}

}  // namespace capek::fri
