#include "util/json.hpp"

#include <algorithm>

namespace capek {
namespace {

using Json = nlohmann::ordered_json;

// Where a document stops being JSON, and why. The library's parse_error carries the byte but its
// number overflow ("1e400") does not; a SAX parser is told the position of both.
class ErrorAt final : public nlohmann::json_sax<Json> {
 public:
  std::size_t chars_read = 0;  // up to and including the offending character
  std::string what;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&, const Json::exception& e) override {
    chars_read = position;
    what = e.what();
    return false;
  }
};

// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error …" → "syntax error …":
// the position is said once, in the project's FILE:LINE:COLUMN form.
std::string reason(std::string what) {
  if (what.rfind("[json.exception.", 0) == 0)
    if (const auto end = what.find("] "); end != std::string::npos) what.erase(0, end + 2);
  if (what.rfind("parse error", 0) == 0)
    if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
  return what;
}

}  // namespace

std::string json_text(const nlohmann::ordered_json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// The position is where the parser stopped: the character it could not take, past the end for a
// document cut short ("[1, 2" → column 6), the last character of a number too large for a double.
std::optional<nlohmann::ordered_json> parse_json(std::string_view text, const std::string& source, std::string* error) {
  Json doc = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_discarded()) return doc;
  if (error) {
    ErrorAt at;
    Json::sax_parse(text, &at);
    const std::size_t offset = std::min(at.chars_read > 0 ? at.chars_read - 1 : 0, text.size());
    const std::string_view before = text.substr(0, offset);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
    *error = source + ":" + std::to_string(line) + ":" + std::to_string(offset - line_start + 1) +
             ": not JSON: " + reason(at.what);
  }
  return std::nullopt;
}

}  // namespace capek
