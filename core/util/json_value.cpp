#include "util/json_value.hpp"

#include <charconv>
#include <cstdlib>

// GCC 12 reports a false -Wmaybe-uninitialized inside std::variant<std::string, …> when an
// optional<JsonValue> is returned (GCC bug 105593-like); the code initialises every member.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace capek {
namespace {

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  std::optional<JsonValue> document(std::string* error) {
    auto v = value(0);
    skip();
    if (v && pos_ != t_.size()) fail("trailing characters");
    if (!error_.empty()) {
      if (error) *error = error_ + " at offset " + std::to_string(pos_);
      return std::nullopt;
    }
    return v;
  }

 private:
  void fail(const char* what) {
    if (error_.empty()) error_ = what;
  }
  void skip() {
    while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < t_.size() && t_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool literal(std::string_view w) {
    if (t_.substr(pos_, w.size()) == w) {
      pos_ += w.size();
      return true;
    }
    return false;
  }

  std::optional<JsonValue> value(int depth) {
    if (depth > 200) {
      fail("nesting too deep");
      return std::nullopt;
    }
    skip();
    if (pos_ >= t_.size()) {
      fail("unexpected end");
      return std::nullopt;
    }
    const char c = t_[pos_];
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') {
      auto s = string();
      if (!s) return std::nullopt;
      return JsonValue(std::move(*s));
    }
    if (literal("true")) return JsonValue(true);
    if (literal("false")) return JsonValue(false);
    if (literal("null")) return JsonValue();
    return number();
  }

  std::optional<JsonValue> number() {
    const char* begin = t_.data() + pos_;
    double d = 0;
    const auto res = std::from_chars(begin, t_.data() + t_.size(), d);
    if (res.ec != std::errc() || res.ptr == begin) {
      fail("expected a value");
      return std::nullopt;
    }
    pos_ += static_cast<std::size_t>(res.ptr - begin);
    return JsonValue(d);
  }

  std::optional<std::string> string() {
    ++pos_;  // opening quote
    std::string s;
    while (pos_ < t_.size()) {
      const char c = t_[pos_++];
      if (c == '"') return s;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (pos_ >= t_.size()) break;
      const char e = t_[pos_++];
      switch (e) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': {
          if (pos_ + 4 > t_.size()) break;
          unsigned code = 0;
          std::from_chars(t_.data() + pos_, t_.data() + pos_ + 4, code, 16);
          pos_ += 4;
          if (code < 0x80) {
            s += static_cast<char>(code);
          } else if (code < 0x800) {
            s += static_cast<char>(0xC0 | (code >> 6));
            s += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            s += static_cast<char>(0xE0 | (code >> 12));
            s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default: s += e;
      }
    }
    fail("unterminated string");
    return std::nullopt;
  }

  std::optional<JsonValue> array(int depth) {
    ++pos_;
    JsonValue::Array a;
    if (eat(']')) return JsonValue(std::move(a));
    do {
      auto v = value(depth + 1);
      if (!v) return std::nullopt;
      a.push_back(std::move(*v));
    } while (eat(','));
    if (!eat(']')) {
      fail("expected ',' or ']'");
      return std::nullopt;
    }
    return JsonValue(std::move(a));
  }

  std::optional<JsonValue> object(int depth) {
    ++pos_;
    JsonValue::Object o;
    if (eat('}')) return JsonValue(std::move(o));
    do {
      skip();
      if (pos_ >= t_.size() || t_[pos_] != '"') {
        fail("expected a key");
        return std::nullopt;
      }
      auto k = string();
      if (!k) return std::nullopt;
      if (!eat(':')) {
        fail("expected ':'");
        return std::nullopt;
      }
      auto v = value(depth + 1);
      if (!v) return std::nullopt;
      o.insert_or_assign(std::move(*k), std::move(*v));
    } while (eat(','));
    if (!eat('}')) {
      fail("expected ',' or '}'");
      return std::nullopt;
    }
    return JsonValue(std::move(o));
  }

  std::string_view t_;
  std::size_t pos_ = 0;
  std::string error_;
};

const JsonValue& null_value() {
  static const JsonValue v;
  return v;
}

}  // namespace

std::optional<JsonValue> JsonValue::parse(std::string_view text, std::string* error) {
  return Parser(text).document(error);
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (!is_object()) return nullptr;
  const auto& o = as_object();
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &it->second;
}

const JsonValue& JsonValue::operator[](std::string_view key) const {
  const JsonValue* v = find(key);
  return v ? *v : null_value();
}

const JsonValue& JsonValue::operator[](std::size_t i) const {
  if (!is_array() || i >= as_array().size()) return null_value();
  return as_array()[i];
}

std::size_t JsonValue::size() const {
  if (is_array()) return as_array().size();
  if (is_object()) return as_object().size();
  return 0;
}

}  // namespace capek
