#pragma once
#include <optional>
#include <string>
#include <vector>

namespace capek {

// Where a configuration is wrong: file:line:column (1-based), the key path and what is wrong.
struct ConfigError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;
  std::string message;

  std::string to_string() const;  // "file:12:5: robot.joints[2].d_m: must be finite"
};

// A configuration value or every error that prevented it: never both, never half.
template <class T>
struct Loaded {
  std::optional<T> value;
  std::vector<ConfigError> errors;
  bool ok() const { return value.has_value(); }
  std::string error_text() const {
    std::string s;
    for (const auto& e : errors) s += e.to_string() + "\n";
    return s;
  }
};

}  // namespace capek
