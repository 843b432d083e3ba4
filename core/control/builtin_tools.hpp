#pragma once
#include <string>

#include "control/tool.hpp"

namespace capek {

// The shipped tool files by name — "none", "flange" (resources/tools/flange.yaml) and "brush"
// (resources/tools/brush.yaml) — compiled in, so the programs run with no files beside them.
// Nothing for another name.
const ToolDescription* builtin_tool(const std::string& name);

}  // namespace capek
