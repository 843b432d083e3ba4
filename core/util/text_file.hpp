#pragma once
#include <optional>
#include <string>

namespace capek {
// The whole file as bytes, or nothing when it cannot be read.
std::optional<std::string> read_text_file(const std::string& path);
}  // namespace capek
