#pragma once
#include <optional>
#include <string>
#include <vector>

#include "util/phrase.hpp"

namespace capek {

// Where a configuration is wrong: file:line:column (1-based), the key path and what is wrong. The
// file and the key path are the file's own words (verbatim in every language); the message is a
// phrase, so the console words it in the operator's language (Texts::config_error).
struct ConfigError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;
  Phrase message;

  std::string to_string() const;  // "file:12:5: robot.joints[2].d_m: must be finite"
  // A file that could not be read (every loader's first check).
  static ConfigError cannot_open(const std::string& path) {
    return {path, 0, 0, "", Phrase(CAPEK_PHRASE("yaml", "cannot open the file"))};
  }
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
