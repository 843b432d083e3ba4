# capek-bench: the benchmarks `capek bench NAME` runs. KDL is linked here as the baseline, and
# only here and in the oracle test: never into capek_core or capek. Not part of ctest — timings
# depend on the machine and its load, so they are reported, not asserted.
find_package(benchmark REQUIRED)  # only for benchmark::DoNotOptimize

add_executable(capek-bench
  main.cpp
  bench_common.cpp
  bench_ik.cpp
  bench_kinematics.cpp
  bench_loop.cpp
  bench_sim.cpp
  bench_fri.cpp
  bench_open.cpp
  ${PROJECT_SOURCE_DIR}/tests/tests_support/kdl_chain.cpp
)
target_include_directories(capek-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests/tests_support)
target_link_libraries(capek-bench PRIVATE capek_core ${orocos_kdl_LIBRARIES} benchmark::benchmark mujoco::mujoco)
# Beside capek, where `capek bench` looks for it.
set_target_properties(capek-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# `cmake --build build --target bench` builds both programs and runs the benchmarks through capek-bench.
add_custom_target(bench
  COMMAND capek-bench ik --json
  COMMAND capek-bench kinematics --json
  COMMAND capek-bench sim --json
  COMMAND capek-bench loop --json
  USES_TERMINAL
  COMMENT "Running capek-bench (ik, kinematics)"
)
# Target-level dependencies: add_custom_target's DEPENDS is for files, not targets.
add_dependencies(bench capek-bench capek)
