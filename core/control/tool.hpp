#pragma once
#include <cmath>
#include <optional>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "model/types.hpp"

namespace capek {

// A tool file describes at most this many rigid parts (the brush cell has two: the extended
// flange and the brush motor); more is surely a mistake, and the bound keeps the file honest.
inline constexpr std::size_t kMaxToolParts = 4;
// The iiwa 7's rated payload (thesis 1): a tool file heavier than this is wrong or unsafe.
inline constexpr double kMaxToolMassKg = 7.0;
// A centre of mass farther than this from the flange is a unit mistake (millimetres as metres).
inline constexpr double kMaxToolComDistanceM = 1.0;
// The gravity the compensation assumes, as in the simulated cell [m/s²]; base z points up.
inline constexpr double kGravityZ = -9.81;

// One rigid part of the tool as the controller knows it. (Not `ToolPart`: that name is the
// simulated cell's true part in sim/cell_settings.hpp, deliberately a different fact.)
struct ToolPartSpec {
  std::string name;
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  // centre of mass in the flange frame
};

// The roller brush as a plan needs it (resources/tools/brush.yaml's `roller`): where its axis
// lies in the flange frame — through `centre_m`, along `axis()`, the motor mounted at 45° in the
// flange's xy plane — and its bristles' radius and length.
struct RollerGeometry {
  Eigen::Vector3d centre_m{0, 0, 0.16};
  double axis_deg = -45;  // in the flange xy plane, from the flange x axis
  double radius_m = 0.04, length_m = 0.10;
  Eigen::Vector3d axis() const {
    const double a = axis_deg * 3.14159265358979323846 / 180;
    return {std::cos(a), std::sin(a), 0};
  }
};

// What the controller believes is mounted on the flange (resources/tools/*.yaml).
struct ToolDescription {
  std::string name;
  std::vector<ToolPartSpec> parts;  // at most kMaxToolParts; allocated when loaded, never in the loop
  // The shift of the measured wrench when the brush motor is switched on (thesis 9.6), [f; m] at
  // the flange point in the FLANGE frame. Its causes (the motor's reaction torque, the mean pull
  // of the running brush, the cable) turn with the tool, so a base-frame value measured at one pose
  // would be wrong at every other orientation; calibration measures it in the base frame at the
  // working pose and stores Rᵀ·offset (rotate_wrench(R.transpose(), ...)).
  Wrench brush_on_offset = Wrench::Zero();
  // What the wrench reads with the tool's weight removed and nothing touching it, [f; m] in the
  // FLANGE frame (like a force sensor's bias): the calibration fits it with the mass; mostly the
  // controller model's error around the working poses. Zero until calibrated.
  Wrench wrench_offset = Wrench::Zero();
  // The roller, when the tool is a brush (what shoe cleaning plans with); none for other tools.
  std::optional<RollerGeometry> roller;

  double total_mass() const;
  // The mass-weighted centre of mass in the flange frame; zero for a tool without mass.
  Eigen::Vector3d com() const;

  // Nothing on the flange: compensation subtracts nothing.
  static ToolDescription none();
  // The compiled-in resources/tools/brush.yaml, the cell's default tool.
  static const ToolDescription& builtin();
};

// Loads and validates a whole tool file: every key known, required keys present, finite numbers,
// positive masses, at most kMaxToolParts parts with unique non-empty names, centres of mass within
// kMaxToolComDistanceM, total mass within kMaxToolMassKg. Every error carries file:line:column and
// its key path.
Loaded<ToolDescription> load_tool_yaml_text(std::string_view text, const std::string& file_label);
Loaded<ToolDescription> load_tool_yaml_file(const std::string& path);
// The same format, for saving (what the calibration writes); loads back to the same values.
std::string tool_yaml(const ToolDescription& tool, const std::string& comment = {});

// [R·f; R·m]: a wrench about the same point, re-expressed in another frame.
inline Wrench rotate_wrench(const Eigen::Matrix3d& r, const Wrench& w) {
  Wrench out;
  out.head<3>() = r * w.head<3>();
  out.tail<3>() = r * w.tail<3>();
  return out;
}

// Removes the tool's weight (and the brush's switch-on offset) from the flange wrench.
//
// Sign convention: the raw wrench is (Jᵀ)⁺ τ_ext, and τ_ext = Jᵀ F for an external force F on the
// flange; so a weight hanging on the flange reads F = m·g, pointing down (−z). The gravity wrench
// below is that reading, and subtracting it leaves ~0 for a tool that only hangs there.
//
// Only the tool's mass and first moment Σ mᵢ cᵢ are kept: the per-cycle calls allocate nothing and
// cost two 3×3 products.
class ToolCompensation {
 public:
  ToolCompensation() = default;  // no tool
  explicit ToolCompensation(const ToolDescription& tool);

  // The wrench the tool's weight exerts at the flange point, in the base frame:
  //   f = Σ mᵢ g,   m = Σ (R cᵢ) × (mᵢ g) = (R Σ mᵢ cᵢ) × g,   g = [0, 0, kGravityZ].
  // The moment is taken about the flange point, so the flange position does not enter: only the
  // orientation R = R_base_flange (KinematicState::flange.linear()) does.
  Wrench gravity_wrench(const Eigen::Matrix3d& r_base_flange) const;
  // The same while the tool's centre of mass accelerates at `a` (base frame): by d'Alembert the
  // tool pulls on the flange with m(g − a) instead of m·g. τ_c models the arm without the tool, so
  // without this every acceleration of the 3 kg brush tool reads as an external force against the
  // motion — at an impact, as tens of newtons. The tool's rotational inertia is neglected (about
  // 0.01 kg·m²: below 0.1 N·m at the wrist's accelerations).
  Wrench load_wrench(const Eigen::Matrix3d& r_base_flange, const Eigen::Vector3d& com_acceleration) const;
  // Where the tool's centre of mass is, base frame, for a flange at (p, R); p when the tool has no mass.
  Eigen::Vector3d com_position(const Eigen::Vector3d& flange_p, const Eigen::Matrix3d& r_base_flange) const;

  // raw − load_wrench(R, a) − rotate_wrench(R, wrench_offset)
  //     − (brush_on ? rotate_wrench(R, brush_on_offset) : 0), base frame.
  Wrench compensate(const Wrench& raw_base, const Eigen::Matrix3d& r_base_flange, bool brush_on,
                    const Eigen::Vector3d& com_acceleration = Eigen::Vector3d::Zero()) const;

  double mass_kg() const { return mass_kg_; }
  const Eigen::Vector3d& first_moment_kgm() const { return first_moment_kgm_; }  // Σ mᵢ cᵢ, flange frame
  // Σ mᵢ |cᵢ|²: the parts' inertia about the flange point as point masses — what turning the tool
  // about the flange moves, the rotations' counterpart of mass_kg().
  double second_moment_kgm2() const { return second_moment_kgm2_; }
  const Wrench& brush_on_offset() const { return brush_on_offset_; }
  const Wrench& wrench_offset() const { return wrench_offset_; }

 private:
  double mass_kg_ = 0;
  Eigen::Vector3d first_moment_kgm_ = Eigen::Vector3d::Zero();
  double second_moment_kgm2_ = 0;
  Wrench brush_on_offset_ = Wrench::Zero();
  Wrench wrench_offset_ = Wrench::Zero();
};

}  // namespace capek
