# The controller core: plain C++20 + Eigen + yaml-cpp. No Qt here (see architecture.md).
find_package(Threads REQUIRED)  # the recorder's writer thread
add_library(capek_core STATIC
  analysis/spectrum.cpp
  analysis/step_metrics.cpp
  record/csv_sample_writer.cpp
  record/csv_reader.cpp
  record/meta_json.cpp
  record/recorder.cpp
  sim/cell_settings.cpp
  sim/mjcf_builder.cpp
  sim/mujoco_model.cpp
  sim/sim_link.cpp
  sim/simulated_cell.cpp
  control/filters.cpp
  control/tool.cpp
  config/io_box.cpp
  control/admittance.cpp
  control/builtin_tools.cpp
  control/controller_settings.cpp
  experiments/brush_noise.cpp
  experiments/jacobian_check.cpp
  experiments/joint_step.cpp
  experiments/parameters.cpp
  experiments/real_force.cpp
  experiments/runner.cpp
  experiments/simulated_force.cpp
  experiments/torque_model_error.cpp
  config/named_poses.cpp
  config/robot_yaml.cpp
  config/yaml_reader.cpp
  kinematics/inverse_kinematics.cpp
  link/robot_state.cpp
  loop/control_loop.cpp
  loop/joint_trajectory.cpp
  loop/cartesian_trajectory.cpp
  link/state_sample.cpp
  model/forward_kinematics.cpp
  model/pseudo_inverse.cpp
  model/robot_description.cpp
  safety/supervisor.cpp
  util/json_value.cpp
  util/json_writer.cpp
  util/text_file.cpp
)
target_include_directories(capek_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_core PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads PRIVATE capek_resources mujoco::mujoco)
