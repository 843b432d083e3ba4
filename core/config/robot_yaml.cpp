#include "config/robot_yaml.hpp"

#include "config/yaml_reader.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

Pose pose_from_xyz_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy_rad) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy_rad[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return p;
}

void read_joint(YamlReader& r, const YAML::Node& node, const std::string& path, JointSpec& j) {
  if (!r.expect_map(node, path,
                    {"name", "d_m", "a_m", "alpha_deg", "theta_offset_deg", "position_min_deg", "position_max_deg",
                     "velocity_max_deg_s", "torque_max_nm"}))
    return;
  j.name = r.string(node, "name", path).value_or("");
  j.d_m = r.number(node, "d_m", path).value_or(0);
  j.a_m = r.number(node, "a_m", path).value_or(0);
  j.alpha_rad = deg_to_rad(r.number(node, "alpha_deg", path).value_or(0));
  j.theta_offset_rad = deg_to_rad(r.number(node, "theta_offset_deg", path).value_or(0));
  const auto lo = r.number(node, "position_min_deg", path);
  const auto hi = r.number(node, "position_max_deg", path);
  const auto v = r.number(node, "velocity_max_deg_s", path);
  const auto t = r.number(node, "torque_max_nm", path);
  if (lo && hi && !(*lo < *hi))
    r.error(node["position_max_deg"], YamlReader::join(path, "position_max_deg"),
            "must be greater than position_min_deg");
  if (lo && (*lo < -360 || *lo > 360))
    r.error(node["position_min_deg"], YamlReader::join(path, "position_min_deg"), "must lie within ±360°");
  if (hi && (*hi < -360 || *hi > 360))
    r.error(node["position_max_deg"], YamlReader::join(path, "position_max_deg"), "must lie within ±360°");
  if (v && !(*v > 0))
    r.error(node["velocity_max_deg_s"], YamlReader::join(path, "velocity_max_deg_s"), "must be positive");
  if (t && !(*t > 0)) r.error(node["torque_max_nm"], YamlReader::join(path, "torque_max_nm"), "must be positive");
  j.position_min_rad = deg_to_rad(lo.value_or(0));
  j.position_max_rad = deg_to_rad(hi.value_or(0));
  j.velocity_max_rad_s = deg_to_rad(v.value_or(0));
  j.torque_max_nm = t.value_or(0);
}

}  // namespace

Loaded<RobotDescription> load_robot_yaml_text(std::string_view text, const std::string& file_label) {
  YamlReader r(file_label);
  Loaded<RobotDescription> out;
  const auto root = r.parse(text);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  RobotDescription desc;
  if (r.expect_map(*root, "", {"robot"})) {
    const YAML::Node robot = (*root)["robot"];
    if (robot && r.expect_map(robot, "robot", {"name", "joints"}, {"flange"})) {
      desc.name = r.string(robot, "name", "robot").value_or("");
      const YAML::Node joints = robot["joints"];
      if (joints && r.expect_sequence(joints, "robot.joints", kJoints)) {
        for (int i = 0; i < kJoints; ++i)
          read_joint(r, joints[i], YamlReader::index("robot.joints", static_cast<std::size_t>(i)), desc.joints[i]);
      }
      const YAML::Node flange = robot["flange"];
      if (flange && r.expect_map(flange, "robot.flange", {"xyz_m", "rpy_deg"})) {
        const auto xyz = r.numbers(flange, "xyz_m", "robot.flange", 3);
        auto rpy = r.numbers(flange, "rpy_deg", "robot.flange", 3);
        if (xyz && rpy) {
          for (double& a : *rpy) a = deg_to_rad(a);
          desc.flange_from_frame7 = pose_from_xyz_rpy(*xyz, *rpy);
        }
      }
    }
  }
  out.errors = r.errors();
  if (out.errors.empty()) out.value = std::move(desc);
  return out;
}

Loaded<RobotDescription> load_robot_yaml_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return {std::nullopt, {ConfigError{path, 0, 0, "", "cannot open the file"}}};
  return load_robot_yaml_text(*text, path);
}

}  // namespace capek
