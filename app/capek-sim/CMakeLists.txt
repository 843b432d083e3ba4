# capek-sim: the simulated cell as an FRI-speaking KUKA controller (issue 5).
add_executable(capek-sim main.cpp)
target_link_libraries(capek-sim PRIVATE capek_core capek_cli_args capek_version)
set_target_properties(capek-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS capek-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
