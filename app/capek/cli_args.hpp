#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace capek::cli {

// A bad command line: main prints "capek: <what>" on one line and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Strict number parsing: the whole token must be a finite decimal number.
std::optional<double> parse_number(std::string_view token);
std::optional<long long> parse_integer(std::string_view token);

// The arguments after the subcommand, consumed option by option.
class Args {
 public:
  Args(std::string command, std::vector<std::string> args) : command_(std::move(command)), args_(std::move(args)) {}

  bool flag(std::string_view name);                         // --name present (removed)
  std::optional<std::string> value(std::string_view name);  // --name VALUE
  // --name followed by exactly n numbers (or one comma-separated token of n numbers).
  std::optional<std::vector<double>> numbers(std::string_view name, std::size_t n);
  std::optional<long long> integer(std::string_view name, long long min, long long max);
  std::optional<std::string> positional();  // the first argument, when it is not an option
  void finish() const;                      // anything left over is an error naming it

  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string command_;
  std::vector<std::string> args_;
};

}  // namespace capek::cli
