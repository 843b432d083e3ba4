#include "fri/fri_link.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "fri/fri_codec.hpp"
#include "fri/fri_state_map.hpp"
#include "fri/realtime.hpp"

namespace capek::fri {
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

FriLink::FriLink(const FriLinkSettings& settings)
    : settings_(settings), version_(settings.version), version_known_(!settings.detect_version) {}

FriLink::~FriLink() {
  stop();
}

bool FriLink::start(std::string* error) {
  Phrase why;
  std::lock_guard io(io_mutex_);
  if (!socket_.open({settings_.bind_address, settings_.port}, &why)) {
    std::lock_guard lock(mutex_);
    error_ = Phrase(CAPEK_PHRASE("link", "FRI: %1"), {why});
    ended_ = true;
    if (error) *error = to_string(error_);
    return false;
  }
  stopping_ = false;
  wait_from_ns_ = now_ns();
  {
    std::lock_guard lock(mutex_);
    refused_ = {};
  }
  loop_seen_ns_ = wait_from_ns_;
  keeper_ = std::thread([this] { keep(); });
  return true;
}

void FriLink::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  keeper_cv_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  // The loop's receive() sees stopping_ within one wait slice; the socket closes after it. It waits
  // without io_mutex_: once this holds it, the loop is out of that wait within a slice, and reads
  // nothing more (the socket closed).
  std::lock_guard io(io_mutex_);
  while (loop_waiting_) std::this_thread::sleep_for(std::chrono::microseconds(200));
  std::lock_guard lock(mutex_);
  pending_ = false;
  socket_.close();
}

void FriLink::end(Phrase why) {
  {
    std::lock_guard lock(mutex_);
    if (!ended_) error_ = std::move(why);
    ended_ = true;
    pending_ = false;
    in_hand_.valid = false;
    stats_.session = SessionState::Idle;
    in_session_ = false;  // under mutex_ too: the keeper reads it rescuing a message the loop holds
  }
}

void FriLink::reopen() {
  std::lock_guard lock(mutex_);
  reopen_requested_ = true;
  ended_ = false;
  error_ = {};
}

FriLink::Pumped FriLink::pump(bool for_loop, bool rescue) {
  std::array<std::uint8_t, kMaxDatagram + 1> buffer;
  while (true) {
    if (stopping_) return Pumped::Stopped;
    if (!for_loop && !rescue && loop_in_receive_) return Pumped::Yield;
    std::int64_t period_ns = 0;
    {
      // reopen() clears the end at once; the session state here follows.
      std::lock_guard lock(mutex_);
      if (reopen_requested_) {
        reopen_requested_ = false;
        in_session_ = false;
        wait_from_ns_ = now_ns();
        refused_ = {};
      }
      if (ended_) return Pumped::Ended;
      period_ns = period_ms_ ? period_ms_ * 1000000LL : static_cast<std::int64_t>(settings_.expected_period_s * 1e9);
    }
    // The deadline of this wait: the await time before a session, a few periods inside one.
    const std::int64_t deadline_ns = in_session_ ? last_rx_ns_ + settings_.receive_timeout_periods * period_ns
                                                 : wait_from_ns_ + static_cast<std::int64_t>(settings_.await_s * 1e9);
    const std::int64_t t = now_ns();
    // A message waiting is no silence of the controller's: this thread was late to read it (a
    // loaded machine; a 1 ms link's 5 periods are 5 ms), so it is read rather than the link ended.
    if (t >= deadline_ns && !(in_session_ && socket_.wait(0) > 0)) {
      // What came instead, if anything: a controller of another version is not silence.
      Phrase refused = phrase(refusal_report());
      if (refused.empty() && !in_session_)
        refused = Phrase(CAPEK_PHRASE("link", "nothing arrived on port %1"), {std::to_string(local_port())});
      const int periods = settings_.receive_timeout_periods;
      if (in_session_)
        end(refused.empty()
                ? Phrase(CAPEK_PHRASE("link", "FRI: no monitoring message for %1 periods (link lost)"), {periods})
                : Phrase(CAPEK_PHRASE("link",
                                      "FRI: no monitoring message for %1 periods (link lost); since the last "
                                      "one: %2"),
                         {periods, refused}));
      else
        end(refused.empty() ? Phrase(CAPEK_PHRASE("link", "FRI: no monitoring message within %1 s"),
                                     {Phrase::Arg::g(settings_.await_s)})
                            : Phrase(CAPEK_PHRASE("link", "FRI: no monitoring message within %1 s: %2"),
                                     {Phrase::Arg::g(settings_.await_s), refused}));
      return Pumped::Ended;
    }
    // Short slices so stop() and reopen() are seen within 20 ms, and the keeper gives the socket
    // back within a period.
    long timeout_us = std::min<long>((deadline_ns - t) / 1000 + 1, 20000);
    if (!for_loop) timeout_us = std::min<long>(timeout_us, period_ns / 1000 + 1);
    if (for_loop && settings_.busy_poll_us > 0 && in_session_) {
      // Sleep until shortly before the next message is due, then poll without sleeping.
      const std::int64_t due = last_rx_ns_ + period_ns, spin = settings_.busy_poll_us * 1000LL;
      if (t < due - spin)
        timeout_us = std::min<long>(timeout_us, (due - spin - t) / 1000);
      else if (t < due + spin)
        timeout_us = 0;
    }
    Endpoint from;
    std::int64_t arrival_ns = 0;
    long n = 0;
    if (for_loop) {
      // The wait without io_mutex_ (receive() holds it otherwise): a thread woken for a message but
      // not scheduled leaves the socket to the keeper, which answers what waits past its deadline.
      loop_waiting_ = true;
      io_mutex_.unlock();
      const int ready = socket_.wait(timeout_us);
      loop_waiting_ = false;
      if (ready > 0 && stall_hook_) stall_hook_(StallPoint::Waiting);
      io_mutex_.lock();
      if (stopping_ || !socket_.is_open()) return Pumped::Stopped;
      if (ready < 0) {
        end(Phrase(CAPEK_PHRASE("link", "FRI: receive failed")));
        return Pumped::Ended;
      }
      if (ready == 0) continue;
      n = socket_.receive(buffer, from, 0, &arrival_ns);  // 0: the keeper took it meanwhile
    } else if (rescue) {
      // Only what has waited past its deadline: a younger message is the loop's, which may yet run.
      std::int64_t waiting_ns = 0;
      const auto deadline = static_cast<std::int64_t>(settings_.reply_deadline_fraction * static_cast<double>(period_ns));
      if (!socket_.peek(&waiting_ns) || waiting_ns == 0 || realtime_ns() - waiting_ns < deadline) return Pumped::Yield;
      n = socket_.receive(buffer, from, 0, &arrival_ns);
    } else {
      n = socket_.receive(buffer, from, timeout_us, &arrival_ns);
    }
    if (n == 0) continue;
    if (n < 0) {
      end(Phrase(CAPEK_PHRASE("link", "FRI: receive failed")));
      return Pumped::Ended;
    }
    // The datagram's age when this thread got it: the latency counts from the kernel's arrival.
    const std::int64_t age_ns = arrival_ns > 0 ? std::max<std::int64_t>(0, realtime_ns() - arrival_ns) : 0;
    const std::int64_t rx_ns = now_ns() - age_ns;
    if (for_loop) {
      // Published before anything else is done with it, for the keeper should this thread stall.
      std::lock_guard lock(mutex_);
      in_hand_.valid = true;
      in_hand_.claimed = in_hand_.answered = false;
      in_hand_.rx_ns = rx_ns;
      in_hand_.from = from;
      in_hand_.size = static_cast<std::size_t>(std::min<long>(n, static_cast<long>(in_hand_.bytes.size())));
      std::copy_n(buffer.data(), in_hand_.size, in_hand_.bytes.data());
    }
    if (for_loop && stall_hook_) stall_hook_(StallPoint::Read);
    if ((settings_.controller_address && from.address != settings_.controller_address) ||
        (in_session_ && !(from == peer_))) {
      std::lock_guard lock(mutex_);
      ++stats_.dropped_foreign;
      ++refused_.foreign;
      refused_.foreign_from = from;
      refused_.foreign_in_session = in_session_;
      continue;
    }
    MonitorMessage m;
    if (!decode_datagram({buffer.data(), static_cast<std::size_t>(std::min<long>(n, buffer.size()))}, from, m))
      continue;
    if (m.session == SessionState::Idle) {
      // Never answered. After a session it is the session's end.
      if (in_session_) {
        end(Phrase(CAPEK_PHRASE("link", "FRI: the controller ended the session (IDLE)")));
        return Pumped::Ended;
      }
      std::lock_guard lock(mutex_);
      refused_from_locked(from);
      ++refused_.idle;
      continue;
    }
    last_rx_ns_ = rx_ns;
    if (!handle(m, from, rx_ns)) continue;
    if (for_loop) return Pumped::Cycle;
    // The keeper, for a loop that is away: the hold at once.
    std::lock_guard lock(mutex_);
    if (pending_ && rescue) ++stats_.held_for_stalled_loop;
    if (pending_) hold_locked();
  }
}

bool FriLink::decode_datagram(std::span<const std::uint8_t> bytes, const Endpoint& from, MonitorMessage& m) {
  constexpr std::array<Version, 2> kVersions = {Version::V1_15, Version::V2_7};
  std::array<const char*, 2> why{};
  std::array<bool, 2> decoded{};
  const int current = static_cast<int>(version_);
  if (version_known_) {
    decoded[current] = decode(version_, bytes, m, &why[current]);
    if (decoded[current] && m.has_connection) return true;  // the cycle's path: one decode
  }
  // Refused in the version, or none yet: the other version(s), to detect one (before a session) or
  // to say what the datagram looks like.
  MonitorMessage other;
  int clean = 0, clean_k = -1;
  for (int k = 0; k < 2; ++k) {
    if (version_known_ && k == current) continue;
    MonitorMessage attempt;
    decoded[k] = decode(kVersions[k], bytes, attempt, &why[k]);
    if (decoded[k] && attempt.has_connection) {
      if (++clean == 1) other = attempt;
      clean_k = k;
    }
  }
  if (settings_.detect_version && !in_session_ && clean == 1) {
    std::lock_guard lock(mutex_);
    if (version_known_) {
      detected_before_ = true;
      version_before_ = version_;
    }
    version_ = kVersions[clean_k];
    version_known_ = true;
    detected_from_ = from;
    m = other;
    return true;
  }
  std::lock_guard lock(mutex_);
  ++stats_.dropped_malformed;
  refused_from_locked(from);
  if (version_known_ && decoded[current]) {
    ++refused_.no_connection;
  } else if (!version_known_ && clean == 2) {
    ++refused_.ambiguous;
  } else if (!version_known_ && (decoded[0] || decoded[1])) {
    ++refused_.no_connection;
  } else {
    ++refused_.undecodable;
    for (int k = 0; k < 2; ++k)
      if (why[k]) refused_.why[k] = why[k];
    if (version_known_ && clean == 1) {
      ++refused_.other_version;
      refused_.other = kVersions[clean_k];
      ++stats_.dropped_other_version;
    }
  }
  return false;
}

void FriLink::refused_from_locked(const Endpoint& from) {
  if (refused_.datagrams++ > 0 && !(from == refused_.from)) refused_.several_ports = true;
  refused_.from = from;
}

namespace {
std::string address_text(std::uint32_t address) {
  std::string a = Endpoint{address, 0}.to_string();
  return a.substr(0, a.rfind(':'));
}
}  // namespace

LinkRefusals FriLink::refusals_locked() const {
  const Refused& r = refused_;
  LinkRefusals out;
  out.datagrams = r.datagrams;
  out.from = r.from.to_string();
  out.several_ports = r.several_ports;
  out.version = version_known_ ? to_string(version_) : "";
  out.undecodable = r.undecodable;
  for (int k = 0; k < 2; ++k)
    if (!version_known_ || k == static_cast<int>(version_)) out.why[static_cast<std::size_t>(k)] = r.why[static_cast<std::size_t>(k)];
  out.other_version = r.other_version;
  out.other = to_string(r.other);
  out.suggest_other = !settings_.detect_version;
  out.ambiguous = r.ambiguous;
  out.no_connection = r.no_connection;
  out.idle = r.idle;
  out.foreign = r.foreign;
  out.foreign_from = r.foreign_from.to_string();
  out.foreign_in_session = r.foreign_in_session;
  out.expected = r.foreign_in_session ? peer_.to_string() : address_text(settings_.controller_address);
  return out;
}

// The words are the console's too (Texts::fri_refusals): counts after the noun where a plural
// would be needed in Czech, the codec's reasons and the addresses as they are.
Phrase phrase(const LinkRefusals& r) {
  const auto datagrams_from = [](std::uint64_t n, const std::string& from) {
    return n == 1 ? Phrase(CAPEK_PHRASE("link", "1 datagram from %1"), {from})
                  : Phrase(CAPEK_PHRASE("link", "%1 datagrams from %2"), {n, from});
  };
  std::vector<Phrase> parts;
  if (r.datagrams > 0) {
    Phrase t = datagrams_from(r.datagrams, r.from);
    if (r.several_ports) t = Phrase(CAPEK_PHRASE("link", "%1 (and other ports)"), {t});
    const Phrase version = !r.version.empty() ? Phrase("FRI " + r.version) : Phrase(CAPEK_PHRASE("link", "FRI 1.15 or 2.7"));
    std::string reasons;  // the codec's own words
    for (int k = 0; k < 2; ++k) {
      if (!r.why[static_cast<std::size_t>(k)]) continue;
      if (!reasons.empty()) reasons += "; ";
      if (r.version.empty()) reasons += std::string(to_string(static_cast<Version>(k))) + ": ";
      reasons += r.why[static_cast<std::size_t>(k)];
    }
    std::vector<Phrase> said{t};
    const auto part = [&](std::uint64_t n, const Phrase& all, const Phrase& some) {
      if (n > 0) said.push_back(n == r.datagrams ? all : some);
    };
    const auto with_reasons = [&](Phrase p) {
      return reasons.empty() ? p : Phrase(CAPEK_PHRASE("list", "%1 (%2)"), {p, reasons});
    };
    part(r.undecodable, with_reasons(Phrase(CAPEK_PHRASE("link", "none an %1 monitoring message"), {version})),
         with_reasons(Phrase(CAPEK_PHRASE("link", "%1 not an %2 monitoring message"), {r.undecodable, version})));
    part(r.ambiguous, Phrase(CAPEK_PHRASE("link", "all decodable as both 1.15 and 2.7 (none taken)")),
         Phrase(CAPEK_PHRASE("link", "%1 decodable as both 1.15 and 2.7 (not taken)"), {r.ambiguous}));
    part(r.no_connection, Phrase(CAPEK_PHRASE("link", "all without connectionInfo")),
         Phrase(CAPEK_PHRASE("link", "%1 without connectionInfo"), {r.no_connection}));
    part(r.idle, Phrase(CAPEK_PHRASE("link", "all IDLE (the controller's FRI session has not started)")),
         Phrase(CAPEK_PHRASE("link", "%1 IDLE before a session"), {r.idle}));
    t = listed(said, ',');
    if (r.other_version > 0) {
      const bool all = r.other_version == r.undecodable;
      Phrase other =
          r.other == "2.7"
              ? (all ? Phrase(CAPEK_PHRASE("link", "they look like FRI 2.7 (length + CRC-32 framing)"))
                     : Phrase(CAPEK_PHRASE("link", "%1 of them look like FRI 2.7 (length + CRC-32 framing)"),
                              {r.other_version}))
              : (all ? Phrase(CAPEK_PHRASE("link", "they decode as FRI 1.15 (bare protobuf, no framing)"))
                     : Phrase(CAPEK_PHRASE("link", "%1 of them decode as FRI 1.15 (bare protobuf, no framing)"),
                              {r.other_version}));
      if (r.suggest_other) other = Phrase(CAPEK_PHRASE("link", "%1: try --fri %2 or --fri auto"), {other, r.other});
      t = listed({t, other});
    }
    parts.push_back(t);
  }
  if (r.foreign > 0) {
    const Phrase from = datagrams_from(r.foreign, r.foreign_from);
    parts.push_back(r.foreign_in_session
                        ? Phrase(CAPEK_PHRASE("link", "%1 refused: not the session's controller %2"), {from, r.expected})
                        : Phrase(CAPEK_PHRASE("link", "%1 refused: not the controller %2"), {from, r.expected}));
  }
  return listed(parts);
}

std::string to_string(const LinkRefusals& r) {
  return to_string(phrase(r));
}

std::string FriLink::refusals() const {
  return to_string(refusal_report());
}

LinkRefusals FriLink::refusal_report() const {
  std::lock_guard lock(mutex_);
  return refusals_locked();
}

bool FriLink::handle(const MonitorMessage& m, const Endpoint& from, std::int64_t received_ns) {
  std::lock_guard lock(mutex_);
  // The message the loop read, already answered by the keeper while the loop stalled with it: its
  // state is taken as every message's, but there is no reply left for the loop to give.
  const bool held_by_keeper = in_hand_.valid && in_hand_.answered && in_hand_.rx_ns == received_ns;
  if (in_hand_.valid && in_hand_.rx_ns == received_ns) in_hand_.valid = false;
  if (refused_.datagrams > 0 || refused_.foreign > 0) refused_ = {};  // counted since the last one accepted
  const bool new_session = !in_session_;
  if (!in_session_) {
    in_session_ = true;
    peer_ = from;
    session_peer_ = from;
    send_counter_ = 0;
    commanding_started_ = false;
    ++stats_.sessions;
  }
  ++stats_.received;
  stats_.session = m.session;
  if (m.has_send_period && m.send_period_ms > 0) period_ms_ = m.send_period_ms;
  multiplier_ = m.has_receive_multiplier && m.receive_multiplier > 0 ? m.receive_multiplier : 1;
  stats_.send_period_ms = period_ms_;
  stats_.receive_multiplier = multiplier_;
  state_from_monitor(m, state_);
  // Θ_c once this link commands: what it sent last, which the controller took. ipoData is the
  // robot application's own interpolator (the held pose under a position hold) and does not follow
  // the client (fri-protocol.md §4): a hold there would jump the robot back to it.
  if (commanding(m.session) && commanding_started_) state_.q_commanded_rad = last_sent_q_;
  state_.command_replaced = commanding(m.session) && commanding_started_ && last_reply_replaced_;
  // The time base is the controller's own cycles: its sequence counter times sendPeriod, not its
  // timestamps. A cabinet sends once a period; stamps spaced irregularly (3–16 ms apart instead of
  // 10, issue 15) made t_s jitter with them, and an experiment's last step window fell short of its
  // end. A datagram lost on the way still counts its period (the counter skips it); a counter that
  // stands, jumps back or restarts (a new session) counts one period, so time never runs back.
  const double step_s = period_ms_ ? period_ms_ * 1e-3 : settings_.expected_period_s;
  if (have_sequence_) {
    std::uint32_t skipped = m.header.sequence - last_sequence_;  // modulo 2^32
    if (new_session || skipped == 0 || skipped > kMaxSequenceGap) skipped = 1;
    time_s_ += skipped * step_s;
  }
  have_sequence_ = true;
  last_sequence_ = m.header.sequence;
  state_.time_s = time_s_;
  const std::int64_t period_ns = period_ns_locked();
  const auto deadline_ns =
      static_cast<std::int64_t>(settings_.reply_deadline_fraction * static_cast<double>(period_ns));
  // The SDK's rule: answer every receiveMultiplier-th message; the loop sees those only.
  if (++send_counter_ < multiplier_) {
    next_deadline_ns_ = received_ns + (multiplier_ - send_counter_) * period_ns + deadline_ns;
    return false;
  }
  send_counter_ = 0;
  if (held_by_keeper) {
    next_deadline_ns_ = received_ns + multiplier_ * period_ns + deadline_ns;
    return false;
  }
  if (pending_) hold_locked();  // the loop took this state without answering the previous one
  state_.cycle = exchanges_++;
  pending_ = true;
  pending_m_ = m;
  pending_from_ = from;
  pending_rx_ns_ = received_ns;
  pending_deadline_ns_ = received_ns + deadline_ns;
  pending_first_commanding_ = commanding(m.session) && !commanding_started_;
  pending_reader_ = std::this_thread::get_id();
  pending_hold_q_ = state_.q_commanded_rad;
  handed_ns_ = now_ns();
  next_deadline_ns_ = received_ns + multiplier_ * period_ns + deadline_ns;
  // The keeper sleeps until the deadline it expected; only a deadline well before that (the
  // period shrank, a message came early) needs it woken, still in time for the hold.
  if (pending_deadline_ns_ < keeper_wake_ns_ - (period_ns - deadline_ns) / 2) keeper_cv_.notify_all();
  return true;
}

void FriLink::hold_locked() {
  // Hold where the interpolator is. The brush keeps running over a late reply or two only while the
  // robot reports nothing wrong; a stopped robot, or a loop that stays away, switches it off (the
  // loop's own rule — requested, drives on, no stop — cannot be applied without the loop).
  RobotCommand cmd;
  cmd.q_rad = pending_hold_q_;
  cmd.brush_on = last_command_.brush_on && ++consecutive_holds_ <= kBrushHolds && state_.drives_active() &&
                 !state_.estop.any() && state_.safety == SafetyState::Normal;
  ++stats_.late_commands;
  last_reply_replaced_ = true;
  answer_locked(cmd);
}

void FriLink::answer_locked(const RobotCommand& cmd) {
  pending_ = false;
  CommandMessage c;
  fill_reply(pending_m_, cmd, pending_first_commanding_, c);
  std::array<std::uint8_t, kMaxDatagram> out;
  const std::size_t size = encode(version_, c, out);
  if (size == 0) return;  // cannot happen for a command built here; never sends garbage
  ++stats_.answered;      // counted before it leaves, so whoever sees the reply sees the count
  const bool sent = socket_.send({out.data(), size}, pending_from_);
  commanding_started_ = commanding(pending_m_.session);
  if (commanding_started_)
    for (int i = 0; i < kJointCount; ++i) last_sent_q_[i] = c.q.value[i];
  last_command_ = cmd;
  if (sent) stats_.latency.add(static_cast<double>(now_ns() - pending_rx_ns_) * 1e-3);
}

void FriLink::keep() {
  if (settings_.cpu >= 0) try_pin_to_cpu(settings_.cpu);
  const bool rt = settings_.realtime_priority > 0 && try_realtime_priority(settings_.realtime_priority);
  std::unique_lock lock(mutex_);
  stats_.realtime = rt;
  while (!stopping_) {
    const std::int64_t t = now_ns();
    if (pending_ && t >= pending_deadline_ns_) {
      hold_locked();  // the loop is late
      continue;
    }
    const std::int64_t period_ns = period_ns_locked();
    const auto deadline_ns =
        static_cast<std::int64_t>(settings_.reply_deadline_fraction * static_cast<double>(period_ns));
    // In receive() but not running (woken and not scheduled, or stalled with the message read): a
    // message past its deadline that nobody has answered gets the hold. The loop holds io_mutex_
    // only while it reads and handles, so the keeper can read one that still waits.
    std::int64_t rescue_wake = std::numeric_limits<std::int64_t>::max();
    if (!pending_ && !ended_ && in_session_ && loop_in_receive_) {
      if (rescue_in_hand_locked(t, deadline_ns)) continue;
      if (in_hand_.valid && !in_hand_.claimed) rescue_wake = in_hand_.rx_ns + deadline_ns;
      std::int64_t arrival_ns = 0;
      if (socket_.peek(&arrival_ns) && arrival_ns > 0) {
        const std::int64_t age_ns = realtime_ns() - arrival_ns;
        if (age_ns < deadline_ns) {
          rescue_wake = std::min(rescue_wake, t + deadline_ns - age_ns);
        } else {
          lock.unlock();
          const bool took = io_mutex_.try_lock();  // fails while the loop reads and handles
          if (took) {
            if (socket_.is_open()) pump(false, true);
            io_mutex_.unlock();
          }
          lock.lock();
          if (took) continue;
          rescue_wake = std::min(rescue_wake, t + std::max<std::int64_t>(period_ns / 20, 50000));
        }
      }
    }
    // Away: a message has waited unread for half its deadline and the loop is not in receive()
    // to read it (the console's worker at a dialog). The keeper reads and holds until it is back.
    std::int64_t arrival_ns = 0;
    if (!pending_ && !ended_ && !loop_in_receive_ && socket_.peek(&arrival_ns) &&
        (arrival_ns == 0 || realtime_ns() - arrival_ns >= deadline_ns / 2)) {
      lock.unlock();
      const bool took = io_mutex_.try_lock();  // fails only while the loop is entering receive()
      if (took) {
        if (!loop_in_receive_ && socket_.is_open()) pump(false);
        io_mutex_.unlock();
      }
      lock.lock();
      if (took) continue;
    }
    // Asleep until the deadline of the message the loop holds, or else of the next one expected:
    // in the normal cycle once a period, after the loop's reply.
    std::int64_t wake = 0;
    if (pending_)
      wake = pending_deadline_ns_;
    else if (stats_.session != SessionState::Idle)
      wake = next_deadline_ns_ > t ? next_deadline_ns_ : t + deadline_ns;
    else
      wake = t + std::max<std::int64_t>(deadline_ns, 20000000);
    wake = std::min(wake, rescue_wake);
    keeper_wake_ns_ = wake;
    keeper_cv_.wait_until(lock, Clock::time_point(std::chrono::nanoseconds(wake)));
    keeper_wake_ns_ = std::numeric_limits<std::int64_t>::max();
  }
}

bool FriLink::rescue_in_hand_locked(std::int64_t t, std::int64_t deadline_ns) {
  if (!in_hand_.valid || in_hand_.claimed || t < in_hand_.rx_ns + deadline_ns) return false;
  in_hand_.claimed = true;
  // The loop's own checks (pump(), handle()) on a copy: only a message it would answer is held.
  MonitorMessage m;
  if (!decode(settings_.version, {in_hand_.bytes.data(), in_hand_.size}, m) || !m.has_connection ||
      m.session == SessionState::Idle || !(in_hand_.from == peer_) ||
      (settings_.controller_address && in_hand_.from.address != settings_.controller_address))
    return false;
  const std::uint32_t multiplier = m.has_receive_multiplier && m.receive_multiplier > 0 ? m.receive_multiplier : 1;
  if (send_counter_ + 1 < multiplier) return false;
  pending_ = true;
  pending_m_ = m;
  pending_from_ = in_hand_.from;
  pending_rx_ns_ = in_hand_.rx_ns;
  pending_deadline_ns_ = in_hand_.rx_ns + deadline_ns;
  pending_first_commanding_ = commanding(m.session) && !commanding_started_;
  pending_reader_ = std::this_thread::get_id();
  // As handle() sets it: the commanded position, which is the last command sent once commanding.
  pending_hold_q_ = commanding(m.session) && commanding_started_ ? last_sent_q_ : state_.q_commanded_rad;
  ++stats_.held_for_stalled_loop;
  hold_locked();
  in_hand_.answered = true;
  return true;
}

void FriLink::fill_reply(const MonitorMessage& m, const RobotCommand& cmd, bool first_commanding, CommandMessage& c) {
  c.header = {kCommandMessageId, sequence_++, m.header.sequence};
  if (!commanding(m.session)) {
    // The monitoring reply: 1.x echoes the commanded position, 2.x is header only.
    if (version_ == Version::V1_15 && m.commanded_q.present) {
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
  loop_in_receive_ = true;
  Pumped r = Pumped::Stopped;
  {
    std::lock_guard io(io_mutex_);  // the keeper gives the socket back within a period
    if (socket_.is_open()) r = pump(true);
    state = state_;
  }
  loop_seen_ns_ = now_ns();
  loop_in_receive_ = false;
  if (r == Pumped::Cycle) return true;
  std::lock_guard lock(mutex_);
  if (error_.empty()) error_ = Phrase(CAPEK_PHRASE("link", "FRI: link stopped"));
  return false;
}

void FriLink::send(const RobotCommand& command) {
  const std::int64_t t = now_ns();
  loop_seen_ns_ = t;
  std::lock_guard lock(mutex_);
  if (!pending_) return;  // too late: the keeper has sent the hold (or the link ended)
  stats_.cycle.add(static_cast<double>(t - handed_ns_) * 1e-3);
  if (t > pending_deadline_ns_) {
    hold_locked();  // past the deadline, before the keeper woke: the hold, as if it had
    return;
  }
  if (pending_reader_ == std::this_thread::get_id()) ++stats_.answered_on_receiving_thread;
  consecutive_holds_ = 0;
  last_reply_replaced_ = pending_first_commanding_;  // that reply is the interpolator's position
  answer_locked(command);
}

double FriLink::period_s_locked() const {
  return period_ms_ ? period_ms_ * multiplier_ * 1e-3 : settings_.expected_period_s;
}

std::int64_t FriLink::period_ns_locked() const {
  return period_ms_ ? period_ms_ * 1000000LL : static_cast<std::int64_t>(settings_.expected_period_s * 1e9);
}

double FriLink::period_s() const {
  std::lock_guard lock(mutex_);
  return period_s_locked();
}

bool session_period_matches(double robot_period_s, double loop_period_s, Phrase* why) {
  if (std::abs(robot_period_s - loop_period_s) <= 1e-9) return true;
  if (why)
    *why = Phrase(CAPEK_PHRASE("link", "the robot's FRI period is %1 ms, the loop's %2 ms"),
                  {Phrase::Arg::g(1e3 * robot_period_s), Phrase::Arg::g(1e3 * loop_period_s)});
  return false;
}

std::string to_string(const LinkDescription& l) {
  std::string d = "KUKA FRI ";
  if (l.version.empty())
    d += "client (version to be detected)";
  else if (!l.detected_from.empty())
    d += l.version + " client (detected from " + l.detected_from + ")";
  else
    d += l.version + " client";
  d += " on port " + std::to_string(l.port);
  if (!l.controller.empty()) d += ", controller " + l.controller + (l.no_session_yet ? " (no session yet)" : "");
  return d;
}

std::string FriLink::description() const {
  return to_string(describe());
}

LinkDescription FriLink::describe() const {
  std::lock_guard lock(mutex_);
  LinkDescription d;
  if (!settings_.detect_version || version_known_) d.version = to_string(version_);
  if (settings_.detect_version && version_known_) d.detected_from = detected_from_.to_string();
  d.port = local_port();
  // The address the session came from once there is one (port included: a cabinet sends from its
  // own); before that the one configured, whose port is not known yet.
  if (session_peer_.address) {
    d.controller = session_peer_.to_string();
  } else if (settings_.controller_address) {
    d.controller = address_text(settings_.controller_address);
    d.no_session_yet = true;
  }
  return d;
}

std::optional<Version> FriLink::version() const {
  std::lock_guard lock(mutex_);
  if (!version_known_) return std::nullopt;
  return version_;
}

std::string FriLink::version_note() const {
  std::lock_guard lock(mutex_);
  if (!settings_.detect_version || !version_known_) return {};
  return std::string("FRI: detected ") + to_string(version_) + " from " + detected_from_.to_string() +
         (detected_before_ ? std::string(", before ") + to_string(version_before_) : std::string());
}

Phrase FriLink::last_error() const {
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
