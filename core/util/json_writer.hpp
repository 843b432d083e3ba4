#pragma once
#include <string>
#include <string_view>

namespace capek {

// A minimal streaming JSON writer for the CLI's machine-readable output. Numbers are
// written in shortest round-trip form; NaN and Inf, which JSON lacks, become null.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  template <class Range>
  JsonWriter& numbers(const Range& r) {
    begin_array();
    for (auto x : r) value(static_cast<double>(x));
    return end_array();
  }
  const std::string& str() const { return out_; }

  static std::string quote(std::string_view s);
  static std::string number(double v);

 private:
  void separator();
  std::string out_;
  bool need_comma_ = false;
};

}  // namespace capek
