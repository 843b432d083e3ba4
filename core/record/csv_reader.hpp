#pragma once
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace capek {

// A numeric CSV as the recorder writes it (shared/docs/sample-format.md), column-major.
struct CsvTable {
  std::vector<std::string> names;            // the header (or the columns asked for), in file order
  std::vector<std::vector<double>> columns;  // columns[i] belongs to names[i]; each rows() long
  std::size_t row_count = 0;

  // "SOURCE:LINE:COLUMN: what" (1-based, column in characters) on malformed input, else
  // empty. The rows before the offending line are kept, so a damaged file still shows.
  std::string error;
  // The last line had no newline and was cut short (fewer fields, or a last field that is
  // not a number yet): what a crash mid-write leaves. It is dropped and `warning` says where;
  // this alone is not an error.
  bool truncated_last_line = false;
  std::string warning;

  bool ok() const { return error.empty(); }
  std::size_t rows() const { return row_count; }
  // Index in names/columns, or -1.
  int index_of(std::string_view name) const;
  // The column called `name`, or nullptr.
  const std::vector<double>* column(std::string_view name) const;
};

struct CsvReadOptions {
  // Keep only these columns (names absent from the file are skipped); empty keeps all. Every
  // field is still checked. A recording of hours is gigabytes as doubles, a few columns not.
  std::vector<std::string> only_columns;
};

// Reads a whole file, streamed through a 1 MiB buffer. Fields are numbers as std::from_chars
// reads them ('.' decimal point whatever the locale; nan and inf as to_chars writes them),
// spaces around them allowed, no quoting, "\n" or "\r\n" line ends, the final newline
// optional, blank lines at the end ignored. Empty fields and blank lines inside are errors:
// nothing the recorder writes has them.
CsvTable read_csv_file(const std::string& path, const CsvReadOptions& options = {});
// The same for text in memory; `source` names it in messages.
CsvTable read_csv_text(std::string_view text, std::string_view source = "<text>", const CsvReadOptions& options = {});

// For a reader that keeps its own store (the replay's compact columns): the same parser and the
// same checks as read_csv_file, each good row handed over instead of kept as doubles.
class CsvRowSink {
 public:
  virtual ~CsvRowSink() = default;
  // The kept columns, in file order. False refuses the file; `why` says why (the header's line 1).
  virtual bool header(const std::vector<std::string>& names, std::string* why) = 0;
  // About how many rows will follow, from the file's size and the first row's length.
  virtual void reserve(std::size_t /*rows*/) {}
  // One good row, the kept columns' values. False stops here: the row is not kept, `why` says
  // why and `*bad_column` (an index into the kept columns) where, for the line:column message.
  virtual bool row(std::span<const double> values, std::string* why, std::size_t* bad_column) = 0;
};

struct CsvStreamResult {
  std::string error, warning;  // as CsvTable's
  bool truncated_last_line = false;
  std::size_t rows = 0;  // handed to the sink and accepted
  // Where the error (or else the warning) is, as numbers, for a reader of parts that renumbers
  // the lines; line 0: none. `what`: the message without "SOURCE:LINE:COLUMN: ".
  struct At {
    std::size_t line = 0, column = 0;
    std::string what;
  } at;
  std::size_t lines = 0;                // lines seen, the header included
  std::size_t trailing_blank_line = 0;  // the first of the blank lines at the end, 0 if none
  bool ok() const { return error.empty(); }
};

// Called after each buffer of the file with the bytes read so far and the file's size (0 if
// unknown); false cancels (the result's error says so).
using CsvProgress = std::function<bool(std::size_t done, std::size_t total)>;

CsvStreamResult stream_csv_file(const std::string& path, const CsvReadOptions& options, CsvRowSink& sink,
                                const CsvProgress& progress = {});
// One part of the file, for reading parts in parallel: the header (the file's first line), then
// the lines in bytes [begin, end) — `begin` at a line's start, `end` after a '\n' or at the file's
// end. Line numbers count the header as line 1 and the part's first line as line 2.
CsvStreamResult stream_csv_part(const std::string& path, const CsvReadOptions& options, CsvRowSink& sink,
                                std::size_t begin, std::size_t end, const CsvProgress& progress = {});

}  // namespace capek
