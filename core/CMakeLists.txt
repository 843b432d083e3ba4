# The controller core: plain C++20 + Eigen + yaml-cpp. No Qt here (see architecture.md).
find_package(Threads REQUIRED)  # the recorder's writer thread

# FRI's messages: nanopb code generated at build time from the project's own schemas
# (fri/fri1.proto for 1.14–1.16, fri/fri2.proto for 2.7) by Debian's nanopb generator, linked
# against Debian's libnanopb-dev. Nothing is downloaded; see README's design notes.
enable_language(C)
find_package(nanopb CONFIG REQUIRED)
find_program(NANOPB_GENERATOR nanopb_generator.py REQUIRED)
set(CAPEK_FRI_GEN ${CMAKE_CURRENT_BINARY_DIR}/fri_gen)
set(CAPEK_FRI_PB_SOURCES)
foreach(v 1 2)
  add_custom_command(
    OUTPUT ${CAPEK_FRI_GEN}/fri${v}.pb.c ${CAPEK_FRI_GEN}/fri${v}.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CAPEK_FRI_GEN}
    COMMAND ${NANOPB_GENERATOR} -q -I ${CMAKE_CURRENT_SOURCE_DIR}/fri -D ${CAPEK_FRI_GEN}
            -f ${CMAKE_CURRENT_SOURCE_DIR}/fri/fri${v}.options fri${v}.proto
    DEPENDS fri/fri${v}.proto fri/fri${v}.options
    COMMENT "nanopb: fri${v}.proto"
    VERBATIM)
  list(APPEND CAPEK_FRI_PB_SOURCES ${CAPEK_FRI_GEN}/fri${v}.pb.c)
endforeach()
add_library(capek_fri_pb STATIC ${CAPEK_FRI_PB_SOURCES})
target_include_directories(capek_fri_pb PUBLIC ${CAPEK_FRI_GEN} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_fri_pb PUBLIC nanopb::protobuf-nanopb-static)
set_target_properties(capek_fri_pb PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(capek_core STATIC
  analysis/spectrum.cpp
  analysis/step_metrics.cpp
  calibration/payload_identification.cpp
  calibration/calibration_poses.cpp
  calibration/calibration_run.cpp
  calibration/calibration_baseline.cpp
  calibration/calibration_report.cpp
  check/connection_check.cpp
  record/csv_sample_writer.cpp
  record/csv_reader.cpp
  record/csv_cut.cpp
  record/recording.cpp
  record/recording_parts.cpp
  record/run_meta_reader.cpp
  record/meta_json.cpp
  record/recorder.cpp
  shoe/coverage.cpp
  shoe/mesh_files.cpp
  shoe/mesh_problems.cpp
  shoe/ply_reader.cpp
  shoe/shoe_description.cpp
  shoe/shoe_regions.cpp
  shoe/shoe_shape.cpp
  shoe/stl_reader.cpp
  shoe/tessellation.cpp
  clean/cleaning_plan.cpp
  clean/cleaning_run.cpp
  clean/shoe_locating.cpp
  loop/joint_path.cpp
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
  experiments/run_phase.cpp
  experiments/simulated_force.cpp
  experiments/torque_model_error.cpp
  fri/fri_codec.cpp
  fri/fri_link.cpp
  fri/fri_state_map.cpp
  fri/udp_socket.cpp
  fri/simulated_controller.cpp
  fri/fri_session.cpp
  fri/realtime.cpp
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
  plot/decimation.cpp
  safety/supervisor.cpp
  session/session.cpp
  session/activity_note.cpp
  util/json.cpp
  util/number_text.cpp
  util/phrase.cpp
  util/text_file.cpp
)
target_include_directories(capek_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads PRIVATE capek_resources mujoco::mujoco capek_fri_pb)
