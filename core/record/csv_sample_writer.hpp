#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "record/sample.hpp"
#include "util/phrase.hpp"

namespace capek {

// Writes Samples as the CSV of shared/docs/sample-format.md, on the recorder's thread.
// Rows are formatted into a fixed row buffer and appended to a block buffer whose capacity
// the caller chooses; the block goes to fwrite only as whole lines, so a recording cut off
// by a crash is valid CSV up to its last complete line. No allocation per row, no
// exceptions: the first I/O error is latched, reported by error(), and every later call
// returns false.
//
// The contact column: a record from the simulated cell carries the physics' brush–shoe normal
// force (Sample::contact_n), which no real robot knows. The first sample decides: when its
// contact_n is a number, the header gets a `contact_n` column after the others (the controller
// columns where there are any) and every row fills it; when it is NaN the file has no such column
// and is byte for byte what it was before contact truth existed. So the header waits for the
// first row: flush() before it writes nothing, and close() without any row writes the header
// without the column (a record of no samples knows no contact).
class CsvSampleWriter {
 public:
  static constexpr std::size_t kDefaultBufferBytes = std::size_t{1} << 16;

  // Writes to a stream the caller owns (and closes). Its buffering is left as it is.
  CsvSampleWriter(std::FILE* file, bool controller_columns, std::size_t buffer_bytes = kDefaultBufferBytes);
  // Creates (truncates) `path` with fopen "wb"; a failure to open is reported by error().
  CsvSampleWriter(const std::string& path, bool controller_columns, std::size_t buffer_bytes = kDefaultBufferBytes);
  ~CsvSampleWriter();  // close(), ignoring the result: call close() to know it

  CsvSampleWriter(const CsvSampleWriter&) = delete;
  CsvSampleWriter& operator=(const CsvSampleWriter&) = delete;

  // The header of sample-format.md: the base columns, then the controller columns, then contact_n.
  static std::vector<std::string> header(bool controller_columns, bool contact_column = false);

  // Appends one row (the header goes first, with the first row). The controller columns are
  // written from the Sample's fields whenever the writer has them, whatever has_controller
  // says, so every row has the header's field count; so is contact_n, NaN or not.
  bool write(const Sample& s);
  // Hands the buffered lines to the stream and fflush()es it.
  bool flush();
  // Flushes and, for a file this writer opened, fcloses it. Idempotent.
  bool close();

  bool ok() const { return error_.empty(); }
  // The first I/O error, the system's text verbatim inside it (to_string() for the English).
  const Phrase& error() const { return error_; }
  bool controller_columns() const { return controller_columns_; }
  bool contact_column() const { return contact_column_; }       // decided by the first row
  std::uint64_t rows_written() const { return rows_written_; }  // accepted by write()
  std::uint64_t rows_flushed() const { return rows_flushed_; }  // of those, handed to fwrite successfully

 private:
  // Generous upper bound of one row: 64 fields of at most 24 characters, a separator each.
  static constexpr std::size_t kMaxRowBytes = 2048;

  void init(std::size_t buffer_bytes);
  bool write_header(bool contact_column);
  bool drain();  // fwrite the block buffer; it holds whole lines only
  bool append_line(const char* begin, const char* end);
  void fail(const Phrase& what, int errnum);

  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  bool closed_ = false;
  bool controller_columns_ = false;
  bool header_pending_ = true;
  bool contact_column_ = false;
  std::string path_;  // for messages; empty for a caller's stream
  std::string buffer_;
  std::size_t capacity_ = 0;
  std::uint64_t rows_written_ = 0;
  std::uint64_t rows_flushed_ = 0;
  std::uint64_t rows_in_buffer_ = 0;
  Phrase error_;
  std::array<char, kMaxRowBytes> row_{};
};

}  // namespace capek
