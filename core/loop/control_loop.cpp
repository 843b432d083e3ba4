#include "loop/control_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace capek {
namespace {

// The rotation vector of R (axis·angle), for small Cartesian orientation errors.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

}  // namespace

ControlLoop::ControlLoop(const RobotDescription& robot, const ControllerSettings& settings,
                         const SupervisorSettings& supervisor, const ToolDescription& tool)
    : robot_(robot),
      settings_(settings),
      supervisor_(robot, supervisor),
      tool_(tool),
      notch_(make_notch(settings.period_s)),
      brush_frequency_(make_tracker(settings.period_s)) {
  apply_settings(settings);
  tool_mass_kg_ = tool_.mass_kg();
  force_limit_n_ = supervisor.wrench_force_limit_n;
}

void ControlLoop::apply_settings(const ControllerSettings& s) {
  settings_ = s;
  // The tool's own inertia is not in τ_c: accelerating it reads as a force against the motion
  // and feeds back through the wrench with the loop's delay. Below twice the tool's mass that
  // feedback outweighs the virtual mass and the free-space loop oscillates, so the translations'
  // virtual mass never goes below it (the settings the operator sees keep their value). The
  // rotations likewise: turning the tool about the flange moves Σ mᵢ|cᵢ|² (0.022 kg·m² for the
  // brush tool, above the default 0.02) plus the parts' own inertia, which no tool file holds
  // (the motor's ~0.005 kg·m²): with the floor at 2× a soft rotation (5 N·m/rad) in free space at
  // 10 ms still rang at 3–4 Hz with a 0.95 N line (1.3–2.1 N without it), at 3× 0.23–0.29 N.
  ControllerSettings effective = s;
  for (int i = 0; i < 3; ++i) effective.virtual_mass[i] = std::max(s.virtual_mass[i], 2 * tool_.mass_kg());
  for (int i = 3; i < 6; ++i) effective.virtual_mass[i] = std::max(s.virtual_mass[i], 3 * tool_.second_moment_kgm2());
  admittance_.configure(effective);
  if (s.lowpass_hz > 0) lowpass_.configure(LowPassSettings{s.lowpass_hz, s.period_s});
}

// The brush notch and the frequency tracker depend on the period alone (their buffers are sized
// by it). They start at the thesis's measured brush speed, 24.6 Hz.
TrackingNotch ControlLoop::make_notch(double period_s) {
  NotchSettings notch;
  notch.sample_period_s = period_s;
  return TrackingNotch(notch);
}
FrequencyTracker ControlLoop::make_tracker(double period_s) {
  FrequencyTrackerSettings tracker;
  tracker.sample_period_s = period_s;
  tracker.min_amplitude = 0.2;  // N: below it there is no running brush to follow
  return FrequencyTracker(tracker);
}

bool ControlLoop::submit_settings(const ControllerSettings& s, Phrase* error) {
  const auto problems = s.problems();
  if (!problems.empty()) {
    if (error) *error = listed(problems);
    return false;
  }
  TrackingNotch notch = make_notch(s.period_s);
  FrequencyTracker tracker = make_tracker(s.period_s);
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.settings = s;
  pending_.notch = std::move(notch);
  pending_.tracker = std::move(tracker);
  return true;
}

void ControlLoop::submit_tool(const ToolDescription& tool) {
  const ToolCompensation compensation(tool);
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.tool = compensation;
}

void ControlLoop::set_injected_wrench(const Wrench& w) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.injected = w;
}

void ControlLoop::set_compliance(bool on) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.compliance = on;
}

void ControlLoop::move_to(const JointVector& target, const JointTrajectory::Limits& limits) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.move = std::make_pair(target, limits);
  pending_.linear.reset();
  pending_.step.reset();
  pending_.path.reset();
  pending_.motion = ++motions_requested_;
}

void ControlLoop::move_linear(const Pose& target, std::optional<double> delta,
                              const CartesianTrajectory::Limits& limits) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.linear = Pending::Linear{target, delta, limits};
  pending_.move.reset();
  pending_.step.reset();
  pending_.path.reset();
  pending_.motion = ++motions_requested_;
}

void ControlLoop::step_to(const JointVector& target) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.step = target;
  pending_.move.reset();
  pending_.linear.reset();
  pending_.path.reset();
  pending_.motion = ++motions_requested_;
}

void ControlLoop::follow_path(std::shared_ptr<const JointPath> path) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.path = std::move(path);
  pending_.move.reset();
  pending_.linear.reset();
  pending_.step.reset();
  pending_.motion = ++motions_requested_;
}

void ControlLoop::set_reference_offset(const Eigen::Vector3d& offset_m) {
  if (!offset_m.allFinite()) return;
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.reference_offset = offset_m;
}

void ControlLoop::set_force_limit(double newtons) {
  if (!(newtons > 0) || !std::isfinite(newtons)) return;  // no limit is no option
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.force_limit = newtons;
}

void ControlLoop::request_brush(bool on) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_.brush = on;
}

std::string ControlLoop::last_brush_refusal() const {
  std::lock_guard<std::mutex> lock(refusal_mutex_);
  return brush_refusal_;
}

void ControlLoop::restart() {
  restart_requested_ = true;
}

Phrase ControlLoop::last_move_refusal() const {
  std::lock_guard<std::mutex> lock(refusal_mutex_);
  return move_refusal_;
}

void ControlLoop::request_stop() {
  stop_requested_ = true;
}
void ControlLoop::notify_link_lost() {
  link_lost_ = true;
}
void ControlLoop::request_acknowledge() {
  acknowledge_requested_ = true;
}
void ControlLoop::request_limit_recovery() {
  recovery_requested_ = true;
}

std::string ControlLoop::last_acknowledge_refusal() const {
  std::lock_guard<std::mutex> lock(refusal_mutex_);
  return refusal_;
}

StopCauses ControlLoop::last_acknowledge_refusal_causes() const {
  std::lock_guard<std::mutex> lock(refusal_mutex_);
  return refusal_causes_;
}

void ControlLoop::take_pending(const RobotState& state) {
  // try_lock: a cycle never waits for another thread; what is pending now waits one more cycle.
  std::unique_lock<std::mutex> lock(pending_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (pending_.settings) {
    const bool period_changed = pending_.settings->period_s != settings_.period_s;
    apply_settings(*pending_.settings);
    if (period_changed) {
      // A stiffness change keeps the tracked brush frequency; a new period needs new buffers.
      std::swap(notch_, *pending_.notch);
      std::swap(brush_frequency_, *pending_.tracker);
      admittance_.reset();
      tool_acceleration_.reset();
    }
    pending_.settings.reset();
  }
  if (pending_.tool) {
    tool_ = *pending_.tool;
    apply_settings(settings_);   // the virtual-mass floor follows the tool's mass
    tool_acceleration_.reset();  // its centre of mass moved: no acceleration from the jump
    tool_mass_kg_ = tool_.mass_kg();
    pending_.tool.reset();
  }
  if (pending_.injected) {
    injected_ = *pending_.injected;
    pending_.injected.reset();
  }
  if (pending_.compliance) {
    compliance_ = *pending_.compliance;
    pending_.compliance.reset();
  }
  take_motion(state);
  if (pending_.reference_offset) {
    // Dropped while stopped, as every request that would move the arm after Acknowledge.
    if (!supervisor_.stopped()) reference_offset_ = *pending_.reference_offset;
    pending_.reference_offset.reset();
  }
  if (pending_.force_limit) {
    supervisor_.set_wrench_force_limit(*pending_.force_limit);
    force_limit_n_ = *pending_.force_limit;
    pending_.force_limit.reset();
  }
  if (pending_.brush) {
    // Refused while stopped, and dropped: a request is never kept to act after Acknowledge.
    const bool refused = *pending_.brush && supervisor_.stopped();
    brush_requested_ = *pending_.brush && !refused;
    std::unique_lock<std::mutex> refusal(refusal_mutex_, std::try_to_lock);
    if (refusal.owns_lock())
      brush_refusal_ =
          refused ? std::string("the brush: ") + describe(supervisor_.reason()) + ": acknowledge first" : std::string();
    pending_.brush.reset();
  }
}

// A step that one cycle cannot travel within v_max·T is refused whole, the joint and the limit named
// (the limit would otherwise turn it into a ramp, which is no step).
Phrase ControlLoop::step_refusal(const JointVector& target) const {
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& js = robot_.joints[i];
    const double travel = std::abs(target[i] - previous_command_[i]);
    if (!std::isfinite(target[i])) return {CAPEK_PHRASE("loop", "step: A%1 is not a number"), {i + 1}};
    if (target[i] < js.position_min_rad || target[i] > js.position_max_rad)
      return {CAPEK_PHRASE("loop", "step: A%1 beyond its joint limit"), {i + 1}};
    const double limit = step_limit_rad(js, settings_.period_s);
    if (travel > limit)
      return {
          CAPEK_PHRASE("loop", "step: A%1 would travel %2 rad in one cycle, above v_max·T = %3 rad (%4 rad/s × %5 s)"),
          {i + 1, Phrase::Arg::g(travel, 4), Phrase::Arg::g(limit, 4), Phrase::Arg::g(js.velocity_max_rad_s, 4),
           Phrase::Arg::g(settings_.period_s, 4)}};
  }
  return {};
}

void ControlLoop::refuse_motion(const Phrase& why) {
  move_refused_ = !why.empty();
  // Only a refusal builds text (an operator's request that failed, not the cycle's own work).
  std::unique_lock<std::mutex> refusal(refusal_mutex_, std::try_to_lock);
  if (refusal.owns_lock()) move_refusal_ = why;
}

// The motion requested last (a move, a line or a step: a new one replaces one not yet taken). A
// stopped loop refuses new motion until acknowledged; the refusal is reported, not silent.
void ControlLoop::take_motion(const RobotState& state) {
  if (pending_.motion == motions_taken_.load()) return;
  Phrase why;
  if (supervisor_.stopped()) why = Phrase(CAPEK_PHRASE("loop", "stopped: acknowledge first"));
  bool moving = false;
  if (pending_.move) {
    if (why.empty()) {
      trajectory_.move(previous_command_, pending_.move->first, state.time_s, robot_, pending_.move->second);
      linear_.reset();
      stepping_ = false;
      moving = true;
    }
  } else if (pending_.linear) {
    if (why.empty()) {
      auto line = CartesianTrajectory::plan(robot_, previous_command_, pending_.linear->target, pending_.linear->delta,
                                            state.time_s, pending_.linear->limits, &why);
      if (line) {
        linear_ = std::move(line);
        stepping_ = false;
        moving = true;
      }
    }
  } else if (pending_.step) {
    if (why.empty()) why = step_refusal(*pending_.step);
    if (why.empty()) {
      trajectory_.hold(*pending_.step);
      linear_.reset();
      stepping_ = true;
      moving = true;
    }
  } else if (pending_.path) {
    if (why.empty()) {
      // The path continues the reference where it is now (the command is the reference displaced by
      // the compliance, which the path keeps): a start elsewhere would be a jump of the reference.
      const JointVector now = linear_ ? linear_->at(state.time_s)
                              : path_ ? path_->at(state.time_s - path_t0_)
                                      : trajectory_.at(state.time_s);
      for (int i = 0; i < kJoints && why.empty(); ++i)
        if (std::abs(pending_.path->front()[i] - now[i]) > step_limit_rad(robot_.joints[i], settings_.period_s))
          why =
              Phrase(CAPEK_PHRASE("loop", "path: A%1 starts away from the present reference: move to its start first"),
                     {i + 1});
    }
    if (why.empty()) {
      // The requester keeps its own reference to every path (follow_path), so dropping one here
      // never frees it in the cycle.
      path_ = pending_.path;
      path_t0_ = state.time_s;
      linear_.reset();
      stepping_ = false;
      moving = true;
    }
  }
  // Any other motion ends a path and works in the base frame again.
  if (moving && !pending_.path) {
    path_.reset();
    task_frame_.setIdentity();
  }
  // A refused motion leaves what ran before it running (a hold, or the motion it did not replace).
  if (moving) trajectory_done_ = false;
  frame_changed_ |= moving;
  refuse_motion(why);
  pending_.move.reset();
  pending_.linear.reset();
  pending_.step.reset();
  pending_.path.reset();
  motions_taken_ = pending_.motion;
}

void ControlLoop::estimate_wrench(const RobotState& state) {
  forward_kinematics(robot_, state.q_rad, fk_measured_);
  damped_pseudo_inverses(flange_jacobian(fk_measured_), settings_.dls, pinv_measured_);
  wrench_raw_.noalias() = pinv_measured_.jt_pinv * state.tau_ext_nm;
  const Eigen::Matrix3d& r = fk_measured_.flange.linear();
  const Eigen::Vector3d& a = tool_acceleration_.push(tool_.com_position(fk_measured_.F, r), settings_.period_s);
  Wrench w = tool_.compensate(wrench_raw_, r, state.brush_output, a);
  // The notch follows the brush only while it runs; otherwise it passes the wrench unchanged.
  const bool notch_on = settings_.notch && state.brush_output;
  notch_.set_enabled(notch_on);
  if (notch_on) {
    const FrequencyEstimate& f = brush_frequency_.process(w[0]);
    if (f.valid) notch_.set_centre_hz(f.frequency_hz);
  }
  w = notch_.process(w);
  notch_status_.running = true;
  notch_status_.active = notch_on;
  notch_status_.centre_hz = notch_.centre_hz();
  notch_status_.delay_s = notch_.group_delay_dc_s();
  // While the brush is off the tracker is not fed: its last estimate is no longer the brush's.
  const FrequencyEstimate& tracked = brush_frequency_.estimate();
  notch_status_.tracking = notch_on && tracked.valid;
  notch_status_.tracked_hz = notch_status_.tracking ? tracked.frequency_hz : std::numeric_limits<double>::quiet_NaN();
  notch_status_.tracked_amplitude =
      notch_status_.tracking ? tracked.amplitude : std::numeric_limits<double>::quiet_NaN();
  if (settings_.lowpass_hz > 0) w = lowpass_.process(w);
  wrench_ = w + injected_;
}

// Thesis chapter 8, with its slip corrected: F_d = (Jᵀ)⁺ τ_d (here the compensated, filtered
// wrench), x_d = K⁻¹ F_d, Θ_d = J⁺ x_d, Θ_r = Θ_t + Θ_d, Θ_a = diag(K_p)(Θ_r − Θ_m),
// |Θ_a,i| ≤ v_max,i·T, Θ_c = Θ_a + Θ_m.
JointVector ControlLoop::thesis_law(const RobotState& state, const JointVector& q_t) {
  for (int i = 0; i < 6; ++i) thesis_deflection_[i] = compliance_ ? wrench_[i] / settings_.stiffness[i] : 0.0;
  const JointVector theta_d = pinv_measured_.j_pinv * thesis_deflection_;
  const JointVector theta_r = q_t + theta_d;
  JointVector theta_a = settings_.kp.cwiseProduct(theta_r - state.q_rad);
  for (int i = 0; i < kJoints; ++i) {
    const double step = robot_.joints[i].velocity_max_rad_s * settings_.period_s;
    theta_a[i] = std::clamp(theta_a[i], -step, step);
  }
  return theta_a + state.q_rad;
}

// The robust mode: the Cartesian admittance's deflection x_d displaces the reference pose; one
// damped least-squares step from the previous command goes towards it, and the null space pulls
// the arm towards the trajectory's joints, which keeps the elbow angle δ where the trajectory has it.
JointVector ControlLoop::robust_law(const JointVector& q_t) {
  if (frame_changed_) {
    admittance_.change_frame(stepped_frame_, task_frame_);
    frame_changed_ = false;
  }
  stepped_frame_ = task_frame_;
  const Wrench& x_d = compliance_ ? admittance_.step(wrench_, fk_measured_.F, task_frame_) : Wrench::Zero().eval();
  forward_kinematics(robot_, previous_command_, fk_command_);
  const Jacobian j = flange_jacobian(fk_command_);
  damped_pseudo_inverses(j, settings_.dls, pinv_command_);
  const Eigen::Vector3d p_target = fk_reference_.F + reference_offset_ + x_d.head<3>();
  const Eigen::Matrix3d r_target =
      Eigen::AngleAxisd(x_d.tail<3>().norm(),
                        x_d.tail<3>().norm() > 1e-12 ? x_d.tail<3>().normalized() : Eigen::Vector3d::UnitZ().eval())
          .toRotationMatrix() *
      fk_reference_.flange.linear();
  Wrench error;
  error.head<3>() = p_target - fk_command_.F;
  error.tail<3>() = rotation_vector(r_target * fk_command_.flange.linear().transpose());
  const JointVector dq_task = pinv_command_.j_pinv * error;
  const Eigen::Matrix<double, kJoints, kJoints> null =
      Eigen::Matrix<double, kJoints, kJoints>::Identity() - pinv_command_.j_pinv * j;
  const JointVector dq_null = null * (settings_.nullspace_gain * (q_t - previous_command_));
  return previous_command_ + dq_task + dq_null;
}

void ControlLoop::hold_here(const RobotState& state) {
  // Hold where the robot is, but never at a position that is not a number (the joint holds its
  // last command instead) nor beyond a joint limit (the hold is the limit): a stop caused by a
  // bad measurement must not command it.
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& js = robot_.joints[i];
    const double q = std::isfinite(state.q_rad[i]) ? state.q_rad[i] : previous_command_[i];
    hold_q_[i] = std::clamp(q, js.position_min_rad, js.position_max_rad);
  }
  trajectory_.hold(hold_q_);
  linear_.reset();
  path_.reset();  // the task frame stays: nothing turns under a stop
  // A stop forgets the reference offset as it forgets the motion: the hold is where the arm is, and
  // an offset kept would move the target by it at Acknowledge.
  reference_offset_.setZero();
  stepping_ = false;
  trajectory_done_ = true;
  admittance_.reset();
}

void ControlLoop::start_limit_recovery(const RobotState& state) {
  const double out = supervisor_.settings().joint_limit_margin_rad + deg_to_rad(1);
  JointVector target = hold_q_;
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& js = robot_.joints[i];
    target[i] = std::clamp(target[i], js.position_min_rad + out, js.position_max_rad - out);
  }
  JointTrajectory::Limits slow;
  slow.velocity_fraction = 0.1;
  slow.acceleration_rad_s2 = 0.5;
  trajectory_.move(hold_q_, target, state.time_s, robot_, slow);
  recovering_ = true;
}

const RobotCommand& ControlLoop::cycle(const RobotState& state) {
  if (restart_requested_.exchange(false)) started_ = false;
  if (!started_) {
    started_ = true;
    t0_ = state.time_s;
    previous_command_ = state.q_commanded_rad.allFinite() ? state.q_commanded_rad : state.q_rad;
    hold_here(state);
    lowpass_.reset(Wrench::Zero());
    notch_.reset(Wrench::Zero());
  }
  // The robot took another command than ours last (the link's hold for a late reply, or the
  // interpolator's position as the first commanding reply): the next one is limited from that.
  // From our own, it could be two steps at once: 1.08 v_max·T at 1 ms, which the robot refused.
  if (state.command_replaced && state.q_commanded_rad.allFinite()) previous_command_ = state.q_commanded_rad;
  take_pending(state);
  if (stop_requested_.exchange(false)) supervisor_.software_stop();
  if (link_lost_.exchange(false)) supervisor_.link_lost();
  estimate_wrench(state);
  supervisor_.check_state(state, wrench_);
  if (acknowledge_requested_.exchange(false)) {
    std::string why;
    StopCauses still;
    const bool accepted = supervisor_.acknowledge(state, &why, &still);
    // try_lock: a reader of the refusal (the console) must never hold the cycle up; the next
    // acknowledge says it again. An accepted acknowledge clears the old refusal.
    std::unique_lock<std::mutex> lock(refusal_mutex_, std::try_to_lock);
    if (lock.owns_lock()) {
      refusal_ = accepted ? std::string() : why;
      refusal_causes_ = still;  // empty when accepted
      if (!accepted) acknowledge_refusals_.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // Limits: never faster than v_max from the command sent last, never beyond a joint limit —
  // for every command, the held one too: the measured position a stop holds at can be farther
  // from the last command than v_max·T (tracking error, a bad measurement), and the robot would
  // refuse that jump; the hold is approached at v_max instead, within a cycle when it followed.
  auto limit = [&](JointVector& q) {
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& js = robot_.joints[i];
      const double step = step_limit_rad(js, settings_.period_s);
      q[i] = std::clamp(q[i], previous_command_[i] - step, previous_command_[i] + step);
      q[i] = std::clamp(q[i], js.position_min_rad, js.position_max_rad);
    }
    // T1 (manual reduced speed): the flange no faster than 250 mm/s, which the robot itself
    // monitors; the step is shortened along itself (the joint limits above still hold, a shorter
    // step inside them). Linear in q to first order: a second pass catches the curvature.
    if (state.operation_mode != OperationMode::Test1) return;
    const double most = kTest1FlangeSpeedMps * settings_.period_s;
    forward_kinematics(robot_, previous_command_, fk_t1_from_);
    for (int pass = 0; pass < 2; ++pass) {
      forward_kinematics(robot_, q, fk_t1_to_);
      const double moved = (fk_t1_to_.F - fk_t1_from_.F).norm();
      if (moved <= most) break;
      q = previous_command_ + (q - previous_command_) * (0.999 * most / moved);
      speed_limited_ = true;
    }
  };
  speed_limited_ = false;
  JointVector q_command;
  if (linear_ && linear_->done(state.time_s)) {
    trajectory_.hold(linear_->end());
    linear_.reset();
  }
  if (path_ && state.time_s - path_t0_ >= path_->duration_s()) {
    trajectory_.hold(path_->back());
    task_frame_ = path_->frame_at(path_->duration_s());
    path_.reset();
  }
  if (path_) task_frame_ = path_->frame_at(state.time_s - path_t0_);
  const JointVector q_t = linear_ ? linear_->at(state.time_s)
                          : path_ ? path_->at(state.time_s - path_t0_)
                                  : trajectory_.at(state.time_s);
  forward_kinematics(robot_, q_t, fk_reference_);  // the reference pose: the robust law's and the record's
  const bool recovery_asked = recovery_requested_.exchange(false);
  if (supervisor_.stopped()) {
    // Every stop holds where the robot is and forgets the motion it interrupted.
    if (!was_stopped_) {
      hold_here(state);
      recovering_ = false;
    }
    was_stopped_ = true;
    if (recovery_asked && !recovering_ && supervisor_.only_joint_margin_persists(state)) start_limit_recovery(state);
    if (recovering_ && supervisor_.causes_besides_joint_margin(state)) {
      recovering_ = false;  // anything else wrong during the recovery: hold where it got to
      hold_here(state);
    }
    if (recovering_) {
      q_command = trajectory_.at(state.time_s);
      if (trajectory_.done(state.time_s)) {
        recovering_ = false;
        hold_q_ = trajectory_.target();
      }
    } else {
      q_command = hold_q_;
    }
    limit(q_command);
  } else {
    recovering_ = false;
    if (was_stopped_) {
      // Acknowledged: resume from the hold, the command continuous with what was sent
      // (previous_command_ stays the command sent last, so the first new one cannot jump).
      hold_here(state);
      was_stopped_ = false;
    }
    if (stepping_)
      q_command = q_t;  // a step input, checked like every command below
    else
      q_command = settings_.mode == ComplianceMode::Thesis ? thesis_law(state, q_t) : robust_law(q_t);
    limit(q_command);
    if (!supervisor_.check_command(q_command, previous_command_, settings_.period_s)) {
      hold_here(state);
      q_command = hold_q_;
      limit(q_command);
    }
  }
  // A motion whose command the T1 limit held back is not done until the command got there.
  trajectory_done_ = !linear_ && !path_ && trajectory_.done(state.time_s) && !speed_limited_;
  speed_limited_flag_ = speed_limited_;
  recovering_flag_ = recovering_;
  // The brush, by its one rule: requested, the drives on, no stop latched; a stop drops the request.
  const bool stopped = supervisor_.stopped();
  if (stopped) brush_requested_ = false;
  stopped_flag_ = stopped;
  command_.brush_on = brush_requested_.load() && !stopped && state.drives_active();
  command_.q_rad = q_command;
  previous_command_ = q_command;

  // The record of this cycle.
  sample_.t_s = state.time_s - t0_;
  sample_.q_rad = state.q_rad;
  sample_.qc_rad = q_command;
  sample_.tau_m_nm = state.tau_measured_nm;
  sample_.tau_c_nm = state.tau_commanded_nm;
  sample_.tau_ext_nm = state.tau_ext_nm;
  sample_.wrench_raw = wrench_raw_;
  sample_.flange_p_m = fk_measured_.F;
  sample_.brush_on = state.brush_output;
  sample_.estop = state.estop.any();
  sample_.fault = static_cast<std::uint16_t>(supervisor_.reason());
  sample_.has_controller = true;
  sample_.wrench_ctrl = wrench_;
  sample_.deflection = settings_.mode == ComplianceMode::Thesis ? thesis_deflection_ : admittance_.deflection();
  sample_.reference_p_m = fk_reference_.F;
  sample_.contact_n = state.contact_n;
  return command_;
}

}  // namespace capek
