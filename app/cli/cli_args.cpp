#include "cli_args.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace capek::cli {
namespace {
// "86400" rather than std::to_string's "86400.000000".
std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

std::optional<double> parse_number(std::string_view t) {
  if (t.empty()) return std::nullopt;
  if (t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view t) {
  long long v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || res.ec != std::errc() || res.ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto at = s.find(separator, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

Args::Args(std::string prefix, std::vector<std::string> args, std::string help)
    : prefix_(std::move(prefix)), help_(std::move(help)), args_(std::move(args)), used_(args_.size(), false) {}

bool Args::is_option(std::string_view t) {
  return t.size() >= 2 && t[0] == '-' && (t[1] == '-' || std::isalpha(static_cast<unsigned char>(t[1])));
}

void Args::fail(const std::string& what) const {
  throw UsageError(prefix_.empty() ? what : prefix_ + ": " + what);
}

std::size_t Args::find(std::string_view name) {
  if (std::find(asked_.begin(), asked_.end(), name) == asked_.end()) asked_.emplace_back(name);
  for (std::size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) return i;
  return args_.size();
}

const std::string& Args::next_value(std::size_t i, std::string_view name) const {
  if (i + 1 >= args_.size()) fail(std::string(name) + ": missing value");
  const std::string& v = args_[i + 1];
  if (is_option(v)) fail(std::string(name) + ": missing value (the next argument, '" + v + "', is an option)");
  if (used_[i + 1]) fail(std::string(name) + ": missing value");  // taken already, as another option's value
  return v;
}

bool Args::flag(std::string_view name) {
  const std::size_t i = find(name);
  if (i == args_.size()) return false;
  used_[i] = true;
  return true;
}

std::optional<std::string> Args::value(std::string_view name) {
  const std::size_t i = find(name);
  if (i == args_.size()) return std::nullopt;
  std::string v = next_value(i, name);
  used_[i] = used_[i + 1] = true;
  return v;
}

std::optional<std::vector<double>> Args::numbers(std::string_view name, std::size_t n) {
  const std::size_t i = find(name);
  if (i == args_.size()) return std::nullopt;
  const std::string& first = next_value(i, name);
  std::vector<std::string> tokens;
  std::size_t end = i + 1;
  if (first.find(',') != std::string::npos) {
    tokens = split(first, ',');  // one comma-separated token: q1,q2,...
    ++end;
  } else {
    while (end < args_.size() && !used_[end] && tokens.size() < n && parse_number(args_[end]))
      tokens.push_back(args_[end++]);
  }
  if (tokens.size() != n)
    fail(std::string(name) + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(tokens.size()));
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k) {
    const auto v = parse_number(tokens[k]);
    if (!v) fail(std::string(name) + ": '" + tokens[k] + "' is not a finite number (value " + std::to_string(k + 1) + ")");
    out.push_back(*v);
  }
  std::fill(used_.begin() + static_cast<std::ptrdiff_t>(i), used_.begin() + static_cast<std::ptrdiff_t>(end), true);
  return out;
}

std::optional<long long> Args::integer(std::string_view name, long long min, long long max) {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto i = parse_integer(*v);
  if (!i || *i < min || *i > max)
    fail(std::string(name) + ": expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], got '" + *v + "'");
  return i;
}

std::optional<double> Args::number(std::string_view name, double min, double max) {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto x = parse_number(*v);
  if (!x || *x < min || *x > max)
    fail(std::string(name) + ": expected a number in [" + number_text(min) + ", " + number_text(max) + "], got '" +
         *v + "'");
  return x;
}

std::optional<std::size_t> Args::choice(std::string_view name, const std::vector<std::string_view>& words) {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto it = std::find(words.begin(), words.end(), *v);
  if (it != words.end()) return static_cast<std::size_t>(it - words.begin());
  std::string expected;
  for (std::size_t k = 0; k < words.size(); ++k)
    expected += (k == 0 ? "" : k + 1 == words.size() ? " or " : ", ") + std::string(words[k]);
  fail(std::string(name) + ": expected " + expected + ", got '" + *v + "'");
}

std::optional<std::string> Args::positional() {
  const auto it = std::find(used_.begin(), used_.end(), false);
  if (it == used_.end()) return std::nullopt;
  const auto i = static_cast<std::size_t>(it - used_.begin());
  if (is_option(args_[i])) return std::nullopt;
  used_[i] = true;
  return args_[i];
}

void Args::finish() const {
  const auto it = std::find(used_.begin(), used_.end(), false);
  if (it == used_.end()) return;
  const std::string& a = args_[static_cast<std::size_t>(it - used_.begin())];
  if (!is_option(a)) fail("unexpected argument '" + a + "'");
  if (std::find(asked_.begin(), asked_.end(), a) != asked_.end()) fail(a + ": given more than once");
  fail(a + ": unknown option" + (help_.empty() ? "" : " (see " + help_ + ")"));
}

}  // namespace capek::cli
