#pragma once
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace capek {

// JSON in Capek is nlohmann::ordered_json (the nlohmann-json library): an object keeps its members in
// the order they were added, so meta.json, summary.json and the CLI's answers read in the order
// their writers chose (program before settings, a pose's rise time before its settling time) and a
// parsed document keeps the file's order. Not for the control cycle.
//
// Numbers as dump() writes them: an integer as an integer (a seed of 2^64 − 1 exactly), a double in
// the shortest form that reads back as the same double (0.1 + 0.2 → 0.30000000000000004, 172.38 →
// 172.38), with ".0" when it is whole (25.0). A NaN or an infinite double, which JSON lacks, is
// written as null — as the writer before it did: a metric that could not be measured (the mean of
// no samples, a time constant never reached) reads as null, "no value", never as a number.

// The document on one line, as the files and the CLI write it. Bytes that are not UTF-8 in a string
// (an odd path, an argument) become U+FFFD instead of making dump() throw.
std::string json_text(const nlohmann::ordered_json& j);

// Parses a whole document. On failure nothing, and `error` (if given) names the source and the
// position as "SOURCE:LINE:COLUMN: not JSON: what" (LINE and COLUMN from 1); never throws.
std::optional<nlohmann::ordered_json> parse_json(std::string_view text, const std::string& source,
                                                 std::string* error = nullptr);

// v with `decimals` decimals, for JSON that reads cleanly (a benchmark's 1234.5 ns, not
// 1234.4871): dividing by the power of ten (rather than multiplying by 0.1) gives the double
// nearest the decimal, which dump() prints as such.
inline double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

// A JSON array of the numbers in `r` (an Eigen vector, a std::array, a std::vector), as doubles.
// An index loop: no reliance on Eigen's iterators.
template <class Range>
nlohmann::ordered_json json_numbers(const Range& r) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (decltype(r.size()) i = 0; i < r.size(); ++i) a.push_back(static_cast<double>(r[i]));
  return a;
}

}  // namespace capek
