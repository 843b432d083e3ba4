#include "fri/fri_link.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "fri/fri_codec.hpp"
#include "fri/fri_state_map.hpp"
#include "fri/realtime.hpp"

namespace capek::fri {
namespace {
// "10" rather than std::to_string's "10.000000".
inline std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}
}  // namespace
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}
std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}
bool commanding(SessionState s) {
  return s == SessionState::CommandingWait || s == SessionState::CommandingActive;
}

}  // namespace

void LatencyHistogram::add(double us) {
  const int bin = us < 0 ? 0 : static_cast<int>(std::min<double>(us, kBins));
  ++bins[bin];
  ++count;
}

double LatencyHistogram::percentile_us(double p) const {
  if (count == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(count)));
  std::uint64_t seen = 0;
  for (int i = 0; i <= kBins; ++i) {
    seen += bins[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return i + 1;
  }
  return kBins + 1;
}

FriLink::FriLink(const FriLinkSettings& settings) : settings_(settings) {}

FriLink::~FriLink() {
  stop();
}

bool FriLink::start(std::string* error) {
  std::string why;
  if (!socket_.open({settings_.bind_address, settings_.port}, &why)) {
    std::lock_guard lock(mutex_);
    error_ = "FRI: " + why;
    ended_ = true;
    if (error) *error = error_;
    return false;
  }
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  return true;
}

void FriLink::stop() {
  stopping_ = true;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  socket_.close();
}

void FriLink::end(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (!ended_) error_ = why;
    ended_ = true;
    stats_.session = SessionState::Idle;
  }
  in_session_ = false;
  cv_.notify_all();
}

void FriLink::reopen() {
  std::lock_guard lock(mutex_);
  reopen_requested_ = true;
  ended_ = false;
  error_.clear();
  state_ready_ = false;
}

void FriLink::run() {
  if (settings_.cpu >= 0) try_pin_to_cpu(settings_.cpu);
  if (settings_.realtime_priority > 0 && try_realtime_priority(settings_.realtime_priority)) {
    std::lock_guard lock(mutex_);
    stats_.realtime = true;
  }
  std::array<std::uint8_t, kMaxDatagram + 1> buffer{};
  std::int64_t wait_from_ns = now_ns(), last_rx_ns = 0;
  // reopen() clears the end at once; the thread's own session state follows here.
  const auto take_reopen = [&] {
    std::lock_guard lock(mutex_);
    if (reopen_requested_) {
      reopen_requested_ = false;
      in_session_ = false;
      wait_from_ns = now_ns();
    }
    return ended_;
  };
  while (!stopping_) {
    bool ended = take_reopen();
    // The deadline of this wait: the await time before a session, a few periods inside one.
    std::int64_t deadline_ns = wait_from_ns + static_cast<std::int64_t>(settings_.await_s * 1e9);
    if (in_session_) {
      const double period_ms = period_ms_ ? period_ms_ : settings_.expected_period_s * 1e3;
      deadline_ns = last_rx_ns + static_cast<std::int64_t>(settings_.receive_timeout_periods * period_ms * 1e6);
    }
    const std::int64_t t = now_ns();
    if (!ended && t >= deadline_ns) {
      end(in_session_ ? "FRI: no monitoring message for " + std::to_string(settings_.receive_timeout_periods) +
                            " periods (link lost)"
                      : "FRI: no monitoring message within " + seconds_text(settings_.await_s) + " s");
      continue;
    }
    // Short slices so stop() and reopen() are seen within 20 ms.
    const long timeout_us = ended ? 20000 : std::min<long>((deadline_ns - t) / 1000 + 1, 20000);
    Endpoint from;
    std::int64_t arrival_ns = 0;
    const long n = socket_.receive(buffer, from, timeout_us, &arrival_ns);
    if (n == 0) continue;
    if (n < 0) {
      end("FRI: receive failed");
      continue;
    }
    // The datagram's age when this thread got it: the latency counts from the kernel's arrival.
    const std::int64_t age_ns = arrival_ns > 0 ? std::max<std::int64_t>(0, realtime_ns() - arrival_ns) : 0;
    const std::int64_t rx_ns = now_ns() - age_ns;
    if (take_reopen()) continue;  // after the end nothing is answered, until reopen()
    if ((settings_.controller_address && from.address != settings_.controller_address) ||
        (in_session_ && !(from == peer_))) {
      std::lock_guard lock(mutex_);
      ++stats_.dropped_foreign;
      continue;
    }
    MonitorMessage m;
    if (!decode(settings_.version, {buffer.data(), static_cast<std::size_t>(std::min<long>(n, buffer.size()))}, m) ||
        !m.has_connection) {
      std::lock_guard lock(mutex_);
      ++stats_.dropped_malformed;
      continue;
    }
    if (m.session == SessionState::Idle) {
      // Never answered. After a session it is the session's end.
      if (in_session_) end("FRI: the controller ended the session (IDLE)");
      continue;
    }
    last_rx_ns = rx_ns;
    handle(m, from, rx_ns);
  }
}

void FriLink::handle(const MonitorMessage& m, const Endpoint& from, std::int64_t received_ns) {
  if (!in_session_) {
    in_session_ = true;
    peer_ = from;
    send_counter_ = 0;
    commanding_started_ = false;
    std::lock_guard lock(mutex_);
    ++stats_.sessions;
  }
  const bool is_commanding = commanding(m.session);
  const bool first_commanding = is_commanding && !commanding_started_;
  std::uint32_t send_period_ms;
  {
    std::lock_guard lock(mutex_);
    ++stats_.received;
    stats_.session = m.session;
    if (m.has_send_period && m.send_period_ms > 0) period_ms_ = m.send_period_ms;
    multiplier_ = m.has_receive_multiplier && m.receive_multiplier > 0 ? m.receive_multiplier : 1;
    send_period_ms = period_ms_;
    state_from_monitor(m, state_);
    if (m.has_timestamp) {
      const double ts = m.timestamp_sec + 1e-9 * m.timestamp_nanosec;
      if (!have_t0_) {
        have_t0_ = true;
        t0_ = ts;
      }
      state_.time_s = ts - t0_;
    }
  }
  // The SDK's rule: answer every receiveMultiplier-th message; the loop sees those only.
  if (++send_counter_ < multiplier_) return;
  send_counter_ = 0;

  RobotCommand cmd;
  {
    std::unique_lock lock(mutex_);
    if (!m.has_timestamp) state_.time_s = static_cast<double>(exchanges_) * period_s_locked();
    state_.cycle = exchanges_++;
    state_ready_ = true;
    command_ready_ = false;
    lock.unlock();
    cv_.notify_all();
    lock.lock();
    const double period_ms = send_period_ms ? send_period_ms : settings_.expected_period_s * 1e3;
    const auto deadline = Clock::time_point(std::chrono::nanoseconds(
        received_ns + static_cast<std::int64_t>(settings_.reply_deadline_fraction * period_ms * 1e6)));
    if (cv_.wait_until(lock, deadline, [&] { return command_ready_ || stopping_.load(); }) && command_ready_) {
      cmd = command_;
    } else {
      // The loop is late: hold where the interpolator is.
      ++stats_.late_commands;
      cmd.q_rad = state_.q_commanded_rad;
      cmd.brush_on = last_command_.brush_on;
    }
    command_ready_ = false;
    last_command_ = cmd;
  }
  CommandMessage c;
  fill_reply(m, cmd, first_commanding, c);
  std::array<std::uint8_t, kMaxDatagram> out{};
  const std::size_t size = encode(settings_.version, c, out);
  if (size == 0) return;  // cannot happen for a command built here; never sends garbage
  {
    std::lock_guard lock(mutex_);
    ++stats_.answered;  // counted before it leaves, so whoever sees the reply sees the count
  }
  const bool sent = socket_.send({out.data(), size}, from);
  commanding_started_ = is_commanding;
  std::lock_guard lock(mutex_);
  if (sent) stats_.latency.add(static_cast<double>(now_ns() - received_ns) * 1e-3);
}

void FriLink::fill_reply(const MonitorMessage& m, const RobotCommand& cmd, bool first_commanding, CommandMessage& c) {
  c.header = {kCommandMessageId, sequence_++, m.header.sequence};
  if (!commanding(m.session)) {
    // The monitoring reply: 1.x echoes the commanded position, 2.x is header only.
    if (settings_.version == Version::V1_15 && m.commanded_q.present) {
      c.has_command_data = true;
      c.q = m.commanded_q;
    }
    return;
  }
  c.has_command_data = true;
  c.q.present = true;
  if (first_commanding && m.ipo_q.present) {
    c.q = m.ipo_q;  // start from the interpolator: the loop's command was made for a monitoring state
  } else {
    for (int i = 0; i < kJointCount; ++i) c.q.value[i] = cmd.q_rad[i];
  }
  const ClientCommandMode mode = m.has_command_mode ? m.command_mode : ClientCommandMode::JointPosition;
  std::lock_guard lock(mutex_);
  if (mode == ClientCommandMode::Torque) {
    c.tau.present = true;
    for (int i = 0; i < kJointCount; ++i) c.tau.value[i] = torque_overlay_[i];
  } else if (mode == ClientCommandMode::Wrench) {
    c.has_wrench = true;
    for (int i = 0; i < 6; ++i) c.wrench[i] = wrench_overlay_[i];
  }
  add_brush_write(m, cmd.brush_on, c);
}

bool FriLink::receive(RobotState& state) {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return state_ready_ || ended_ || stopping_.load(); });
  state = state_;
  if (!state_ready_) {
    if (error_.empty()) error_ = "FRI: link stopped";
    return false;
  }
  state_ready_ = false;
  return true;
}

void FriLink::send(const RobotCommand& command) {
  {
    std::lock_guard lock(mutex_);
    command_ = command;
    command_ready_ = true;
  }
  cv_.notify_all();
}

double FriLink::period_s_locked() const {
  return period_ms_ ? period_ms_ * multiplier_ * 1e-3 : settings_.expected_period_s;
}

double FriLink::period_s() const {
  std::lock_guard lock(mutex_);
  return period_s_locked();
}

std::string FriLink::description() const {
  std::string d =
      std::string("KUKA FRI ") + to_string(settings_.version) + " client on port " + std::to_string(local_port());
  if (settings_.controller_address) d += ", controller " + Endpoint{settings_.controller_address, 0}.to_string();
  return d;
}

std::string FriLink::last_error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void FriLink::set_torque_overlay(const JointVector& tau_nm) {
  std::lock_guard lock(mutex_);
  torque_overlay_ = tau_nm;
}

void FriLink::set_wrench_overlay(const Wrench& wrench) {
  std::lock_guard lock(mutex_);
  wrench_overlay_ = wrench;
}

FriLinkStats FriLink::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace capek::fri
