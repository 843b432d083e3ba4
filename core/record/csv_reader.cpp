#include "record/csv_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <set>
#include <system_error>
#include <utility>

namespace capek {
namespace {

constexpr std::size_t kLongestLine = std::size_t{64} << 20;

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

struct Line {
  std::string_view text;  // without the '\n'
  bool terminated = false;
};

Line next_line(std::string_view text, std::size_t& pos) {
  Line l;
  const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
  const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) : text.size();
  l.text = text.substr(pos, end - pos);
  l.terminated = nl != nullptr;
  pos = nl ? end + 1 : end;
  return l;
}

struct RowStatus {
  enum Kind { kOk, kTooFew, kTooMany, kBadNumber } kind = kOk;
  std::size_t column = 0;          // 0-based character offset of the offending field
  std::size_t fields = 0;          // fields seen (for the messages)
  bool field_reaches_end = false;  // kBadNumber: the bad field is the line's last
  std::string_view field;          // kBadNumber: the field's text
};

// Parses one data line into `out` (sized to the header) in a single pass.
RowStatus parse_row(std::string_view line, std::vector<double>& out) {
  RowStatus st;
  const char* const begin = line.data();
  const char* const end = begin + line.size();
  const char* p = begin;
  const std::size_t n = out.size();
  for (std::size_t i = 0;; ++i) {
    const char* const field_start = p;
    if (i == n) {
      st.kind = RowStatus::kTooMany;
      st.column = static_cast<std::size_t>(p - begin);
      st.fields = n + 1;
      return st;
    }
    while (p < end && is_space(*p)) ++p;
    const auto r = std::from_chars(p, end, out[i]);
    const char* q = r.ptr;
    while (q < end && is_space(*q)) ++q;
    if (r.ec != std::errc() || (q < end && *q != ',')) {
      const char* comma = static_cast<const char*>(std::memchr(field_start, ',', end - field_start));
      st.kind = RowStatus::kBadNumber;
      st.column = static_cast<std::size_t>(field_start - begin);
      st.field_reaches_end = comma == nullptr;
      st.field = std::string_view(field_start, static_cast<std::size_t>((comma ? comma : end) - field_start));
      return st;
    }
    if (q == end) {
      st.fields = i + 1;
      if (st.fields < n) {
        st.kind = RowStatus::kTooFew;
        st.column = line.size();
      }
      return st;
    }
    p = q + 1;  // past the comma
  }
}

std::string where(std::string_view source, std::size_t line_no, std::size_t column) {
  return std::string(source) + ":" + std::to_string(line_no) + ":" + std::to_string(column + 1) + ": ";
}

std::string describe(const RowStatus& st, std::size_t expected) {
  switch (st.kind) {
    case RowStatus::kTooFew: return std::to_string(st.fields) + " fields, the header has " + std::to_string(expected);
    case RowStatus::kTooMany: return "more fields than the header's " + std::to_string(expected);
    case RowStatus::kBadNumber:
      return st.field.empty() ? std::string("empty field") : "not a number: '" + std::string(st.field) + "'";
    case RowStatus::kOk: break;
  }
  return {};
}

// The character offset of field `index` (0-based) in `line`.
std::size_t field_offset(std::string_view line, std::size_t index) {
  std::size_t pos = 0;
  for (std::size_t i = 0; i < index; ++i) {
    const std::size_t comma = line.find(',', pos);
    if (comma == std::string_view::npos) return pos;
    pos = comma + 1;
  }
  return pos;
}

// Takes the input one line at a time, so that a file can be streamed through a fixed
// buffer instead of being held whole beside its table; each good row goes to the sink.
class Parser {
 public:
  // `size_hint`: the input's length in bytes, for reserving the columns; 0 if unknown.
  Parser(std::string_view source, std::size_t size_hint, const CsvReadOptions& options, CsvRowSink& sink)
      : source_(source), size_hint_(size_hint), options_(options), sink_(sink) {}

  // `line` without its '\n' (a '\r' before it is dropped here); `terminated` is false only
  // for a last line without a newline. Returns false once parsing is over.
  bool line(std::string_view line, bool terminated) {
    if (done_) return false;
    ++line_no_;
    const std::size_t raw_bytes = line.size() + (terminated ? 1 : 0);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no_ == 1) return header(line);
    if (line.empty()) {
      // Blank lines are fine only at the end, as editors leave them: decided by what follows.
      if (blank_line_ == 0) blank_line_ = line_no_;
      return true;
    }
    if (blank_line_ != 0) return fail_at(blank_line_, 0, "blank line");
    const RowStatus st = parse_row(line, row_);
    if (st.kind != RowStatus::kOk) {
      // What a crash leaves: an unterminated last line cut inside a field or before its end.
      const bool cut =
          !terminated && (st.kind == RowStatus::kTooFew || (st.kind == RowStatus::kBadNumber && st.field_reaches_end));
      if (!cut) return fail_at(line_no_, st.column, describe(st, row_.size()));
      r_.truncated_last_line = true;
      r_.at = {line_no_, st.column, describe(st, row_.size()) + " (truncated last line, ignored)"};
      r_.warning = where(source_, line_no_, st.column) + r_.at.what;
      done_ = true;
      return false;
    }
    if (line_no_ == 2 && size_hint_ > consumed_) {
      // Rows are about as long as the first one; this saves the vectors' regrowth copies.
      const std::size_t estimate = (size_hint_ - consumed_) / raw_bytes + 1;
      sink_.reserve(estimate + estimate / 8);
    }
    for (std::size_t i = 0; i < kept_.size(); ++i) kept_values_[i] = row_[kept_[i]];
    std::string why;
    std::size_t bad = 0;
    if (!sink_.row(kept_values_, &why, &bad)) {
      const std::size_t column = bad < kept_.size() ? field_offset(line, kept_[bad]) : 0;
      return fail_at(line_no_, column, why);
    }
    ++r_.rows;
    consumed_ += raw_bytes;
    return true;
  }

  CsvStreamResult finish() {
    if (line_no_ == 0 && !done_) fail_at(1, 0, "no header line");
    r_.lines = line_no_;
    r_.trailing_blank_line = blank_line_;
    return std::move(r_);
  }

  bool fail(std::string msg) {
    r_.error = std::move(msg);
    done_ = true;
    return false;
  }
  bool fail_at(std::size_t line, std::size_t column, std::string what) {
    r_.at = {line, column, what};
    return fail(where(source_, line, column) + what);
  }

 private:
  bool header(std::string_view line) {
    consumed_ = line.size() + 1;
    if (trim(line).empty()) return fail_at(1, 0, "no header line");
    std::set<std::string_view> seen;
    std::vector<std::string> names;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      const std::string_view name =
          trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (name.empty()) return fail_at(1, start, "empty column name");
      if (!seen.insert(name).second) {
        return fail_at(1, start, "duplicate column '" + std::string(name) + "'");
      }
      if (wanted(name)) {
        names.emplace_back(name);
        kept_.push_back(seen.size() - 1);
      }
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    row_.resize(seen.size());
    kept_values_.resize(kept_.size());
    std::string why;
    if (!sink_.header(names, &why)) return fail_at(1, 0, why);
    return true;
  }
  bool wanted(std::string_view name) const {
    if (options_.only_columns.empty()) return true;
    for (const auto& c : options_.only_columns) {
      if (c == name) return true;
    }
    return false;
  }

  std::string_view source_;
  std::size_t size_hint_;
  std::size_t consumed_ = 0;
  std::size_t line_no_ = 0;
  std::size_t blank_line_ = 0;
  bool done_ = false;
  const CsvReadOptions& options_;
  CsvRowSink& sink_;
  std::vector<double> row_;          // every field of the line
  std::vector<std::size_t> kept_;    // the file's column of each of the kept columns
  std::vector<double> kept_values_;  // the kept columns of the line, for the sink
  CsvStreamResult r_;
};

// CsvTable's store: every kept column as doubles.
class TableSink : public CsvRowSink {
 public:
  bool header(const std::vector<std::string>& names, std::string*) override {
    t.names = names;
    t.columns.resize(names.size());
    return true;
  }
  void reserve(std::size_t rows) override {
    for (auto& c : t.columns) c.reserve(rows);
  }
  bool row(std::span<const double> values, std::string*, std::size_t*) override {
    for (std::size_t i = 0; i < values.size(); ++i) t.columns[i].push_back(values[i]);
    ++t.row_count;
    return true;
  }
  CsvTable take(CsvStreamResult r) {
    t.error = std::move(r.error);
    t.warning = std::move(r.warning);
    t.truncated_last_line = r.truncated_last_line;
    return std::move(t);
  }

 private:
  CsvTable t;
};

}  // namespace

int CsvTable::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::vector<double>* CsvTable::column(std::string_view name) const {
  const int i = index_of(name);
  return i < 0 ? nullptr : &columns[static_cast<std::size_t>(i)];
}

CsvTable read_csv_text(std::string_view text, std::string_view source, const CsvReadOptions& options) {
  TableSink sink;
  Parser parser(source, text.size(), options, sink);
  std::size_t pos = 0;
  while (pos < text.size()) {
    const Line l = next_line(text, pos);
    if (!parser.line(l.text, l.terminated)) break;
  }
  return sink.take(parser.finish());
}

CsvTable read_csv_file(const std::string& path, const CsvReadOptions& options) {
  TableSink sink;
  return sink.take(stream_csv_file(path, options, sink));
}

namespace {

// The file's bytes [begin, end) through one buffer, after its header line (the first line of the
// file, read first when begin > 0): what both the whole-file and the part readers do.
CsvStreamResult stream_range(const std::string& path, const CsvReadOptions& options, CsvRowSink& sink,
                             const CsvProgress& progress, std::size_t begin, std::size_t end, bool whole) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    CsvStreamResult r;
    r.error = path + ": cannot open: " + std::strerror(errno);
    return r;
  }
  std::size_t size = 0;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long e = std::ftell(f);
    if (e > 0) size = static_cast<std::size_t>(e);
    std::rewind(f);
  }
  if (whole) end = size;
  // Streamed through one buffer: recordings reach gigabytes, and the table is big enough.
  Parser parser(path, whole ? size : end - begin, options, sink);
  std::string buffer(std::size_t{1} << 20, '\0');
  std::size_t filled = 0;  // bytes of buffer in use; [0, filled) starts at a line
  std::size_t read_total = 0;
  bool more = true;
  bool failed = false;
  if (!whole) {
    // The header first, then the part.
    std::string header;
    for (int c; (c = std::fgetc(f)) != EOF && c != '\n' && header.size() < kLongestLine;) header += static_cast<char>(c);
    more = parser.line(header, true);
    if (std::fseek(f, static_cast<long>(begin), SEEK_SET) != 0) more = false;
  }
  std::size_t left = whole ? SIZE_MAX : end - begin;  // bytes of the range still to read
  while (more && left > 0) {
    if (filled == buffer.size()) {
      // A line longer than the buffer; beyond 64 MiB it is no CSV line (a binary file has no
      // newline for gigabytes) and is not held whole.
      if (buffer.size() >= kLongestLine) {
        parser.fail(path + ": a line longer than 64 MiB: not a CSV file");
        more = false;
        break;
      }
      buffer.resize(buffer.size() * 2);
    }
    const std::size_t got = std::fread(buffer.data() + filled, 1, std::min(buffer.size() - filled, left), f);
    if (got == 0) {
      failed = std::ferror(f) != 0;
      break;
    }
    filled += got;
    read_total += got;
    left -= got;
    const std::string_view data(buffer.data(), filled);
    std::size_t pos = 0;
    for (std::size_t nl; more && (nl = data.find('\n', pos)) != std::string_view::npos; pos = nl + 1) {
      more = parser.line(data.substr(pos, nl - pos), true);
    }
    filled -= pos;
    std::memmove(buffer.data(), buffer.data() + pos, filled);
    if (more && progress && !progress(read_total, whole ? size : end - begin)) {
      more = false;
      parser.fail(path + ": cancelled");
    }
  }
  const int errnum = errno;
  std::fclose(f);
  if (failed) {
    CsvStreamResult r;
    r.error = path + ": read error: " + std::strerror(errnum);
    return r;
  }
  if (more && filled > 0) parser.line(std::string_view(buffer.data(), filled), false);
  return parser.finish();
}

}  // namespace

CsvStreamResult stream_csv_file(const std::string& path, const CsvReadOptions& options, CsvRowSink& sink,
                                const CsvProgress& progress) {
  return stream_range(path, options, sink, progress, 0, 0, true);
}

CsvStreamResult stream_csv_part(const std::string& path, const CsvReadOptions& options, CsvRowSink& sink,
                                std::size_t begin, std::size_t end, const CsvProgress& progress) {
  return stream_range(path, options, sink, progress, begin, end, false);
}

}  // namespace capek
