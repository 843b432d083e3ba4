#include "config/yaml_reader.hpp"

#include "util/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace capek {

std::string ConfigError::to_string() const {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ':' << line << ':' << column;
  s << ": ";
  if (!key_path.empty()) s << key_path << ": ";
  s << capek::to_string(message);
  return s.str();
}

std::string YamlReader::join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string YamlReader::index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::optional<YAML::Node> YamlReader::parse(std::string_view text) {
  try {
    YAML::Node root = YAML::Load(std::string(text));
    last_mark_ = root.Mark();
    return root;
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own message stays as it is (English, from the library).
    ConfigError err{file_, e.mark.line + 1, e.mark.column + 1, "",
                    Phrase(CAPEK_PHRASE("yaml", "YAML syntax error: %1"), {e.msg})};
    if (e.mark.is_null()) err.line = err.column = 0;
    errors_.push_back(std::move(err));
    return std::nullopt;
  }
}

std::optional<YAML::Node> YamlReader::parse_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) {
    errors_.push_back(ConfigError::cannot_open(file_));
    return std::nullopt;
  }
  return parse(*text);
}

void YamlReader::error(const YAML::Node& at, const std::string& path, const Phrase& message) {
  YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (mark.is_null()) mark = last_mark_;
  ConfigError err{file_, 0, 0, path, message};
  if (!mark.is_null()) {
    err.line = mark.line + 1;
    err.column = mark.column + 1;
  }
  errors_.push_back(std::move(err));
}

bool YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            std::initializer_list<std::string_view> required,
                            std::initializer_list<std::string_view> optional) {
  if (!node.IsMap()) {
    error(node, path.empty() ? "(document)" : path, Phrase(CAPEK_PHRASE("yaml", "expected a map of keys")));
    return false;
  }
  last_mark_ = node.Mark();
  auto known = [&](const std::string& k) {
    return std::find(required.begin(), required.end(), k) != required.end() ||
           std::find(optional.begin(), optional.end(), k) != optional.end();
  };
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (!known(key)) {
      std::string list;
      for (auto k : required) list += (list.empty() ? "" : ", ") + std::string(k);
      for (auto k : optional) list += (list.empty() ? "" : ", ") + std::string(k);
      error(it->first, join(path, key), Phrase(CAPEK_PHRASE("yaml", "unknown key (expected one of: %1)"), {list}));
    }
  }
  for (auto k : required) {
    if (!node[std::string(k)]) error(node, join(path, k), Phrase(CAPEK_PHRASE("yaml", "missing required key")));
  }
  return true;
}

bool YamlReader::expect_sequence(const YAML::Node& node, const std::string& path, std::size_t exact_size) {
  if (!node.IsSequence()) {
    error(node, path, Phrase(CAPEK_PHRASE("yaml", "expected a list")));
    return false;
  }
  if (node.size() != exact_size) {
    error(node, path, Phrase(CAPEK_PHRASE("yaml", "expected exactly %1 entries, got %2"), {exact_size, node.size()}));
    return false;
  }
  return true;
}

std::optional<double> YamlReader::number(const YAML::Node& scalar, const std::string& path) {
  if (!scalar.IsScalar()) {
    error(scalar, path, Phrase(CAPEK_PHRASE("yaml", "expected a number")));
    return std::nullopt;
  }
  double v = 0;
  if (!YAML::convert<double>::decode(scalar, v)) {
    error(scalar, path, Phrase(CAPEK_PHRASE("yaml", "expected a number, got '%1'"), {scalar.Scalar()}));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(scalar, path, Phrase(CAPEK_PHRASE("yaml", "must be a finite number, got '%1'"), {scalar.Scalar()}));
    return std::nullopt;
  }
  return v;
}

std::optional<double> YamlReader::number(const YAML::Node& map, std::string_view key, const std::string& path) {
  const YAML::Node n = map[std::string(key)];
  if (!n) return std::nullopt;
  return number(n, join(path, key));
}

std::optional<std::string> YamlReader::string(const YAML::Node& map, std::string_view key, const std::string& path) {
  const YAML::Node n = map[std::string(key)];
  if (!n) return std::nullopt;
  if (!n.IsScalar()) {
    error(n, join(path, key), Phrase(CAPEK_PHRASE("yaml", "expected a string")));
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& map, std::string_view key,
                                                       const std::string& path, std::size_t n) {
  const YAML::Node seq = map[std::string(key)];
  if (!seq) return std::nullopt;
  const std::string p = join(path, key);
  if (!expect_sequence(seq, p, n)) return std::nullopt;
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    auto v = number(seq[i], index(p, i));
    ok = ok && v.has_value();
    out.push_back(v.value_or(0));
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace capek
