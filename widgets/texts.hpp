#pragma once
#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <string>

#include "config/config_error.hpp"
#include "experiments/parameters.hpp"
#include "experiments/run_phase.hpp"
#include "link/robot_state.hpp"
#include "session/activity_note.hpp"
#include "session/session.hpp"
#include "shoe/shoe_shape.hpp"
#include "safety/supervisor.hpp"
#include "util/phrase.hpp"

namespace capek::fri {
struct LinkDescription;
struct LinkRefusals;
}
namespace capek {
enum class CheckHint : std::uint8_t;
}

namespace capek::console {

// Operator-facing names of the core's enumerations, translated (the core's own to_string()
// and describe() stay English for logs and files).
class Texts {
  Q_DECLARE_TR_FUNCTIONS(Texts)
 public:
  static QString reason(StopReason r);
  static QString safety(SafetyState s);
  static QString mode(OperationMode m);
  static QString drive(DriveState d);
  static QString session(SessionState s);
  static QString quality(ConnectionQuality q);
  static QString region(ShoeRegion r);
  // One stop cause in words, present tense ("smartPAD e-stop pressed", "A3 at 168,2 °, within
  // 2,0 ° of its limit 170,0 °"); every cause joined with "; " (cause_texts.cpp).
  static QString cause(const StopCause& c);
  static QString causes(const StopCauses& all);
  // The thesis procedures by id ("joint-step"): title, description and parameters (experiment_texts.cpp);
  // an unknown id shows the core's English (`english`) or the id itself.
  static QString experiment_title(const QString& name);
  static QString experiment_summary(const QString& name, const QString& english);
  static QString parameter_name(const QString& key);
  static QString parameter_help(const QString& experiment, const QString& key, const QString& english);
  // The experiment runner's texts as the core reports them, as data (run_texts.cpp): why an activity
  // was refused or ended, a run's phase, why a parameter value is not accepted ("step_rad: must be
  // within [0, 0,1], got 3"), and the question that starts an experiment (its plan).
  static QString activity_note(const ActivityNote& n);
  static QString run_phase(const RunPhase& p);
  static QString param_problem(const ParamProblem& p);
  static QString experiment_question(const Question& q);
  // The FRI link as the timing panel names it ("KUKA FRI 1.15 client on port 30200, controller …"),
  // from FriLink::describe() (link_texts.cpp).
  static QString fri_link(const fri::LinkDescription& d);
  // What the FRI link refused since the last accepted message (link_texts.cpp), "" when nothing.
  static QString fri_refusals(const fri::LinkRefusals& r);
  // What to do about a connection check's warn or fail (check_texts.cpp); `tool` for Calibrate.
  static QString check_hint(CheckHint h, const std::string& tool);
  // A phrase of the core (an error's detail: a refused move, a settings problem, a plan's reason) in
  // the operator's language, its numbers in the language's format (phrase_texts.cpp).
  static QString phrase(const Phrase& p);
  // A configuration file's error (config_texts.cpp): "file:12:5: controller.kp[2]: " as the core
  // writes it (the file's own words), then what is wrong in the operator's language; every error of
  // a file, one a line.
  static QString config_error(const ConfigError& e);
  static QString config_errors(const std::vector<ConfigError>& errors);
  // A figure in the current language's format (decimal comma in Czech).
  static QString number(double value, int decimals);
  // A duration as minutes and seconds, "2:05" (a recording's length).
  static QString minutes_seconds(double seconds);
  // A cleaning stroke or touch by the core's name ("across x=+35 mm", "toe front y=-10 mm",
  // "touch heel back", with ", first half"/", second half"), in the operator's language; a name of
  // another form as the core gives it.
  static QString stroke(const std::string& core_name);
  // What the console is connected to, as app/capek-console words it (context "main", before the
  // translator is installed, so in English): translated here, when shown.
  static QString connection(const QString& english);
  // "about 2 min 40 s", "about 45 s".
  static QString about_duration(double seconds);
  // A cleaning's question (Question::Kind::StartCleaning or ResumeCleaning) as the operator reads it:
  // the strokes, the time, the force, the brush; or from which stroke it resumes (`stroke_name`).
  static QString cleaning_question(const Question& q, double force_n, const QString& stroke_name);
};

}  // namespace capek::console
