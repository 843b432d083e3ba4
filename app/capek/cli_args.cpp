#include "cli_args.hpp"

#include "commands.hpp"

#include <charconv>
#include <cmath>

namespace capek::cli {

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

RunMeta run_meta(const std::string& program, const std::vector<std::string>& command_line, std::uint64_t seed,
                 double period_s, const std::string& robot, const std::string& tool) {
  RunMeta meta;
  meta.program_name = program;
  meta.program_version = CAPEK_VERSION;
  meta.command_line = command_line;
  meta.start_time_utc = iso8601_utc(std::chrono::system_clock::now());
  meta.random_seed = seed;
  meta.period_s = period_s;
  meta.robot = robot;
  meta.tool = tool;
  return meta;
}

void Args::fail(const std::string& what) const {
  throw UsageError(command_ + ": " + what);
}

bool Args::flag(std::string_view name) {
  for (auto it = args_.begin(); it != args_.end(); ++it) {
    if (*it == name) {
      args_.erase(it);
      return true;
    }
  }
  return false;
}

std::optional<std::string> Args::value(std::string_view name) {
  for (auto it = args_.begin(); it != args_.end(); ++it) {
    if (*it == name) {
      if (it + 1 == args_.end()) fail(std::string(name) + ": missing value");
      std::string v = *(it + 1);
      args_.erase(it, it + 2);
      return v;
    }
  }
  return std::nullopt;
}

std::optional<std::vector<double>> Args::numbers(std::string_view name, std::size_t n) {
  for (auto it = args_.begin(); it != args_.end(); ++it) {
    if (*it != name) continue;
    std::vector<std::string> tokens;
    auto end = it + 1;
    if (end != args_.end() && end->find(',') != std::string::npos) {
      // One comma-separated token: q1,q2,...
      std::string s = *end;
      std::size_t start = 0;
      while (true) {
        const auto comma = s.find(',', start);
        tokens.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      ++end;
    } else {
      while (end != args_.end() && tokens.size() < n && parse_number(*end)) tokens.push_back(*end++);
    }
    if (tokens.size() != n)
      fail(std::string(name) + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(tokens.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = parse_number(tokens[i]);
      if (!v)
        fail(std::string(name) + ": '" + tokens[i] + "' is not a finite number (value " + std::to_string(i + 1) + ")");
      out.push_back(*v);
    }
    args_.erase(it, end);
    return out;
  }
  return std::nullopt;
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

std::optional<std::string> Args::positional() {
  if (args_.empty() || args_.front().rfind("--", 0) == 0) return std::nullopt;
  std::string v = args_.front();
  args_.erase(args_.begin());
  return v;
}

void Args::finish() const {
  if (!args_.empty()) fail("unexpected argument '" + args_.front() + "'");
}

}  // namespace capek::cli
