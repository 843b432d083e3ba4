#pragma once
#include <cstdint>

#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "model/robot_description.hpp"
#include "record/meta_json.hpp"

namespace capek::console {

// meta.json's common part for what the console records (its recordings, its experiments).
RunMeta console_meta(const char* what, const RobotDescription& robot, const ToolDescription& tool,
                     const ControllerSettings& s, std::uint64_t seed);

}  // namespace capek::console
