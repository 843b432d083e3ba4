#include "controller_facade.hpp"

#include <QCoreApplication>
#include <QDir>
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "link/state_sample.hpp"
#include "record/meta_json.hpp"
#include "util/json_writer.hpp"

namespace capek::console {
namespace {

using Clock = std::chrono::steady_clock;

template <std::size_t N>
void copy_text(std::array<char, N>& out, std::string_view text) {
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(out.data(), text.data(), n);
  out[n] = '\0';
}

RunMeta console_meta(const char* what, const RobotDescription& robot, const ToolDescription& tool,
                     const ControllerSettings& s, std::uint64_t seed) {
  RunMeta meta;
  meta.program_name = what;
  meta.program_version = CAPEK_VERSION;
  for (const QString& a : QCoreApplication::arguments()) meta.command_line.push_back(a.toStdString());
  meta.random_seed = seed;
  meta.period_s = s.period_s;
  meta.robot = robot.name;
  meta.tool = tool.name;
  meta.controller_mode = to_string(s.mode);
  meta.fault_codes = fault_code_table();
  meta.settings_json = JsonWriter::quote(s.fingerprint());
  meta.extra.emplace_back("controller_yaml", JsonWriter::quote(controller_yaml(s)));
  return meta;
}

}  // namespace

// During an experiment the procedure owns its own ControlLoop and drives the link itself; this
// wrapper lets the console keep plotting and recording (robot columns) and keeps the cell's
// inputs (e-stops) live, without the procedure knowing.
class ControllerFacade::TeeLink : public RobotLink {
 public:
  TeeLink(ControllerFacade& f, double total_s) : f_(f), sampler_(f.robot_), total_s_(total_s) {}
  bool receive(RobotState& state) override {
    f_.take_cell_requests();
    const auto now = Clock::now();
    const bool ok = f_.link_->receive(state);
    if (!started_) {
      started_ = true;
      t0_ = state.time_s;
    }
    const double jitter =
        last_ ? std::abs(std::chrono::duration<double>(now - *last_).count() - f_.period_s_) * 1e6 : 0.0;
    last_ = now;
    sampler_.fill(state, t0_, 0, sample_);
    f_.experiment_progress_ = std::clamp((state.time_s - t0_) / total_s_, 0.0, 1.0);
    f_.publish(state, sample_, false, StopReason::None, {}, 0, jitter);
    return ok;
  }
  void send(const RobotCommand& command) override { f_.link_->send(command); }
  double period_s() const override { return f_.link_->period_s(); }
  std::string description() const override { return f_.link_->description(); }
  std::string last_error() const override { return f_.link_->last_error(); }

 private:
  ControllerFacade& f_;
  StateSampler sampler_;
  Sample sample_;
  double total_s_, t0_ = 0;
  bool started_ = false;
  std::optional<Clock::time_point> last_;
};

ControllerFacade::ControllerFacade(Options options, QObject* parent)
    : QObject(parent), options_(options), robot_(RobotDescription::builtin()), cell_settings_(CellSettings::builtin()) {
  poll_.setInterval(1000 / std::clamp(options_.poll_hz, 25, 40));
  connect(&poll_, &QTimer::timeout, this, &ControllerFacade::poll);
}

ControllerFacade::~ControllerFacade() {
  shutdown();
}

bool ControllerFacade::start(QString* error) {
  const auto q0 = named_pose(options_.pose.toStdString());
  if (!q0) {
    if (error) *error = tr("unknown pose '%1'").arg(options_.pose);
    return false;
  }
  tool_ = builtin_tool(to_string(cell_settings_.tool));
  if (!tool_) {
    if (error) *error = tr("no built-in tool for the cell's mount");
    return false;
  }
  std::string why;
  cell_ = SimulatedCell::create(robot_, cell_settings_, *q0, &why);
  if (!cell_) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  period_s_ = cell_settings_.period_s;
  link_ = std::make_unique<SimLink>(*cell_, options_.realtime);
  ControllerSettings s;
  s.period_s = period_s_;
  active_ = submitted_ = s;
  loop_ = std::make_unique<ControlLoop>(robot_, s, SupervisorSettings{}, *tool_);
  quit_ = false;
  worker_ = std::thread([this] { run(); });
  poll_.start();
  return true;
}

void ControllerFacade::shutdown() {
  poll_.stop();
  abort_experiment_ = true;
  quit_ = true;
  if (worker_.joinable()) worker_.join();
  recorder_.stop();
}

QString ControllerFacade::link_description() const {
  return link_ ? QString::fromStdString(link_->description()) : QString();
}

ControllerSettings ControllerFacade::active_settings() const {
  std::lock_guard<std::mutex> lock(settings_mutex_);
  return active_;
}

QString ControllerFacade::active_fingerprint() const {
  return QString::fromStdString(active_settings().fingerprint());
}

bool ControllerFacade::apply_settings(const ControllerSettings& s, QString* error) {
  if (s.period_s != period_s_) {
    if (error) *error = tr("period_s: must be the link's period, %1 s").arg(period_s_);
    return false;
  }
  std::string why;
  std::lock_guard<std::mutex> loop_lock(loop_mutex_);
  if (!loop_ || !loop_->submit_settings(s, &why)) {
    if (error) *error = QString::fromStdString(why).trimmed();
    return false;
  }
  std::lock_guard<std::mutex> lock(settings_mutex_);
  submitted_ = s;
  ++submitted_generation_;
  return true;
}

void ControllerFacade::software_stop() {
  software_stop_ = true;
  std::lock_guard<std::mutex> lock(loop_mutex_);
  if (loop_) loop_->request_stop();
}

void ControllerFacade::acknowledge() {
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.acknowledge = true;
}

QString ControllerFacade::last_acknowledge_refusal() const {
  std::lock_guard<std::mutex> lock(loop_mutex_);
  return loop_ ? QString::fromStdString(loop_->last_acknowledge_refusal()) : QString();
}

void ControllerFacade::set_estop(EStopSource source, bool pressed) {
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.estops.emplace_back(source, pressed);
}

void ControllerFacade::set_partner_jumper(bool fitted) {
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.jumper = fitted;
}

void ControllerFacade::set_brush(bool on) {
  brush_requested_ = on;
}

bool ControllerFacade::move_to(const JointVector& q, QString* error) {
  if (stopped()) {
    if (error) *error = tr("the robot is stopped: acknowledge the stop first");
    return false;
  }
  if (experiment_busy()) {
    if (error) *error = tr("an experiment is running");
    return false;
  }
  if (!robot_.within_limits(q)) {
    if (error) *error = tr("the target is outside the joint limits");
    return false;
  }
  std::lock_guard<std::mutex> lock(loop_mutex_);
  loop_->move_to(q);
  return true;
}

bool ControllerFacade::start_recording(const QString& dir, QString* error) {
  std::string why;
  const RunMeta meta = console_meta("capek-console", robot_, *tool_, active_settings(), cell_settings_.seed);
  if (!recorder_.start(dir.toStdString(), true, meta, &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  recording_dir_ = dir;
  return true;
}

void ControllerFacade::stop_recording() {
  recorder_.stop();
}

bool ControllerFacade::run_simulated_force(const SimulatedForceParams& params, const QString& out_dir, QString* error) {
  if (experiment_busy()) {
    if (error) *error = tr("an experiment is already running");
    return false;
  }
  if (stopped()) {
    if (error) *error = tr("the robot is stopped: acknowledge the stop first");
    return false;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir.toStdString(), ec);
  if (ec) {
    if (error) *error = tr("cannot create %1: %2").arg(out_dir, QString::fromStdString(ec.message()));
    return false;
  }
  experiment_params_ = params;
  experiment_dir_ = out_dir.toStdString();
  abort_experiment_ = false;
  experiment_progress_ = 0;
  experiment_wait_cycles_ = 0;
  {
    std::lock_guard<std::mutex> lock(loop_mutex_);
    loop_->move_to(named_pose("P3").value());
  }
  experiment_phase_ = ExperimentPhase::Moving;  // the worker takes it from here
  return true;
}

void ControllerFacade::take_cell_requests() {
  // try_lock: the cycle never waits for the GUI; what is queued now waits one more cycle.
  std::unique_lock<std::mutex> lock(requests_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  for (const auto& [source, pressed] : requests_.estops) cell_->set_estop(source, pressed);
  requests_.estops.clear();
  if (requests_.jumper) {
    partner_jumper_ = *requests_.jumper;
    cell_->set_partner_jumper(partner_jumper_);
    requests_.jumper.reset();
  }
  if (requests_.acknowledge) {
    requests_.acknowledge = false;
    if (!cell_->stop_reason().empty()) cell_->reset();  // the cabinet's reset first, then the supervisor's
    software_stop_ = false;
    loop_->request_acknowledge();
  }
}

void ControllerFacade::publish(const RobotState& state, const Sample& sample, bool stopped, StopReason reason,
                               std::string_view detail, double cost_us, double jitter_us) {
  recorder_.push(sample);
  if (!samples_.try_push(sample)) ++gui_drops_;
  CellStatus st;
  st.time_s = state.time_s;
  st.cycle = state.cycle;
  st.estop = state.estop;
  st.safety = state.safety;
  st.operation_mode = state.operation_mode;
  st.drives = state.drives;
  st.session = state.session;
  st.quality = state.quality;
  st.io = state.io;
  st.brush_output = state.brush_output;
  st.brush_requested = brush_requested_;
  st.partner_jumper = partner_jumper_;
  st.brush_speed_hz = cell_->brush_speed_hz();
  st.reason = stopped ? reason : StopReason::None;
  copy_text(st.detail, detail);
  copy_text(st.cabinet_reason, cell_->stop_reason());
  st.trajectory_done = loop_->trajectory_done();
  st.cycle_cost_us = cost_us;
  st.jitter_us = jitter_us;
  st.period_s = period_s_;
  st.published_s = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  st.experiment_running = experiment_phase_.load() != ExperimentPhase::None;
  st.experiment_progress = experiment_progress_;
  statuses_.try_push(st);  // only the latest matters to the GUI: a full ring just skips one
}

void ControllerFacade::check_settings_taken() {
  // Rare (after an Apply): the loop takes pending settings at a cycle start, so compare what it
  // runs with what was submitted until they agree, then publish it as active.
  const std::uint64_t gen = submitted_generation_.load();
  if (gen == taken_generation_) return;
  std::lock_guard<std::mutex> lock(settings_mutex_);
  if (loop_->settings().fingerprint() == submitted_.fingerprint()) {
    active_ = loop_->settings();
    taken_generation_ = gen;
  }
}

void ControllerFacade::run() {
  RobotState state;
  std::optional<Clock::time_point> last;
  bool was_stopped = false;
  while (!quit_) {
    take_cell_requests();
    if (experiment_phase_.load() == ExperimentPhase::Moving) {
      if (loop_->supervisor().stopped() || abort_experiment_) {
        experiment_phase_ = ExperimentPhase::None;
        QMetaObject::invokeMethod(
            this, [this] { Q_EMIT experimentFinished(false, tr("stopped before the experiment began"), {}); },
            Qt::QueuedConnection);
      } else if (++experiment_wait_cycles_ > 3 && loop_->trajectory_done()) {
        run_experiment_now();
        last.reset();
        continue;
      }
    }
    if (!link_->receive(state)) break;  // the simulated cell never ends; a real link would report here
    const auto received = Clock::now();
    const double jitter =
        last ? std::abs(std::chrono::duration<double>(received - *last).count() - period_s_) * 1e6 : 0.0;
    last = received;
    RobotCommand command = loop_->cycle(state);
    const bool stopped = loop_->supervisor().stopped();
    // A stop switches the brush off; it comes back only when the operator switches it on again.
    if (stopped && !was_stopped) brush_requested_ = false;
    was_stopped = stopped;
    command.brush_on = brush_requested_ && !stopped;
    link_->send(command);
    const double cost = std::chrono::duration<double>(Clock::now() - received).count() * 1e6;
    check_settings_taken();
    publish(state, loop_->sample(), stopped, loop_->supervisor().reason(), loop_->supervisor().detail(), cost, jitter);
  }
}

void ControllerFacade::run_experiment_now() {
  experiment_phase_ = ExperimentPhase::Running;
  const SimulatedForceParams p = experiment_params_;
  const ControllerSettings settings = active_settings();
  RunMeta meta =
      console_meta("capek-console experiment simulated-force", robot_, *tool_, settings, cell_settings_.seed);
  meta.parameters = {
      {"axis", std::string(1, "xyz"[p.axis])}, {"force_n", p.force_n}, {"hold_s", p.hold_s}, {"pose", "P3"}};
  TeeLink tee(*this, p.lead_in_s + 4 * p.hold_s);
  const SimulatedForceResult r =
      capek::run_simulated_force(tee, robot_, settings, *tool_, p, experiment_dir_, meta,
                                 [this] { return abort_experiment_.load() || software_stop_.load() || quit_.load(); });
  // The procedure's loop is gone; a fresh one holds where the arm is. A stop that ended the
  // experiment stays latched in it, so motion resumes only after Acknowledge.
  {
    // The latest settings the operator applied, also one applied during the experiment (it
    // reached the idle loop, which is gone now).
    ControllerSettings next;
    {
      std::lock_guard<std::mutex> lock(settings_mutex_);
      next = submitted_;
    }
    std::lock_guard<std::mutex> lock(loop_mutex_);
    loop_ = std::make_unique<ControlLoop>(robot_, next, SupervisorSettings{}, *tool_);
    if (r.aborted) loop_->request_stop();
  }
  QString summary;
  for (const auto& s : r.steps)
    summary += tr("%1: %2 mm (expected %3 mm), τ63 %4 s, overshoot %5%6\n")
                   .arg(QString::fromStdString(s.step))
                   .arg(1e3 * s.deflection_m, 0, 'f', 2)
                   .arg(1e3 * s.expected_m, 0, 'f', 2)
                   .arg(s.time_constant_s, 0, 'f', 3)
                   .arg(QString::number(100 * s.overshoot, 'f', 1) + QStringLiteral(" %"))
                   .arg(s.settled ? QString() : tr(" (not settled)"));
  if (r.aborted) summary += tr("aborted: %1\n").arg(QString::fromStdString(r.abort_reason));
  summary += tr("%1 samples, %2 drops").arg(r.samples).arg(r.drops);
  const QString dir = QString::fromStdString(experiment_dir_);
  const bool completed = r.completed;
  experiment_progress_ = 1;
  experiment_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(
      this, [this, completed, summary, dir] { Q_EMIT experimentFinished(completed, summary, dir); },
      Qt::QueuedConnection);
}

void ControllerFacade::poll() {
  samples_.drain([this](const Sample& s) { history_.append(s); });
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  statuses_.drain([this, now](const CellStatus& s) {
    // How late the screen learns that the stop state changed: from the cycle that first shows the
    // change to this drain, after which the panels repaint.
    const bool stop_state = s.estop.any() || s.reason != StopReason::None;
    if (statuses_seen_ > 0 && stop_state != last_stop_state_) last_change_latency_ms_ = 1e3 * (now - s.published_s);
    last_stop_state_ = stop_state;
    status_ = s;
    ++statuses_seen_;
    if (s.cycle_cost_us > 0) cost_us_.push_back(s.cycle_cost_us);
    jitter_us_.push_back(s.jitter_us);
    if (collect_) collected_jitter_us_.push_back(s.jitter_us);
  });
  const std::size_t keep = static_cast<std::size_t>(2.0 / period_s_);
  while (cost_us_.size() > keep) cost_us_.pop_front();
  while (jitter_us_.size() > keep) jitter_us_.pop_front();
  Q_EMIT updated();
}

}  // namespace capek::console
