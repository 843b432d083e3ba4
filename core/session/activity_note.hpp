#pragma once
#include <string>
#include <utility>

#include "safety/stop_cause.hpp"
#include "util/phrase.hpp"

namespace capek {

class ControlLoop;

// Why an activity (an experiment, the calibration, a cleaning) was refused or ended, as data (issue
// 16): the runners report it so, to_string() words it in English for the command line, summary.json
// and logs, and the console words the same data in the operator's language. `detail` is another
// part's report inside the sentence (a settings problem, the link's error, a file's error): a Phrase,
// translated too where that part words it as one, shown as it is where it is verbatim. A latched stop carries its cause as figures too:
// `detail` is then latched_stop_text(), the English the console does not show.
struct ActivityNote {
  enum class Code {
    None,
    Text,              // detail alone, as is
    StopsPending,      // an e-stop pressed or the drives off: release and reset first
    StopLatched,       // a stop latched before it started: acknowledge first
    NoAsker,           // no one to confirm the question
    NotConfirmed,      // the question was answered no
    StopWhileAsked,    // a stop latched while the question was open
    AbortedByOperator,
    AskLinkEnded,      // the link ended while the question was open: detail
    Stopped,           // a stop latched during the run
    LinkEnded,         // the link ended during the run: detail
    CannotRecord,      // detail: the recorder's error
    RecordingFailed,   // detail: the recorder's error
    Settings,          // the run's controller settings are not valid: detail
    SettingsRefused,   // the loop refused them: detail
    MoveRefused,       // the loop refused a move: detail
    // The cleaning's own
    NoStrokes,         // the plan has none
    OtherPeriod,       // the plan was made for another control period
    CleaningSettings,  // the cleaning's settings are not valid: detail
    Controller,        // the cleaning's controller is not valid: detail
    MotionRefused,     // the loop refused a motion: detail
    NotResumed,        // the resume question's answer was no: `inner` (with detail and cause) says why
    ShoeNotFound,      // the touches did not find the shoe described: detail (the fit's reason)
    Ended,             // ended without another reason
    // The calibration's own
    RefusedStopLatched,  // a stop latched before it started: acknowledge first
    PoseNotConfirmed,    // the move to pose `index`: `inner` says why not
    NotAtRest,           // the arm did not come to rest at pose `index`
    Disturbed,           // pose `index` disturbed in `count` recordings in a row, its force changing by `value` N
    TimedOut,
  };
  ActivityNote(Code c = Code::None, Phrase d = {}, const StopCause& s = {}, Code in = Code::None, int i = 0)
      : code(c), detail(std::move(d)), cause(s), inner(in), index(i) {}
  Code code;
  Phrase detail;
  StopCause cause;  // StopLatched, StopWhileAsked, Stopped, RefusedStopLatched: the latched cause
  Code inner;       // NotResumed, PoseNotConfirmed: the question's answer (NotConfirmed, StopWhileAsked …)
  int index;        // the calibration's: the pose (1-based)
  int count = 0;    // Disturbed: the recordings
  double value = 0;  // Disturbed: the force's change [N]

  static ActivityNote text(Phrase s) { return {Code::Text, std::move(s), {}, Code::None}; }
  static ActivityNote with(Code c, Phrase d = {}) { return {c, std::move(d), {}, Code::None}; }
  // NotResumed for the question's answer `why`; inner_note() gives that answer back.
  static ActivityNote not_resumed(const ActivityNote& why) { return {Code::NotResumed, why.detail, why.cause, why.code}; }
  static ActivityNote pose_not_confirmed(int pose, const ActivityNote& why) {
    return {Code::PoseNotConfirmed, why.detail, why.cause, why.code, pose};
  }
  ActivityNote inner_note() const { return {inner, detail, cause, Code::None}; }
  // A code whose detail is the loop's latched stop: its English wording and its figures.
  static ActivityNote latched(Code c, const ControlLoop& loop);
  bool empty() const { return code == Code::None; }
};

// In English, as the runners have always worded it ("a stop is latched (…): acknowledge it first").
std::string to_string(const ActivityNote& n);

}  // namespace capek
