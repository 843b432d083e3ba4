#include "record/recording_parts.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>
#include <thread>

namespace capek {
namespace {

std::string where(const std::string& path, std::size_t line, std::size_t column) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(column + 1) + ": ";
}

// The start of the first line at or after `offset` (the file's size if none).
std::size_t line_start_after(std::FILE* f, std::size_t offset, std::size_t size) {
  if (offset == 0) return 0;
  if (std::fseek(f, static_cast<long>(offset - 1), SEEK_SET) != 0) return size;
  std::size_t pos = offset - 1;
  for (int c; (c = std::fgetc(f)) != EOF; ++pos)
    if (c == '\n') return pos + 1;
  return size;
}

// The character offset of field `index` in the line starting at `offset`.
std::size_t field_column(const std::string& path, std::size_t offset, std::size_t index) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  std::size_t column = 0, commas = 0;
  if (std::fseek(f, static_cast<long>(offset), SEEK_SET) == 0) {
    for (int c; commas < index && (c = std::fgetc(f)) != EOF && c != '\n'; ++column)
      if (c == ',') ++commas;
  }
  std::fclose(f);
  return column;
}

std::size_t index_in(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return 0;
}


// A part's rows written straight into the whole store at the part's place (its first row's
// index, known from a count of the lines before it), so the parts are never joined by copying.
class PlacedSink : public CsvRowSink {
 public:
  PlacedSink(Recording& r, std::size_t base, std::size_t limit) : r_(r), base_(base), limit_(limit) {}
  bool header(const std::vector<std::string>& names, std::string* why) override {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "t_s")
        t_index_ = i;
      else
        slot_.push_back(i);
    }
    if (t_index_ == kNone || slot_.size() != r_.columns.size()) {
      *why = "no t_s column: not a sample record (shared/docs/sample-format.md)";
      return false;
    }
    return true;
  }
  bool row(std::span<const double> values, std::string* why, std::size_t* bad_column) override {
    const double t = values[t_index_];
    if (!std::isfinite(t)) {
      *why = "t_s is not a finite time";
      *bad_column = t_index_;
      return false;
    }
    if (rows > 0 && t < last_t) {
      *why = "t_s goes back in time (" + std::to_string(t) + " after " + std::to_string(last_t) + ")";
      *bad_column = t_index_;
      return false;
    }
    if (base_ + rows >= limit_) {  // more rows than lines counted: the file changed under the reader
      *why = "the file changed while it was read";
      return false;
    }
    r_.t_s[base_ + rows] = t;
    for (std::size_t k = 0; k < slot_.size(); ++k) r_.columns[k][base_ + rows] = static_cast<float>(values[slot_[k]]);
    if (rows == 0) first_t = t;
    last_t = t;
    ++rows;
    return true;
  }
  std::size_t rows = 0;
  double first_t = 0, last_t = 0;

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  Recording& r_;
  std::size_t base_, limit_;
  std::size_t t_index_ = kNone;
  std::vector<std::size_t> slot_;
};

// The lines in bytes [begin, end) (a last line without a newline counts); stops early, with a
// count that means nothing, once `stop` is set.
std::size_t count_lines(const std::string& path, std::size_t begin, std::size_t end, const std::atomic<bool>& stop) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  std::size_t lines = 0, left = end - begin;
  char last = '\n';
  if (std::fseek(f, static_cast<long>(begin), SEEK_SET) == 0) {
    std::vector<char> buffer(std::size_t{1} << 20);
    for (std::size_t n; left > 0 && !stop.load() && (n = std::fread(buffer.data(), 1, std::min(buffer.size(), left), f)) > 0;) {
      left -= n;
      for (const char* p = buffer.data(); (p = static_cast<const char*>(std::memchr(p, '\n', n - static_cast<std::size_t>(p - buffer.data()))));) {
        ++lines;
        ++p;
      }
      last = buffer[n - 1];
    }
  }
  std::fclose(f);
  return lines + (last != '\n' ? 1 : 0);
}

}  // namespace

void load_recording_in_parts(Recording& r, const std::string& path, const CsvReadOptions& read, unsigned parts,
                             std::size_t size, const std::function<bool(double)>& progress) {
  std::vector<std::size_t> bounds;
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
      r.error = path + ": cannot open";
      return;
    }
    const std::size_t header_end = line_start_after(f, 1, size);
    bounds.push_back(header_end);
    for (unsigned k = 1; k < parts; ++k) {
      const std::size_t b = line_start_after(f, header_end + (size - header_end) / parts * k, size);
      if (b > bounds.back() && b < size) bounds.push_back(b);
    }
    bounds.push_back(size);
    std::fclose(f);
  }
  const std::size_t n = bounds.size() - 1;
  std::atomic<bool> cancel{false};
  // Asked every 20 ms while threads work: the caller may cancel (a replay window closed while it
  // opens an hour-long file must not wait for the whole pass).
  const auto keep_going = [&](double fraction) {
    if (progress && !cancel && !progress(fraction)) {
      cancel = true;
      r.cancelled = true;
    }
  };
  // First the lines of each part (memchr: a fraction of the parsing's time), for their places.
  std::vector<std::size_t> base(n + 1, 0);
  {
    std::vector<std::size_t> lines(n, 0);
    std::atomic<std::size_t> counted_parts{0};
    std::vector<std::thread> counters;
    for (std::size_t k = 0; k < n; ++k)
      counters.emplace_back([&, k] {
        lines[k] = count_lines(path, bounds[k], bounds[k + 1], cancel);
        ++counted_parts;
      });
    do {  // asked at least once before the parsing, which the fraction is of
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      keep_going(0);
    } while (counted_parts.load() < n);
    for (auto& t : counters) t.join();
    if (cancel) return;
    for (std::size_t k = 0; k < n; ++k) base[k + 1] = base[k] + lines[k];
  }
  for (const std::string& name : r.file_columns)
    if (name != "t_s" && std::find(read.only_columns.begin(), read.only_columns.end(), name) != read.only_columns.end())
      r.names.push_back(name);
  r.t_s.resize(base[n]);
  r.columns.assign(r.names.size(), std::vector<float>(base[n]));

  std::vector<std::unique_ptr<PlacedSink>> sinks;
  for (std::size_t k = 0; k < n; ++k) sinks.push_back(std::make_unique<PlacedSink>(r, base[k], base[k + 1]));
  std::vector<CsvStreamResult> res(n);
  std::atomic<std::size_t> done_bytes{0}, finished{0};
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < n; ++k) {
    threads.emplace_back([&, k] {
      std::size_t last = 0;
      res[k] = stream_csv_part(path, read, *sinks[k], bounds[k], bounds[k + 1], [&](std::size_t d, std::size_t) {
        done_bytes += d - last;
        last = d;
        return !cancel.load();
      });
      ++finished;
    });
  }
  while (finished.load() < n) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    keep_going(static_cast<double>(done_bytes.load()) / static_cast<double>(size));
  }
  for (auto& t : threads) t.join();
  if (progress && !cancel) progress(1);

  // The parts in order: the lines renumbered, and what only the whole file shows — a time going
  // back across two parts, blank lines before a later part's rows — checked at the joins.
  const std::size_t t_index = index_in(r.file_columns, "t_s");
  std::size_t lines_before = 0, blank_line = 0, rows = 0;
  double last_t = 0;
  bool have_t = false;
  auto global = [&](std::size_t line) { return line <= 1 ? line : line + lines_before; };
  for (std::size_t k = 0; k < n; ++k) {
    CsvStreamResult& x = res[k];
    const PlacedSink& sink = *sinks[k];
    const bool has_lines = x.lines > 1 && x.trailing_blank_line != 2;
    if (blank_line != 0 && has_lines) {
      r.error = where(path, blank_line, 0) + "blank line";
      break;
    }
    if (have_t && sink.rows > 0 && sink.first_t < last_t) {
      r.error = where(path, lines_before + 2, field_column(path, bounds[k], t_index)) + "t_s goes back in time (" +
                std::to_string(sink.first_t) + " after " + std::to_string(last_t) + ")";
      break;
    }
    // A part's rows follow the last part's without a gap: every part before it was whole.
    rows = base[k] + sink.rows;
    if (!x.error.empty()) {
      r.error = x.at.line > 0 ? where(path, global(x.at.line), x.at.column) + x.at.what : x.error;
      break;
    }
    if (!x.warning.empty()) r.warning = where(path, global(x.at.line), x.at.column) + x.at.what;
    if (x.trailing_blank_line != 0 && blank_line == 0) blank_line = global(x.trailing_blank_line);
    if (sink.rows > 0) {
      last_t = sink.last_t;
      have_t = true;
    }
    lines_before += x.lines - 1;
  }
  r.t_s.resize(rows);
  r.t_s.shrink_to_fit();
  for (auto& c : r.columns) {
    c.resize(rows);
    c.shrink_to_fit();
  }
}


}  // namespace capek
