// The experiment runner's reports (core/experiments, core/session/activity_note.hpp) in the
// operator's words and numbers: the core gives codes and figures and words them in English for the
// command line and the files; the console words the same data here. A `detail` the core cannot type
// (another part's English) is shown as it is inside the translated sentence.
#include <QLocale>

#include "experiments/runner.hpp"
#include "language.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

// A parameter's bound or value as the operator types it, in the language's format.
QString figure(double v) {
  return Language::locale().toString(v, 'g', 10);
}

}  // namespace

QString Texts::activity_note(const ActivityNote& n) {
  using C = ActivityNote::Code;
  const QString d = phrase(n.detail);
  switch (n.code) {
    case C::None: return {};
    case C::Text: return d;
    case C::StopsPending:
      return tr("a stop is latched (emergency stop or drives off): release and reset it first");
    case C::StopLatched: return tr("a stop is latched (%1): acknowledge it first").arg(cause(n.cause));
    case C::NoAsker: return tr("no one to confirm it (a move must be confirmed before the robot moves)");
    case C::NotConfirmed: return tr("not confirmed");
    case C::StopWhileAsked: return tr("a stop was latched while the question was open: %1").arg(cause(n.cause));
    case C::AbortedByOperator: return tr("aborted by the operator");
    case C::AskLinkEnded: return tr("the link ended: %1").arg(d);
    case C::LinkEnded: return tr("link ended: %1").arg(d);
    case C::Stopped: return tr("stopped: %1").arg(cause(n.cause));
    case C::CannotRecord: return tr("cannot record: %1").arg(d);
    case C::RecordingFailed: return tr("recording failed: %1").arg(d);
    case C::Settings: return tr("settings: %1").arg(d);
    case C::SettingsRefused: return tr("settings refused: %1").arg(d);
    case C::MoveRefused: return tr("move refused: %1").arg(d);
    case C::MotionRefused: return tr("motion refused: %1").arg(d);
    case C::NoStrokes: return tr("the plan has no strokes");
    case C::OtherPeriod: return tr("the plan was made for another period");
    case C::CleaningSettings: return tr("cleaning settings: %1").arg(d);
    case C::Controller: return tr("controller: %1").arg(d);
    case C::NotResumed: return tr("not resumed: %1").arg(activity_note(n.inner_note()));
    case C::ShoeNotFound: return tr("the shoe was not found where its description has it: %1").arg(d);
    case C::Ended: return tr("ended");
    case C::RefusedStopLatched: return tr("refused: a stop is latched (%1): acknowledge first").arg(cause(n.cause));
    case C::PoseNotConfirmed:
      return tr("the move to pose %1: %2").arg(n.index).arg(activity_note(n.inner_note()));
    case C::NotAtRest: return tr("the arm did not come to rest at pose %1").arg(n.index);
    case C::Disturbed:
      return tr("pose %1 was disturbed in %2 recordings in a row (its force changed by up to %3 N)")
          .arg(n.index)
          .arg(n.count)
          .arg(number(n.value, 2));
    case C::TimedOut: return tr("timed out");
  }
  return d;
}

QString Texts::run_phase(const RunPhase& p) {
  using C = RunPhase::Code;
  switch (p.code) {
    case C::StartMove: return tr("moving to the start pose");
    case C::Running: return tr("running");
    case C::Plots: return tr("plots");
    case C::MotorOff: return tr("motor off");
    case C::MotorOn: return tr("motor on");
    case C::OntoShoe: return tr("onto the shoe");
    case C::BrushingShoe: return tr("brushing the shoe");
    case C::Axis: return tr("axis %1").arg(text(p.name));
    case C::ToPose: return tr("to %1").arg(text(p.name));
    case C::PushFlange:
      return tr("push the flange along %1").arg((p.sign > 0 ? QStringLiteral("+") : QStringLiteral("−")) + text(p.name));
    case C::Case: return tr("case %1, axis %2").arg(text(p.name), text(p.axis));
    case C::TrajectoryMove: return tr("T1: move %1").arg(p.index);
  }
  return {};
}

QString Texts::param_problem(const ParamProblem& p) {
  using C = ParamProblem::Code;
  const QString got = text(p.got);
  QString why;
  switch (p.code) {
    case C::None: return {};
    case C::File: return tr("the parameters file: %1").arg(got);  // file:line:column kept as it is
    case C::NotKeyValue: return tr("expected key=value, got '%1'").arg(got);
    case C::UnknownKey: why = tr("unknown parameter (expected one of: %1)").arg(text(p.allowed)); break;
    case C::OneValue: why = tr("expected one value, not a list"); break;
    case C::NoValue: why = tr("expected at least one value"); break;
    case C::NotMultiple:
      why = tr("expected a multiple of %1 values, got %2").arg(p.multiple).arg(p.count);
      break;
    case C::NotNumber: why = tr("expected a finite number, got '%1'").arg(got); break;
    case C::OutOfRange:
      why = tr("must be within [%1, %2], got %3").arg(figure(p.min), figure(p.max), got);
      break;
    case C::EmptyText: why = tr("expected a non-empty text"); break;
    case C::NotAChoice: why = tr("expected one of %1, got '%2'").arg(text(p.allowed), got); break;
  }
  // The key as the files and `capek experiment key=value` name it.
  return text(p.key) + QStringLiteral(": ") + why;
}

QString Texts::experiment_question(const Question& q) {
  const QString name = text(q.activity);
  const auto procedure = make_procedure(q.activity);
  const QString section = procedure ? text(procedure->thesis_section()) : QStringLiteral("?");
  // The target is set when the arm is not at the start pose yet (run_experiment).
  return q.target ? tr("Run %1 (thesis %2), moving the robot to its start pose first; the robot moves under the "
                       "procedure's control.")
                        .arg(name, section)
                  : tr("Run %1 (thesis %2); the robot moves under the procedure's control.").arg(name, section);
}

}  // namespace capek::console
