#pragma once
#include <optional>
#include <string>

#include "record/meta_json.hpp"

namespace capek {

// Reads a meta.json (as meta_json() writes it) back for showing: the members RunMeta knows, a
// member of the wrong type left at its default and named in `warning`; the rest in `extra`.
// Nothing when the file cannot be read or is not a JSON object; `error` then says why, as
// "FILE:LINE:COLUMN: …" for a syntax error.
std::optional<RunMeta> read_run_meta(const std::string& path, std::string* error, std::string* warning = nullptr);

}  // namespace capek
