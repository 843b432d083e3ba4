#include "experiments/parameters.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "config/yaml_reader.hpp"
#include "util/number_text.hpp"

namespace capek {

class ParamsBuilder {
 public:
  using Value = Params::Value;
  static void set(Params& p, const std::string& key, Value v) {
    if (!p.values_.count(key)) p.order_.push_back(key);
    p.values_[key] = std::move(v);
  }
  static const Params::Value* find(const Params& p, const std::string& key) {
    const auto it = p.values_.find(key);
    return it == p.values_.end() ? nullptr : &it->second;
  }
};

namespace {

std::optional<double> strict_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Appends piece by piece: GCC 12's -Wrestrict misfires on `"literal" + std::string` here.
std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out.append(separator);
    out.append(item);
  }
  return out;
}

std::string choices_text(const ParamSpec& s) {
  return joined(s.choices, ", ");
}

std::string keys_text(const std::vector<ParamSpec>& spec) {
  std::vector<std::string> keys;
  for (const auto& k : spec) keys.push_back(k.key);
  return joined(keys, ", ");
}

// The one check of a value, from its tokens (a scalar is one token). Code None on success.
ParamProblem parse_value(const ParamSpec& spec, const std::vector<std::string>& tokens, bool is_list,
                         ParamsBuilder::Value& out) {
  using C = ParamProblem::Code;
  out = {};
  out.kind = spec.kind;
  ParamProblem problem;
  problem.key = spec.key;
  auto fail = [&problem](C code, std::string got = {}) {
    problem.code = code;
    problem.got = std::move(got);
    return problem;
  };
  const bool wants_list = spec.kind == ParamSpec::Kind::Numbers || spec.kind == ParamSpec::Kind::Texts;
  if (!wants_list && is_list) return fail(C::OneValue);
  if (tokens.empty()) return fail(C::NoValue);
  if (wants_list && tokens.size() % spec.multiple != 0) {
    problem.multiple = spec.multiple;
    problem.count = tokens.size();
    return fail(C::NotMultiple);
  }
  for (const auto& t : tokens) {
    if (spec.kind == ParamSpec::Kind::Number || spec.kind == ParamSpec::Kind::Numbers) {
      const auto v = strict_number(t);
      if (!v) return fail(C::NotNumber, t);
      if (*v < spec.min || *v > spec.max) {
        problem.min = spec.min;
        problem.max = spec.max;
        return fail(C::OutOfRange, t);
      }
      if (spec.kind == ParamSpec::Kind::Number)
        out.number = *v;
      else
        out.numbers.push_back(*v);
    } else {
      if (t.empty()) return fail(C::EmptyText);
      if (!spec.choices.empty()) {
        bool known = false;
        for (const auto& c : spec.choices) known = known || c == t;
        problem.allowed = choices_text(spec);
        if (!known) return fail(C::NotAChoice, t);
      }
      if (spec.kind == ParamSpec::Kind::Text)
        out.text = t;
      else
        out.texts.push_back(t);
    }
  }
  return {};
}

const ParamSpec* find_spec(const std::vector<ParamSpec>& spec, const std::string& key) {
  for (const auto& s : spec)
    if (s.key == key) return &s;
  return nullptr;
}

const ParamsBuilder::Value& get(const Params& p, const std::string& key, ParamSpec::Kind kind) {
  const auto* v = ParamsBuilder::find(p, key);
  // A procedure asking for a key its spec lacks is a programming error, not an input error.
  if (!v || v->kind != kind) throw std::logic_error("experiment parameter '" + key + "' is not in the spec");
  return *v;
}

}  // namespace

std::string range_text(double min, double max) {
  std::string out("[");
  out.append(number_text(min)).append(", ").append(number_text(max)).append("]");
  return out;
}

std::string problem_text(const ParamProblem& p) {
  using C = ParamProblem::Code;
  switch (p.code) {
    case C::None: return {};
    case C::NotKeyValue: return "expected key=value, got '" + p.got + "'";
    case C::UnknownKey: return "unknown parameter (expected one of: " + p.allowed + ")";
    case C::OneValue: return "expected one value, not a list";
    case C::NoValue: return "expected at least one value";
    case C::NotMultiple:
      return "expected a multiple of " + std::to_string(p.multiple) + " values, got " + std::to_string(p.count);
    case C::NotNumber: return "expected a finite number, got '" + p.got + "'";
    case C::OutOfRange: return "must be within " + range_text(p.min, p.max) + ", got " + p.got;
    case C::EmptyText: return "expected a non-empty text";
    case C::NotAChoice: return "expected one of " + p.allowed + ", got '" + p.got + "'";
    case C::File: return p.got;
  }
  return {};
}

std::string to_string(const ParamProblem& p) {
  const std::string text = problem_text(p);
  if (p.key.empty() || p.code == ParamProblem::Code::None) return text;
  return p.key + ": " + text;
}

std::string param_unit(const std::string& key) {
  auto ends = [&key](const char* suffix) {
    const std::string t(suffix);
    return key.size() > t.size() && key.compare(key.size() - t.size(), t.size(), t) == 0;
  };
  if (ends("_n_per_m")) return "N/m";
  if (ends("_rad")) return "rad";
  if (ends("_s")) return "s";
  if (ends("_n")) return "N";
  if (ends("_m")) return "m";
  return {};
}

double Params::number(const std::string& key) const {
  return get(*this, key, ParamSpec::Kind::Number).number;
}
const std::string& Params::text(const std::string& key) const {
  return get(*this, key, ParamSpec::Kind::Text).text;
}
const std::vector<double>& Params::numbers(const std::string& key) const {
  return get(*this, key, ParamSpec::Kind::Numbers).numbers;
}
const std::vector<std::string>& Params::texts(const std::string& key) const {
  return get(*this, key, ParamSpec::Kind::Texts).texts;
}

std::vector<RunMeta::Parameter> Params::for_meta() const {
  std::vector<RunMeta::Parameter> out;
  for (const auto& key : order_) {
    const Value& v = values_.at(key);
    switch (v.kind) {
      case ParamSpec::Kind::Number: out.push_back({key, v.number}); break;
      case ParamSpec::Kind::Text: out.push_back({key, v.text}); break;
      case ParamSpec::Kind::Numbers: {
        std::vector<std::string> items;
        for (double x : v.numbers) items.push_back(number_text(x));
        out.push_back({key, joined(items, ",")});
        break;
      }
      case ParamSpec::Kind::Texts: {
        out.push_back({key, joined(v.texts, ",")});
        break;
      }
    }
  }
  return out;
}

Loaded<Params> load_params_yaml(std::string_view text, const std::string& label, const std::string& procedure,
                                const std::vector<ParamSpec>& spec) {
  Loaded<Params> result;
  YamlReader r(label);
  const auto root = r.parse(text);
  if (!root) {
    result.errors = r.errors();
    return result;
  }
  if (!r.expect_map(*root, "", {procedure})) {
    result.errors = r.errors();
    return result;
  }
  const YAML::Node map = (*root)[procedure];
  Params params;
  if (!map.IsMap()) {
    r.error(map, procedure, "expected a map of parameters");
  } else {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const std::string path = YamlReader::join(procedure, key);
      const ParamSpec* s = find_spec(spec, key);
      if (!s) {
        ParamProblem unknown{ParamProblem::Code::UnknownKey, key, {}, keys_text(spec)};
        r.error(it->first, path, problem_text(unknown));
        continue;
      }
      std::vector<std::string> tokens;
      const YAML::Node node = it->second;
      if (node.IsScalar()) {
        tokens.push_back(node.Scalar());
      } else if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
          if (!node[i].IsScalar()) {
            r.error(node[i], YamlReader::index(path, i), "expected a value");
            continue;
          }
          tokens.push_back(node[i].Scalar());
        }
      } else {
        r.error(node, path, "expected a value or a list of values");
        continue;
      }
      ParamsBuilder::Value v;
      const ParamProblem problem = parse_value(*s, tokens, node.IsSequence(), v);
      if (problem.code != ParamProblem::Code::None)
        r.error(node, path, problem_text(problem));
      else
        ParamsBuilder::set(params, key, std::move(v));
    }
    for (const auto& s : spec)
      if (!map[s.key]) r.error(map, YamlReader::join(procedure, s.key), "missing parameter");
  }
  if (r.failed()) {
    result.errors = r.errors();
    return result;
  }
  // Spec order, whatever the file's, so meta.json lists them the same way every time.
  Params ordered;
  for (const auto& s : spec) ParamsBuilder::set(ordered, s.key, *ParamsBuilder::find(params, s.key));
  result.value = std::move(ordered);
  return result;
}

std::optional<std::string> apply_param_override(Params& params, const std::vector<ParamSpec>& spec,
                                                std::string_view assignment) {
  if (const auto problem = param_override_problem(params, spec, assignment)) return to_string(*problem);
  return std::nullopt;
}

std::optional<ParamProblem> param_override_problem(Params& params, const std::vector<ParamSpec>& spec,
                                                   std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return ParamProblem{ParamProblem::Code::NotKeyValue, {}, std::string(assignment)};
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  const ParamSpec* s = find_spec(spec, key);
  if (!s) return ParamProblem{ParamProblem::Code::UnknownKey, key, {}, keys_text(spec)};
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (true) {
    const auto comma = value.find(',', start);
    tokens.push_back(value.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  ParamsBuilder::Value v;
  const ParamProblem problem = parse_value(*s, tokens, tokens.size() > 1, v);
  if (problem.code != ParamProblem::Code::None) return problem;
  ParamsBuilder::set(params, key, std::move(v));
  return std::nullopt;
}

}  // namespace capek
