#pragma once
#include <cstddef>
#include <string>

namespace capek {

// Copies the header and the rows with t0 ≤ t_s ≤ t1 of the sample record `source` to `target`,
// the lines as they are in the source (no number is reformatted), so a cut reads exactly as the
// rows it came from. Streamed; stops at the first row after t1 (a record's time never goes
// back). False with `error` when the source has no t_s column or a file cannot be read or written.
bool copy_csv_time_range(const std::string& source, const std::string& target, double t0, double t1,
                         std::size_t* rows_copied, std::string* error);

}  // namespace capek
