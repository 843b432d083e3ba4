#include "experiments/runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "experiments/procedures.hpp"
#include "fri/fri_link.hpp"
#include "record/recorder.hpp"
#include "safety/supervisor.hpp"
#include "sim/simulated_cell.hpp"
#include "util/number_text.hpp"

namespace capek {

namespace {

using Factory = std::unique_ptr<Procedure> (*)();
constexpr Factory kFactories[] = {make_jacobian_check,  make_torque_model_error, make_joint_step,
                                  make_simulated_force, make_real_force,         make_brush_noise};

std::string md_escape(std::string s) {
  for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

// `plots`: each written file with its title.
std::string report_md(const Procedure& p, const Params& params, const ExperimentOutcome& o,
                      const std::vector<ReportRow>& rows,
                      const std::vector<std::pair<std::string, std::string>>& plots) {
  std::string s = "# " + p.name() + " (thesis " + p.thesis_section() + ")\n\n" + p.summary() + "\n\n";
  if (o.completed)
    s += "**Completed.**\n\n";
  else
    s += "**ABORTED: " + o.reason + ".** The metrics below are from what was recorded up to then.\n\n";
  s += "Samples: " + std::to_string(o.samples) + ", dropped: " + std::to_string(o.drops) + ".\n\n";
  s += "## Parameters\n\n| parameter | value |\n|---|---|\n";
  for (const auto& kv : params.for_meta()) {
    const std::string v = std::holds_alternative<double>(kv.value) ? number_text(std::get<double>(kv.value))
                                                                   : std::get<std::string>(kv.value);
    s += "| " + md_escape(kv.key) + " | " + md_escape(v) + " |\n";
  }
  s += "\n## Results beside the thesis\n\n| metric | this run | thesis |\n|---|---|---|\n";
  for (const auto& r : rows)
    s += "| " + md_escape(r.metric) + " | " + md_escape(r.measured) + " | " + md_escape(r.thesis) + " |\n";
  s += "\n## Plots\n\n";
  for (const auto& [file, title] : plots) s += "![" + title + "](" + file + ")\n\n";
  if (!o.plot_error.empty())
    s += "Some plots could not be drawn: " + o.plot_error + ".\n\n";
  else if (plots.empty())
    s += "No plots were rendered for this run.\n\n";
  s += "The record: samples.csv (shared/docs/sample-format.md) and meta.json beside this file; the metrics as "
       "numbers in summary.json.\n";
  return s;
}

}  // namespace

std::vector<std::string> experiment_names() {
  std::vector<std::string> names;
  for (Factory f : kFactories) names.push_back(f()->name());
  return names;
}

std::unique_ptr<Procedure> make_procedure(const std::string& name) {
  for (Factory f : kFactories) {
    auto p = f();
    if (p->name() == name) return p;
  }
  return nullptr;
}

std::optional<Params> experiment_params(const Procedure& p, const std::vector<std::string>& overrides,
                                        std::string* error, ParamProblem* problem) {
  auto fail = [&](const ParamProblem& why) {
    if (error) *error = to_string(why);
    if (problem) *problem = why;
    return std::nullopt;
  };
  auto loaded =
      load_params_yaml(p.default_yaml(), "<built-in resources/experiments/" + p.name() + ".yaml>", p.name(), p.spec());
  if (!loaded.ok()) return fail({ParamProblem::Code::File, {}, loaded.errors.front().to_string()});
  Params params = *loaded.value;
  for (const auto& o : overrides)
    if (const auto why = param_override_problem(params, p.spec(), o)) return fail(*why);
  return params;
}

CellSettings experiment_cell_settings(const Procedure& p, const Params& params, CellSettings base) {
  base.tool = p.tool(params);
  return base;
}

const ToolDescription& experiment_tool(ToolMount mount) {
  switch (mount) {
    case ToolMount::None: return *builtin_tool("none");
    case ToolMount::Flange: return *builtin_tool("flange");
    case ToolMount::Brush: break;
  }
  return *builtin_tool("brush");
}

JointVector pose_or_throw(const std::string& name) {
  const auto q = named_pose(name);
  if (!q) throw std::logic_error("no named pose " + name);
  return *q;
}

ControllerSettings thesis_gains(ControllerSettings s, ComplianceMode mode, double k) {
  const ControllerSettings defaults;
  s.mode = mode;
  s.stiffness[0] = s.stiffness[1] = s.stiffness[2] = k;
  s.kp = defaults.kp * (k / 1000.0);
  return s;
}

double planned_move_s(const RobotDescription& robot, const JointVector& from, const JointVector& to,
                      double velocity_fraction, double settle_s, double period_s) {
  JointTrajectory::Limits limits;
  limits.velocity_fraction = velocity_fraction;
  return JointTrajectory::duration(from, to, robot, limits) + period_s + settle_s;
}

std::string fmt(double v, const char* unit, int digits) {
  if (!std::isfinite(v)) return "—";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  std::string s = b;
  if (*unit) s += std::string(" ") + unit;
  return s;
}

nlohmann::ordered_json experiment_summary(const Procedure& procedure, const Params& params,
                                          const ExperimentOutcome& outcome) {
  nlohmann::ordered_json s;
  s["experiment"] = procedure.name();
  s["thesis_section"] = procedure.thesis_section();
  s["completed"] = outcome.completed;
  s["aborted"] = outcome.aborted;
  if (outcome.aborted) s["abort_reason"] = outcome.reason;
  s["samples"] = outcome.samples;
  s["drops"] = outcome.drops;
  nlohmann::ordered_json p = nlohmann::ordered_json::object();
  for (const auto& kv : params.for_meta())
    p[kv.key] = std::visit([](const auto& v) { return nlohmann::ordered_json(v); }, kv.value);
  s["parameters"] = std::move(p);
  s["metrics"] = outcome.metrics;
  return s;
}

// ---- the context ----

double ExperimentContext::now() const {
  return session_.state().time_s - t_start_;
}

void ExperimentContext::progress(const RunPhase& phase) const {
  if (hooks_.progress) hooks_.progress(to_string(phase));
  if (hooks_.phase) hooks_.phase(phase);
}

void ExperimentContext::mark(const std::string& name) {
  marks_.emplace_back(name, now());
}

std::optional<double> ExperimentContext::mark_time(const std::string& name) const {
  for (const auto& m : marks_)
    if (m.first == name) return m.second;
  return std::nullopt;
}

bool ExperimentContext::submit_settings(const ControllerSettings& s) {
  Phrase error;
  if (session_.loop().submit_settings(s, &error)) return true;
  end(ActivityNote::with(ActivityNote::Code::SettingsRefused, error));
  return false;
}

// Time against the plan; below 1 while it runs (it may outlast its plan), 1 is the runner's to say.
void ExperimentContext::report_fraction() {
  if (!hooks_.fraction || !(planned_s_ > 0)) return;
  const double f = std::min(0.99, now() / planned_s_);
  if (f >= reported_fraction_ + 0.005) {
    reported_fraction_ = f;
    hooks_.fraction(f);
  }
}

void ExperimentContext::end(ActivityNote reason) {
  if (!ended_) {
    ended_ = aborted_ = true;
    reason_ = std::move(reason);
  }
}

// The sample of the cycle just run, on the run's time base (now() before that cycle).
void ExperimentContext::record() {
  Sample s = session_.sample();
  s.t_s = times_.empty() ? 0.0 : times_.back();
  recorder_->push(s);
  samples_.push_back(s);
}

bool ExperimentContext::cycle_once() {
  if (ended_) return false;
  if (hooks_.should_abort && hooks_.should_abort()) {
    end(ActivityNote::with(ActivityNote::Code::AbortedByOperator));
    session_.loop().request_stop();
  }
  times_.push_back(now());
  const bool linked = session_.cycle();
  record();
  report_fraction();
  if (session_.loop().stopped()) {
    end(ActivityNote::latched(ActivityNote::Code::Stopped, session_.loop()));
    // Hold a moment so the record shows the stop, then end.
    for (int k = 0; k < 10 && linked; ++k) {
      times_.push_back(now());
      if (!session_.cycle()) break;
      record();
    }
    return false;
  }
  if (!linked) {
    end(ActivityNote::with(ActivityNote::Code::LinkEnded, session_.link_error()));
    return false;
  }
  return true;
}

bool ExperimentContext::run_for(double seconds, const std::function<void(double t)>& each) {
  const double t_end = now() + seconds;
  while (now() < t_end - 1e-9) {
    if (ended_) return false;
    if (each) each(now());
    if (!cycle_once()) return false;
  }
  return !ended_;
}

bool ExperimentContext::move_to(const JointVector& q, double velocity_fraction, double settle_s) {
  JointTrajectory::Limits limits;
  limits.velocity_fraction = velocity_fraction;
  session_.loop().move_to(q, limits);
  if (!cycle_once()) return false;  // the move is planned at this cycle's start
  if (session_.loop().last_move_refused()) {
    end(ActivityNote::with(ActivityNote::Code::MoveRefused, session_.loop().last_move_refusal()));
    return false;
  }
  while (!session_.loop().trajectory_done())
    if (!cycle_once()) return false;
  return run_for(settle_s);
}

bool ExperimentContext::step_to(const JointVector& q) {
  session_.loop().step_to(q);
  if (!cycle_once()) return false;  // the step is taken at this cycle's start
  if (session_.loop().last_move_refused()) {
    end(ActivityNote::text(session_.loop().last_move_refusal()));
    return false;
  }
  return true;
}

std::vector<double> ExperimentContext::column(const std::function<double(const Sample&)>& f, double t0,
                                              double t1) const {
  std::vector<double> v;
  for (std::size_t i = 0; i < samples_.size(); ++i)
    if (times_[i] >= t0 - 1e-9 && times_[i] < t1 - 1e-9) v.push_back(f(samples_[i]));
  return v;
}

std::vector<double> ExperimentContext::times_in(double t0, double t1) const {
  std::vector<double> v;
  for (double t : times_)
    if (t >= t0 - 1e-9 && t < t1 - 1e-9) v.push_back(t);
  return v;
}

// ---- the run ----

ExperimentOutcome run_experiment(Procedure& procedure, const Params& params, Session& session,
                                 const ToolDescription& tool, const std::string& out_dir, RunMeta meta,
                                 const ExperimentHooks& hooks) {
  ExperimentOutcome out;
  using C = ActivityNote::Code;
  auto refuse = [&](ActivityNote why) {
    out.refused = true;
    out.reason = to_string(why);
    out.why = std::move(why);
    return out;
  };
  ExperimentContext ctx(session, params, hooks);
  ControlLoop& loop = session.loop();
  const RobotDescription& robot = session.robot();
  const RobotState& state = session.state();
  if (state.estop.any() || !state.drives_active() || state.safety != SafetyState::Normal)
    return refuse(ActivityNote::with(C::StopsPending));
  if (loop.stopped()) return refuse(ActivityNote::latched(C::StopLatched, loop));
  const ControllerSettings before = loop.settings();
  const ControllerSettings settings = procedure.settings(params, before);
  if (const auto problems = settings.problems(); !problems.empty())
    return refuse(ActivityNote::with(C::Settings, problems.front().phrase()));
  // The one session-period rule (core/fri), as capek --robot, capek-sim and the console apply it.
  if (Phrase why; !fri::session_period_matches(session.period_s(), settings.period_s, &why))
    return refuse(ActivityNote::with(C::Settings, why));
  if (Phrase why = procedure.check(params, robot, session.period_s()); !why.empty())
    return refuse(ActivityNote::text(std::move(why)));
  const JointVector start = procedure.start_pose(params);
  const bool at_start = (state.q_rad - start).cwiseAbs().maxCoeff() < 1e-3;
  Question question;
  question.kind = Question::Kind::StartExperiment;
  question.activity = procedure.name();
  question.text = "Run " + procedure.name() + " (thesis " + procedure.thesis_section() + ")" +
                  (at_start ? "" : ", moving the robot to its start pose first") +
                  "; the robot moves under the procedure's control.";
  if (!at_start) question.target = start;
  question.brush_on = procedure.uses_brush(params);
  // The run as planned, the start move included (what the progress fraction is measured against).
  question.duration_s = procedure.planned_s(params, robot) +
                        (at_start ? 0.0 : planned_move_s(robot, state.q_rad, start, 0.3, 0.5, session.period_s()));
  if (ActivityNote why; !session.ask(question, hooks.should_abort, &why)) return refuse(std::move(why));
  if (hooks.confirmed) hooks.confirmed();

  Recorder recorder;
  meta.fault_codes = fault_code_table();
  if (meta.controller_mode.empty()) meta.controller_mode = to_string(settings.mode);
  for (auto& p : params.for_meta()) meta.parameters.push_back(p);
  meta.extra.emplace_back("experiment", procedure.name());
  std::string error;
  if (Phrase why; !recorder.start(out_dir, true, meta, &why)) return refuse(ActivityNote::with(C::CannotRecord, why));
  ctx.recorder_ = &recorder;
  // The run's own controller and tool, taken by the session's loop at its next cycle boundary.
  loop.submit_settings(settings);
  loop.submit_tool(tool);
  loop.set_injected_wrench(Wrench::Zero());
  loop.request_brush(false);
  // On a link where time passes meanwhile (a robot, a paced cell), one cycle before the run's
  // first: the state is fresh again after the recorder's start (files, meta.json, its thread:
  // 15–70 ms on the loop's thread, held by the link's keeper), and the record begins there. Its
  // first two rows were that far apart (issue 15: 80–90 ms). An unpaced cell waited for us.
  if (session.link().real_time()) session.cycle();
  ctx.t_start_ = state.time_s;
  ctx.period_s_ = session.period_s();
  ctx.planned_s_ = procedure.planned_s(params, robot) +
                   (at_start ? 0.0 : planned_move_s(robot, state.q_rad, start, 0.3, 0.5, ctx.period_s_));
  // The cycles' samples kept for the metrics, room made for them now: a vector growing on the
  // loop's thread copied all it held at each doubling, 30–40 ms at 2^13 and 2^14 samples of
  // 504 bytes, and at 1 ms the keeper held the robot through 40 periods of it (issue 15).
  const auto planned_cycles = static_cast<std::size_t>(1.25 * ctx.planned_s_ / ctx.period_s_) + 1000;
  ctx.samples_.reserve(planned_cycles);
  ctx.times_.reserve(planned_cycles);
  if (hooks.fraction) hooks.fraction(0);

  if (!at_start) {
    ctx.progress({RunPhase::Code::StartMove});
    loop.set_compliance(false);
    if (ctx.move_to(start)) loop.set_compliance(true);
    ctx.mark("start");
  }
  if (!ctx.ended_) {
    ctx.progress({RunPhase::Code::Running});
    loop.set_compliance(true);
    procedure.run(ctx);
  }
  // The session's loop goes on as it was before the run (a stop that ended it stays latched).
  loop.request_brush(false);
  loop.set_injected_wrench(Wrench::Zero());
  loop.set_compliance(true);
  loop.submit_settings(before);
  out.aborted = ctx.aborted_;
  out.completed = !ctx.aborted_;
  out.why = ctx.reason_;
  recorder.stop();
  out.samples = recorder.samples_written();
  out.drops = recorder.drops();
  if (!recorder.error().empty() && out.completed) {
    out.completed = false;
    out.aborted = true;
    out.why = ActivityNote::with(C::RecordingFailed, recorder.error());
  }
  out.reason = to_string(out.why);

  std::vector<ReportRow> rows;
  out.metrics = nlohmann::ordered_json::object();
  procedure.evaluate(ctx, out.metrics, rows);
  write_text_file_atomically(out_dir + "/summary.json", json_text(experiment_summary(procedure, params, out)) + "\n",
                             &error);
  std::vector<std::pair<std::string, std::string>> linked;
  if (hooks.render_plots) {
    ctx.progress({RunPhase::Code::Plots});
    const std::vector<PlotSpec> specs = procedure.plots(ctx);
    out.plots = hooks.render_plots(out_dir, specs, &out.plot_error);
    for (const auto& file : out.plots)
      for (const auto& spec : specs)
        if (spec.file == file) linked.emplace_back(file, spec.title);
  }
  write_text_file_atomically(out_dir + "/report.md", report_md(procedure, params, out, rows, linked), &error);
  if (out.completed && hooks.fraction) hooks.fraction(1);
  return out;
}

}  // namespace capek
