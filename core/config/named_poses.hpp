#pragma once
#include <map>
#include <optional>
#include <string>

#include "config/config_error.hpp"
#include "model/types.hpp"

namespace capek {

// The thesis's named joint poses P1–P5 (resources/poses.yaml, compiled in).
const std::map<std::string, JointVector>& named_poses();
std::optional<JointVector> named_pose(const std::string& name);
Loaded<std::map<std::string, JointVector>> load_poses_yaml_text(std::string_view text, const std::string& label);

}  // namespace capek
