cmake_minimum_required(VERSION 3.25)
# The release number lives in VERSION alone (cmake/CapekVersion.cmake adds git's part to it).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" _capek_release LIMIT_COUNT 1)
project(CapekConsole VERSION ${_capek_release} LANGUAGES CXX)
include(GNUInstallDirs)
include(cmake/CapekVersion.cmake)
include(cmake/EmbedQtResources.cmake)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CAPEK_BUILD_TESTS "Build the test suite" ON)
option(CAPEK_BUILD_BENCH "Build the benchmarks (the bench target)" ON)
option(CAPEK_WERROR "Treat warnings as errors (CI)" OFF)
option(CAPEK_BUILD_CONSOLE "Build the operator console (Qt5 Widgets)" ON)
option(CAPEK_BUILD_REPORT_PLOTS "Build capek experiment's PNG report plots (Qt5 Gui offscreen; not the console)" ON)
if(CAPEK_BUILD_CONSOLE AND NOT CAPEK_BUILD_REPORT_PLOTS)
  # The console's experiments write the same files as capek experiment, their PNG plots included.
  message(FATAL_ERROR "CAPEK_BUILD_CONSOLE needs CAPEK_BUILD_REPORT_PLOTS (the console renders the experiments' plots)")
endif()
option(CAPEK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CAPEK_WERROR)
  add_compile_options(-Werror)
endif()
if(CAPEK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized misfires under the sanitizers' instrumentation (std::variant,
  # std::optional); the Release build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # Debian nlohmann-json3-dev 3.11.2, header-only: every JSON read or written
find_package(mujoco REQUIRED)  # Debian libmujoco-dev 2.2.2 (its config needs libqhull-dev)

if(CAPEK_BUILD_CONSOLE)
  # Debian 12: qtbase5-dev, libqt5charts5-dev, libqt5opengl5-dev, qttools5-dev(-tools).
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Charts OpenGL LinguistTools Test)
  find_package(OpenGL REQUIRED)
endif()
if(CAPEK_BUILD_REPORT_PLOTS)
  # The report plots need Qt5 Gui only (qtbase5-dev), none of the console's Widgets, Charts or OpenGL.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)
endif()

# capek_version.hpp: CAPEK_VERSION for every program and library that prints or records it, one
# header so that a new version recompiles the few files that include it, not whole targets.
configure_file(cmake/capek_version.hpp.in ${PROJECT_BINARY_DIR}/generated/capek_version.hpp @ONLY)
add_library(capek_version INTERFACE)
target_include_directories(capek_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

add_subdirectory(resources)
add_subdirectory(core)
if(CAPEK_BUILD_REPORT_PLOTS)
  # Report plots (PNG, offscreen): Qt5 Gui and the core (its min/max decimation, core/plot), no widgets/.
  add_subdirectory(report)
endif()
if(CAPEK_BUILD_CONSOLE)
  add_subdirectory(translations)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
# What `cmake --install` and the Debian package add around the programs (issue 17).
add_subdirectory(desktop)
add_subdirectory(man)
add_subdirectory(packaging)

if(CAPEK_BUILD_TESTS OR CAPEK_BUILD_BENCH)
  # KDL is a test oracle and a benchmark baseline only: it is never linked into the product.
  find_package(orocos_kdl REQUIRED)
endif()
if(CAPEK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAPEK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
