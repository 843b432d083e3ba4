#pragma once
#include <string_view>

// The shipped resource files, compiled in verbatim (cmake/EmbedText.cmake).
namespace capek::resources {
std::string_view builtin_iiwa7_yaml();        // robots/iiwa7.yaml
std::string_view builtin_cell_yaml();         // sim/cell.yaml
std::string_view builtin_io_box_yaml();       // io/io-box.yaml
std::string_view builtin_poses_yaml();        // poses.yaml
std::string_view builtin_brush_tool_yaml();   // tools/brush.yaml, the default tool
std::string_view builtin_flange_tool_yaml();  // tools/flange.yaml
std::string_view builtin_shoe_yaml();         // shoes/builtin.yaml, the default shoe
// resources/experiments/NAME.yaml: each procedure's defaults, from the thesis (chapter 9).
std::string_view builtin_experiment_jacobian_check_yaml();
std::string_view builtin_experiment_torque_model_error_yaml();
std::string_view builtin_experiment_joint_step_yaml();
std::string_view builtin_experiment_simulated_force_yaml();
std::string_view builtin_experiment_real_force_yaml();
std::string_view builtin_experiment_brush_noise_yaml();
}  // namespace capek::resources
