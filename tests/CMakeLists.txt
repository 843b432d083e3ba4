find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core link the core alone.
add_executable(capek_unit_tests
  unit/test_robot_yaml.cpp
  unit/test_forward_kinematics.cpp
  unit/test_pseudo_inverse.cpp
  unit/test_ik_thesis.cpp
  unit/test_ik_properties.cpp
  unit/test_json_writer.cpp
  unit/test_admittance.cpp
  unit/test_analysis.cpp
  unit/test_csv_record.cpp
  unit/test_recorder.cpp
  unit/test_control_filters.cpp
  unit/test_tool.cpp
  tests_support/allocation_counter.cpp
  unit/test_supervisor.cpp
  unit/test_control_loop_properties.cpp
  unit/test_cartesian_trajectory.cpp
)
target_link_libraries(capek_unit_tests PRIVATE capek_core GTest::gtest_main)
target_include_directories(capek_unit_tests PRIVATE tests_support)
target_compile_definitions(capek_unit_tests PRIVATE CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(capek_unit_tests DISCOVERY_TIMEOUT 60)

# KDL is the oracle for FK and the Jacobian: linked into this test only.
add_executable(capek_kdl_oracle_tests unit/test_kdl_oracle.cpp tests_support/kdl_chain.cpp)
target_include_directories(capek_kdl_oracle_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS} tests_support)
target_link_libraries(capek_kdl_oracle_tests PRIVATE capek_core ${orocos_kdl_LIBRARIES} GTest::gtest_main)
gtest_discover_tests(capek_kdl_oracle_tests DISCOVERY_TIMEOUT 60)

# The CLI as a user drives it: real processes, real exit codes.
add_library(capek_test_support STATIC tests_support/process.cpp)
target_include_directories(capek_test_support PUBLIC tests_support)
add_executable(capek_cli_tests cli/test_cli.cpp)
target_link_libraries(capek_cli_tests PRIVATE capek_core capek_test_support GTest::gtest_main)
target_compile_definitions(capek_cli_tests PRIVATE CAPEK_EXE="$<TARGET_FILE:capek>" CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(capek_cli_tests capek)
gtest_discover_tests(capek_cli_tests DISCOVERY_TIMEOUT 60)

# Closed loop on the simulated cell (core + MuJoCo).
add_executable(capek_sim_tests sim/test_simulated_cell.cpp sim/test_cell_settings.cpp sim/test_control_loop.cpp sim/test_loop_safety.cpp
  sim/test_contact.cpp sim/test_experiments.cpp)
target_link_libraries(capek_sim_tests PRIVATE capek_core GTest::gtest_main)
target_include_directories(capek_sim_tests PRIVATE sim)
target_compile_definitions(capek_sim_tests PRIVATE CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(capek_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
