#pragma once
#include <string_view>

namespace capek::resources {
// The text of resources/robots/iiwa7.yaml, compiled in.
std::string_view builtin_iiwa7_yaml();
}  // namespace capek::resources
