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
    link_error_.clear();
    return true;
  }
  link_error_ = link_.last_error();
  if (error) *error = "no state from the robot: " + link_error_;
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
  auto fail = [&](const std::string& reason) {
    if (asker_) asker_->withdraw();
    if (why) *why = reason;
    return false;
  };
  if (!asker_) return fail("no one to confirm it (a move must be confirmed before the robot moves)");
  asker_->ask(q);
  for (;;) {
    if (const auto a = asker_->answer()) {
      if (!*a) return fail("not confirmed");
      // The answer counts only if nothing stopped meanwhile: the robot must still be as it was asked about.
      if (loop_.stopped()) return fail("a stop was latched while the question was open: " + latched_stop_text(loop_));
      return true;
    }
    if (should_abort && should_abort()) return fail("aborted by the operator");
    if (!cycle()) return fail("the link ended: " + link_error_);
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
