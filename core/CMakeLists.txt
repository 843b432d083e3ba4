# The controller core: plain C++20 + Eigen + yaml-cpp. No Qt here (see architecture.md).
add_library(capek_core STATIC
  analysis/spectrum.cpp
  analysis/step_metrics.cpp
  record/csv_sample_writer.cpp
  record/csv_reader.cpp
  record/meta_json.cpp
  sim/cell_settings.cpp
  sim/mjcf_builder.cpp
  sim/mujoco_model.cpp
  sim/sim_link.cpp
  sim/simulated_cell.cpp
  config/io_box.cpp
  config/named_poses.cpp
  config/robot_yaml.cpp
  config/yaml_reader.cpp
  kinematics/inverse_kinematics.cpp
  link/robot_state.cpp
  link/state_sample.cpp
  model/forward_kinematics.cpp
  model/pseudo_inverse.cpp
  model/robot_description.cpp
  util/json_value.cpp
  util/json_writer.cpp
  util/text_file.cpp
)
target_include_directories(capek_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE capek_resources mujoco::mujoco)
