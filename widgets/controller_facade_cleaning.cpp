// ControllerFacade, the shoe cleaning (issue 14): the core's plan_cleaning and run_cleaning as an
// activity of the console's one session, on the worker, like the experiments and the calibration
// (controller_facade_activities.cpp); its progress, normal force and coverage to the GUI.
#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "clean/cleaning_run.hpp"
#include "cleaning_figures.hpp"
#include "controller_facade.hpp"
#include "gui_asker.hpp"
#include "run_meta.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

// The roller the plan brushes with: the compensated tool's, else the built-in brush's.
RollerGeometry roller_of(const ToolDescription& tool) {
  if (tool.roller) return *tool.roller;
  if (ToolDescription::builtin().roller) return *ToolDescription::builtin().roller;
  return RollerGeometry{};
}

bool same_parts(const std::vector<ShoePrimitive>& a, const std::vector<ShoePrimitive>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].region != b[i].region ||
        !a[i].half_size_m.isApprox(b[i].half_size_m, 1e-12) || (a[i].centre_m - b[i].centre_m).norm() > 1e-12)
      return false;
  return true;
}

constexpr double kForceHistoryS = 30;  // the normal force the GUI keeps

// The settings' first problem as the panel shows it (without the planner's "cleaning settings:"),
// checked by both ways of planning before anything else: the check is quick.
bool settings_valid(const CleaningSettings& s, Phrase* why) {
  const auto p = s.validate();
  if (!p.empty() && why) *why = p.front();
  return p.empty();
}

// Any thread, with settings that are valid: the robot description is immutable; the roller and
// the period are the caller's.
std::optional<CleaningPlan> make_plan(const RobotDescription& robot, const ShoeDescription& shoe,
                                      const CleaningSettings& s, const RollerGeometry& roller, double period_s,
                                      Phrase* why) {
  if (shoe.mesh.triangles.empty()) {
    if (why) *why = Phrase(CAPEK_PHRASE("cleaning", "the shoe has no surface to brush"));
    return std::nullopt;
  }
  return capek::plan_cleaning(robot, shoe.mesh, shoe.pose, roller, s, period_s, why);
}

}  // namespace

std::optional<CleaningPlan> ControllerFacade::plan_cleaning(const ShoeDescription& shoe, const CleaningSettings& s,
                                                            QString* why) const {
  Phrase reason;
  auto plan = settings_valid(s, &reason) ? make_plan(robot_, shoe, s, roller_of(current_tool()), period_s_, &reason)
                                         : std::nullopt;
  if (!plan && why) *why = Texts::phrase(reason);
  return plan;
}

bool ControllerFacade::plan_cleaning_async(const ShoeDescription& shoe, const CleaningSettings& s, PlanDone done,
                                           QString* why) {
  if (planner_.joinable()) {
    if (why) *why = tr("a plan is being made: wait for it");
    return false;
  }
  // Settings that cannot be planned with are refused at once, not after a thread.
  if (Phrase problem; !settings_valid(s, &problem)) {
    if (why) *why = Texts::phrase(problem);
    return false;
  }
  planner_ = std::thread([this, shoe, s, roller = roller_of(current_tool()), period = period_s_.load(),
                          done = std::move(done)] {
    auto reason = std::make_shared<Phrase>();
    auto plan = std::make_shared<std::optional<CleaningPlan>>(make_plan(robot_, shoe, s, roller, period, reason.get()));
    // Dropped if the facade is gone; shutdown() joins this thread first, so `this` outlives it.
    QMetaObject::invokeMethod(
        this,
        [this, plan, reason, done] {
          if (planner_.joinable())
            planner_.join();  // it has nothing left to do but return (shutdown may have joined it)
          done(std::move(*plan), *reason);
        },
        Qt::QueuedConnection);
  });
  return true;
}

bool ControllerFacade::start_cleaning(const ShoeDescription& shoe, const CleaningSettings& s,
                                      const std::optional<ShoeShift>& shift, const QString& out_dir, Ask ask,
                                      QString* error) {
  auto refuse = [error](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!simulated() && shift && (shift->m.norm() > 0 || shift->yaw_rad != 0))
    return refuse(tr("the shoe's shift is the simulated cell's: on the robot the shoe is where it stands"));
  if (simulated() && shoe.primitives.empty())
    return refuse(tr("%1 is a scanned mesh: the simulated cell builds shoes from primitives only; brush it on the "
                     "robot")
                      .arg(QString::fromStdString(shoe.source)));
  if (activity_busy()) return refuse(tr("an experiment, a calibration or a cleaning is already running"));
  if (planner_.joinable()) return refuse(tr("a plan is being made: wait for it"));
  if (stopped()) return refuse(tr("the robot is stopped: acknowledge the stop first"));
  if (shift) {
    CellSettings c = cell_settings_;
    c.shoe_shift_m = shift->m;
    c.shoe_shift_yaw_rad = shift->yaw_rad;
    if (const auto p = validate(c); !p.empty()) return refuse(QString::fromStdString(p.front()));
  }
  auto job = std::make_unique<CleaningJob>();
  job->shoe = shoe;
  job->settings = s;
  job->shift = simulated() ? shift : std::nullopt;
  job->out_dir = out_dir.toStdString();
  job->ask = std::move(ask);
  // Busy from here: no other activity starts while the plan is being made. The bars are this
  // run's from here too (the worker runs no cleaning now, so the worker's figures are free).
  abort_cleaning_ = false;
  reset_cleaning_progress();
  cleaning_phase_ = ExperimentPhase::Planning;
  // Shared: std::function wants a copyable functor.
  std::shared_ptr<CleaningJob> handed = std::move(job);
  QString why;
  const bool planning = plan_cleaning_async(
      shoe, s,
      [this, handed](std::optional<CleaningPlan> plan, const Phrase& reason) {
        begin_cleaning(std::make_unique<CleaningJob>(std::move(*handed)), std::move(plan), reason);
      },
      &why);
  if (!planning) {
    cleaning_phase_ = ExperimentPhase::None;
    return refuse(why);
  }
  return true;
}

// GUI thread, with no cleaning on the worker: the progress the panel reads starts afresh.
void ControllerFacade::reset_cleaning_progress() {
  cleaning_progress_ = CleaningProgress{};
  cleaning_stroke_ = -1;
  cleaning_touch_ = -1;
  cleaning_touches_ = 0;
  cleaning_stroke_fraction_ = 0;
  cleaning_overall_ = 0;
  std::lock_guard<std::mutex> lock(phase_mutex_);
  cleaning_phase_text_.clear();
}

// A cleaning that ends before it starts: no plan, an Abort while it was being made, no coverage grid.
void ControllerFacade::end_cleaning_unstarted(ActivityNote why) {
  cleaning_result_ = CleaningResult{};
  cleaning_result_.refused = why.code != ActivityNote::Code::AbortedByOperator;
  cleaning_result_.aborted = !cleaning_result_.refused;
  cleaning_result_.why = std::move(why);
  reset_cleaning_progress();  // not the previous run's bars
  cleaning_phase_ = ExperimentPhase::None;
  Q_EMIT cleaningFinished();
}

// GUI thread, with the plan made off it: the run is handed to the worker (or ends here).
void ControllerFacade::begin_cleaning(std::unique_ptr<CleaningJob> job, std::optional<CleaningPlan> plan,
                                      const Phrase& why) {
  if (abort_cleaning_ || quit_)
    return end_cleaning_unstarted(ActivityNote::with(ActivityNote::Code::AbortedByOperator));
  if (!plan)
    return end_cleaning_unstarted(ActivityNote::text(Phrase(CAPEK_PHRASE("cleaning", "the plan cannot be made: %1"), {why})));
  job->plan = std::make_shared<const CleaningPlan>(std::move(*plan));
  try {
    job->coverage = std::make_unique<CoverageGrid>(job->shoe.mesh);
  } catch (const std::exception& e) {
    return end_cleaning_unstarted(ActivityNote::text(e.what()));
  }
  const ShoeDescription& shoe = job->shoe;
  // The GUI's own copies: the plan (shared, immutable), the cells (the grid's brushed flags are the
  // worker's; their changes come through the ring).
  cleaning_plan_gui_ = job->plan;
  coverage_cells_ = job->coverage->cells();
  coverage_brushed_.assign(coverage_cells_.size(), false);
  coverage_brushed_count_ = 0;
  CellSettings planned = cell_settings_;
  planned.shoe_pose = shoe.pose;
  if (job->shift) {
    planned.shoe_shift_m = job->shift->m;
    planned.shoe_shift_yaw_rad = job->shift->yaw_rad;
  } else if (!simulated()) {
    planned.shoe_shift_m.setZero();
    planned.shoe_shift_yaw_rad = 0;
  }
  coverage_shoe_pose_ = simulated() ? planned.actual_shoe_pose() : shoe.pose;
  normal_force_.clear();
  reset_cleaning_progress();
  cleaning_progress_.strokes = static_cast<int>(job->plan->strokes.size());
  cleaning_result_ = CleaningResult{};
  coverage_overflow_ = false;
  cleaning_job_ = std::move(job);
  cleaning_phase_ = ExperimentPhase::Pending;  // the worker takes it from here
  Q_EMIT cleaningStarted();
}

// The cleaning as an activity of the console's session: the cell gets the shoe first (nothing
// moves), then the core's run_cleaning asks through the GuiAsker (the loop holds meanwhile),
// cycles the session (which publishes every cycle as when idle) and, after a stop, waits cycling
// for the Acknowledge and asks to resume. The cell keeps the shoe afterwards.
void ControllerFacade::run_cleaning_now() {
  cleaning_phase_ = ExperimentPhase::Running;
  CleaningJob& job = *cleaning_job_;
  const CleaningPlan& plan = *job.plan;
  const ToolDescription tool = current_tool();
  const RollerGeometry roller = roller_of(tool);
  Pose shoe_in_base = job.shoe.pose;
  if (cell_) {
    CellSettings c = cell_settings_;
    c.shoe_present = true;
    c.shoe_pose = job.shoe.pose;
    c.shoe_parts = job.shoe.primitives;
    c.shoe_shift_m = job.shift ? job.shift->m : Eigen::Vector3d::Zero();
    c.shoe_shift_yaw_rad = job.shift ? job.shift->yaw_rad : 0.0;
    const bool differs = !cell_settings_.shoe_present || !cell_settings_.shoe_pose.isApprox(c.shoe_pose, 1e-12) ||
                         !same_parts(cell_settings_.shoe_parts, c.shoe_parts) ||
                         (cell_settings_.shoe_shift_m - c.shoe_shift_m).norm() > 1e-12 ||
                         cell_settings_.shoe_shift_yaw_rad != c.shoe_shift_yaw_rad;
    if (differs) {
      // The shoe fields only: the GUI thread reads other fields (the seed) meanwhile.
      cell_settings_.shoe_present = true;
      cell_settings_.shoe_pose = c.shoe_pose;
      cell_settings_.shoe_parts = c.shoe_parts;
      cell_settings_.shoe_shift_m = c.shoe_shift_m;
      cell_settings_.shoe_shift_yaw_rad = c.shoe_shift_yaw_rad;
      rebuild_cell(c, session_->state().q_rad);  // time carried over by the ConsoleLink
    }
    shoe_in_base = cell_->settings().actual_shoe_pose();
  }
  // The 3D view: the shoe where it now is (over FRI: where the plan expects it).
  CellSettings shown = cell_ ? cell_->settings() : cell_settings_;
  if (!cell_) {
    shown.shoe_present = true;
    shown.shoe_pose = job.shoe.pose;
    shown.shoe_parts = job.shoe.primitives;
    shown.shoe_shift_m.setZero();
    shown.shoe_shift_yaw_rad = 0;
  }
  std::shared_ptr<const TriangleMesh> mesh;
  if (job.shoe.primitives.empty()) mesh = std::make_shared<const TriangleMesh>(job.shoe.mesh);
  QMetaObject::invokeMethod(
      this,
      [this, shown, mesh] {
        shown_cell_ = shown;
        shown_mesh_ = mesh;
        Q_EMIT cellChanged();
      },
      Qt::QueuedConnection);

  const ControllerSettings settings = active_settings();
  RunMeta meta = console_meta("capek-console", robot_, tool, settings, cell_settings_.seed);
  meta.program_name = "capek-console clean";
  meta.extra.emplace_back("shoe", job.shoe.source);
  if (cell_) {
    meta.extra.emplace_back("shoe_shift_m", std::vector<double>{cell_settings_.shoe_shift_m.x(),
                                                                cell_settings_.shoe_shift_m.y(),
                                                                cell_settings_.shoe_shift_m.z()});
    meta.extra.emplace_back("shoe_shift_yaw_deg", rad_to_deg(cell_settings_.shoe_shift_yaw_rad));
    meta.extra.emplace_back("leather_stiffness_n_per_m", cell_settings_.shoe_stiffness_n_per_m);
  } else {
    meta.extra.emplace_back("robot_link", link_->description());
  }

  // The overall fraction as the plan's stroke time done (the strokes before, and this one's part).
  std::vector<double> before(plan.strokes.size() + 1, 0.0);
  for (std::size_t i = 0; i < plan.strokes.size(); ++i) before[i + 1] = before[i] + plan.strokes[i].duration_s();
  CleaningHooks hooks;
  hooks.should_abort = [this] { return abort_cleaning_.load() || quit_.load(); };
  hooks.progress = [this](const std::string& what) {
    std::lock_guard<std::mutex> lock(phase_mutex_);
    cleaning_phase_text_ = what;
  };
  hooks.fraction = [this, &plan, &before](int stroke, double f, double) {
    const auto k = static_cast<std::size_t>(std::clamp(stroke, 0, static_cast<int>(plan.strokes.size()) - 1));
    cleaning_stroke_ = stroke;
    cleaning_stroke_fraction_ = f;
    const double all = std::max(before.back(), 1e-9);
    cleaning_overall_ = std::clamp((before[k] + f * plan.strokes[k].duration_s()) / all, 0.0, 1.0);
  };
  hooks.touching = [this](int touch, int touches) {
    cleaning_touch_ = touch;
    cleaning_touches_ = touches;
  };
  // The plan where the shoe was found: the GUI's copy for the 3D view and the panel.
  hooks.replanned = [this](const CleaningPlan& found, const ShoeFix&) {
    auto p = std::make_shared<const CleaningPlan>(found);
    QMetaObject::invokeMethod(
        this,
        [this, p] {
          cleaning_plan_gui_ = p;
          Q_EMIT cleaningReplanned();
        },
        Qt::QueuedConnection);
  };
  hooks.resume_after_stop = true;
  hooks.render = report::render_cleaning;  // the same figures as `capek clean`
  coverage_published_.assign(job.coverage->cells().size(), 0);
  cleaning_running_ = &job;

  const Ask ask = job.ask;
  GuiAsker asker(this, [ask](const Question& q) { return ask && ask(q); });
  session_->set_asker(&asker);
  const CleaningOutcome r = run_cleaning(plan, *session_, job.settings, *job.coverage, shoe_in_base, roller,
                                         job.out_dir, meta, hooks);
  session_->set_asker(nullptr);
  publish_cleaning();  // the last cells
  cleaning_running_ = nullptr;
  {
    // The latest settings the operator applied (the run put back those it found).
    std::lock_guard<std::mutex> lock(settings_mutex_);
    session_->loop().submit_settings(submitted_);
  }

  CleaningResult out;
  out.refused = r.refused;
  out.completed = r.completed;
  out.aborted = r.aborted;
  out.why = r.why;
  out.stopped_in = r.stopped_in;
  out.resumes = r.resumes;
  out.strokes = static_cast<int>(plan.strokes.size());
  out.strokes_completed =
      static_cast<int>(std::count_if(r.strokes.begin(), r.strokes.end(), [](const auto& s) { return s.completed; }));
  out.rms_error_n = r.normal_force_rms_error_n;
  out.max_force_n = r.max_contact_force_n;
  out.coverage = r.coverage;
  out.duration_s = r.duration_s;
  out.estimated_s = plan.estimated_s;
  out.truth = r.truth;
  out.located = r.fix.ok;
  out.found_shift_m = r.fix.shift_m;
  out.found_yaw_deg = rad_to_deg(r.fix.yaw_rad);
  out.fit_rms_mm = 1000 * r.fix.rms_residual_m;
  out.figure_error = QString::fromStdString(r.figure_error);
  if (!r.refused) {
    out.out_dir = QString::fromStdString(job.out_dir);
    for (const char* f : {"samples.csv", "meta.json", "summary.json", "report.md"}) out.files << QString::fromLatin1(f);
    for (const std::string& f : r.figures) {
      const QString name = QString::fromStdString(f).section(QLatin1Char('/'), -1);
      if (!out.files.contains(name)) out.files << name;
    }
  }
  const double overall = r.completed ? 1.0 : cleaning_overall_.load();
  cleaning_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(
      this,
      [this, out, overall] {
        poll();  // the last force points and cells first
        cleaning_result_ = out;
        cleaning_progress_.overall = overall;
        if (out.completed) cleaning_progress_.stroke_fraction = 1;
        Q_EMIT cleaningFinished();
      },
      Qt::QueuedConnection);
}

// Worker, after each cycle of a cleaning: the normal force (the physics' contact_n on the simulated
// cell, else the controller's wrench along the stroke's normal where it is) and the cells brushed
// since the last cycle. Lock-free; a full ring drops a force point, and keeps a cell for later.
void ControllerFacade::publish_cleaning() {
  const CleaningJob* job = cleaning_running_;
  if (!job) return;
  const Sample& s = session_->sample();
  CleaningForcePoint p;
  p.t_s = session_->state().time_s;
  p.truth = std::isfinite(s.contact_n);
  if (p.truth) {
    p.force_n = s.contact_n;
  } else {
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    const int k = cleaning_stroke_.load();
    if (k >= 0 && k < static_cast<int>(job->plan->strokes.size())) {
      const auto& normals = job->plan->strokes[static_cast<std::size_t>(k)].normals;
      if (!normals.empty()) {
        const double f = std::clamp(cleaning_stroke_fraction_.load(), 0.0, 1.0);
        n = normals[static_cast<std::size_t>(std::lround(f * static_cast<double>(normals.size() - 1)))];
      }
    }
    p.force_n = std::max(0.0, s.wrench_ctrl.head<3>().dot(n));
  }
  cleaning_force_.try_push(p);
  const CoverageGrid& grid = *job->coverage;
  const int cells = static_cast<int>(coverage_published_.size());
  for (int i = 0; i < cells; ++i) {
    if (coverage_published_[static_cast<std::size_t>(i)] || !grid.brushed(i)) continue;
    if (!cleaning_brushed_.try_push(i)) break;  // the rest at the next cycle
    coverage_published_[static_cast<std::size_t>(i)] = 1;
  }
}

// GUI thread, from poll(): the force points and brushed cells the worker published.
void ControllerFacade::drain_cleaning() {
  cleaning_force_.drain([this](const CleaningForcePoint& p) {
    normal_force_.emplace_back(p.t_s, p.force_n);
    cleaning_progress_.normal_force_n = p.force_n;
    cleaning_progress_.force_truth = p.truth;
  });
  while (!normal_force_.empty() && normal_force_.back().first - normal_force_.front().first > kForceHistoryS)
    normal_force_.pop_front();
  cleaning_brushed_.drain([this](int i) {
    if (i < 0 || i >= static_cast<int>(coverage_brushed_.size()) || coverage_brushed_[static_cast<std::size_t>(i)])
      return;
    coverage_brushed_[static_cast<std::size_t>(i)] = true;
    ++coverage_brushed_count_;
  });
  if (cleaning_busy()) {
    cleaning_progress_.stroke = cleaning_stroke_.load();
    cleaning_progress_.touch = cleaning_touch_.load();
    cleaning_progress_.touches = cleaning_touches_.load();
    cleaning_progress_.stroke_fraction = cleaning_stroke_fraction_.load();
    cleaning_progress_.overall = cleaning_overall_.load();
    std::lock_guard<std::mutex> lock(phase_mutex_);
    cleaning_progress_.phase = QString::fromStdString(cleaning_phase_text_);
  }
}

}  // namespace capek::console
