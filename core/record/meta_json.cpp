#include "record/meta_json.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

#include "util/json_value.hpp"
#include "util/json_writer.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#endif

namespace capek {
namespace {

// JsonWriter cannot splice a pre-rendered value, so the top-level object is assembled here
// from members that each render their value with it (or are checked fragments).
class Members {
 public:
  void add(std::string_view key, std::string_view json) {
    if (!keys_.insert(std::string(key)).second) {
      warnings_.push_back("duplicate member '" + std::string(key) + "' dropped");
      return;
    }
    out_ += out_.empty() ? '{' : ',';
    out_ += JsonWriter::quote(key);
    out_ += ':';
    out_ += json;
  }
  // A caller's fragment: spliced in only when it is one valid JSON value.
  void add_fragment(std::string_view key, std::string_view json) {
    std::string why;
    if (JsonValue::parse(json, &why)) {
      add(key, json);
    } else {
      // Appended piecewise: GCC 12 reports a false -Wrestrict on "'" + std::string(...).
      std::string what = "member '";
      what += key;
      what += "' is not valid JSON (" + why + "); stored as a string";
      warnings_.push_back(std::move(what));
      add(key, JsonWriter::quote(json));
    }
  }
  void warn(std::string what) { warnings_.push_back(std::move(what)); }
  std::string finish() {
    if (!warnings_.empty()) {
      JsonWriter w;
      w.begin_array();
      for (const auto& s : warnings_) w.value(s);
      w.end_array();
      warnings_.clear();
      add("meta_warnings", w.str());
    }
    return out_.empty() ? "{}" : out_ + "}";
  }

 private:
  std::string out_;
  std::set<std::string> keys_;
  std::vector<std::string> warnings_;
};

std::string str(std::string_view s) {
  return JsonWriter::quote(s);
}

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
  Members m;
  m.add("program", str(meta.program_name));
  m.add("program_version", str(meta.program_version));
  {
    JsonWriter w;
    w.begin_array();
    for (const auto& a : meta.command_line) w.value(a);
    w.end_array();
    m.add("command_line", w.str());
  }
  m.add("start_time_utc", str(meta.start_time_utc));
  if (meta.random_seed) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, *meta.random_seed);
    m.add("random_seed", std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
  } else {
    m.add("random_seed", "null");
  }
  m.add("period_s", JsonWriter::number(meta.period_s));
  m.add("robot", str(meta.robot));
  m.add("tool", str(meta.tool));
  m.add("controller_mode", str(meta.controller_mode));
  {
    JsonWriter w;
    w.begin_object();
    std::set<std::string_view> keys;
    for (const auto& p : meta.parameters) {
      if (!keys.insert(p.key).second) {  // JSON objects have one value per key: the first wins
        m.warn("duplicate parameter '" + p.key + "' dropped");
        continue;
      }
      w.key(p.key);
      if (const auto* s = std::get_if<std::string>(&p.value)) {
        w.value(*s);
      } else {
        w.value(std::get<double>(p.value));
      }
    }
    w.end_object();
    m.add("parameters", w.str());
  }
  {
    JsonWriter w;
    w.begin_object();
    for (const auto& [code, text] : meta.fault_codes) w.key(std::to_string(code)).value(text);
    w.end_object();
    m.add("fault_codes", w.str());
  }
  if (meta.settings_json.empty()) {
    m.add("settings", "null");
  } else {
    m.add_fragment("settings", meta.settings_json);
  }
  for (const auto& [key, json] : meta.extra) m.add_fragment(key, json);
  return m.finish() + "\n";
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
