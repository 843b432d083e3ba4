#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "record/sample.hpp"

namespace capek {

// Writes Samples as the CSV of shared/docs/sample-format.md, on the recorder's thread.
// Rows are formatted into a fixed row buffer and appended to a block buffer whose capacity
// the caller chooses; the block goes to fwrite only as whole lines, so a recording cut off
// by a crash is valid CSV up to its last complete line. No allocation per row, no
// exceptions: the first I/O error is latched, reported by error(), and every later call
// returns false.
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

  // The header of sample-format.md: the base columns, then the controller columns.
  static std::vector<std::string> header(bool controller_columns);

  // Appends one row (the header goes first, on construction). The controller columns are
  // written from the Sample's fields whenever the writer has them, whatever has_controller
  // says, so every row has the header's field count.
  bool write(const Sample& s);
  // Hands the buffered lines to the stream and fflush()es it.
  bool flush();
  // Flushes and, for a file this writer opened, fcloses it. Idempotent.
  bool close();

  bool ok() const { return error_.empty(); }
  std::string error() const { return error_; }
  bool controller_columns() const { return controller_columns_; }
  std::uint64_t rows_written() const { return rows_written_; }  // accepted by write()
  std::uint64_t rows_flushed() const { return rows_flushed_; }  // of those, handed to fwrite successfully

 private:
  // Generous upper bound of one row: 63 fields of at most 24 characters, a separator each.
  static constexpr std::size_t kMaxRowBytes = 2048;

  void init(std::size_t buffer_bytes);
  bool drain();  // fwrite the block buffer; it holds whole lines only
  bool append_line(const char* begin, const char* end);
  void fail(const char* what, int errnum);

  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  bool closed_ = false;
  bool controller_columns_ = false;
  std::string path_;  // for messages; empty for a caller's stream
  std::string buffer_;
  std::size_t capacity_ = 0;
  std::uint64_t rows_written_ = 0;
  std::uint64_t rows_flushed_ = 0;
  std::uint64_t rows_in_buffer_ = 0;
  std::string error_;
  std::array<char, kMaxRowBytes> row_{};
};

}  // namespace capek
