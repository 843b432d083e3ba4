#pragma once
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace capek {

// What produced a recording: the meta.json beside every CSV (shared/docs/sample-format.md).
struct RunMeta {
  struct Parameter {
    std::string key;
    std::variant<std::string, double> value;
  };

  std::string program_name = "capek";
  std::string program_version;
  std::vector<std::string> command_line;  // argv, one element each
  std::string start_time_utc;             // ISO-8601, e.g. from iso8601_utc()
  std::optional<std::uint64_t> random_seed;
  double period_s = 0;
  std::string robot;  // the robot description's name
  std::string tool;
  std::string controller_mode;                       // empty when no controller runs
  std::vector<Parameter> parameters;                 // experiment parameters, in order
  std::map<std::uint16_t, std::string> fault_codes;  // the CSV's `fault` column → text
  // A complete JSON value (e.g. JsonWriter::str()) stored as "settings": gains, filters, …
  std::string settings_json;
  // Further top-level members: key → a complete JSON value as text, written as given.
  std::vector<std::pair<std::string, std::string>> extra;
};

// The document, one JSON object. The seed is an exact integer literal (a reader that keeps
// numbers as doubles, JsonValue included, is exact up to 2^53). The document stays valid
// whatever the caller passes: a settings or extra value that does not parse is stored as a
// JSON string instead, an extra key already used and a repeated parameter key are dropped,
// and each of these is listed in a "meta_warnings" array.
std::string meta_json(const RunMeta& meta);

// "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string iso8601_utc(std::chrono::system_clock::time_point t);

// Writes `text` to path + ".tmp", syncs it and renames it over `path`, so a reader (or a
// crash) sees the old file or the new one, never half of one. On failure the .tmp is
// removed, `error` (if given) says why and `path` is untouched.
bool write_text_file_atomically(const std::string& path, std::string_view text, std::string* error);

}  // namespace capek
