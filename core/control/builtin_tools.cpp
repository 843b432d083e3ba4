#include "control/builtin_tools.hpp"

#include <stdexcept>

#include "capek/resources/embedded.hpp"

namespace capek {

const ToolDescription* builtin_tool(const std::string& name) {
  static const ToolDescription none = ToolDescription::none();
  static const ToolDescription flange = [] {
    auto t = load_tool_yaml_text(resources::builtin_flange_tool_yaml(), "<built-in resources/tools/flange.yaml>");
    if (!t.ok()) throw std::logic_error("built-in flange tool invalid:\n" + t.error_text());
    return *t.value;
  }();
  if (name == "none") return &none;
  if (name == "flange") return &flange;
  if (name == "brush") return &ToolDescription::builtin();
  return nullptr;
}

}  // namespace capek
