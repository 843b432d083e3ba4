#include "config/named_poses.hpp"

#include <stdexcept>

#include "capek/resources/embedded.hpp"
#include "config/yaml_reader.hpp"

namespace capek {

Loaded<std::map<std::string, JointVector>> load_poses_yaml_text(std::string_view text, const std::string& label) {
  YamlReader r(label);
  Loaded<std::map<std::string, JointVector>> out;
  const auto root = r.parse(text);
  if (root && r.expect_map(*root, "", {"poses"})) {
    const YAML::Node poses = (*root)["poses"];
    std::map<std::string, JointVector> map;
    if (poses.IsMap()) {
      for (auto it = poses.begin(); it != poses.end(); ++it) {
        const std::string name = it->first.Scalar();
        const std::string path = "poses." + name;
        if (!r.expect_map(it->second, path, {"q_rad"})) continue;
        if (const auto q = r.numbers(it->second, "q_rad", path, kJoints))
          map[name] = Eigen::Map<const JointVector>(q->data());
      }
    } else {
      r.error(poses, "poses", Phrase(CAPEK_PHRASE("yaml", "expected a map of named poses")));
    }
    if (!r.failed()) out.value = std::move(map);
  }
  out.errors = r.errors();
  return out;
}

const std::map<std::string, JointVector>& named_poses() {
  static const std::map<std::string, JointVector> poses = [] {
    auto loaded = load_poses_yaml_text(resources::builtin_poses_yaml(), "<built-in resources/poses.yaml>");
    if (!loaded.ok()) throw std::logic_error("built-in poses invalid:\n" + loaded.error_text());
    return *loaded.value;
  }();
  return poses;
}

std::optional<JointVector> named_pose(const std::string& name) {
  const auto& p = named_poses();
  const auto it = p.find(name);
  if (it == p.end()) return std::nullopt;
  return it->second;
}

}  // namespace capek
