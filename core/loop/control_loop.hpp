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

  // Any thread. Validated here; applied at the next cycle boundary. False (with the reasons)
  // when invalid: nothing changes then.
  bool submit_settings(const ControllerSettings& s, std::string* error = nullptr);
  void set_injected_wrench(const Wrench& w);  // simulated forces (thesis 9.4), base frame, added to the estimate
  void set_compliance(bool on);               // off: the trajectory alone, as "follow joint trajectory"
  void move_to(const JointVector& target, const JointTrajectory::Limits& limits = {});
  void request_stop();         // the software Stop: latched like any other stop
  void request_acknowledge();  // taken at the next cycle, refused while a cause persists
  bool trajectory_done() const { return trajectory_done_.load(); }
  std::string last_acknowledge_refusal() const;

 private:
  struct Pending {
    std::optional<ControllerSettings> settings;
    std::optional<Wrench> injected;
    std::optional<bool> compliance;
    std::optional<std::pair<JointVector, JointTrajectory::Limits>> move;
  };
  void take_pending(const RobotState& state);
  void apply_settings(const ControllerSettings& s);
  void estimate_wrench(const RobotState& state);
  JointVector thesis_law(const RobotState& state, const JointVector& q_t);
  JointVector robust_law(const JointVector& q_t);
  void hold_here(const RobotState& state);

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

  KinematicState fk_measured_, fk_command_, fk_reference_;
  PseudoInverses pinv_measured_, pinv_command_;
  Wrench wrench_raw_ = Wrench::Zero(), wrench_ = Wrench::Zero(), injected_ = Wrench::Zero();
  Wrench thesis_deflection_ = Wrench::Zero();
  JointVector previous_command_ = JointVector::Zero(), hold_q_ = JointVector::Zero();
  RobotCommand command_;
  Sample sample_;
  bool started_ = false, compliance_ = true, was_stopped_ = false;
  double t0_ = 0;

  std::mutex pending_mutex_;
  Pending pending_;
  std::atomic<bool> stop_requested_{false}, acknowledge_requested_{false}, trajectory_done_{true};
  mutable std::mutex refusal_mutex_;
  std::string refusal_;
};

}  // namespace capek
