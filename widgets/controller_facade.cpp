#include "controller_facade.hpp"

#include "run_meta.hpp"
#include "texts.hpp"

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
#include "fri/fri_session.hpp"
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

}  // namespace

ControllerFacade::ControllerFacade(Options options, QObject* parent)
    : QObject(parent),
      options_(options),
      robot_(RobotDescription::builtin()),
      cell_settings_(CellSettings::builtin()),
      sampler_(robot_) {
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
  std::unique_ptr<RobotLink> link;
  if (options_.robot) {
    // The robot's session may be minutes away (the operator starts the FRI application on the
    // smartPAD): the link waits for it as long as the console runs; a loss is the worker's to report.
    fri::FriLinkSettings fs = *options_.robot;
    fs.await_s = 1e6;
    fs.expected_period_s = period_s_;
    // As `capek --robot` does: the keeper, which holds for a late loop, above the worker (which
    // does the exchange itself, see run()), where the system allows SCHED_FIFO; both on fs.cpu
    // (the last CPU unless the console's --no-pin).
    fs.realtime_priority = 80;
    auto fri = std::make_unique<fri::FriLink>(fs);
    if (!fri->start()) {
      if (error) *error = Texts::phrase(fri->last_error());
      return false;
    }
    fri_ = fri.get();
    link = std::move(fri);
  } else {
    cell_ = SimulatedCell::create(robot_, cell_settings_, *q0, &why);
    if (!cell_) {
      if (error) *error = QString::fromStdString(why);
      return false;
    }
    link = std::make_unique<SimLink>(*cell_, options_.realtime);
  }
  link_ = std::make_unique<ConsoleLink>(
      std::move(link), fri_, period_s_, [this] { take_cell_requests(); },
      [this](const RobotState& state) { publish_held(state); });
  link_->set_period_follower([this](double p, Phrase* why) { return follow_period(p, why); });
  ControllerSettings s;
  s.period_s = period_s_;
  active_ = submitted_ = s;
  session_ = std::make_unique<Session>(*link_, robot_, s, *tool_, cell_.get());
  session_->set_observer([this](const Session&) { publish_cycle(); });
  link_description_ = QString::fromStdString(link_->description());
  shown_cell_ = cell_settings_;
  quit_ = false;
  worker_ = std::thread([this] { run(); });
  poll_.start();
  return true;
}

void ControllerFacade::shutdown() {
  poll_.stop();
  abort_experiment_ = true;
  abort_cleaning_ = true;
  quit_ = true;
  if (fri_) fri_->stop();  // wakes the worker out of receive()
  if (worker_.joinable()) worker_.join();
  if (planner_.joinable()) planner_.join();  // its plan's callback is then dropped with the facade
  recorder_.stop();
}

QString ControllerFacade::link_description() const {
  // Over FRI the link's own, live: with --fri auto it names the version once detected.
  if (fri_) return QString::fromStdString(fri_->description());
  return link_description_;  // the link may be rebuilt by the worker (a cell for an experiment's tool)
}

std::optional<fri::LinkDescription> ControllerFacade::fri_link_description() const {
  if (!fri_) return std::nullopt;
  return fri_->describe();
}

QString ControllerFacade::fri_refusals() const {
  return fri_ ? Texts::fri_refusals(fri_->refusal_report()) : QString();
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
    if (error) *error = tr("period_s: must be the link's period, %1 s").arg(period_s_.load());
    return false;
  }
  // A running activity runs its own controller settings (a procedure's, the calibration's).
  if (activity_busy()) {
    if (error) *error = tr("an experiment, a calibration or a cleaning is running: apply the settings after it");
    return false;
  }
  Phrase why;
  if (!session_ || !session_->loop().submit_settings(s, &why)) {
    if (error) *error = Texts::phrase(why);
    return false;
  }
  std::lock_guard<std::mutex> lock(settings_mutex_);
  submitted_ = s;
  ++submitted_generation_;
  return true;
}

// The worker (the loop's thread), in the link's receive: the loop takes the robot's period with
// the settings it runs now, their filters built here, off the cycle, and taken at the next one.
bool ControllerFacade::follow_period(double robot_period_s, Phrase* why) {
  ControllerSettings s = session_->loop().settings();
  Phrase reason;
  if (!fri::follow_robot_period(robot_period_s, s, &reason) || !session_->loop().submit_settings(s, &reason)) {
    std::lock_guard<std::mutex> lock(period_refusal_mutex_);
    period_refusal_ = reason;
    if (why) *why = reason;
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(settings_mutex_);
    submitted_ = s;
    ++submitted_generation_;
  }
  {
    std::lock_guard<std::mutex> lock(period_refusal_mutex_);
    period_refusal_ = {};
  }
  period_s_ = robot_period_s;
  return true;
}

QString ControllerFacade::period_refusal() const {
  std::lock_guard<std::mutex> lock(period_refusal_mutex_);
  return Texts::phrase(period_refusal_);
}

void ControllerFacade::software_stop() {
  if (session_) session_->loop().request_stop();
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

StopCauses ControllerFacade::last_acknowledge_refusal_causes() const {
  return session_ ? session_->loop().last_acknowledge_refusal_causes() : StopCauses{};
}

unsigned ControllerFacade::acknowledge_refusal_count() const {
  return session_ ? session_->loop().acknowledge_refusal_count() : 0;
}

QString ControllerFacade::last_acknowledge_refusal() const {
  if (fri_ && !link_up_) return tr("no session with the robot: waiting for it");
  if (period_refused_) return tr("the robot's session is refused: %1").arg(period_refusal());
  return session_ ? QString::fromStdString(session_->loop().last_acknowledge_refusal()) : QString();
}

void ControllerFacade::set_estop(EStopSource source, bool pressed) {
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.estops.emplace_back(source, pressed);
}

void ControllerFacade::set_partner_jumper(bool fitted) {
  std::lock_guard<std::mutex> lock(requests_mutex_);
  requests_.jumper = fitted;
}

bool ControllerFacade::set_brush(bool on, QString* error) {
  if (on && stopped()) {
    if (error) *error = tr("the robot is stopped: acknowledge the stop first");
    return false;
  }
  if (session_) session_->loop().request_brush(on);
  return true;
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
  if (calibration_busy()) {
    if (error) *error = tr("a calibration is running");
    return false;
  }
  if (cleaning_busy()) {
    if (error) *error = tr("a cleaning is running");
    return false;
  }
  if (check_busy()) {
    if (error) *error = tr("the connection check is running");
    return false;
  }
  if (!robot_.within_limits(q)) {
    if (error) *error = tr("the target is outside the joint limits");
    return false;
  }
  session_->loop().move_to(q);
  move_name_.clear();
  return true;
}

bool ControllerFacade::move_to(const JointVector& q, const QString& name, QString* error) {
  if (!move_to(q, error)) return false;
  move_name_ = name;
  move_end_s_ = status_.time_s + move_duration_s(q);
  move_started_cycle_ = status_.cycle;
  return true;
}

std::optional<ControllerFacade::MoveInProgress> ControllerFacade::move_in_progress() const {
  // A move planned at a later cycle than the last status: not yet shown as started.
  if (move_name_.isEmpty() || stopped() || (status_.trajectory_done && status_.cycle > move_started_cycle_ + 2))
    return std::nullopt;
  return MoveInProgress{move_name_, std::max(0.0, move_end_s_ - status_.time_s)};
}

double ControllerFacade::recording_seconds() const {
  return recording() ? std::max(0.0, status_.time_s - recording_started_s_) : 0.0;
}

double ControllerFacade::move_duration_s(const JointVector& q) const {
  // The loop plans from the command it sent last, at its next cycle: the duration it will choose,
  // from the GUI's last look at that command (no sample yet: nothing known, 0).
  const JointVector from = history_.size() > 0 ? last_sample_.qc_rad : q;
  return JointTrajectory::duration(from, q, robot_, JointTrajectory::Limits{});
}

bool ControllerFacade::start_recording(const QString& dir, Phrase* why) {
  const RunMeta meta = console_meta("capek-console", robot_, current_tool(), active_settings(), cell_settings_.seed);
  if (!recorder_.start(dir.toStdString(), true, meta, why)) return false;
  recording_dir_ = dir;
  recording_started_s_ = status_.time_s;
  return true;
}

void ControllerFacade::stop_recording() {
  recorder_.stop();
}

void ControllerFacade::take_cell_requests() {
  if (check_phase_.load() == ExperimentPhase::Pending) start_check_now();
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
    session_->loop().request_acknowledge();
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
  st.brush_requested = session_->loop().brush_requested();
  st.partner_jumper = partner_jumper_;
  st.brush_speed_hz = cell_ ? cell_->brush_speed_hz() : 0.0;
  st.notch = notch;
  st.period_refused = period_refused_;
  st.robot_period_s = link_->period_s();
  st.reason = stopped ? reason : StopReason::None;
  copy_text(st.detail, detail);
  // The causes as figures, for the operator's language; the present ones on this very state, so a
  // released button is gone from the display at once (the latch keeps only the first cause).
  const Supervisor& sv = session_->loop().supervisor();
  st.present = sv.present_causes(state);
  if (stopped) {
    st.latched = sv.reason() == reason ? sv.latched_cause() : StopCause{};
    st.latched.reason = reason;
    st.stopped_at_s = sv.reason() == reason ? sv.stopped_at_s() : std::numeric_limits<double>::quiet_NaN();
  }
  if (stopped && reason == StopReason::LinkLost && !st.present.has(StopReason::LinkLost) &&
      st.present.count < kStopReasonCount)  // a loss the loop has not cycled yet
    st.present.items[st.present.count++].reason = StopReason::LinkLost;
  copy_text(st.cabinet_reason, cell_ ? cell_->stop_reason() : std::string());
  st.trajectory_done = session_->loop().trajectory_done();
  st.cycle_cost_us = cost_us;
  st.jitter_us = jitter_us;
  st.period_s = period_s_;
  st.published_s = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  st.experiment_running = experiment_phase_.load() != ExperimentPhase::None;
  st.experiment_progress = experiment_progress_;
  st.calibration_running = calibration_phase_.load() != ExperimentPhase::None;
  st.cleaning_running = cleaning_phase_.load() != ExperimentPhase::None;
  st.tool_mass_kg = session_->loop().tool_mass_kg();
  statuses_.try_push(st);  // only the latest matters to the GUI: a full ring just skips one
}

void ControllerFacade::check_settings_taken() {
  // Rare (after an Apply): the loop takes pending settings at a cycle start, so compare what it
  // runs with what was submitted until they agree, then publish it as active.
  const std::uint64_t gen = submitted_generation_.load();
  if (gen == taken_generation_) return;
  std::lock_guard<std::mutex> lock(settings_mutex_);
  if (session_->loop().settings().fingerprint() == submitted_.fingerprint()) {
    active_ = session_->loop().settings();
    taken_generation_ = gen;
  }
}

// The worker: the session's first state (over FRI: once the robot commands), then one cycle after
// the other — idle, the loop holds or runs the operator's moves; an activity, when one is asked
// for, runs its cycles on this same session and returns here.
void ControllerFacade::run() {
  // Over FRI this thread receives and answers the robot's datagrams itself: at normal priority a
  // loaded desktop could delay a reply past the period: pinned (as bench fri --pin same) and at
  // SCHED_FIFO where allowed. (The embedded cell needs no such thing.)
  if (fri_) fri::place_loop_thread(options_.robot->cpu, 70);
  bool linked = session_->start();
  while (!quit_) {
    if (!linked) {
      if (!fri_ || quit_) break;  // the simulated cell never ends; a stopped link is not reopened
      link_lost();
      // A new session after a loss: the loop starts afresh from its first state (the robot may
      // have moved meanwhile) with LinkLost latched, so nothing moves before Acknowledge.
      linked = session_->restart();
      continue;
    }
    link_up_ = true;
    if (experiment_phase_.load() == ExperimentPhase::Pending) {
      run_experiment_now();
    } else if (calibration_phase_.load() == ExperimentPhase::Pending) {
      run_calibration_now();
    } else if (cleaning_phase_.load() == ExperimentPhase::Pending) {
      run_cleaning_now();
    } else {
      linked = session_->cycle();
      continue;
    }
    linked = !session_->ended();  // the activity's cycles may have met the link's end
  }
}

void ControllerFacade::publish_cycle() {
  const Session& s = *session_;
  const ControlLoop& loop = s.loop();
  const double cost = std::chrono::duration<double>(Clock::now() - link_->received()).count() * 1e6;
  period_refused_ = false;  // a state the loop cycled is one of a session at the console's period
  loss_pending_ = false;    // latched by this cycle, if there was one
  check_settings_taken();
  const Supervisor& sv = loop.supervisor();
  publish(s.state(), loop.sample(), sv.stopped(), sv.reason(), sv.detail(), cost, link_->jitter_us(),
          loop.notch_status());
  if (cleaning_running_) publish_cleaning();
}

// A state no loop cycled (the session not commanding yet, or refused): the robot columns, and as
// reference the pose the robot is held at, with the loop's stop state.
void ControllerFacade::publish_held(const RobotState& state) {
  period_refused_ = link_->period_refused();
  link_up_ = true;
  fill_held_sample(robot_, sampler_, held_fk_, state, held_);
  if (loss_pending_) {  // the new session's first cycle latches it
    publish(state, held_, true, StopReason::LinkLost, lost_reason_, 0, 0);
    return;
  }
  const Supervisor& sv = session_->loop().supervisor();
  publish(state, held_, sv.stopped(), sv.reason(), sv.detail(), 0, 0);
}

// The session ended (IDLE, silence, the robot's side gone): the loop latches LinkLost at its next
// cycle, but there is no cycle without a state, so the console is told here, at once. Then the
// link waits for a new session; its first cycle latches LinkLost, which needs the operator's
// Acknowledge before anything moves.
void ControllerFacade::link_lost() {
  link_up_ = false;
  period_refused_ = false;  // the next session says its own period
  ++link_losses_;
  // In English: the status's detail is for logs, and the check's report is written in English.
  const std::string why = to_string(session_->link_error());
  lost_reason_ = why;
  if (check_) {
    link_->set_monitor(nullptr);
    finish_check(why.empty() ? "the link ended" : why);
  }
  // Lost before the loop ever cycled on this session: it must latch the loss all the same.
  session_->loop().notify_link_lost();
  loss_pending_ = true;
  RobotState state = session_->state();
  state.session = SessionState::Idle;
  state.quality = ConnectionQuality::Poor;
  // The last sample again, with the stop: the loop may never have cycled (lost before commanding),
  // and its empty sample would plot the arm at zero.
  publish(state, last_published_, true, StopReason::LinkLost, lost_reason_, 0, 0);
  fri_->reopen();
}

bool ControllerFacade::start_check(double seconds, const QString& out_dir, QString* error) {
  const auto refuse = [error](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!fri_) return refuse(tr("the connection check runs over FRI only (start the console with --robot)"));
  if (activity_busy()) return refuse(tr("an experiment, a calibration, a cleaning or a check is running"));
  // The check holds the robot where the loop last commanded it: not in the middle of a move.
  if (session_ && !session_->loop().trajectory_done())
    return refuse(tr("the robot is moving: start the check once it holds"));
  if (!(seconds >= 0.5 && seconds <= 3600)) return refuse(tr("the duration must be 0.5–3600 s"));
  if (out_dir.isEmpty()) return refuse(tr("no folder for the report"));
  if (!QDir().mkpath(out_dir)) return refuse(tr("cannot make the folder %1").arg(out_dir));
  CheckSettings s;
  s.seconds = seconds;
  s.controller = active_settings();
  s.tool = current_tool();
  s.tool_label = s.tool.name.empty() ? std::string("none") : s.tool.name;
  check_settings_ = s;
  check_dir_ = out_dir.toStdString();
  abort_check_ = false;
  check_progress_ = 0;
  check_phase_ = ExperimentPhase::Pending;  // the worker takes it before its next receive
  return true;
}

ControllerFacade::CheckResult ControllerFacade::check_result() const {
  std::lock_guard<std::mutex> lock(check_mutex_);
  return check_result_;
}

void ControllerFacade::start_check_now() {
  check_ = std::make_unique<ConnectionCheck>(robot_, check_settings_);
  check_before_ = fri_->stats();
  check_phase_ = ExperimentPhase::Running;
  link_->set_monitor([this](const RobotState& state) { return observe_check(state); });
}

bool ControllerFacade::observe_check(const RobotState& state) {
  const auto now = Clock::now();
  const double unix_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  check_->observe(state, std::chrono::duration<double>(now.time_since_epoch()).count(), unix_s);
  check_progress_ = std::min(1.0, check_->elapsed_s() / check_settings_.seconds);
  if (abort_check_) {
    finish_check("cancelled");
    return false;
  }
  if (!check_->done()) return true;
  finish_check({});
  return false;
}

void ControllerFacade::finish_check(const std::string& ended) {
  CheckLinkFigures figures = link_figures(*fri_, check_before_);
  figures.ended_early = !ended.empty();
  figures.end_reason = ended;
  CheckResult r;
  r.report = check_->evaluate(figures);
  r.out_dir = QString::fromStdString(check_dir_);
  std::string why;
  if (!write_check_report(check_dir_, r.report, check_settings_, &why)) r.write_error = QString::fromStdString(why);
  check_.reset();
  {
    std::lock_guard<std::mutex> lock(check_mutex_);
    check_result_ = std::move(r);
  }
  check_phase_ = ExperimentPhase::None;
  QMetaObject::invokeMethod(this, [this] { Q_EMIT checkFinished(); }, Qt::QueuedConnection);
}

void ControllerFacade::poll() {
  samples_.drain([this](const Sample& s) {
    history_.append(s);
    last_sample_ = s;
  });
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
  drain_cleaning();
  const std::size_t keep = static_cast<std::size_t>(2.0 / period_s_);
  while (cost_us_.size() > keep) cost_us_.pop_front();
  while (jitter_us_.size() > keep) jitter_us_.pop_front();
  Q_EMIT updated();
}

}  // namespace capek::console
