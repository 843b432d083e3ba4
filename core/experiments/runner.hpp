#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "experiments/parameters.hpp"
#include "experiments/plot_spec.hpp"
#include "experiments/run_phase.hpp"
#include "link/robot_link.hpp"
#include "loop/control_loop.hpp"
#include "model/robot_description.hpp"
#include "record/meta_json.hpp"
#include "record/sample.hpp"
#include "session/activity_note.hpp"
#include "session/session.hpp"
#include "sim/cell_settings.hpp"
#include "util/json.hpp"
#include "util/phrase.hpp"

namespace capek {

class SimulatedCell;
class ExperimentContext;

// A line of report.md: a metric, what this run measured and what the thesis reports for it.
struct ReportRow {
  std::string metric, measured, thesis;
};

// One thesis experiment. An instance serves one run: run() may keep what evaluate() needs.
// Everything common — parameters, confirmation, the stop check, recording, abort, the summary
// and the report — is the runner's (run_experiment), so a procedure holds only its own logic.
class Procedure {
 public:
  virtual ~Procedure() = default;
  virtual std::string name() const = 0;            // "joint-step"
  virtual std::string summary() const = 0;         // one line for `capek experiment --list`
  virtual std::string thesis_section() const = 0;  // "9.3"
  virtual std::vector<ParamSpec> spec() const = 0;
  virtual std::string_view default_yaml() const = 0;  // resources/experiments/NAME.yaml, compiled in
  // What the cell must carry (on the real robot: what the operator mounts) and where the run starts.
  virtual ToolMount tool(const Params& p) const = 0;
  virtual JointVector start_pose(const Params& p) const = 0;
  // The controller the run starts with, from the one given (--settings, or the defaults).
  virtual ControllerSettings settings(const Params&, const ControllerSettings& base) const { return base; }
  // How long run() takes as planned [s], from the start pose on: its holds, levels and moves
  // (planned_move_s), so the runner can publish the run's progress as a fraction. An estimate (a
  // move waits for its trajectory, the cycles round up), never shown above 1.
  virtual double planned_s(const Params& p, const RobotDescription& robot) const = 0;
  // Why these parameters cannot run on this robot at this period (empty: they can), asked before
  // anything moves; e.g. a step beyond what one period at v_max travels.
  virtual Phrase check(const Params&, const RobotDescription&, double /*period_s*/) const { return {}; }
  // The brush motor runs during the run (the confirmation says so).
  virtual bool uses_brush(const Params&) const { return false; }
  // The motions and stimuli. Every ExperimentContext call that runs cycles returns false once the
  // run must end (aborted, stopped, link lost): return then.
  virtual void run(ExperimentContext& ctx) = 0;
  // Metrics from what was recorded, which may be cut short: members of the JSON object `metrics`
  // (in the order they are added; NaN for what could not be measured, written as null), and the
  // rows of report.md.
  virtual void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& metrics,
                        std::vector<ReportRow>& report) = 0;
  // The report's figures (the thesis's), asked after evaluate(): samples.csv columns over the
  // windows this run used, metrics as points or reference lines. Only what was recorded.
  virtual std::vector<PlotSpec> plots(const ExperimentContext&) const { return {}; }
};

// The registry: every procedure, in thesis order.
std::vector<std::string> experiment_names();
std::unique_ptr<Procedure> make_procedure(const std::string& name);  // null when unknown
// Parameters: the compiled-in defaults, then each "key=value" override in order. The first
// error, as "file:line:column: key.path: msg" or "key: msg", in `error`, and as data in `problem`.
std::optional<Params> experiment_params(const Procedure& p, const std::vector<std::string>& overrides,
                                        std::string* error, ParamProblem* problem = nullptr);

// The cell a procedure needs, from `base` (tool mount set; the shoe stays where base puts it).
CellSettings experiment_cell_settings(const Procedure& p, const Params& params, CellSettings base);
const ToolDescription& experiment_tool(ToolMount mount);

struct ExperimentHooks {
  // Polled every cycle: true → hold under a latched software stop, output marked aborted.
  std::function<bool()> should_abort;
  // Called once the run is confirmed, between two cycles, before the loop takes the run's settings
  // and tool (the console mounts the procedure's tool on its simulated cell here, not before the
  // question: the loop keeps cycling while it is open, compensating the tool it has).
  std::function<void()> confirmed;
  std::function<void(const std::string&)> progress;  // phase by phase, for a panel or a log
  std::function<void(const RunPhase&)> phase;         // the same as data, for a display to word
  // The run's progress, 0–1, non-decreasing: the record's time against the procedure's plan
  // (the start move included), called when it has grown by 0.5 % or more; 1 once a run has
  // completed (its summary and report written), never for a refused or aborted one.
  std::function<void(double fraction)> fraction;
  // Draws the procedure's plots into out_dir once samples.csv and summary.json are written
  // (report/: capek::report::render_plots); returns the files written, which report.md links, and
  // sets *error when some could not be drawn. Unset: no plots (the core cannot draw).
  std::function<std::vector<std::string>(const std::string& out_dir, const std::vector<PlotSpec>& plots,
                                         std::string* error)>
      render_plots;
};

struct ExperimentOutcome {
  bool refused = false;  // nothing moved and nothing was written
  bool completed = false;
  bool aborted = false;
  std::string reason;  // why refused or aborted: to_string(why)
  ActivityNote why;    // the same as data
  std::uint64_t samples = 0, drops = 0;
  std::vector<std::string> plots;  // the PNG files written in out_dir
  std::string plot_error;          // why some plots are missing, or empty
  // The procedure's metrics (evaluate()), the object summary.json holds as "metrics"; null when
  // refused. For a front end to show without reading summary.json back.
  nlohmann::ordered_json metrics;
};

// summary.json's document for a run that was not refused: the experiment, how it ended, its
// parameters and `outcome.metrics`. run_experiment writes it; the CLI prints the same.
nlohmann::ordered_json experiment_summary(const Procedure& procedure, const Params& params,
                                          const ExperimentOutcome& outcome);

// The common run, as an activity of `session` (its one loop; the session's Asker confirms):
// refuses while a stop is latched, for parameters the robot cannot run, or without confirmation;
// records every cycle to out_dir (samples.csv with the controller columns, t from the run's start;
// meta.json with the parameters); gives the loop the procedure's settings and `tool`; moves to the
// start pose; runs the procedure; writes summary.json and report.md, marked aborted when it was.
// Afterwards the loop runs the settings it had before, compliance on, the brush off, no injected
// wrench; the tool stays `tool` (the caller puts its own back).
ExperimentOutcome run_experiment(Procedure& procedure, const Params& params, Session& session,
                                 const ToolDescription& tool, const std::string& out_dir, RunMeta meta,
                                 const ExperimentHooks& hooks);

// What a procedure sees while it runs: the loop, the cycles it runs, what has been recorded.
class ExperimentContext {
 public:
  ControlLoop& loop() { return session_.loop(); }
  const ControlLoop& loop() const { return session_.loop(); }
  SimulatedCell* cell() const { return session_.cell(); }  // the simulated cell's hook, null on the real robot
  const Params& params() const { return params_; }
  const RobotDescription& robot() const { return session_.robot(); }
  double period_s() const { return period_s_; }
  double now() const;  // s since the record began, of the next cycle

  // Runs cycles for `seconds`; `each(t)` before each one (t: that cycle's time).
  bool run_for(double seconds, const std::function<void(double t)>& each = {});
  // A joint move through the loop (planned within v_max), then `settle_s` of holding.
  bool move_to(const JointVector& q, double velocity_fraction = 0.3, double settle_s = 0.5);
  // A step input (ControlLoop::step_to: the loop commands q itself, through its limits and its
  // supervisor); false, the run ended with the loop's reason, when the loop refuses it.
  bool step_to(const JointVector& q);
  void set_brush(bool on) { session_.loop().request_brush(on); }
  bool submit_settings(const ControllerSettings& s);
  void progress(const RunPhase& phase) const;
  // A named instant (the record's time now), for evaluate().
  void mark(const std::string& name);
  std::optional<double> mark_time(const std::string& name) const;

  bool ended() const { return ended_; }
  bool aborted() const { return aborted_; }
  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<double>& times() const { return times_; }  // each sample's cycle time, as now()
  // One column over [t0, t1).
  std::vector<double> column(const std::function<double(const Sample&)>& f, double t0, double t1) const;
  std::vector<double> times_in(double t0, double t1) const;

 private:
  friend ExperimentOutcome run_experiment(Procedure&, const Params&, Session&, const ToolDescription&,
                                          const std::string&, RunMeta, const ExperimentHooks&);
  ExperimentContext(Session& session, const Params& params, const ExperimentHooks& hooks)
      : session_(session), params_(params), hooks_(hooks) {}
  bool cycle_once();
  void record();
  void end(ActivityNote reason);
  void report_fraction();

  Session& session_;
  const Params& params_;
  const ExperimentHooks& hooks_;
  class Recorder* recorder_ = nullptr;
  double t_start_ = 0, period_s_ = 0.01;
  double planned_s_ = 0, reported_fraction_ = 0;  // the whole run's plan; the fraction last reported
  bool ended_ = false, aborted_ = false;
  ActivityNote reason_;
  std::vector<Sample> samples_;
  std::vector<double> times_;
  std::vector<std::pair<std::string, double>> marks_;
};

// ExperimentContext::move_to's duration as planned: the trajectory (JointTrajectory::duration at
// these limits), the cycle that plans it and the settling hold.
double planned_move_s(const RobotDescription& robot, const JointVector& from, const JointVector& to,
                      double velocity_fraction = 0.3, double settle_s = 0.5, double period_s = 0.01);

// Report formatting: a number with `digits` significant digits and its unit ("0.662 s"), "—" for NaN.
std::string fmt(double v, const char* unit = "", int digits = 3);

}  // namespace capek
