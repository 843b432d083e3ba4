#include "record/run_meta_reader.hpp"

#include <fstream>
#include <sstream>

#include "util/json.hpp"

namespace capek {
namespace {

using Json = nlohmann::ordered_json;

// The member's value when it has the expected type; otherwise a note for the warning.
template <class T, class Check>
void take(const Json& d, const char* key, Check is_type, T& out, std::string& notes) {
  if (!d.contains(key) || d[key].is_null()) return;
  if (!is_type(d[key])) {
    notes += std::string(notes.empty() ? "" : ", ") + key;
    return;
  }
  out = d[key].get<T>();
}

}  // namespace

std::optional<RunMeta> read_run_meta(const std::string& path, std::string* error, std::string* warning) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = path + ": cannot open";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const auto doc = parse_json(text.str(), path, error);
  if (!doc) return std::nullopt;
  if (!doc->is_object()) {
    if (error) *error = path + ":1:1: not a JSON object";
    return std::nullopt;
  }
  const Json& d = *doc;
  RunMeta m;
  std::string notes;
  const auto is_string = [](const Json& j) { return j.is_string(); };
  const auto is_number = [](const Json& j) { return j.is_number(); };
  take(d, "program", is_string, m.program_name, notes);
  take(d, "program_version", is_string, m.program_version, notes);
  take(d, "start_time_utc", is_string, m.start_time_utc, notes);
  take(d, "period_s", is_number, m.period_s, notes);
  take(d, "robot", is_string, m.robot, notes);
  take(d, "tool", is_string, m.tool, notes);
  take(d, "controller_mode", is_string, m.controller_mode, notes);
  if (d.contains("random_seed") && d["random_seed"].is_number_unsigned()) m.random_seed = d["random_seed"].get<std::uint64_t>();
  if (d.contains("command_line") && d["command_line"].is_array())
    for (const Json& a : d["command_line"])
      if (a.is_string()) m.command_line.push_back(a.get<std::string>());
  if (d.contains("parameters") && d["parameters"].is_object()) {
    for (const auto& [key, value] : d["parameters"].items()) {
      if (value.is_number())
        m.parameters.push_back({key, value.get<double>()});
      else if (value.is_string())
        m.parameters.push_back({key, value.get<std::string>()});
      else
        m.parameters.push_back({key, json_text(value)});
    }
  } else if (d.contains("parameters") && !d["parameters"].is_null()) {
    notes += std::string(notes.empty() ? "" : ", ") + "parameters";
  }
  if (d.contains("fault_codes") && d["fault_codes"].is_object()) {
    for (const auto& [key, value] : d["fault_codes"].items()) {
      char* end = nullptr;
      const unsigned long code = std::strtoul(key.c_str(), &end, 10);
      if (end == key.c_str() || *end != '\0' || code > 65535 || !value.is_string()) {
        notes += std::string(notes.empty() ? "" : ", ") + "fault_codes." + key;
        continue;
      }
      m.fault_codes[static_cast<std::uint16_t>(code)] = value.get<std::string>();
    }
  }
  if (d.contains("settings")) m.settings = d["settings"];
  static const char* const known[] = {"program",  "program_version", "command_line",    "start_time_utc",
                                      "random_seed", "period_s",     "robot",           "tool",
                                      "controller_mode", "parameters", "fault_codes",   "settings"};
  for (const auto& [key, value] : d.items()) {
    bool is_known = false;
    for (const char* k : known) is_known = is_known || key == k;
    if (!is_known) m.extra.emplace_back(key, value);
  }
  if (warning) *warning = notes.empty() ? std::string() : path + ": members of an unexpected type ignored: " + notes;
  return m;
}

}  // namespace capek
