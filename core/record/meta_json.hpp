#pragma once
#include <chrono>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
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
  // Stored as "settings": gains, filters, … (null when there are none).
  nlohmann::ordered_json settings;
  // Further top-level members, after the ones above, in this order.
  std::vector<std::pair<std::string, nlohmann::ordered_json>> extra;
};

// The document, one JSON object on one line (util/json.hpp: json_text), its members in the order
// above, then `extra`, then "meta_warnings" when there are any. The seed is an exact integer
// literal (a reader that keeps numbers as doubles is exact up to 2^53). An extra key already used
// (or "meta_warnings") and a repeated parameter key are dropped, the first one kept, and each is
// listed in a "meta_warnings" array.
std::string meta_json(const RunMeta& meta);

// "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string iso8601_utc(std::chrono::system_clock::time_point t);

// Writes `text` to path + ".tmp", syncs it and renames it over `path`, so a reader (or a
// crash) sees the old file or the new one, never half of one. On failure the .tmp is
// removed, `error` (if given) says why and `path` is untouched.
bool write_text_file_atomically(const std::string& path, std::string_view text, std::string* error);

}  // namespace capek
