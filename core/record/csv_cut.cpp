#include "record/csv_cut.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

namespace capek {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string_view field(std::string_view line, std::size_t index) {
  std::size_t pos = 0;
  for (std::size_t i = 0; i < index; ++i) {
    const std::size_t comma = line.find(',', pos);
    if (comma == std::string_view::npos) return {};
    pos = comma + 1;
  }
  const std::size_t comma = line.find(',', pos);
  std::string_view f = line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
  while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
  return f;
}

}  // namespace

bool copy_csv_time_range(const std::string& source, const std::string& target, double t0, double t1,
                         std::size_t* rows_copied, std::string* error) {
  auto failed = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (rows_copied) *rows_copied = 0;
  File in(std::fopen(source.c_str(), "rb"));
  if (!in) return failed(source + ": cannot open: " + std::strerror(errno));
  File out(std::fopen(target.c_str(), "wb"));
  if (!out) return failed(target + ": cannot create: " + std::strerror(errno));
  std::string buffer(std::size_t{1} << 20, '\0');
  std::size_t filled = 0, line_no = 0, t_index = 0, copied = 0;
  bool more = true;
  while (more) {
    if (filled == buffer.size()) buffer.resize(buffer.size() * 2);
    const std::size_t got = std::fread(buffer.data() + filled, 1, buffer.size() - filled, in.get());
    const bool at_end = got == 0;
    filled += got;
    std::string_view data(buffer.data(), filled);
    std::size_t pos = 0;
    while (more) {
      std::size_t nl = data.find('\n', pos);
      if (nl == std::string_view::npos) {
        if (!at_end || pos == data.size()) break;
        nl = data.size();  // the last line without a newline
      }
      std::string_view line = data.substr(pos, nl - pos);
      const std::string_view with_newline = data.substr(pos, std::min(nl + 1, data.size()) - pos);
      pos = std::min(nl + 1, data.size());
      ++line_no;
      std::string_view text = line;
      if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
      bool keep = false;
      if (line_no == 1) {
        bool found = false;
        std::size_t start = 0;
        for (std::size_t i = 0; !found; ++i) {
          const std::size_t comma = text.find(',', start);
          std::string_view name = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
          while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
          while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
          if (name == "t_s") {
            t_index = i;
            found = true;
          }
          if (comma == std::string_view::npos) break;
          start = comma + 1;
        }
        if (!found) return failed(source + ":1:1: no t_s column");
        keep = true;
      } else if (!text.empty()) {
        const std::string_view f = field(text, t_index);
        double t = 0;
        const auto r = std::from_chars(f.data(), f.data() + f.size(), t);
        if (r.ec != std::errc()) continue;  // a line the replay did not read either
        if (t > t1) {
          more = false;
          break;
        }
        keep = t >= t0;
        if (keep) ++copied;
      }
      if (keep) {
        std::fwrite(with_newline.data(), 1, with_newline.size(), out.get());
        if (with_newline.back() != '\n') std::fputc('\n', out.get());
      }
    }
    filled -= pos;
    std::memmove(buffer.data(), buffer.data() + pos, filled);
    if (at_end) break;
  }
  if (std::ferror(in.get())) return failed(source + ": read error");
  if (std::fflush(out.get()) != 0 || std::ferror(out.get())) return failed(target + ": write failed");
  if (rows_copied) *rows_copied = copied;
  return true;
}

}  // namespace capek
