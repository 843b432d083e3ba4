# Resource files compiled into the core, so the programs run with no files beside them and
# each file stays the one source of its numbers.
set(_embedded)
function(capek_embed file function_name)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${function_name}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${file} -DOUT=${out} -DNAME=${function_name}
            -DNS=capek::resources -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding ${file}")
  set(_embedded ${_embedded} ${out} PARENT_SCOPE)
endfunction()
capek_embed(robots/iiwa7.yaml builtin_iiwa7_yaml)
capek_embed(sim/cell.yaml builtin_cell_yaml)
capek_embed(io/io-box.yaml builtin_io_box_yaml)
capek_embed(poses.yaml builtin_poses_yaml)
capek_embed(tools/brush.yaml builtin_brush_tool_yaml)
capek_embed(tools/flange.yaml builtin_flange_tool_yaml)
capek_embed(shoes/builtin.yaml builtin_shoe_yaml)
capek_embed(experiments/jacobian-check.yaml builtin_experiment_jacobian_check_yaml)
capek_embed(experiments/torque-model-error.yaml builtin_experiment_torque_model_error_yaml)
capek_embed(experiments/joint-step.yaml builtin_experiment_joint_step_yaml)
capek_embed(experiments/simulated-force.yaml builtin_experiment_simulated_force_yaml)
capek_embed(experiments/real-force.yaml builtin_experiment_real_force_yaml)
capek_embed(experiments/brush-noise.yaml builtin_experiment_brush_noise_yaml)
add_library(capek_resources STATIC ${_embedded})
target_include_directories(capek_resources PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The same files installed (issue 17), for the options that take one (capek clean --shoe
# share/capek/shoes/builtin.yaml, --settings, --description): the programs never look for them,
# their defaults stay compiled in, so an installed program needs neither the source nor this folder.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capek
        FILES_MATCHING PATTERN "*.yaml" PATTERN "include" EXCLUDE)
