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

// Applies one `key=value` override (a list as comma-separated values). On error returns the reason
// ("step_rad: must be within [0.001, 0.1], got 3") and leaves `params` unchanged.
std::optional<std::string> apply_param_override(Params& params, const std::vector<ParamSpec>& spec,
                                                std::string_view assignment);

}  // namespace capek
