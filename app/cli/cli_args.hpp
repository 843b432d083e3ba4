#pragma once
// The command-line parsing of capek and capek-sim: options read by name, in any order, and
// errors as one line naming the argument (the program prints it and exits with 2).
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace capek::cli {

// A bad command line: the program prints "<program>: <what>" on one line and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Strict number parsing: the whole token must be a finite decimal number.
std::optional<double> parse_number(std::string_view token);
std::optional<long long> parse_integer(std::string_view token);
// "a,b,,c" → {"a", "b", "", "c"}; one part when there is no separator.
std::vector<std::string> split(const std::string& s, char separator);

// The arguments (after the subcommand, if any), consumed option by option. A token that looks
// like an option ("--name", "-h"; not "-", "-5" or "-0.3,1") is never taken as a value: an option
// followed by one is missing its value. Consumed tokens stay in place, so what follows an option
// is what followed it on the command line, whatever order the options are read in.
class Args {
 public:
  // prefix: what every error begins with ("experiment" gives "experiment: --out: …"; "" none).
  // help: where an unknown option's error points ("capek --help").
  Args(std::string prefix, std::vector<std::string> args, std::string help = {});

  static bool is_option(std::string_view token);

  bool flag(std::string_view name);                         // --name present
  std::optional<std::string> value(std::string_view name);  // --name VALUE
  // --name followed by exactly n numbers (or one comma-separated token of n numbers).
  std::optional<std::vector<double>> numbers(std::string_view name, std::size_t n);
  std::optional<long long> integer(std::string_view name, long long min, long long max);
  std::optional<double> number(std::string_view name, double min, double max);
  // --name one of the words (its index): "--tool: expected none, flange or brush, got 'x'" else.
  std::optional<std::size_t> choice(std::string_view name, const std::vector<std::string_view>& words);
  std::optional<std::string> positional();  // the first argument left, when it is not an option
  // Anything left over is an error naming it: an unknown option, a known one given twice, or a
  // stray argument.
  void finish() const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  // The first unconsumed token equal to name, or args_.size().
  std::size_t find(std::string_view name);
  // The option at i takes the token after it as its value: refused when there is none, or when
  // it is consumed already or an option.
  const std::string& next_value(std::size_t i, std::string_view name) const;

  std::string prefix_, help_;
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::vector<std::string> asked_;  // every name read: one left over was given more than once
};

}  // namespace capek::cli
