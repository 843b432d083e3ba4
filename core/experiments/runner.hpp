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
#include "link/robot_link.hpp"
#include "loop/control_loop.hpp"
#include "model/robot_description.hpp"
#include "record/meta_json.hpp"
#include "record/sample.hpp"
#include "sim/cell_settings.hpp"
#include "util/json.hpp"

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
// error, as "file:line:column: key.path: msg" or "key: msg", in `error`.
std::optional<Params> experiment_params(const Procedure& p, const std::vector<std::string>& overrides,
                                        std::string* error);

// The cell a procedure needs, from `base` (tool mount set; the shoe stays where base puts it).
CellSettings experiment_cell_settings(const Procedure& p, const Params& params, CellSettings base);
const ToolDescription& experiment_tool(ToolMount mount);

struct ExperimentHooks {
  // Asked once, before anything moves, with what the run will do; false refuses the run. Required:
  // the CLI passes one that accepts (its operator started it on purpose), the console its
  // confirmation dialog.
  std::function<bool(const std::string& plan)> confirm;
  std::function<bool()> should_abort;  // polled every cycle: true → hold, output marked aborted
  // A stop latched outside the link's state (the console's own loop, its supervisor): the reason,
  // or empty. The runner itself checks the robot's e-stops, drives and safety state.
  std::function<std::string()> latched_stop;
  std::function<void(const std::string&)> progress;  // phase by phase, for a panel or a log
  // The run's progress, 0–1, non-decreasing: the record's time against the procedure's plan
  // (the start move included), called when it has grown by 0.5 % or more; 1 once a run has
  // completed (its summary and report written), never for a refused or aborted one.
  std::function<void(double fraction)> fraction;
  // After every cycle: the procedure's loop, the state it cycled on and the sample recorded, for a
  // live display (the console's plots, its stop banner); on the cycling thread, so keep it short.
  std::function<void(const ControlLoop& loop, const RobotState& state, const Sample& recorded)> cycled;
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
  std::string reason;  // why refused or aborted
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

// The common run: refuses while a stop is latched or without confirmation; records every cycle
// to out_dir (samples.csv with the controller columns, meta.json with the parameters); moves to
// the start pose; runs the procedure; writes summary.json and report.md, marked aborted when
// it was. `cell` is the simulated cell behind `link`, or null on the real robot.
ExperimentOutcome run_experiment(Procedure& procedure, const Params& params, RobotLink& link, SimulatedCell* cell,
                                 const RobotDescription& robot, const ControllerSettings& settings,
                                 const ToolDescription& tool, const std::string& out_dir, RunMeta meta,
                                 const ExperimentHooks& hooks);

// What a procedure sees while it runs: the loop, the cycles it runs, what has been recorded.
class ExperimentContext {
 public:
  ControlLoop& loop() { return *loop_; }
  const ControlLoop& loop() const { return *loop_; }
  SimulatedCell* cell() const { return cell_; }  // the simulated cell's hook, null on the real robot
  const Params& params() const { return params_; }
  const RobotDescription& robot() const { return robot_; }
  double period_s() const { return period_s_; }
  double now() const;  // s since the record began, of the next cycle

  // Runs cycles for `seconds`; `each(t)` before each one (t: that cycle's time).
  bool run_for(double seconds, const std::function<void(double t)>& each = {});
  // A joint move through the loop (planned within v_max), then `settle_s` of holding.
  bool move_to(const JointVector& q, double velocity_fraction = 0.3, double settle_s = 0.5);
  // Commands these joints instead of the loop's trajectory while nothing is stopped (a step input,
  // which a planned move would smooth); nullopt gives the loop its command back.
  void override_joints(const std::optional<JointVector>& q) { override_ = q; }
  void set_brush(bool on) { brush_ = on; }
  bool submit_settings(const ControllerSettings& s);
  void progress(const std::string& what) const;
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
  friend ExperimentOutcome run_experiment(Procedure&, const Params&, RobotLink&, SimulatedCell*,
                                          const RobotDescription&, const ControllerSettings&, const ToolDescription&,
                                          const std::string&, RunMeta, const ExperimentHooks&);
  ExperimentContext(RobotLink& link, SimulatedCell* cell, const RobotDescription& robot, const Params& params,
                    const ExperimentHooks& hooks)
      : link_(link), cell_(cell), robot_(robot), params_(params), hooks_(hooks) {}
  bool cycle_once();
  void end(const std::string& reason);
  void report_fraction();

  RobotLink& link_;
  SimulatedCell* cell_;
  const RobotDescription& robot_;
  const Params& params_;
  const ExperimentHooks& hooks_;
  std::unique_ptr<ControlLoop> loop_;
  class Recorder* recorder_ = nullptr;
  RobotState state_;
  double t_start_ = 0, period_s_ = 0.01;
  double planned_s_ = 0, reported_fraction_ = 0;  // the whole run's plan; the fraction last reported
  std::optional<JointVector> override_;
  bool brush_ = false, ended_ = false, aborted_ = false;
  std::string reason_;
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
