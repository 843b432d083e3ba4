#include "record/recording.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <thread>

#include "record/csv_reader.hpp"
#include "record/recording_parts.hpp"

namespace capek {
namespace {

// Keeps t_s as double and the rest as float; checks that the time is a record's time.
class RecordingSink : public CsvRowSink {
 public:
  explicit RecordingSink(Recording& r) : r_(r) {}

  bool header(const std::vector<std::string>& names, std::string* why) override {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "t_s") {
        t_index_ = i;
      } else {
        r_.names.push_back(names[i]);
        slot_.push_back(i);
      }
    }
    if (t_index_ == kNone) {
      *why = "no t_s column: not a sample record (shared/docs/sample-format.md)";
      return false;
    }
    r_.columns.resize(r_.names.size());
    return true;
  }
  void reserve(std::size_t rows) override {
    r_.t_s.reserve(rows);
    for (auto& c : r_.columns) c.reserve(rows);
  }
  bool row(std::span<const double> values, std::string* why, std::size_t* bad_column) override {
    const double t = values[t_index_];
    if (!std::isfinite(t)) {
      *why = "t_s is not a finite time";
      *bad_column = t_index_;
      return false;
    }
    if (!r_.t_s.empty() && t < r_.t_s.back()) {
      *why = "t_s goes back in time (" + std::to_string(t) + " after " + std::to_string(r_.t_s.back()) + ")";
      *bad_column = t_index_;
      return false;
    }
    r_.t_s.push_back(t);
    for (std::size_t k = 0; k < slot_.size(); ++k) r_.columns[k].push_back(static_cast<float>(values[slot_[k]]));
    return true;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  Recording& r_;
  std::size_t t_index_ = kNone;
  std::vector<std::size_t> slot_;  // the kept value of each of r_.columns
};

// The header alone, for file_columns: the reader keeps only what was asked.
class HeaderSink : public CsvRowSink {
 public:
  bool header(const std::vector<std::string>& n, std::string*) override {
    names = n;
    return false;  // stop after the header
  }
  bool row(std::span<const double>, std::string*, std::size_t*) override { return false; }
  std::vector<std::string> names;
};

void take_result(Recording& r, CsvStreamResult res) {
  r.error = std::move(res.error);
  r.warning = std::move(res.warning);
}

}  // namespace

int Recording::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

const std::vector<float>* Recording::column(std::string_view name) const {
  const int i = index_of(name);
  return i < 0 ? nullptr : &columns[static_cast<std::size_t>(i)];
}

std::size_t Recording::row_at(double t) const {
  if (t_s.empty()) return 0;
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  return it == t_s.begin() ? 0 : static_cast<std::size_t>(it - t_s.begin()) - 1;
}

std::size_t Recording::bytes() const {
  std::size_t n = t_s.capacity() * sizeof(double);
  for (const auto& c : columns) n += c.capacity() * sizeof(float);
  return n;
}

const std::vector<std::string>& replay_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    for (const char* prefix : {"q", "qc"})
      for (int i = 1; i <= 7; ++i) c.push_back(prefix + std::to_string(i) + "_rad");
    for (int i = 1; i <= 7; ++i) c.push_back("tau_ext" + std::to_string(i) + "_nm");
    for (const char* n : {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm", "px_m", "py_m", "pz_m", "brush_on",
                          "estop", "fault", "fcx_n", "fcy_n", "fcz_n", "mcx_nm", "mcy_nm", "mcz_nm", "xdx_m",
                          "xdy_m", "xdz_m", "rx_m", "ry_m", "rz_m"})
      c.push_back(n);
    return c;
  }();
  return columns;
}

Recording load_recording(const std::string& csv_path, const RecordingLoadOptions& options) {
  Recording r;
  {
    HeaderSink header;  // stops after the first buffer: the whole header, for the export and the info
    stream_csv_file(csv_path, {}, header);
    r.file_columns = std::move(header.names);
  }
  CsvReadOptions read;
  read.only_columns = options.columns;
  read.only_columns.push_back("t_s");
  std::error_code ec;
  const auto size = static_cast<std::size_t>(std::filesystem::file_size(csv_path, ec));
  const unsigned parts = options.threads > 0 ? options.threads : std::min(4u, std::thread::hardware_concurrency());
  if (!ec && size >= options.parallel_min_bytes && parts > 1 && !r.file_columns.empty()) {
    load_recording_in_parts(r, csv_path, read, parts, size, options.progress);
    return r;
  }
  RecordingSink sink(r);
  CsvProgress progress;
  if (options.progress) {
    progress = [&](std::size_t done, std::size_t total) {
      if (options.progress(total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0)) return true;
      r.cancelled = true;
      return false;
    };
  }
  take_result(r, stream_csv_file(csv_path, read, sink, progress));
  return r;
}

}  // namespace capek
