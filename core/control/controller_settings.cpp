#include "control/controller_settings.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "config/yaml_reader.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

constexpr const char* kKeys[] = {"mode",
                                 "stiffness",
                                 "kp",
                                 "virtual_mass",
                                 "damping_ratio",
                                 "force_reference",
                                 "dead_band",
                                 "max_bandwidth_rad_s",
                                 "nullspace_gain",
                                 "lowpass_hz",
                                 "notch",
                                 "dls",
                                 "period_s",
                                 "contact_force_n",
                                 "environment_stiffness_n_per_m",
                                 "approach_speed_m_s",
                                 "contact_lever_m"};

// The same figures as number_text() writes them, so the English is unchanged (number_arg).
SettingsProblem range_problem(const char* key, int index, std::string name, double v, double lo, double hi) {
  return {key, index, lo, hi, v, std::move(name),
          Phrase(CAPEK_PHRASE("settings", "must lie in [%1, %2], got %3"), {number_arg(lo), number_arg(hi), number_arg(v)})};
}

// `first`: the index of v[0] in the key's list (the rotations are stiffness[3..5]); the text
// keeps validate()'s names, "stiffness (rotation)[1]".
template <std::size_t N>
void check_all(std::vector<SettingsProblem>& e, const char* key, const char* name, const std::array<double, N>& v,
               double lo, double hi, int first = 0) {
  for (std::size_t i = 0; i < N; ++i)
    if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi)
      e.push_back(range_problem(key, first + static_cast<int>(i), std::string(name) + "[" + std::to_string(i) + "]",
                                v[i], lo, hi));
}

void check(std::vector<SettingsProblem>& e, const char* name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) e.push_back(range_problem(name, -1, name, v, lo, hi));
}

}  // namespace

Phrase SettingsProblem::phrase() const {
  return Phrase(CAPEK_PHRASE("settings", "%1: %2"), {name, message});
}

Phrase listed(const std::vector<SettingsProblem>& problems) {
  std::vector<Phrase> parts;
  for (const SettingsProblem& p : problems) parts.push_back(p.phrase());
  return listed(parts);
}

const char* to_string(ComplianceMode m) {
  return m == ComplianceMode::Thesis ? "thesis" : "robust";
}

std::vector<std::string> ControllerSettings::validate() const {
  std::vector<std::string> e;
  for (const SettingsProblem& p : problems()) e.push_back(to_string(p.phrase()));
  return e;
}

std::vector<SettingsProblem> ControllerSettings::problems() const {
  std::vector<SettingsProblem> e;
  std::array<double, 3> kt{stiffness[0], stiffness[1], stiffness[2]}, kr{stiffness[3], stiffness[4], stiffness[5]};
  check_all(e, "stiffness", "stiffness (translation)", kt, 1, 1e6);
  check_all(e, "stiffness", "stiffness (rotation)", kr, 0.1, 1e5, 3);
  std::array<double, kJoints> kp_a;
  for (int i = 0; i < kJoints; ++i) kp_a[i] = kp[i];
  check_all(e, "kp", "kp", kp_a, 0, 1);
  check_all(e, "virtual_mass", "virtual_mass", virtual_mass, 1e-3, 1e3);
  check_all(e, "damping_ratio", "damping_ratio", damping_ratio, 0.1, 10);
  check_all(e, "force_reference", "force_reference", force_reference, -200, 200);
  check_all(e, "dead_band", "dead_band", dead_band, 0, 50);
  check(e, "max_bandwidth_rad_s", max_bandwidth_rad_s, 1, 1000);
  check(e, "nullspace_gain", nullspace_gain, 0, 1);
  check(e, "lowpass_hz", lowpass_hz, 0, 0.5 / period_s);
  check(e, "dls.singular_threshold", dls.singular_threshold, 0, 1);
  check(e, "dls.max_damping", dls.max_damping, 1e-6, 1);
  check(e, "period_s", period_s, 1e-3, 1e-2);
  check(e, "contact_force_n", contact_force_n, 0.1, 100);
  check(e, "approach_speed_m_s", approach_speed_m_s, 0.001, 1);
  check(e, "environment_stiffness_n_per_m", environment_stiffness_n_per_m, 0, 1e6);
  check(e, "contact_lever_m", contact_lever_m, 0, 1);
  return e;
}

std::string ControllerSettings::fingerprint() const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the bytes of every value
  auto mix = [&](double v) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ULL;
  };
  mix(mode == ComplianceMode::Thesis ? 1 : 2);
  for (double v : stiffness) mix(v);
  for (int i = 0; i < kJoints; ++i) mix(kp[i]);
  for (const auto* a : {&virtual_mass, &damping_ratio, &force_reference, &dead_band})
    for (double v : *a) mix(v);
  for (double v :
       {max_bandwidth_rad_s, approach_speed_m_s, contact_force_n, environment_stiffness_n_per_m, contact_lever_m,
        nullspace_gain, lowpass_hz, notch ? 1.0 : 0.0, dls.singular_threshold, dls.max_damping, period_s})
    mix(v);
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(h ^ (h >> 32)));
  return buf;
}

Loaded<ControllerSettings> load_controller_yaml_text(std::string_view text, const std::string& label) {
  YamlReader r(label);
  Loaded<ControllerSettings> out;
  const auto root = r.parse(text);
  ControllerSettings s;
  if (root && r.expect_map(*root, "", {"controller"})) {
    const YAML::Node c = (*root)["controller"];
    const std::string p = "controller";
    if (c && r.expect_map(c, p, {},
                          {kKeys[0], kKeys[1], kKeys[2], kKeys[3], kKeys[4], kKeys[5], kKeys[6], kKeys[7], kKeys[8],
                           kKeys[9], kKeys[10], kKeys[11], kKeys[12], kKeys[13], kKeys[14], kKeys[15], kKeys[16]})) {
      if (const auto m = r.string(c, "mode", p)) {
        if (*m == "thesis")
          s.mode = ComplianceMode::Thesis;
        else if (*m == "robust")
          s.mode = ComplianceMode::Robust;
        else
          r.error(c["mode"], p + ".mode", Phrase(CAPEK_PHRASE("settings", "expected thesis or robust, got '%1'"), {*m}));
      }
      auto six = [&](const char* key, std::array<double, 6>& dst) {
        if (const auto v = r.numbers(c, key, p, 6))
          for (int i = 0; i < 6; ++i) dst[i] = (*v)[i];
      };
      six("stiffness", s.stiffness);
      six("virtual_mass", s.virtual_mass);
      six("damping_ratio", s.damping_ratio);
      six("force_reference", s.force_reference);
      six("dead_band", s.dead_band);
      if (const auto v = r.numbers(c, "kp", p, kJoints))
        for (int i = 0; i < kJoints; ++i) s.kp[i] = (*v)[i];
      if (const auto v = r.number(c, "max_bandwidth_rad_s", p)) s.max_bandwidth_rad_s = *v;
      if (const auto v = r.number(c, "nullspace_gain", p)) s.nullspace_gain = *v;
      if (const auto v = r.number(c, "lowpass_hz", p)) s.lowpass_hz = *v;
      if (const auto v = r.number(c, "period_s", p)) s.period_s = *v;
      if (const auto v = r.number(c, "contact_force_n", p)) s.contact_force_n = *v;
      if (const auto v = r.number(c, "approach_speed_m_s", p)) s.approach_speed_m_s = *v;
      if (const auto v = r.number(c, "environment_stiffness_n_per_m", p)) s.environment_stiffness_n_per_m = *v;
      if (const auto v = r.number(c, "contact_lever_m", p)) s.contact_lever_m = *v;
      if (const YAML::Node n = c["notch"]; n && !YAML::convert<bool>::decode(n, s.notch))
        r.error(n, p + ".notch", Phrase(CAPEK_PHRASE("yaml", "expected true or false")));
      if (const YAML::Node d = c["dls"]; d && r.expect_map(d, p + ".dls", {"singular_threshold", "max_damping"})) {
        s.dls.singular_threshold = r.number(d, "singular_threshold", p + ".dls").value_or(s.dls.singular_threshold);
        s.dls.max_damping = r.number(d, "max_damping", p + ".dls").value_or(s.dls.max_damping);
      }
      // Range checks after parsing, reported at the controller map (values are all known here).
      if (!r.failed())
        for (const SettingsProblem& problem : s.problems()) r.error(c, p + "." + problem.name, problem.message);
    }
  }
  out.errors = r.errors();
  if (out.errors.empty()) out.value = s;
  return out;
}

Loaded<ControllerSettings> load_controller_yaml_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return {std::nullopt, {ConfigError::cannot_open(path)}};
  return load_controller_yaml_text(*text, path);
}

std::string controller_yaml(const ControllerSettings& s) {
  std::ostringstream y;
  auto list = [&](const auto& v, int n) {
    y << "[";
    for (int i = 0; i < n; ++i) y << (i ? ", " : "") << number_text(v[i]);
    y << "]\n";
  };
  y << "# Capek controller settings (fingerprint " << s.fingerprint() << ")\ncontroller:\n";
  y << "  mode: " << to_string(s.mode) << "\n";
  y << "  stiffness: ";
  list(s.stiffness, 6);
  y << "  kp: ";
  list(s.kp, kJoints);
  y << "  virtual_mass: ";
  list(s.virtual_mass, 6);
  y << "  damping_ratio: ";
  list(s.damping_ratio, 6);
  y << "  force_reference: ";
  list(s.force_reference, 6);
  y << "  dead_band: ";
  list(s.dead_band, 6);
  y << "  max_bandwidth_rad_s: " << number_text(s.max_bandwidth_rad_s) << "\n";
  y << "  nullspace_gain: " << number_text(s.nullspace_gain) << "\n";
  y << "  lowpass_hz: " << number_text(s.lowpass_hz) << "\n";
  y << "  notch: " << (s.notch ? "true" : "false") << "\n";
  y << "  dls: {singular_threshold: " << number_text(s.dls.singular_threshold)
    << ", max_damping: " << number_text(s.dls.max_damping) << "}\n";
  y << "  period_s: " << number_text(s.period_s) << "\n";
  y << "  contact_force_n: " << number_text(s.contact_force_n) << "\n";
  y << "  approach_speed_m_s: " << number_text(s.approach_speed_m_s) << "\n";
  y << "  environment_stiffness_n_per_m: " << number_text(s.environment_stiffness_n_per_m) << "\n";
  y << "  contact_lever_m: " << number_text(s.contact_lever_m) << "\n";
  return y.str();
}

}  // namespace capek
