#include "session/session.hpp"

namespace capek {

Session::Session(RobotLink& link, const RobotDescription& robot, const ControllerSettings& settings,
                 const ToolDescription& tool, SimulatedCell* cell)
    : link_(link),
      robot_(robot),
      cell_(cell),
      loop_(robot, settings, SupervisorSettings{}, tool),
      command_(&initial_command_) {}

bool Session::start(std::string* error) {
  ended_ = !link_.receive(state_);
  if (!ended_) {
    link_error_ = {};
    return true;
  }
  link_error_ = link_.last_error();
  if (error) *error = "no state from the robot: " + to_string(link_error_);
  return false;
}

bool Session::cycle() {
  if (ended_) return false;  // no state to cycle on: start() or restart() first
  command_ = &loop_.cycle(state_);
  link_.send(*command_);
  if (observer_) observer_(*this);
  if (link_.receive(state_)) return true;
  ended_ = true;
  link_error_ = link_.last_error();
  loop_.notify_link_lost();
  return false;
}

bool Session::ask(const Question& q, const std::function<bool()>& should_abort, std::string* why) {
  ActivityNote note;
  const bool yes = ask(q, should_abort, &note);
  if (why && !yes) *why = to_string(note);
  return yes;
}

bool Session::ask(const Question& q, const std::function<bool()>& should_abort, ActivityNote* why) {
  using C = ActivityNote::Code;
  auto fail = [&](ActivityNote reason) {
    if (asker_) asker_->withdraw();
    if (why) *why = std::move(reason);
    return false;
  };
  if (!asker_) return fail(ActivityNote::with(C::NoAsker));
  asker_->ask(q);
  for (;;) {
    if (const auto a = asker_->answer()) {
      if (!*a) return fail(ActivityNote::with(C::NotConfirmed));
      // The answer counts only if nothing stopped meanwhile: the robot must still be as it was asked about.
      if (loop_.stopped()) return fail(ActivityNote::latched(C::StopWhileAsked, loop_));
      return true;
    }
    if (should_abort && should_abort()) return fail(ActivityNote::with(C::AbortedByOperator));
    if (!cycle()) return fail(ActivityNote::with(C::AskLinkEnded, link_error_));
  }
}

std::string latched_stop_text(const ControlLoop& loop) {
  if (!loop.stopped()) return {};
  const Supervisor& s = loop.supervisor();
  std::string text = describe(s.reason());
  if (!s.detail().empty()) text += " (" + std::string(s.detail()) + ")";
  return text;
}

}  // namespace capek
