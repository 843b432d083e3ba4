# The controller core: plain C++20 + Eigen + yaml-cpp. No Qt here (see architecture.md).
add_library(capek_core STATIC
  config/robot_yaml.cpp
  config/yaml_reader.cpp
  kinematics/inverse_kinematics.cpp
  model/forward_kinematics.cpp
  model/pseudo_inverse.cpp
  model/robot_description.cpp
  util/json_value.cpp
  util/json_writer.cpp
  util/text_file.cpp
)
target_include_directories(capek_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE capek_resources)
