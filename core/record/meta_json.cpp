#include "record/meta_json.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "util/json.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#endif

namespace capek {
namespace {

void set_error(std::string* error, const std::string& what) {
  if (error) *error = what;
}

// Durability of the rename itself; best effort, as not every file system allows it.
void sync_directory_of(const std::filesystem::path& p) {
#if defined(__unix__) || defined(__APPLE__)
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
#else
  (void)p;
#endif
}

}  // namespace

std::string meta_json(const RunMeta& meta) {
  using Json = nlohmann::ordered_json;
  std::vector<std::string> warnings;
  Json d = Json::object();
  d["program"] = meta.program_name;
  d["program_version"] = meta.program_version;
  d["command_line"] = meta.command_line;
  d["start_time_utc"] = meta.start_time_utc;
  d["random_seed"] = meta.random_seed ? Json(*meta.random_seed) : Json(nullptr);
  d["period_s"] = meta.period_s;
  d["robot"] = meta.robot;
  d["tool"] = meta.tool;
  d["controller_mode"] = meta.controller_mode;
  Json parameters = Json::object();
  for (const auto& p : meta.parameters) {
    if (parameters.contains(p.key)) {  // JSON objects have one value per key: the first wins
      warnings.push_back("duplicate parameter '" + p.key + "' dropped");
      continue;
    }
    parameters[p.key] = std::visit([](const auto& v) { return Json(v); }, p.value);
  }
  d["parameters"] = std::move(parameters);
  Json faults = Json::object();
  for (const auto& [code, text] : meta.fault_codes) faults[std::to_string(code)] = text;
  d["fault_codes"] = std::move(faults);
  d["settings"] = meta.settings;
  for (const auto& [key, value] : meta.extra) {
    if (d.contains(key) || key == "meta_warnings") {
      warnings.push_back("duplicate member '" + key + "' dropped");
      continue;
    }
    d[key] = value;
  }
  if (!warnings.empty()) d["meta_warnings"] = warnings;
  return json_text(d) + "\n";
}

std::string iso8601_utc(std::chrono::system_clock::time_point t) {
  using namespace std::chrono;
  const auto day = floor<days>(t);
  const year_month_day ymd{day};
  const hh_mm_ss hms{floor<milliseconds>(t - day)};
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()),
                static_cast<int>(hms.hours().count()), static_cast<int>(hms.minutes().count()),
                static_cast<int>(hms.seconds().count()), static_cast<int>(hms.subseconds().count()));
  return buf;
}

bool write_text_file_atomically(const std::string& path, std::string_view text, std::string* error) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    set_error(error, "cannot create '" + tmp + "': " + std::strerror(errno));
    return false;
  }
  errno = 0;
  bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
#if defined(__unix__) || defined(__APPLE__)
  // Without it a power cut after the rename can leave `path` empty on some file systems.
  written = written && ::fsync(::fileno(f)) == 0;
#endif
  const int errnum = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    set_error(error, "cannot write '" + tmp + "': " + std::strerror(written ? errno : errnum));
    std::remove(tmp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    set_error(error, "cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
    std::remove(tmp.c_str());
    return false;
  }
  sync_directory_of(path);
  return true;
}

}  // namespace capek
