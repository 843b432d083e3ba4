find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core link the core alone.
add_executable(capek_unit_tests
  unit/test_robot_yaml.cpp
  unit/test_forward_kinematics.cpp
  unit/test_pseudo_inverse.cpp
  unit/test_ik_thesis.cpp
  unit/test_ik_properties.cpp
  unit/test_json.cpp
  unit/test_admittance.cpp
  unit/test_analysis.cpp
  unit/test_csv_record.cpp
  unit/test_recording.cpp
  unit/test_recorder.cpp
  unit/test_control_filters.cpp
  unit/test_tool.cpp
  tests_support/allocation_counter.cpp
  unit/test_supervisor.cpp
  unit/test_stop_causes.cpp
  unit/test_core_notes.cpp
  unit/test_control_loop_properties.cpp
  unit/test_cartesian_trajectory.cpp
  unit/test_payload_identification.cpp
  unit/test_decimation.cpp
  unit/test_shoe_tessellation.cpp
  unit/test_mesh_files.cpp
  unit/test_shoe_regions.cpp
  unit/test_shoe_description.cpp
  unit/test_coverage.cpp
  unit/test_connection_check.cpp
  tests_support/mesh_bytes.cpp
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
target_link_libraries(capek_cli_tests PRIVATE capek_core capek_test_support capek_version GTest::gtest_main)
target_compile_definitions(capek_cli_tests PRIVATE CAPEK_EXE="$<TARGET_FILE:capek>" CAPEK_SIM_EXE="$<TARGET_FILE:capek-sim>"
                                                   CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(capek_cli_tests capek capek-sim)
if(CAPEK_BUILD_BENCH)
  add_dependencies(capek_cli_tests capek-bench)  # `capek bench`'s list of benchmarks is checked against the help
endif()
gtest_discover_tests(capek_cli_tests DISCOVERY_TIMEOUT 60)

# Closed loop on the simulated cell (core + MuJoCo).
add_executable(capek_sim_tests sim/test_simulated_cell.cpp sim/test_cell_settings.cpp sim/test_control_loop.cpp sim/test_loop_safety.cpp
  sim/test_contact.cpp sim/test_calibration.cpp sim/test_experiments.cpp sim/test_shoe_shift.cpp
  sim/test_contact_truth.cpp sim/test_bristle_friction.cpp)
target_link_libraries(capek_sim_tests PRIVATE capek_core GTest::gtest_main)
target_include_directories(capek_sim_tests PRIVATE sim tests_support)
target_compile_definitions(capek_sim_tests PRIVATE CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(capek_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Shoe cleaning (issue 14): the plan and closed-loop runs on the simulated cell.
add_executable(capek_clean_tests clean/test_cleaning.cpp)
target_link_libraries(capek_clean_tests PRIVATE capek_core GTest::gtest_main)
target_include_directories(capek_clean_tests PRIVATE tests_support)
gtest_discover_tests(capek_clean_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The FRI codec, FriLink and capek-sim (issue 5): byte-level, randomized and loopback tests.
add_executable(capek_fri_tests fri/test_fri_codec.cpp fri/test_fri_fuzz.cpp fri/test_fri_link.cpp fri/test_fri_session.cpp
  fri/test_fri_options.cpp fri/test_fri_version_detect.cpp)
target_link_libraries(capek_fri_tests PRIVATE capek_core GTest::gtest_main)
target_include_directories(capek_fri_tests PRIVATE fri)
gtest_discover_tests(capek_fri_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_executable(capek_fri_process_tests fri/test_fri_process.cpp)
target_link_libraries(capek_fri_process_tests PRIVATE capek_core capek_test_support GTest::gtest_main)
target_include_directories(capek_fri_process_tests PRIVATE fri)
target_compile_definitions(capek_fri_process_tests PRIVATE CAPEK_SIM_EXE="$<TARGET_FILE:capek-sim>"
                                                          CAPEK_EXE="$<TARGET_FILE:capek>")
add_dependencies(capek_fri_process_tests capek-sim capek)
gtest_discover_tests(capek_fri_process_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The decoders under libFuzzer (clang only; not part of ctest — the randomized corpus test is).
option(CAPEK_FRI_FUZZER "Build the libFuzzer target for the FRI decoders (clang)" OFF)
if(CAPEK_FRI_FUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(capek_fri_fuzzer fri/fuzz_fri_decode.cpp ${PROJECT_SOURCE_DIR}/core/fri/fri_codec.cpp)
  target_include_directories(capek_fri_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(capek_fri_fuzzer PRIVATE capek_fri_pb Eigen3::Eigen)
  target_compile_options(capek_fri_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(capek_fri_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

# The console's widgets (QtTest), offscreen, on the real facade and simulated cell.
if(CAPEK_BUILD_CONSOLE)
  set(CMAKE_AUTOMOC ON)
  set(_lsan "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/gui/lsan.supp")
  # capek_gui_test(NAME SOURCE TIMEOUT [DEFINES …] [LIBS …] [INCLUDES …] [DEPENDS …]): the QtTest
  # program capek_gui_NAME_tests on the console's widgets, run offscreen as the ctest gui.NAME.
  function(capek_gui_test name source timeout)
    cmake_parse_arguments(G "" "" "DEFINES;LIBS;INCLUDES;DEPENDS" ${ARGN})
    set(exe capek_gui_${name}_tests)
    add_executable(${exe} ${source})
    target_compile_definitions(${exe} PRIVATE QT_NO_KEYWORDS ${G_DEFINES})
    target_link_libraries(${exe} PRIVATE capek_widgets Qt5::Test ${G_LIBS})
    target_include_directories(${exe} PRIVATE gui ${G_INCLUDES})
    if(G_DEPENDS)
      add_dependencies(${exe} ${G_DEPENDS})
    endif()
    add_test(NAME gui.${name} COMMAND ${exe})
    set_tests_properties(gui.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${_lsan}" TIMEOUT ${timeout})
  endfunction()

  # The console's panels end to end; the panel's experiment is compared with capek's own.
  capek_gui_test(console gui/test_console.cpp 300 DEFINES CAPEK_EXE="$<TARGET_FILE:capek>" LIBS capek_version
                 DEPENDS capek)
  # File → Open recording: replay, bad files, export, overlay (issue 16).
  capek_gui_test(replay gui/test_replay.cpp 600 DEFINES CAPEK_EXE="$<TARGET_FILE:capek>" DEPENDS capek)
  # Issue 16: every stop cause in words, nothing left English in Czech, numbers in the language.
  capek_gui_test(texts gui/test_texts.cpp 300)
  # Issue 16: what the core reports as data (plans, phases, validation errors, reasons, the details'
  # phrases), in words of both languages.
  capek_gui_test(core_texts gui/test_core_texts.cpp 300)
  # The tool calibration wizard end to end on the unpaced simulated cell (issue 8).
  capek_gui_test(calibration gui/test_calibration_wizard.cpp 600 INCLUDES tests_support)
  # The shoe cleaning panel end to end (issue 14), its plan made off the GUI thread.
  capek_gui_test(clean gui/test_clean_panel.cpp 600 DEFINES CAPEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Issue 16: the stiffness editor's errors and last file, confirmations with their ghost, Help.
  capek_gui_test(editor gui/test_editor_help.cpp 300 LIBS capek_version)
  # The console over FRI against capek-sim as a separate process.
  capek_gui_test(fri gui/test_console_fri.cpp 300 DEFINES CAPEK_SIM_EXE="$<TARGET_FILE:capek-sim>" INCLUDES fri
                 DEPENDS capek-sim)
  # No text cut short, and the console's own states and controls as the operator sees them (issue 16).
  capek_gui_test(layout gui/test_layout.cpp 300)
  capek_gui_test(operator gui/test_operator.cpp 300)

  # Every text of the console and every phrase of the core is in the catalogue, with its Czech
  # (translations/update.sh --check runs lupdate into a temporary folder and compares).
  add_test(NAME translations.current COMMAND bash ${PROJECT_SOURCE_DIR}/translations/update.sh --check)
  set_tests_properties(translations.current PROPERTIES TIMEOUT 120 ENVIRONMENT "LUPDATE=$<TARGET_FILE:Qt5::lupdate>")

  # The screenshot needs a real X server with (software) OpenGL for the 3D view.
  add_executable(capek_gui_screenshot_tests gui/test_screenshot.cpp)
  target_compile_definitions(capek_gui_screenshot_tests PRIVATE QT_NO_KEYWORDS)
  target_link_libraries(capek_gui_screenshot_tests PRIVATE capek_widgets Qt5::Test)
  target_include_directories(capek_gui_screenshot_tests PRIVATE gui)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME gui.screenshot COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24"
                                         $<TARGET_FILE:capek_gui_screenshot_tests>)
    # A real X server: test.sh exports QT_QPA_PLATFORM=offscreen for the other GUI tests.
    set_tests_properties(gui.screenshot PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=xcb;${_lsan}")
    # On a 1280×800 screen the 1600×1000 default shrinks to fit it (issue 16).
    add_test(NAME gui.small_screen COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                                           $<TARGET_FILE:capek_gui_screenshot_tests> theWindowNeverOpensLargerThanItsScreen)
    set_tests_properties(gui.small_screen PROPERTIES TIMEOUT 120
                         ENVIRONMENT "QT_QPA_PLATFORM=xcb;CAPEK_TEST_SCREEN=1280x800;${_lsan}")
  else()
    message(STATUS "xvfb-run not found: the console's screenshot test is not registered (scripts/install-deps.sh installs it)")
  endif()
endif()

# The report's PNG plots (report/): the renderer offscreen, and capek experiment's PNGs decoded.
if(TARGET capek_report)
  add_executable(capek_report_tests report/test_report.cpp)
  target_link_libraries(capek_report_tests PRIVATE capek_report capek_test_support GTest::gtest_main)
  target_compile_definitions(capek_report_tests PRIVATE CAPEK_EXE="$<TARGET_FILE:capek>")
  add_dependencies(capek_report_tests capek)
  gtest_discover_tests(capek_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# capek-console's command line as a user meets it: no display needed, one-line errors, exit 2.
if(CAPEK_BUILD_CONSOLE)
  function(capek_console_cli_test name regex)
    add_test(NAME gui.cli.${name} COMMAND sh -c "\"$0\" \"$@\" 2>&1; echo \"rc=$?\"" $<TARGET_FILE:capek-console> ${ARGN})
    set_tests_properties(gui.cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=")
  endfunction()
  capek_console_cli_test(help "--screenshot <FILE>.*--bench <SECONDS>.*rc=0" --help)
  capek_console_cli_test(fri "^capek-console: --fri: expected auto, 1.14, 1.15, 1.16 or 2.7, got '3.0'\nrc=2"
                         --robot 192.168.1.10:30200 --fri 3.0)
  capek_console_cli_test(fri_alone "^capek-console: --fri: only with --robot\nrc=2" --fri 2.7)
  capek_console_cli_test(no_pin_alone "^capek-console: --no-pin: only with --robot\nrc=2" --no-pin)
  capek_console_cli_test(robot_bad "^capek-console: --robot: expected HOST\\[:PORT\\] with a port in 1…65535, got 'a:99999'\nrc=2"
                         --robot a:99999)
  capek_console_cli_test(redraw "^capek-console: --redraw-hz: expected a number in \\[25, 40\\], got '99'\nrc=2" --redraw-hz 99)
  capek_console_cli_test(settings "^capek-console: --settings: [^\n]*nowhere.yaml[^\n]*\nrc=2" --settings /nowhere.yaml)
  # Checked before any window (with a display each also gets a dialog; not here: no display).
  capek_console_cli_test(pose "^capek-console: --pose: expected one of P1, P2, P3, P4, P5, got 'P9'\nrc=2" --pose P9)
  capek_console_cli_test(language "^capek-console: --language: expected en or cs, got 'de'\nrc=2" --language de)
endif()

# Issue 17: cmake --install into a temporary prefix and the Debian package, run from there.
add_subdirectory(install)
