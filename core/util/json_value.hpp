#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace capek {

// A parsed JSON document, for reading back what the programs write (summaries, meta.json,
// the CLI's answers in tests). Not for the control cycle.
class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::map<std::string, JsonValue, std::less<>>;

  JsonValue() = default;
  explicit JsonValue(bool b) : v_(b) {}
  explicit JsonValue(double d) : v_(d) {}
  explicit JsonValue(std::string s) : v_(std::move(s)) {}
  explicit JsonValue(Array a) : v_(std::move(a)) {}
  explicit JsonValue(Object o) : v_(std::move(o)) {}

  // Parses a whole document; on failure returns nothing and sets `error` (with the offset).
  static std::optional<JsonValue> parse(std::string_view text, std::string* error = nullptr);

  bool is_null() const { return std::holds_alternative<std::monostate>(v_); }
  bool is_bool() const { return std::holds_alternative<bool>(v_); }
  bool is_number() const { return std::holds_alternative<double>(v_); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_array() const { return std::holds_alternative<Array>(v_); }
  bool is_object() const { return std::holds_alternative<Object>(v_); }

  bool as_bool() const { return std::get<bool>(v_); }
  double as_number() const { return std::get<double>(v_); }
  const std::string& as_string() const { return std::get<std::string>(v_); }
  const Array& as_array() const { return std::get<Array>(v_); }
  const Object& as_object() const { return std::get<Object>(v_); }

  // Object member or nullptr (also when this is not an object).
  const JsonValue* find(std::string_view key) const;
  const JsonValue& operator[](std::string_view key) const;  // null value when absent
  const JsonValue& operator[](std::size_t i) const;         // null value when out of range
  std::size_t size() const;

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

}  // namespace capek
