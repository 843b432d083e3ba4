#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "record/meta_json.hpp"

namespace capek {

// One parameter of a procedure: its kind and what values it accepts. The defaults are not here but in
// resources/experiments/NAME.yaml (the thesis's numbers), so the file stays their one source.
struct ParamSpec {
  enum class Kind { Number, Text, Numbers, Texts };
  std::string key;
  Kind kind = Kind::Number;
  double min = -1e300, max = 1e300;  // Number, Numbers: every value within
  std::vector<std::string> choices;  // Text, Texts: one of these (empty: any non-empty text)
  std::string help;
  std::size_t multiple = 1;  // Numbers, Texts: the count must be a multiple of this (7: joint vectors)
};

// A parameter's unit, from its key's suffix, the procedures' naming rule: "_rad" rad, "_s" s,
// "_n" N, "_m" m, "_n_per_m" N/m; empty for the others (counts, fractions, names).
std::string param_unit(const std::string& key);

// A procedure's parameter values, every key of its spec present and valid.
class Params {
 public:
  double number(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  const std::vector<double>& numbers(const std::string& key) const;
  const std::vector<std::string>& texts(const std::string& key) const;

  // For meta.json: the values in spec order, lists as "a,b,c".
  std::vector<RunMeta::Parameter> for_meta() const;

 private:
  friend class ParamsBuilder;
  struct Value {
    ParamSpec::Kind kind;
    double number = 0;
    std::string text;
    std::vector<double> numbers;
    std::vector<std::string> texts;
  };
  std::vector<std::string> order_;
  std::map<std::string, Value> values_;
};

// Reads `NAME: {key: value, …}` (the document's one top-level key is the procedure's name) and
// checks it whole against the spec: every key present, no other, each value of its kind and range.
// Errors carry file:line:column and the key path ("joint-step.step_rad").
Loaded<Params> load_params_yaml(std::string_view text, const std::string& label, const std::string& procedure,
                                const std::vector<ParamSpec>& spec);

// Why a value is not accepted, as data (issue 16): to_string() words it in English for the command
// line and the files' errors, the console in the operator's language. `key` is the parameter (empty
// for NotKeyValue and File), `got` the value as given (NotKeyValue: the whole assignment; File: the
// parameters file's error whole, "file:line:column: key.path: msg"), `allowed` the keys (UnknownKey)
// or choices (NotAChoice) joined with ", ", [min, max] the range (OutOfRange), `multiple` and
// `count` the list's (NotMultiple).
struct ParamProblem {
  enum class Code { None, NotKeyValue, UnknownKey, OneValue, NoValue, NotMultiple, NotNumber, OutOfRange,
                    EmptyText, NotAChoice, File };
  ParamProblem(Code c = Code::None, std::string k = {}, std::string g = {}, std::string a = {})
      : code(c), key(std::move(k)), got(std::move(g)), allowed(std::move(a)) {}
  Code code;
  std::string key, got, allowed;
  double min = 0, max = 0;
  std::size_t multiple = 0, count = 0;
};
// "step_rad: must be within [0, 0.1], got 0.2"; problem_text() without the key ("must be within …").
std::string to_string(const ParamProblem& p);
std::string problem_text(const ParamProblem& p);
// A range as the messages give it: "[0.001, 0.1]".
std::string range_text(double min, double max);

// Applies one `key=value` override (a list as comma-separated values). On error returns the reason
// ("step_rad: must be within [0.001, 0.1], got 3") and leaves `params` unchanged.
std::optional<std::string> apply_param_override(Params& params, const std::vector<ParamSpec>& spec,
                                                std::string_view assignment);
// The same, the reason as data.
std::optional<ParamProblem> param_override_problem(Params& params, const std::vector<ParamSpec>& spec,
                                                   std::string_view assignment);

}  // namespace capek
