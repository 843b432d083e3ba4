#include "console_link.hpp"

#include <cmath>

namespace capek::console {

ConsoleLink::ConsoleLink(std::unique_ptr<RobotLink> link, fri::FriLink* fri, double console_period_s,
                         std::function<void()> before_receive, std::function<void(const RobotState&)> held)
    : link_(std::move(link)),
      fri_(fri),
      console_period_s_(console_period_s),
      before_receive_(std::move(before_receive)),
      held_(std::move(held)) {}

void ConsoleLink::replace(std::unique_ptr<RobotLink> link) {
  link_ = std::move(link);
  carry_time_ = true;
}

bool ConsoleLink::receive(RobotState& state) {
  for (;;) {
    if (before_receive_) before_receive_();
    if (!link_->receive(state)) {
      have_last_ = false;
      period_refused_ = false;  // the next session says its own period
      refused_period_s_ = 0;
      return false;
    }
    if (carry_time_) {
      // A new cell starts its clock at zero: continue from the last state the session saw.
      time_offset_s_ = last_time_s_ + link_->period_s() - state.time_s;
      carry_time_ = false;
    }
    state.time_s += time_offset_s_;
    if (!fri_) break;
    // The robot's period is its session's (the FRI application's send period): as the CLI does,
    // the console follows it where its controller settings are valid at it, and refuses the
    // session otherwise, here by never commanding it. The link knows the period from the
    // session's first message.
    const double robot_period_s = link_->period_s();
    if (!fri::session_period_matches(robot_period_s, console_period_s_) && follow_ &&
        !fri::session_period_matches(robot_period_s, refused_period_s_)) {
      Phrase why;
      if (follow_(robot_period_s, &why))
        console_period_s_ = robot_period_s;
      else
        refused_period_s_ = robot_period_s;
    }
    period_refused_ = !fri::session_period_matches(robot_period_s, console_period_s_);
    const bool monitoring = static_cast<bool>(monitor_);
    if (!monitoring && !period_refused_ && state.session == SessionState::CommandingActive) break;
    link_->send(RobotCommand{state.q_commanded_rad, false});
    if (monitoring && !monitor_(state)) monitor_ = nullptr;
    have_last_ = false;
    if (held_) held_(state);
  }
  const auto now = std::chrono::steady_clock::now();
  jitter_us_ =
      have_last_ ? std::abs(std::chrono::duration<double>(now - received_).count() - link_->period_s()) * 1e6 : 0.0;
  received_ = now;
  have_last_ = true;
  last_time_s_ = state.time_s;
  return true;
}

}  // namespace capek::console
