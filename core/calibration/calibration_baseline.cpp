#include "calibration/calibration_baseline.hpp"

#include <cmath>

#include "util/json.hpp"
#include "util/text_file.hpp"

namespace capek {

std::string baseline_json(const CalibrationRunResult& r, const CalibrationPoseSettings& s) {
  nlohmann::ordered_json poses = nlohmann::ordered_json::array();
  for (const auto& q : r.poses) poses.push_back(json_numbers(q));
  const nlohmann::ordered_json doc = {{"format", "capek-calibration-baseline"},
                                      {"version", 1},
                                      {"mass_kg", r.estimate.mass_kg},
                                      {"first_moment_kgm", json_numbers(r.estimate.first_moment)},
                                      {"offset", json_numbers(r.estimate.offset)},
                                      {"condition", r.estimate.condition},
                                      {"flange_point_m", json_numbers(s.flange_point_m)},
                                      {"poses", std::move(poses)}};
  return json_text(doc) + "\n";
}

bool load_baseline(const std::string& path, CalibrationBaseline& b, Phrase* why) {
  const auto text = read_text_file(path);
  if (!text) {
    *why = Phrase(CAPEK_PHRASE("calibration", "%1: cannot be read"), {path});
    return false;
  }
  std::string not_json;
  const auto doc = parse_json(*text, path, &not_json);  // "path:line:column: not JSON: …", the parser's English
  if (!doc) {
    *why = Phrase(not_json);
    return false;
  }
  using Json = nlohmann::ordered_json;
  static const Json kAbsent;
  // A member, or null when absent (also when the document is not an object).
  auto member = [&](const char* key) -> const Json& {
    const auto it = doc->find(key);
    return it == doc->end() ? kAbsent : *it;
  };
  auto finite = [](const Json& v) { return v.is_number() && std::isfinite(v.get<double>()); };
  if (member("format") != "capek-calibration-baseline") {
    *why = Phrase(CAPEK_PHRASE("calibration",
                               "%1: format: expected \"capek-calibration-baseline\" (written by capek calibrate "
                               "--mount none)"),
                  {path});
    return false;
  }
  auto vec = [&](const Json& v, std::size_t n, double* out) {
    if (!v.is_array() || v.size() != n) return false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!finite(v[i])) return false;
      out[i] = v[i].get<double>();
    }
    return true;
  };
  b.estimate.ok = true;
  if (!finite(member("mass_kg"))) {
    *why = Phrase(CAPEK_PHRASE("calibration", "%1: %2: expected a number"), {path, "mass_kg"});
    return false;
  }
  b.estimate.mass_kg = member("mass_kg").get<double>();
  if (!vec(member("first_moment_kgm"), 3, b.estimate.first_moment.data())) {
    *why = Phrase(CAPEK_PHRASE("calibration", "%1: %2: expected %3 numbers"), {path, "first_moment_kgm", 3});
    return false;
  }
  if (!vec(member("offset"), 6, b.estimate.offset.data())) {
    *why = Phrase(CAPEK_PHRASE("calibration", "%1: %2: expected %3 numbers"), {path, "offset", 6});
    return false;
  }
  b.estimate.condition = member("condition").is_number() ? member("condition").get<double>() : 0;
  const Json& poses = member("poses");
  if (!poses.is_array() || poses.empty()) {
    *why = Phrase(CAPEK_PHRASE("calibration", "%1: %2: expected a list of joint vectors"), {path, "poses"});
    return false;
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    JointVector q;
    if (!vec(poses[i], kJoints, q.data())) {
      *why = Phrase(CAPEK_PHRASE("calibration", "%1: %2: expected %3 numbers"),
                    {path, "poses[" + std::to_string(i) + "]", kJoints});
      return false;
    }
    b.poses.push_back(q);
  }
  return true;
}

Phrase poses_mismatch(const std::vector<JointVector>& baseline, const std::vector<JointVector>& planned) {
  if (baseline.size() != planned.size())
    return Phrase(CAPEK_PHRASE("calibration", "recorded at %1 poses, this run plans %2 (--poses)"),
                  {baseline.size(), planned.size()});
  for (std::size_t i = 0; i < planned.size(); ++i)
    if ((baseline[i] - planned[i]).cwiseAbs().maxCoeff() > 1e-3)
      return Phrase(CAPEK_PHRASE("calibration",
                                 "recorded at other poses (pose %1 differs): run the baseline from the same "
                                 "start pose with the same --poses"),
                    {i + 1});
  return {};
}

}  // namespace capek
