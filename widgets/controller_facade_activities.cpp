// ControllerFacade, the activity runner: experiments and the calibration, each an activity of the
// console's one session, run on the worker (controller_facade.cpp has the worker and publishing).
#include <QCoreApplication>

#include "calibration/payload_identification.hpp"
#include "config/named_poses.hpp"
#include "controller_facade.hpp"
#include "gui_asker.hpp"
#include "report_plots.hpp"
#include "result_text.hpp"
#include "run_meta.hpp"
#include "texts.hpp"

namespace capek::console {

bool ControllerFacade::start_experiment(const QString& name, const std::vector<std::string>& overrides,
                                        const QString& out_dir, Confirm confirm, QString* error) {
  if (activity_busy()) {
    if (error) *error = tr("an experiment, a calibration or a cleaning is already running");
    return false;
  }
  const auto procedure = make_procedure(name.toStdString());
  if (!procedure) {
    if (error) *error = tr("unknown experiment '%1'").arg(name);
    return false;
  }
  ParamProblem why;
  auto params = experiment_params(*procedure, overrides, nullptr, &why);
  if (!params) {
    if (error) *error = Texts::param_problem(why);
    return false;
  }
  experiment_name_ = name.toStdString();
  experiment_params_ = std::make_unique<Params>(std::move(*params));
  experiment_dir_ = out_dir.toStdString();
  confirm_ = std::move(confirm);
  abort_experiment_ = false;
  experiment_progress_ = 0;
  {
    std::lock_guard<std::mutex> lock(phase_mutex_);
    phase_.reset();
  }
  experiment_phase_ = ExperimentPhase::Pending;  // the worker takes it from here
  return true;
}

QString ControllerFacade::experiment_phase_text() const {
  std::lock_guard<std::mutex> lock(phase_mutex_);
  return phase_ ? Texts::run_phase(*phase_) : QString();
}

// A procedure's tool (none, the extended flange, the brush) is mounted on the simulated cell by
// building it anew where the arm is; the console's own mount comes back the same way after.
void ControllerFacade::rebuild_cell(CellSettings settings, const JointVector& q) {
  std::string why;
  auto cell = SimulatedCell::create(robot_, settings, q, &why);
  if (!cell) return;  // the cell it has keeps running; the runner reports a tool mismatch as model error
  cell->set_partner_jumper(partner_jumper_);
  for (const auto& [source, pressed] : estops_) cell->set_estop(source, pressed);
  link_->replace(std::make_unique<SimLink>(*cell, options_.realtime));
  session_->set_cell(cell.get());
  cell_ = std::move(cell);  // the old cell goes only now: the link that stepped it is gone
}

// An experiment as an activity of the console's session: the runner gives the session's loop the
// procedure's settings and tool, asks through the GuiAsker (the loop holds meanwhile) and cycles
// the session, which publishes every cycle as when idle. Afterwards the loop takes the console's
// tool and the operator's latest settings back; a stop that ended the run stays latched.
void ControllerFacade::run_experiment_now() {
  experiment_phase_ = ExperimentPhase::Running;
  auto procedure = make_procedure(experiment_name_);
  const Params params = *experiment_params_;
  const ToolDescription& tool = experiment_tool(procedure->tool(params));
  const ControllerSettings settings = procedure->settings(params, active_settings());
  RunMeta meta = console_meta("capek-console", robot_, tool, settings, cell_settings_.seed);
  meta.program_name = "capek-console experiment " + experiment_name_;
  if (fri_) meta.extra.emplace_back("robot_link", link_->description());
  // The procedure's tool is mounted on the simulated cell once the run is confirmed (the runner
  // gives the loop that tool's compensation in the same cycle), and the console's own after it.
  const bool remount = cell_ && procedure->tool(params) != cell_settings_.tool;
  bool remounted = false;

  ExperimentHooks hooks;
  hooks.should_abort = [this] { return abort_experiment_.load() || quit_.load(); };
  hooks.confirmed = [&] {
    if (!remount) return;
    rebuild_cell(experiment_cell_settings(*procedure, params, cell_settings_), session_->state().q_rad);
    remounted = true;
  };
  hooks.phase = [this](const RunPhase& phase) {
    std::lock_guard<std::mutex> lock(phase_mutex_);
    phase_ = phase;
  };
  hooks.fraction = [this](double f) { experiment_progress_ = f; };
  hooks.render_plots = report::render_plots;  // the same files as `capek experiment`
  const Confirm confirm = confirm_;
  GuiAsker asker(this, [confirm](const Question& q) { return confirm && confirm(q); });
  session_->set_asker(&asker);
  const ExperimentOutcome r = capek::run_experiment(*procedure, params, *session_, tool, experiment_dir_, meta, hooks);
  session_->set_asker(nullptr);
  if (remounted) rebuild_cell(cell_settings_, session_->state().q_rad);
  session_->loop().submit_tool(current_tool());
  {
    // The latest settings the operator applied (the runner put back those it found).
    std::lock_guard<std::mutex> lock(settings_mutex_);
    session_->loop().submit_settings(submitted_);
  }
  const QString summary = experiment_summary_text(r);
  const QString dir = r.refused ? QString() : QString::fromStdString(experiment_dir_);
  const bool completed = r.completed;
  experiment_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(
      this, [this, completed, summary, dir] { Q_EMIT experimentFinished(completed, summary, dir); },
      Qt::QueuedConnection);
}

ToolDescription ControllerFacade::current_tool() const {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  return applied_tool_ ? *applied_tool_ : *tool_;
}

ToolDescription ControllerFacade::active_tool() const {
  return current_tool();
}

bool ControllerFacade::apply_tool(const ToolDescription& tool, QString* error) {
  if (activity_busy()) {  // an experiment runs its procedure's tool; the calibration measures the tool
    if (error) *error = tr("an experiment, a calibration or a cleaning is running");
    return false;
  }
  // The tool file's own checks (masses, centres of mass, the parts), through its text: a tool the
  // loop takes is one that could have been loaded.
  const auto checked = load_tool_yaml_text(tool_yaml(tool), tool.name + ".yaml");
  if (!checked.ok()) {
    if (error) *error = Texts::config_errors(checked.errors);
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(settings_mutex_);
    applied_tool_ = *checked.value;
  }
  session_->loop().submit_tool(*checked.value);
  return true;
}

std::vector<JointVector> ControllerFacade::plan_calibration(const CalibrationPoseSettings& s, QString* why) const {
  const JointVector q = history_.size() > 0 ? history_.latest().q_rad : named_pose(options_.pose.toStdString()).value();
  Phrase reason;
  auto poses = calibration_poses(robot_, s, q, &reason);
  if (why) *why = Texts::phrase(reason);
  return poses;
}

bool ControllerFacade::start_calibration(const CalibrationRunSettings& s, ConfirmPose confirm, QString* error) {
  if (activity_busy()) {
    if (error) *error = tr("an experiment, a calibration or a cleaning is already running");
    return false;
  }
  if (const Phrase why = check_calibration_settings(s); !why.empty()) {
    if (error) *error = Texts::phrase(why);
    return false;
  }
  calibration_settings_ = s;
  confirm_pose_ = std::move(confirm);
  abort_calibration_ = false;
  calibration_phase_ = ExperimentPhase::Pending;  // the worker takes it from here
  return true;
}

// The calibration as an activity of the console's session, like an experiment: the core's
// run_calibration asks every move through the GuiAsker (the loop holds meanwhile) and cycles the
// session; a run that moved and did not complete leaves the arm holding under a latched stop.
void ControllerFacade::run_calibration_now() {
  calibration_phase_ = ExperimentPhase::Running;
  const CalibrationRunSettings s = calibration_settings_;
  std::vector<PayloadObservation> pass;
  bool pass_brush = false;
  CalibrationProgress last;
  PayloadEstimate estimate;
  auto report = [this](const CalibrationProgress& p, int recorded, const PayloadEstimate& e) {
    QMetaObject::invokeMethod(
        this, [this, p, recorded, e] { Q_EMIT calibrationProgress(p, recorded, e); }, Qt::QueuedConnection);
  };
  CalibrationHooks hooks;
  hooks.should_abort = [this] { return abort_calibration_.load() || quit_.load(); };
  // The running estimate is the current pass's (the motor-off pass, then the running one).
  auto enter_pass = [&](bool brush) {
    if (brush == pass_brush) return;
    pass.clear();
    estimate = PayloadEstimate{};
    pass_brush = brush;
  };
  hooks.progress = [&](const CalibrationProgress& p) {
    enter_pass(p.brush_on);
    last = p;
    report(p, static_cast<int>(pass.size()), estimate);
  };
  hooks.recorded = [&](const CalibrationPoseRecord& rec) {
    enter_pass(rec.brush_on);
    pass.push_back(rec.observation);
    if (pass.size() >= 6) {
      const PayloadEstimate raw = identify_payload(pass, s.no_tool);
      estimate = s.baseline && raw.ok ? subtract_baseline(raw, *s.baseline) : raw;
    } else {
      estimate = PayloadEstimate{};
    }
    report(last, static_cast<int>(pass.size()), estimate);
  };
  const ConfirmPose confirm = confirm_pose_;
  GuiAsker asker(this, [confirm](const Question& q) {
    return confirm && q.target && confirm(q.pose, q.poses, q.brush_on, *q.target);
  });
  session_->set_asker(&asker);
  const CalibrationRunResult r = run_calibration(*session_, s, hooks);
  session_->set_asker(nullptr);
  calibration_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(
      this, [this, r] { Q_EMIT calibrationFinished(r); }, Qt::QueuedConnection);
}

}  // namespace capek::console
