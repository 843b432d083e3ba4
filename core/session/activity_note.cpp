#include "session/activity_note.hpp"

#include "session/session.hpp"

namespace capek {

ActivityNote ActivityNote::latched(Code c, const ControlLoop& loop) {
  return {c, latched_stop_text(loop), loop.supervisor().latched_cause(), Code::None};
}

std::string to_string(const ActivityNote& n) {
  using C = ActivityNote::Code;
  const std::string detail = to_string(n.detail);
  switch (n.code) {
    case C::None: return {};
    case C::Text: return detail;
    case C::StopsPending: return "a stop is latched (emergency stop or drives off): release and reset it first";
    case C::StopLatched: return "a stop is latched (" + detail + "): acknowledge it first";
    case C::NoAsker: return "no one to confirm it (a move must be confirmed before the robot moves)";
    case C::NotConfirmed: return "not confirmed";
    case C::StopWhileAsked: return "a stop was latched while the question was open: " + detail;
    case C::AbortedByOperator: return "aborted by the operator";
    case C::AskLinkEnded: return "the link ended: " + detail;
    case C::Stopped: return "stopped: " + detail;
    case C::LinkEnded: return "link ended: " + detail;
    case C::CannotRecord: return "cannot record: " + detail;
    case C::RecordingFailed: return "recording failed: " + detail;
    case C::Settings: return "settings: " + detail;
    case C::SettingsRefused: return "settings refused: " + detail;
    case C::MoveRefused: return "move refused: " + detail;
    case C::NoStrokes: return "the plan has no strokes";
    case C::OtherPeriod: return "the plan was made for another period";
    case C::CleaningSettings: return "cleaning settings: " + detail;
    case C::Controller: return "controller: " + detail;
    case C::MotionRefused: return "motion refused: " + detail;
    case C::NotResumed: return "not resumed: " + to_string(n.inner_note());
    case C::ShoeNotFound: return "the shoe was not found where its description has it: " + detail;
    case C::Ended: return "ended";
    case C::RefusedStopLatched: return "refused: a stop is latched (" + detail + "): acknowledge first";
    case C::PoseNotConfirmed: return "the move to pose " + std::to_string(n.index) + ": " + to_string(n.inner_note());
    case C::NotAtRest: return "the arm did not come to rest at pose " + std::to_string(n.index);
    case C::Disturbed:
      return "pose " + std::to_string(n.index) + " was disturbed in " + std::to_string(n.count) +
             " recordings in a row (its force changed by up to " + std::to_string(n.value) + " N)";
    case C::TimedOut: return "timed out";
  }
  return detail;
}

}  // namespace capek
