#pragma once
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "link/robot_state.hpp"
#include "model/robot_description.hpp"
#include "sim/cell_settings.hpp"

namespace capek {

class MujocoModel;

enum class EStopSource { SmartPad, ExternalA, ExternalB, Partner };
const char* to_string(EStopSource s);

// One contact of the bristles with the shoe or its stand, as the physics solved it.
struct BrushContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // base frame [m]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, out of the shoe (or stand), towards the brush
  double normal_force_n = 0;                         // ≥ 0, along `normal` on the brush
  std::string part;   // the shoe's part ("toe", "vamp", …) or "stand_post", "stand_plate"
  bool shoe = false;  // a part of the shoe, not of its stand
};

// The lab's cell on MuJoCo: the iiwa 7 in KUKA's joint-position mode, the tool, the brush
// motor, the shoe, the I/O box and the e-stop circuits. One step() is one control period.
// Like the real cabinet it stops by itself on any e-stop and on a command it must refuse,
// and stays stopped until the cause is gone and reset() is called.
class SimulatedCell {
 public:
  static std::unique_ptr<SimulatedCell> create(const RobotDescription& robot, const CellSettings& settings,
                                               const JointVector& q0, std::string* error);
  ~SimulatedCell();

  // Advances one control period with this command; returns the state at its end.
  const RobotState& step(const RobotCommand& command);
  const RobotState& state() const { return state_; }

  // An operator's push: a wrench [f; m] at the flange point, in the base frame, held until changed.
  void set_push(const Wrench& wrench_at_flange) { push_ = wrench_at_flange; }
  void set_estop(EStopSource source, bool pressed);
  // The partner robot's circuit closed by the jumper plug (robots apart) instead of the cross-link.
  void set_partner_jumper(bool fitted);
  // The cabinet's reset: brings the drives back when no stop cause remains. Returns whether it did.
  bool reset();

  const std::string& stop_reason() const { return stop_reason_; }  // the cabinet's own, "" when running
  double time_s() const { return state_.time_s; }
  const CellSettings& settings() const { return settings_; }
  // Brush rotor speed now [Hz] (spins up and down with the motor's time constant).
  double brush_speed_hz() const { return brush_speed_hz_; }
  // The net contact force the environment (shoe, stand) exerts on the brush, base frame [N].
  Eigen::Vector3d brush_contact_force() const;
  // The brush's contacts at the state's instant (the period's end), with their normal forces:
  // the physics' own truth, which a plan's coverage or a test can hold the measured wrench against.
  std::vector<BrushContact> brush_contacts() const;

 private:
  SimulatedCell(const RobotDescription& robot, const CellSettings& settings);
  void update_contact_gate();
  void physics_step();
  void apply_external_forces();
  void update_bristle_friction();
  void measure();
  double shoe_normal_force() const;  // RobotState::contact_n
  void stop(const std::string& reason);
  bool any_estop() const { return estop_.any(); }

  RobotDescription robot_;
  CellSettings settings_;
  std::unique_ptr<MujocoModel> sim_;    // the true cell
  std::unique_ptr<MujocoModel> model_;  // the controller's own (perturbed, no tool) model for τ_c
  int flange_site_ = -1, link7_body_ = -1, brush_body_ = -1, brush_geom_ = -1, brush_site_ = -1, shoe_site_ = -1;
  // What the brush can touch, by geom id: the part's name (empty for none) and whether it is the shoe's.
  std::vector<std::string> touch_part_;
  std::vector<char> touch_shoe_;
  double shoe_reach_m_ = 0;  // the shoe's bounding sphere about shoe_origin, for the contact gate
  std::uint64_t periods_ = 0;
  std::vector<int> io_external_a_, io_external_b_, io_partner_, io_brush_;  // terminals by role

  RobotState state_;
  JointVector accepted_command_, ramp_from_, filter_r_, filter_rd_, hold_q_;
  int substep_ = 0;
  bool drives_on_ = true;
  bool brush_output_ = false;
  double brush_speed_hz_ = 0, brush_phase_rad_ = 0;
  Wrench push_ = Wrench::Zero();
  // The running bristles' friction on the brush, from the last physics step's contacts: the force
  // and its moment about the brush centre, base frame.
  Eigen::Vector3d bristle_force_ = Eigen::Vector3d::Zero(), bristle_moment_ = Eigen::Vector3d::Zero();
  bool bristles_sliding_ = false;  // this period: the running roller's friction instead of MuJoCo's
  EStopInputs estop_;
  bool partner_jumper_ = true;
  std::string stop_reason_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace capek
