#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "control/admittance.hpp"
#include "control/controller_settings.hpp"
#include "control/filters.hpp"
#include "control/tool.hpp"
#include "link/robot_state.hpp"
#include "loop/cartesian_trajectory.hpp"
#include "loop/joint_path.hpp"
#include "loop/joint_trajectory.hpp"
#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "record/sample.hpp"
#include "safety/supervisor.hpp"

namespace capek {

// One cycle = read state → supervisor → external wrench estimate → compliance law → limits →
// command → one Sample. The cycle itself neither sleeps, nor does I/O, nor allocates; the
// link paces it. Requests from other threads (new settings, stop, acknowledge, simulated
// forces) wait in a pending slot that the cycle takes over at its start, all or nothing.
class ControlLoop {
 public:
  ControlLoop(const RobotDescription& robot, const ControllerSettings& settings, const SupervisorSettings& supervisor,
              const ToolDescription& tool);

  const RobotCommand& cycle(const RobotState& state);
  const Sample& sample() const { return sample_; }
  const Supervisor& supervisor() const { return supervisor_; }
  const ControllerSettings& settings() const { return settings_; }
  const CartesianAdmittance& admittance() const { return admittance_; }  // contact state, K̂ (robust mode)
  const ToolCompensation& tool() const { return tool_; }                 // the cycle's thread only
  // Any thread: the mass of the tool the loop compensates now (after a submit_tool, once taken).
  double tool_mass_kg() const { return tool_mass_kg_.load(); }
  // The brush notch and its frequency tracker as of the last cycle (the loop's thread, or a copy
  // the thread that cycles takes after cycle(): it is plain data).
  const NotchStatus& notch_status() const { return notch_status_; }

  // Any thread. Validated here; applied at the next cycle boundary. False (with the reasons)
  // when invalid: nothing changes then.
  bool submit_settings(const ControllerSettings& s, Phrase* error = nullptr);
  // Any thread: a new tool (a calibration's result) — its compensation replaces the old one whole at
  // the next cycle boundary, with the virtual-mass floor it sets. Built here, so the cycle only
  // copies plain numbers.
  void submit_tool(const ToolDescription& tool);
  void set_injected_wrench(const Wrench& w);  // simulated forces (thesis 9.4), base frame, added to the estimate
  void set_compliance(bool on);               // off: the trajectory alone, as "follow joint trajectory"
  // A joint move, planned at the next cycle from the command sent last (within v_max and the
  // joint limits). Refused while stopped (last_move_refused()).
  void move_to(const JointVector& target, const JointTrajectory::Limits& limits = {});
  // A joint step (thesis 9.3): from the next cycle the command is `target` itself, not a planned
  // trajectory towards it, until the next move, step or stop. It goes through the same limits and
  // the supervisor's check as every command, and is refused as a whole — nothing moves — while
  // stopped or when a joint would travel more than v_max·T of the period in force in one cycle
  // (the refusal names the joint and the limit: last_move_refusal()). Compliance is not applied
  // to it: a step is the servo's input.
  void step_to(const JointVector& target);
  // The most one joint may travel in one period of `period_s`, as every command is limited (rad).
  static double step_limit_rad(const JointSpec& joint, double period_s) {
    return joint.velocity_max_rad_s * period_s * 0.999;
  }
  // Any thread. The brush motor's output is decided in the cycle by one rule: on only while it is
  // requested, the drives are on and no stop is latched. Every stop drops the request in the cycle
  // that latches it, so the motor stays off after Acknowledge until it is asked for again; a
  // request to switch on while stopped is refused (last_brush_refusal()) and dropped, never kept.
  void request_brush(bool on);
  bool brush_requested() const { return brush_requested_.load(); }
  std::string last_brush_refusal() const;
  // Any thread: a stop is latched as of the last cycle (the supervisor's own state is the cycle's).
  bool stopped() const { return stopped_flag_.load(); }
  // Any thread: a new robot session (FRI, after a loss) — the next cycle starts afresh from its
  // state (holding at the position the robot reports as commanded, no motion kept) with whatever
  // stop is latched still latched.
  void restart();
  // A straight flange line to `target` (elbow angle δ kept unless given), through the analytic IK
  // in the present configuration; planned at the next cycle from the command sent last. A path
  // that cannot be followed is refused as a whole (last_move_refused(), last_move_refusal()).
  void move_linear(const Pose& target, std::optional<double> delta = std::nullopt,
                   const CartesianTrajectory::Limits& limits = {});
  Phrase last_move_refusal() const;
  // A sampled joint path (a brushing stroke), followed from the next cycle with the compliance law
  // on it and the admittance's axes in the path's task frame (JointPath::frame_at), which stays in
  // force after the path has ended until the next move, line or step. It must start where the
  // reference is (within one period's v_max·T: move there first); refused as a whole otherwise and
  // while stopped (last_move_refusal()). The caller keeps its own reference to the path, so that
  // the cycle never frees it.
  void follow_path(std::shared_ptr<const JointPath> path);
  // The supervisor's limit on |f| of the controller's wrench from the next cycle (an activity's own,
  // e.g. the cleaning's 30 N); a crossing latches WrenchLimit like any stop. Any thread.
  void set_force_limit(double newtons);
  // Any thread: a translation added to the reference position from the next cycle (base frame), e.g.
  // where a cleaning has found the shoe really is; zero by default, kept until changed. Not applied
  // to steps (a step is the servo's input).
  void set_reference_offset(const Eigen::Vector3d& offset_m);
  // The admittance's axes as of the last cycle (the cycling thread only).
  const Eigen::Matrix3d& task_frame() const { return task_frame_; }
  double force_limit() const { return force_limit_n_.load(); }
  void request_stop();  // the software Stop: latched like any other stop
  // The link ended (RobotLink::receive() returned false): latches LinkLost now, so the record, the
  // console and the next session see it; a new session needs an acknowledge. Any thread.
  void notify_link_lost();
  void request_acknowledge();  // taken at the next cycle, refused while a cause persists
  // Stopped at the joint-limit margin with nothing else wrong: moves the joints inside the margin
  // straight out of it (to margin + 1°, at a tenth of v_max, compliance off) while the stop stays
  // latched; afterwards acknowledge succeeds. Ignored in any other situation.
  void request_limit_recovery();
  bool recovering() const { return recovering_flag_.load(); }
  // The robot reports T1 (manual reduced speed): every command keeps the flange within
  // kTest1FlangeSpeedMps; true while that limit shortened the last cycle's command.
  static constexpr double kTest1FlangeSpeedMps = 0.25;
  bool speed_limited() const { return speed_limited_flag_.load(); }
  // Every motion requested so far has been taken by a cycle and has ended (or was refused).
  bool trajectory_done() const {
    const std::uint64_t taken = motions_taken_.load();
    return taken == motions_requested_.load() && trajectory_done_.load();
  }
  // The last move_to arrived while the loop was stopped and was dropped: acknowledge first.
  bool last_move_refused() const { return move_refused_.load(); }
  std::string last_acknowledge_refusal() const;
  // The same refusal as figures: every cause that persisted (empty after an accepted acknowledge).
  StopCauses last_acknowledge_refusal_causes() const;
  // How many Acknowledges were refused so far: a display tells a refusal made since it last saw
  // the causes change from an old one whose causes are back. Any thread.
  unsigned acknowledge_refusal_count() const { return acknowledge_refusals_.load(std::memory_order_relaxed); }

 private:
  struct Pending {
    std::optional<ControllerSettings> settings;
    std::optional<Wrench> injected;
    std::optional<ToolCompensation> tool;
    std::optional<bool> compliance;
    std::optional<std::pair<JointVector, JointTrajectory::Limits>> move;
    struct Linear {
      Pose target;
      std::optional<double> delta;
      CartesianTrajectory::Limits limits;
    };
    std::optional<Linear> linear;
    std::optional<JointVector> step;
    std::shared_ptr<const JointPath> path;
    std::optional<double> force_limit;
    std::optional<Eigen::Vector3d> reference_offset;
    std::optional<bool> brush;
    std::uint64_t motion = 0;  // the generation of the last motion request (move, line or step)
    // Built by the submitting thread for the submitted period, so a period change does not
    // allocate in the cycle: swapped in there, and the old ones wait here until the next
    // submission destroys them, off the cycle too.
    std::optional<TrackingNotch> notch;
    std::optional<FrequencyTracker> tracker;
  };
  void take_pending(const RobotState& state);
  void apply_settings(const ControllerSettings& s);
  static TrackingNotch make_notch(double period_s);
  static FrequencyTracker make_tracker(double period_s);
  void estimate_wrench(const RobotState& state);
  JointVector thesis_law(const RobotState& state, const JointVector& q_t);
  JointVector robust_law(const JointVector& q_t);
  void hold_here(const RobotState& state);
  void start_limit_recovery(const RobotState& state);
  void take_motion(const RobotState& state);
  void refuse_motion(const Phrase& why);
  Phrase step_refusal(const JointVector& target) const;

  const RobotDescription& robot_;
  ControllerSettings settings_;
  Supervisor supervisor_;
  ToolCompensation tool_;
  LowPass2 lowpass_;
  TrackingNotch notch_;
  FrequencyTracker brush_frequency_;
  SecondDifference tool_acceleration_;  // of the tool's centre of mass, from the measured joints
  CartesianAdmittance admittance_;
  JointTrajectory trajectory_;
  std::optional<CartesianTrajectory> linear_;  // while a straight-line move runs
  std::shared_ptr<const JointPath> path_;      // while a sampled path runs
  double path_t0_ = 0;
  Eigen::Matrix3d task_frame_ = Eigen::Matrix3d::Identity();  // the admittance's axes (follow_path)
  // The frame the admittance last stepped in, and whether a new motion may have changed it at once
  // (a path starting in its own frame, a joint move back in the base frame): the admittance's state
  // is then re-expressed so that the deflection stays where it is instead of turning with the axes.
  Eigen::Matrix3d stepped_frame_ = Eigen::Matrix3d::Identity();
  bool frame_changed_ = false;
  Eigen::Vector3d reference_offset_ = Eigen::Vector3d::Zero();
  bool stepping_ = false;                      // the command is the trajectory's hold itself (step_to)

  KinematicState fk_measured_, fk_command_, fk_reference_;
  KinematicState fk_t1_from_, fk_t1_to_;  // the T1 speed limit's scratch
  bool speed_limited_ = false;            // this cycle's command was shortened by it
  PseudoInverses pinv_measured_, pinv_command_;
  Wrench wrench_raw_ = Wrench::Zero(), wrench_ = Wrench::Zero(), injected_ = Wrench::Zero();
  Wrench thesis_deflection_ = Wrench::Zero();
  JointVector previous_command_ = JointVector::Zero(), hold_q_ = JointVector::Zero();
  RobotCommand command_;
  Sample sample_;
  NotchStatus notch_status_;
  bool started_ = false, compliance_ = true, was_stopped_ = false, recovering_ = false;
  double t0_ = 0;

  std::mutex pending_mutex_;
  Pending pending_;
  std::atomic<bool> stop_requested_{false}, acknowledge_requested_{false}, trajectory_done_{true};
  // Requests count up (under pending_mutex_), the cycle records the one it took: trajectory_done()
  // cannot read a finished old motion as the new one's end. trajectory_done_ is the cycle's alone.
  std::atomic<std::uint64_t> motions_requested_{0}, motions_taken_{0};
  std::atomic<bool> brush_requested_{false}, stopped_flag_{false}, restart_requested_{false};
  std::atomic<bool> recovery_requested_{false}, recovering_flag_{false}, move_refused_{false};
  std::atomic<bool> speed_limited_flag_{false};
  std::atomic<bool> link_lost_{false};
  std::atomic<double> tool_mass_kg_{0}, force_limit_n_{0};
  mutable std::mutex refusal_mutex_;
  std::string refusal_, brush_refusal_;
  Phrase move_refusal_;
  StopCauses refusal_causes_;
  std::atomic<unsigned> acknowledge_refusals_{0};  // raised with refusal_causes_, under refusal_mutex_
};

}  // namespace capek
