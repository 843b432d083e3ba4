#pragma once
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"

namespace capek {

// Walks a YAML document and collects every error with its file:line:column and key path,
// so a loader can validate a whole file and report all that is wrong at once.
class YamlReader {
 public:
  explicit YamlReader(std::string file_label) : file_(std::move(file_label)) {}

  // Parses text; a syntax error is recorded and nothing is returned.
  std::optional<YAML::Node> parse(std::string_view text);
  // Reads and parses a file; an unreadable file is recorded as an error.
  std::optional<YAML::Node> parse_file(const std::string& path);

  // `message` a phrase (CAPEK_PHRASE("yaml", …)); a std::string is taken verbatim.
  void error(const YAML::Node& at, const std::string& path, const Phrase& message);

  // The node must be a map holding every key in `required`, and no key outside
  // `required` and `optional`. Returns false (after recording why) when it is not a map.
  bool expect_map(const YAML::Node& node, const std::string& path, std::initializer_list<std::string_view> required,
                  std::initializer_list<std::string_view> optional = {});
  bool expect_sequence(const YAML::Node& node, const std::string& path, std::size_t exact_size);

  // A finite number at map[key] (missing keys were reported by expect_map).
  std::optional<double> number(const YAML::Node& map, std::string_view key, const std::string& path);
  std::optional<double> number(const YAML::Node& scalar, const std::string& path);
  std::optional<std::string> string(const YAML::Node& map, std::string_view key, const std::string& path);
  // A sequence of exactly N finite numbers at map[key].
  std::optional<std::vector<double>> numbers(const YAML::Node& map, std::string_view key, const std::string& path,
                                             std::size_t n);

  const std::vector<ConfigError>& errors() const { return errors_; }
  bool failed() const { return !errors_.empty(); }
  const std::string& file() const { return file_; }

  static std::string join(const std::string& path, std::string_view key);
  static std::string index(const std::string& path, std::size_t i);

 private:
  std::string file_;
  std::vector<ConfigError> errors_;
  // Where to point when a node has no mark (a missing key). A Mark, not a Node: assigning
  // one YAML::Node to another rebinds the shared node and would rewrite the document.
  YAML::Mark last_mark_ = YAML::Mark::null_mark();
};

}  // namespace capek
