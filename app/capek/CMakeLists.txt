# The headless CLI. It links the core only; KDL never enters the product (the KDL
# baseline lives in bench/capek-bench, which `capek bench` runs).
add_executable(capek
  main.cpp
  cmd_bench.cpp
  cmd_calibrate.cpp
  cmd_check.cpp
  cmd_clean.cpp
  cmd_experiment.cpp
  robot_link_options.cpp
  cmd_kinematics.cpp
  cmd_sim.cpp
  run_meta.cpp
)
target_link_libraries(capek PRIVATE capek_core capek_cli_args capek_version)
set_target_properties(capek PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS capek RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The experiments' PNG plots (report/, Qt5 Gui offscreen), unless CAPEK_BUILD_REPORT_PLOTS is off.
if(TARGET capek_report)
  target_link_libraries(capek PRIVATE capek_report)
  target_compile_definitions(capek PRIVATE CAPEK_HAVE_REPORT=1)
endif()
