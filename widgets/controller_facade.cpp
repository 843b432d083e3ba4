#include "controller_facade.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QStringList>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "calibration/payload_identification.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "fri/realtime.hpp"
#include "link/state_sample.hpp"
#include "record/meta_json.hpp"

namespace capek::console {
namespace {

using Clock = std::chrono::steady_clock;

template <std::size_t N>
void copy_text(std::array<char, N>& out, std::string_view text) {
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(out.data(), text.data(), n);
  out[n] = '\0';
}

// A state no loop cycled (the session not commanding yet, or refused): the robot columns, and as
// reference the pose the robot is held at — its own commanded joints, which it is answered with —
// with no deflection. A zero reference would plot p − r as the flange's distance from the base.
void fill_held_sample(const RobotDescription& robot, StateSampler& sampler, KinematicState& fk, const RobotState& state,
                      Sample& out) {
  sampler.fill(state, 0, 0, out);
  const JointVector& held = state.q_commanded_rad.allFinite() ? state.q_commanded_rad : state.q_rad;
  forward_kinematics(robot, held, fk);
  out.reference_p_m = fk.F;
  out.deflection.setZero();
  out.wrench_ctrl.setZero();
  out.has_controller = false;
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
  meta.settings = s.fingerprint();
  meta.extra.emplace_back("controller_yaml", controller_yaml(s));
  return meta;
}

}  // namespace

// During an experiment the procedure owns its own ControlLoop and drives the link itself; this
// wrapper keeps the cell's inputs (e-stops) live and times the states, without the procedure
// knowing. The runner's `cycled` hook publishes the procedure's own samples (controller columns
// included) and stop state, so the console keeps plotting and recording.
class ControllerFacade::TeeLink : public RobotLink {
 public:
  explicit TeeLink(ControllerFacade& f) : f_(f) {}
  bool receive(RobotState& state) override {
    f_.take_cell_requests();
    const auto now = Clock::now();
    const bool ok = f_.link_->receive(state);
    jitter_us_ = last_ ? std::abs(std::chrono::duration<double>(now - *last_).count() - f_.period_s_) * 1e6 : 0.0;
    last_ = now;
    if (ok) last_state_ = state;
    return ok;
  }
  const RobotState& last_state() const { return last_state_; }
  double jitter_us() const { return jitter_us_; }
  void send(const RobotCommand& command) override { f_.link_->send(command); }
  double period_s() const override { return f_.link_->period_s(); }
  std::string description() const override { return f_.link_->description(); }
  std::string last_error() const override { return f_.link_->last_error(); }

 private:
  ControllerFacade& f_;
  double jitter_us_ = 0;
  std::optional<Clock::time_point> last_;
  RobotState last_state_;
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
  period_s_ = cell_settings_.period_s;
  if (options_.robot) {
    // The robot's session may be minutes away (the operator starts the FRI application on the
    // smartPAD): the link waits for it as long as the console runs; a loss is the worker's to report.
    fri::FriLinkSettings fs = *options_.robot;
    fs.await_s = 1e6;
    fs.expected_period_s = period_s_;
    // As `capek --robot` does: the keeper, which holds for a late loop, above the worker (which
    // does the exchange itself, see run()), where the system allows SCHED_FIFO.
    fs.realtime_priority = 80;
    auto link = std::make_unique<fri::FriLink>(fs);
    if (!link->start(&why)) {
      if (error) *error = QString::fromStdString(why);
      return false;
    }
    fri_ = link.get();
    link_ = std::move(link);
  } else {
    cell_ = SimulatedCell::create(robot_, cell_settings_, *q0, &why);
    if (!cell_) {
      if (error) *error = QString::fromStdString(why);
      return false;
    }
    link_ = std::make_unique<SimLink>(*cell_, options_.realtime);
  }
  ControllerSettings s;
  s.period_s = period_s_;
  active_ = submitted_ = s;
  loop_ = std::make_unique<ControlLoop>(robot_, s, SupervisorSettings{}, *tool_);
  link_description_ = QString::fromStdString(link_->description());
  quit_ = false;
  worker_ = std::thread([this] { run(); });
  poll_.start();
  return true;
}

void ControllerFacade::shutdown() {
  poll_.stop();
  abort_experiment_ = true;
  quit_ = true;
  if (fri_) fri_->stop();  // wakes the worker out of receive()
  if (worker_.joinable()) worker_.join();
  recorder_.stop();
}

QString ControllerFacade::link_description() const {
  return link_description_;  // the link may be rebuilt by the worker (a cell for an experiment's tool)
}

std::optional<fri::FriLinkStats> ControllerFacade::fri_stats() const {
  if (!fri_) return std::nullopt;
  return fri_->stats();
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
  // Without a session there is no state to acknowledge against; the new session's LinkLost is
  // acknowledged once it is there, so the operator sees the robot back before motion resumes.
  // A refused session has nothing to acknowledge either (and a request kept for later would
  // acknowledge the next session's stop unseen).
  if (fri_ && (!link_up_ || period_refused_)) return;
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.acknowledge = true;
}

QString ControllerFacade::last_acknowledge_refusal() const {
  if (fri_ && !link_up_) return tr("no session with the robot: waiting for it");
  if (period_refused_) return tr("the robot's session is refused: its period is not the console's");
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
  if (calibration_busy()) {  // its own loop drives the arm; the idle one would keep the move for later
    if (error) *error = tr("a calibration is running");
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
  const RunMeta meta = console_meta("capek-console", robot_, current_tool(), active_settings(), cell_settings_.seed);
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

bool ControllerFacade::start_experiment(const QString& name, const std::vector<std::string>& overrides,
                                        const QString& out_dir, Confirm confirm, QString* error) {
  if (experiment_busy()) {
    if (error) *error = tr("an experiment is already running");
    return false;
  }
  const auto procedure = make_procedure(name.toStdString());
  if (!procedure) {
    if (error) *error = tr("unknown experiment '%1'").arg(name);
    return false;
  }
  std::string why;
  auto params = experiment_params(*procedure, overrides, &why);
  if (!params) {
    if (error) *error = QString::fromStdString(why);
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
    phase_text_.clear();
  }
  experiment_phase_ = ExperimentPhase::Pending;  // the worker takes it from here
  return true;
}

QString ControllerFacade::experiment_phase_text() const {
  std::lock_guard<std::mutex> lock(phase_mutex_);
  return QString::fromStdString(phase_text_);
}

void ControllerFacade::take_cell_requests() {
  // try_lock: the cycle never waits for the GUI; what is queued now waits one more cycle.
  std::unique_lock<std::mutex> lock(requests_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (cell_)
    for (const auto& [source, pressed] : requests_.estops) {
      cell_->set_estop(source, pressed);
      auto held = std::find_if(estops_.begin(), estops_.end(), [&](const auto& e) { return e.first == source; });
      if (held != estops_.end())
        held->second = pressed;
      else
        estops_.emplace_back(source, pressed);
    }
  requests_.estops.clear();
  if (requests_.jumper && !cell_) requests_.jumper.reset();
  if (requests_.jumper) {
    partner_jumper_ = *requests_.jumper;
    cell_->set_partner_jumper(partner_jumper_);
    requests_.jumper.reset();
  }
  if (requests_.acknowledge) {
    requests_.acknowledge = false;
    if (cell_ && !cell_->stop_reason().empty()) cell_->reset();  // the cabinet's reset first, then the supervisor's
    software_stop_ = false;
    loop_->request_acknowledge();
  }
}

void ControllerFacade::publish(const RobotState& state, const Sample& sample, bool stopped, StopReason reason,
                               std::string_view detail, double cost_us, double jitter_us, const NotchStatus& notch) {
  recorder_.push(sample);
  if (!samples_.try_push(sample)) ++gui_drops_;
  if (&sample != &last_published_) last_published_ = sample;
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
  st.brush_speed_hz = cell_ ? cell_->brush_speed_hz() : 0.0;
  st.notch = notch;
  st.period_refused = period_refused_;
  st.robot_period_s = link_->period_s();
  st.reason = stopped ? reason : StopReason::None;
  copy_text(st.detail, detail);
  copy_text(st.cabinet_reason, cell_ ? cell_->stop_reason() : std::string());
  st.trajectory_done = loop_->trajectory_done();
  st.cycle_cost_us = cost_us;
  st.jitter_us = jitter_us;
  st.period_s = period_s_;
  st.published_s = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  st.experiment_running = experiment_phase_.load() != ExperimentPhase::None;
  st.experiment_progress = experiment_progress_;
  st.calibration_running = calibration_phase_.load() != ExperimentPhase::None;
  st.tool_mass_kg = loop_->tool_mass_kg();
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
  // Not an optional: GCC 12 sees a maybe-uninitialized time_point in it.
  Clock::time_point last{};
  bool have_last = false;
  bool was_stopped = false;
  StateSampler sampler(robot_);
  KinematicState held_fk;
  Sample held;
  // Over FRI this thread receives and answers the robot's datagrams itself: at normal priority a
  // loaded desktop could delay a reply past the period. (The embedded cell needs no such thing.)
  if (fri_) fri::try_realtime_priority(70);
  while (!quit_) {
    take_cell_requests();
    // Over FRI a procedure starts only in a commanding session (its loop starts from that state).
    if (experiment_phase_.load() == ExperimentPhase::Pending && (!fri_ || commanding_)) {
      run_experiment_now();
      have_last = false;
      continue;
    }
    if (calibration_phase_.load() == ExperimentPhase::Pending && (!fri_ || commanding_)) {
      run_calibration_now();
      have_last = false;
      continue;
    }
    if (!link_->receive(state)) {
      if (!fri_ || quit_) break;  // the simulated cell never ends
      link_lost(state);
      have_last = false;
      continue;
    }
    link_up_ = true;
    // The robot's period is its session's (the FRI application's send period), the loop's is the
    // console's settings': as the CLI does, a session at another period is refused, here by never
    // commanding it. The link knows the period from the session's first message.
    period_refused_ = fri_ && std::abs(link_->period_s() - period_s_) > 1e-9;
    if (fri_ && (period_refused_ || state.session != SessionState::CommandingActive)) {
      // Until the session commands, the robot is answered with its own commanded position (as
      // fri::hold_until_commanding does) and the loop does not run: a loop cycled on monitoring
      // states would command from where it was, a jump once commanding begins.
      commanding_ = false;
      link_->send(RobotCommand{state.q_commanded_rad, false});
      fill_held_sample(robot_, sampler, held_fk, state, held);
      const bool stopped = relatch_link_lost_ || loop_->supervisor().stopped();
      publish(state, held, stopped, relatch_link_lost_ ? StopReason::LinkLost : loop_->supervisor().reason(),
              relatch_link_lost_ ? std::string_view(lost_reason_) : loop_->supervisor().detail(), 0, 0);
      have_last = false;
      continue;
    }
    if (!commanding_ && relatch_link_lost_) {
      // A new session after a loss: a fresh loop starts from this state (the robot may have moved
      // meanwhile) and latches LinkLost at once, so nothing moves before Acknowledge.
      ControllerSettings next;
      {
        std::lock_guard<std::mutex> lock(settings_mutex_);
        next = submitted_;
      }
      std::lock_guard<std::mutex> lock(loop_mutex_);
      loop_ = std::make_unique<ControlLoop>(robot_, next, SupervisorSettings{}, current_tool());
      loop_->notify_link_lost();
      relatch_link_lost_ = false;
    }
    commanding_ = true;
    const auto received = Clock::now();
    const double jitter =
        have_last ? std::abs(std::chrono::duration<double>(received - last).count() - period_s_) * 1e6 : 0.0;
    last = received;
    have_last = true;
    RobotCommand command = loop_->cycle(state);
    const bool stopped = loop_->supervisor().stopped();
    // A stop switches the brush off; it comes back only when the operator switches it on again.
    if (stopped && !was_stopped) brush_requested_ = false;
    was_stopped = stopped;
    command.brush_on = brush_requested_ && !stopped;
    link_->send(command);
    const double cost = std::chrono::duration<double>(Clock::now() - received).count() * 1e6;
    check_settings_taken();
    publish(state, loop_->sample(), stopped, loop_->supervisor().reason(), loop_->supervisor().detail(), cost, jitter,
            loop_->notch_status());
  }
}

// The session ended (IDLE, silence, the robot's side gone): the loop latches LinkLost at its next
// cycle, but there is no cycle without a state, so the console is told here, at once. Then the
// link waits for a new session; its first cycle latches LinkLost, which needs the operator's
// Acknowledge before anything moves.
void ControllerFacade::link_lost(RobotState& state) {
  link_up_ = false;
  period_refused_ = false;  // the next session says its own period
  commanding_ = false;
  relatch_link_lost_ = true;
  ++link_losses_;
  std::string why = link_->last_error();
  lost_reason_ = why;
  {
    std::lock_guard<std::mutex> lock(loop_mutex_);
    loop_->notify_link_lost();
  }
  brush_requested_ = false;
  state.session = SessionState::Idle;
  state.quality = ConnectionQuality::Poor;
  // The last sample again, with the stop: the loop may never have cycled (lost before commanding),
  // and its empty sample would plot the arm at zero.
  publish(state, last_published_, true, StopReason::LinkLost, why, 0, 0);
  fri_->reopen();
}

// The runner asks on the worker; the question is the GUI's (a dialog, or a test's answerer). The
// worker waits for the answer without cycling: the simulated cell waits with it, a FriLink
// answers the robot with a hold meanwhile.
bool ControllerFacade::confirm_on_gui(const std::string& plan) {
  auto answer = std::make_shared<std::atomic<int>>(-1);
  const Confirm confirm = confirm_;
  const QString question = QString::fromStdString(plan);
  QMetaObject::invokeMethod(
      this, [confirm, question, answer] { answer->store(confirm && confirm(question) ? 1 : 0); }, Qt::QueuedConnection);
  while (answer->load() < 0) {
    if (quit_ || abort_experiment_) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return answer->load() == 1;
}

// A procedure's tool (none, the extended flange, the brush) is mounted on the simulated cell by
// building it anew where the arm is; the console's own mount comes back the same way after.
void ControllerFacade::rebuild_cell(CellSettings settings, const JointVector& q) {
  std::string why;
  auto cell = SimulatedCell::create(robot_, settings, q, &why);
  if (!cell) return;  // the cell it has keeps running; the runner reports a tool mismatch as model error
  cell->set_partner_jumper(partner_jumper_);
  for (const auto& [source, pressed] : estops_) cell->set_estop(source, pressed);
  link_ = std::make_unique<SimLink>(*cell, options_.realtime);
  cell_ = std::move(cell);
}

std::string ControllerFacade::latched_stop() const {
  if (software_stop_) return "software stop";
  if (!loop_->supervisor().stopped()) return {};
  return std::string(describe(loop_->supervisor().reason()));
}

void ControllerFacade::run_experiment_now() {
  experiment_phase_ = ExperimentPhase::Running;
  auto procedure = make_procedure(experiment_name_);
  const Params params = *experiment_params_;
  const ToolDescription& tool = experiment_tool(procedure->tool(params));
  const ControllerSettings settings = active_settings();
  RunMeta meta = console_meta("capek-console", robot_, tool, settings, cell_settings_.seed);
  meta.program_name = "capek-console experiment " + experiment_name_;
  if (fri_) meta.extra.emplace_back("robot_link", link_->description());
  const JointVector q_before = loop_->sample().q_rad;
  // Not while a stop is latched: the runner refuses then, and a new cell would drop the cabinet's latch.
  if (cell_ && latched_stop().empty() && procedure->tool(params) != cell_settings_.tool)
    rebuild_cell(experiment_cell_settings(*procedure, params, cell_settings_), q_before);

  ExperimentHooks hooks;
  hooks.confirm = [this](const std::string& plan) { return confirm_on_gui(plan); };
  hooks.should_abort = [this] { return abort_experiment_.load() || software_stop_.load() || quit_.load(); };
  hooks.latched_stop = [this] { return latched_stop(); };
  hooks.progress = [this](const std::string& what) {
    std::lock_guard<std::mutex> lock(phase_mutex_);
    phase_text_ = what;
  };
  hooks.fraction = [this](double f) { experiment_progress_ = f; };
  TeeLink tee(*this);
  hooks.cycled = [this, &tee](const ControlLoop& loop, const RobotState& state, const Sample& sample) {
    const Supervisor& sv = loop.supervisor();
    publish(state, sample, sv.stopped(), sv.reason(), sv.detail(), 0, tee.jitter_us(), loop.notch_status());
  };
  const ExperimentOutcome r =
      capek::run_experiment(*procedure, params, tee, cell_.get(), robot_, settings, tool, experiment_dir_, meta, hooks);
  const JointVector q_after = tee.last_state().q_rad.isZero() ? q_before : tee.last_state().q_rad;
  if (cell_ && cell_->settings().tool != cell_settings_.tool) rebuild_cell(cell_settings_, q_after);
  // The procedure's loop is gone; a fresh one holds where the arm is. A stop that ended the
  // experiment stays latched in it, so motion resumes only after Acknowledge. A refused run
  // moved nothing: the console's loop (and its latched stop) carries on.
  if (!r.refused) {
    // The latest settings the operator applied, also one applied during the experiment (it
    // reached the idle loop, which is gone now).
    ControllerSettings next;
    {
      std::lock_guard<std::mutex> lock(settings_mutex_);
      next = submitted_;
    }
    std::lock_guard<std::mutex> lock(loop_mutex_);
    loop_ = std::make_unique<ControlLoop>(robot_, next, SupervisorSettings{}, current_tool());
    if (r.aborted) loop_->request_stop();
  }
  QString summary;
  if (r.refused) {
    summary = tr("Refused: %1").arg(QString::fromStdString(r.reason));
  } else {
    summary = r.completed ? tr("Completed.") : tr("Aborted: %1").arg(QString::fromStdString(r.reason));
    summary += QStringLiteral("\n") + tr("%1 samples, %2 drops").arg(r.samples).arg(r.drops);
    // The key metrics as the runner returned them (summary.json's "metrics"), flattened in the
    // procedure's order: "poses.P1.rise_time_s: 0.05".
    using Json = nlohmann::ordered_json;
    QStringList lines;
    std::function<void(const std::string&, const Json&)> add = [&](const std::string& key, const Json& v) {
      if (lines.size() >= 14) return;
      if (v.is_object()) {
        for (const auto& [k, child] : v.items()) add(key.empty() ? k : key + "." + k, child);
      } else if (v.is_array()) {
        // Per pose, axis or case: labelled by its "pose" where it has one, else numbered.
        for (std::size_t i = 0; i < v.size(); ++i) {
          std::string label = std::to_string(i + 1);
          if (const auto n = v[i].find("pose"); n != v[i].end() && n->is_string()) label = n->get<std::string>();
          add(key + "." + label, v[i]);
        }
      } else if (v.is_number()) {
        lines << QStringLiteral("%1: %2").arg(QString::fromStdString(key)).arg(v.get<double>(), 0, 'g', 4);
      }
    };
    add({}, r.metrics);
    if (!lines.isEmpty()) summary += QStringLiteral("\n") + lines.join(QLatin1Char('\n'));
  }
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
  if (calibration_busy()) {
    if (error) *error = tr("a calibration is running");
    return false;
  }
  // The tool file's own checks (masses, centres of mass, the parts), through its text: a tool the
  // loop takes is one that could have been loaded.
  const auto checked = load_tool_yaml_text(tool_yaml(tool), tool.name + ".yaml");
  if (!checked.ok()) {
    if (error) *error = QString::fromStdString(checked.error_text()).trimmed();
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(settings_mutex_);
    applied_tool_ = *checked.value;
  }
  std::lock_guard<std::mutex> lock(loop_mutex_);
  if (loop_) loop_->submit_tool(*checked.value);
  return true;
}

std::vector<JointVector> ControllerFacade::plan_calibration(const CalibrationPoseSettings& s, QString* why) const {
  const JointVector q = history_.size() > 0 ? history_.latest().q_rad : named_pose(options_.pose.toStdString()).value();
  std::string reason;
  auto poses = calibration_poses(robot_, s, q, &reason);
  if (why) *why = QString::fromStdString(reason);
  return poses;
}

bool ControllerFacade::start_calibration(const CalibrationRunSettings& s, ConfirmPose confirm, QString* error) {
  if (experiment_busy() || calibration_busy()) {
    if (error) *error = tr("an experiment or a calibration is already running");
    return false;
  }
  if (const std::string why = check_calibration_settings(s); !why.empty()) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  calibration_settings_ = s;
  confirm_pose_ = std::move(confirm);
  abort_calibration_ = false;
  calibration_phase_ = ExperimentPhase::Pending;  // the worker takes it from here
  return true;
}

// Like run_experiment_now: the core's run_calibration drives the link through the TeeLink with its
// own loop; the console's loop waits and is replaced by a fresh one that holds where the arm is.
void ControllerFacade::run_calibration_now() {
  calibration_phase_ = ExperimentPhase::Running;
  const CalibrationRunSettings s = calibration_settings_;
  bool moved = false;
  int asked = 0;
  std::vector<PayloadObservation> pass;
  bool pass_brush = false;
  CalibrationProgress last;
  PayloadEstimate estimate;
  auto report = [this](const CalibrationProgress& p, int recorded, const PayloadEstimate& e) {
    const QString phase = QString::fromLatin1(p.phase);
    QMetaObject::invokeMethod(
        this, [this, p, phase, recorded, e] { Q_EMIT calibrationProgress(p, phase, recorded, e); },
        Qt::QueuedConnection);
  };
  CalibrationHooks hooks;
  hooks.should_abort = [this] { return abort_calibration_.load() || software_stop_.load() || quit_.load(); };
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
  hooks.confirm_move = [&](int pose, const JointVector& q) {
    // Asked on the GUI thread (a dialog, or a test's answerer); the worker waits without cycling.
    auto answer = std::make_shared<std::atomic<int>>(-1);
    const ConfirmPose confirm = confirm_pose_;
    // calibration_poses plans exactly `count` poses; the motor-off pass comes first.
    const int poses = s.poses.count;
    const bool brush = s.brush_on && (!s.brush_off || asked >= poses);
    ++asked;
    QMetaObject::invokeMethod(
        this, [confirm, pose, poses, brush, q, answer] { answer->store(confirm && confirm(pose, poses, brush, q)); },
        Qt::QueuedConnection);
    while (answer->load() < 0) {
      if (quit_ || abort_calibration_ || software_stop_) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    moved = moved || answer->load() == 1;
    return answer->load() == 1;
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
  CalibrationRunResult r;
  if (!latched_stop().empty()) {
    r.error = "refused: a stop is latched (" + latched_stop() + "): acknowledge first";
  } else {
    TeeLink tee(*this);
    r = run_calibration(tee, robot_, s, hooks);
  }
  if (moved) {
    // The calibration's loop is gone; a fresh one holds where the arm is. One that did not complete
    // leaves a latched software stop, as an aborted experiment does.
    ControllerSettings next;
    {
      std::lock_guard<std::mutex> lock(settings_mutex_);
      next = submitted_;
    }
    std::lock_guard<std::mutex> lock(loop_mutex_);
    loop_ = std::make_unique<ControlLoop>(robot_, next, SupervisorSettings{}, current_tool());
    if (!r.completed) loop_->request_stop();
  }
  calibration_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(
      this, [this, r] { Q_EMIT calibrationFinished(r); }, Qt::QueuedConnection);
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
