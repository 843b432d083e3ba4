#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace capek {

// A sample record as a replay keeps it: the time as doubles (an hour at 1 kHz needs more than a
// float's 24 bits), the drawn columns as floats — what the plots and the 3D view can show, at a
// seventh of the memory of the whole row as doubles (shared/docs/sample-format.md has 60-odd
// columns; a one-hour record at 1 kHz is gigabytes as doubles, some 400 MB here).
struct Recording {
  std::vector<std::string> file_columns;  // the file's whole header
  std::vector<double> t_s;
  std::vector<std::string> names;          // the kept columns, in file order
  std::vector<std::vector<float>> columns;  // columns[i] belongs to names[i]; each rows() long

  // "FILE:LINE:COLUMN: what" when the file stopped being a record there; the rows before it are
  // kept. With no row kept the file is refused.
  std::string error;
  std::string warning;  // a cut-off last line (a crash mid-write): dropped, not an error
  bool cancelled = false;

  std::size_t rows() const { return t_s.size(); }
  bool has_rows() const { return !t_s.empty(); }
  int index_of(std::string_view name) const;
  const std::vector<float>* column(std::string_view name) const;
  // The last row at or before `t` (the first row before the start).
  std::size_t row_at(double t) const;
  double first_time() const { return t_s.empty() ? 0 : t_s.front(); }
  double last_time() const { return t_s.empty() ? 0 : t_s.back(); }
  // What the store holds in memory, bytes (capacities included).
  std::size_t bytes() const;
};

// The columns a replay draws: the wrench (raw and the controller's), τ_ext, the deflection, the
// flange and the reference (for p − r), the joints measured and commanded, brush, e-stop, fault.
const std::vector<std::string>& replay_columns();

struct RecordingLoadOptions {
  std::vector<std::string> columns = replay_columns();  // besides t_s, which is always kept
  // Fraction done in [0, 1], after every MiB (a few times a second when read in parts); false cancels.
  std::function<bool(double fraction)> progress;
  // A file this long or longer is read in parts, one thread each (at most 4, no more than the
  // machine has cores): parsing is what costs, and the parts' lines are independent.
  std::size_t parallel_min_bytes = std::size_t{64} << 20;
  unsigned threads = 0;  // 0: the machine's cores, at most 4
};

// Reads `csv_path` streamed (core/record/csv_reader) into a Recording; the same rows, messages
// and line numbers whether it is read whole or in parts. Refused (no rows, an
// error): no header, no t_s column. Stopped at a line (rows before kept, an error naming the line
// and column): a malformed line, a time that is not a number or goes back.
Recording load_recording(const std::string& csv_path, const RecordingLoadOptions& options = {});

}  // namespace capek
