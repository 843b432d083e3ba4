#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "record/csv_reader.hpp"
#include "record/recording.hpp"

namespace capek {

// load_recording's reader for long files: `parts` byte ranges at line starts, their lines counted
// first (memchr, a fraction of the parsing) so that each part's rows go straight to their place in
// the store, then parsed one thread each. The rows, messages and line numbers are the whole-file
// reader's: the lines renumbered, and what only the whole file shows (a time going back across a
// join, blank lines before a later part's rows) checked at the joins. `r.file_columns` is set.
void load_recording_in_parts(Recording& r, const std::string& path, const CsvReadOptions& read, unsigned parts,
                             std::size_t size, const std::function<bool(double)>& progress);

}  // namespace capek
