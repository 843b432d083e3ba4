#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/config_error.hpp"
#include "link/robot_state.hpp"
#include "model/types.hpp"
#include "shoe/shoe_shape.hpp"

namespace capek {

// A rigid part of the tool: its mass and centre of mass in the flange frame.
struct ToolPart {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
};

enum class ToolMount { None, Flange, Brush };  // Brush = extended flange + brush motor
const char* to_string(ToolMount t);

// Everything about the simulated cell except the robot itself (resources/sim/cell.yaml).
struct CellSettings {
  double timestep_s = 0.001;
  double period_s = 0.01;
  // The mode the cabinet reports (its key switch): T1 makes the loop keep the flange at 250 mm/s.
  OperationMode operation_mode = OperationMode::Automatic;

  double smoothing_s = 0.003;           // time constant of the reference chasing the interpolation ramp
  double acceleration_max_rad_s2 = 15;  // the reference's acceleration limit
  JointVector kp_nm_per_rad, kd_nms_per_rad, armature_kgm2;
  JointVector torque_noise_nm;

  std::array<double, kJoints> model_mass_scale{};
  std::array<Eigen::Vector3d, kJoints> model_com_offset_m{};

  ToolMount tool = ToolMount::Brush;
  ToolPart flange, brush_motor;
  double motor_axis_rad = 0;
  Eigen::Vector3d brush_centre_m = Eigen::Vector3d::Zero();
  double brush_radius_m = 0.04, brush_length_m = 0.1;

  double brush_speed_rpm = 1476, brush_spinup_s = 0.3, brush_unbalance_kgm = 0;
  double brush_reaction_torque_nm = 0;
  Eigen::Vector3d brush_on_force_offset_n = Eigen::Vector3d::Zero();
  double bristle_stiffness_n_per_m = 3000, brush_friction = 0.6;

  bool shoe_present = true;
  Pose shoe_pose = Pose::Identity();  // where the plan expects the shoe (the sole's centre on the stand)
  // The shoe's convex parts in the shoe frame; the cell's geoms are "shoe_" + name.
  std::vector<ShoePrimitive> shoe_parts = builtin_shoe_primitives();
  // Where the shoe really stands differs from shoe_pose by this (the cleaning issue's misplaced
  // shoe): moved in the base frame, turned about its own vertical axis through the sole's centre.
  Eigen::Vector3d shoe_shift_m = Eigen::Vector3d::Zero();
  double shoe_shift_yaw_rad = 0;
  double shoe_stiffness_n_per_m = 8000, shoe_damping_ratio = 0.7, shoe_friction = 0.5;

  std::uint64_t seed = 1;

  // The unit vector of the brush motor's axis in the flange frame.
  Eigen::Vector3d motor_axis() const;
  double brush_frequency_hz() const { return brush_speed_rpm / 60.0; }
  int substeps() const;  // physics steps per control period
  // Where the physical shoe (and its stand) is: Translation(shoe_shift_m) · shoe_pose · Rz(yaw).
  Pose actual_shoe_pose() const;

  // The compiled-in resources/sim/cell.yaml.
  static const CellSettings& builtin();
};

// Validates a whole cell file; every error with file:line:column and key path.
Loaded<CellSettings> load_cell_yaml_text(std::string_view text, const std::string& file_label);
Loaded<CellSettings> load_cell_yaml_file(const std::string& path);
// The same checks for settings changed in code (CLI overrides): empty when valid.
std::vector<std::string> validate(const CellSettings& s);

// The largest shift of the shoe a cell accepts: a shoe set down by hand, not one on another stand.
inline constexpr double kMaxShoeShiftM = 0.1;
inline constexpr double kMaxShoeShiftYawDeg = 30;

// The command line's spelling of a shoe shift, "DX,DY,DZ[,YAW_DEG]" in metres and degrees:
// the shift in m and the yaw in rad, or nullopt with `error` saying why (the limits above included).
std::optional<std::pair<Eigen::Vector3d, double>> parse_shoe_shift(std::string_view text, std::string* error);

}  // namespace capek
