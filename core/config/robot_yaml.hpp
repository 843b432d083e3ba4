#pragma once
#include <string>
#include <string_view>

#include "config/config_error.hpp"
#include "model/robot_description.hpp"

namespace capek {

// Loads and validates a whole robot description (see resources/robots/iiwa7.yaml):
// exactly 7 joints, every key known and present, finite numbers, min < max, positive
// velocity and torque limits. Every error carries file:line:column and its key path.
Loaded<RobotDescription> load_robot_yaml_text(std::string_view text, const std::string& file_label);
Loaded<RobotDescription> load_robot_yaml_file(const std::string& path);

}  // namespace capek
