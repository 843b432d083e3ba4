#include "config/robot_yaml.hpp"

#include <Eigen/Eigenvalues>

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

void read_dh(YamlReader& r, const YAML::Node& node, const std::string& path, JointSpec& j) {
  if (!r.expect_map(node, path, {"d_m", "a_m", "alpha_deg", "theta_offset_deg"})) return;
  j.d_m = r.number(node, "d_m", path).value_or(0);
  j.a_m = r.number(node, "a_m", path).value_or(0);
  j.alpha_rad = deg_to_rad(r.number(node, "alpha_deg", path).value_or(0));
  j.theta_offset_rad = deg_to_rad(r.number(node, "theta_offset_deg", path).value_or(0));
}

void read_limits(YamlReader& r, const YAML::Node& node, const std::string& path, JointSpec& j) {
  if (!r.expect_map(node, path, {"position_min_deg", "position_max_deg", "velocity_max_deg_s", "torque_max_nm"}))
    return;
  const auto lo = r.number(node, "position_min_deg", path);
  const auto hi = r.number(node, "position_max_deg", path);
  const auto v = r.number(node, "velocity_max_deg_s", path);
  const auto t = r.number(node, "torque_max_nm", path);
  auto complain = [&](const char* key, const Phrase& what) { r.error(node[key], YamlReader::join(path, key), what); };
  if (lo && hi && !(*lo < *hi)) complain("position_max_deg", Phrase(CAPEK_PHRASE("yaml", "must be greater than position_min_deg")));
  if (lo && (*lo < -360 || *lo > 360)) complain("position_min_deg", Phrase(CAPEK_PHRASE("yaml", "must lie within ±360°")));
  if (hi && (*hi < -360 || *hi > 360)) complain("position_max_deg", Phrase(CAPEK_PHRASE("yaml", "must lie within ±360°")));
  if (v && !(*v > 0)) complain("velocity_max_deg_s", Phrase(CAPEK_PHRASE("yaml", "must be positive")));
  if (t && !(*t > 0)) complain("torque_max_nm", Phrase(CAPEK_PHRASE("yaml", "must be positive")));
  j.position_min_rad = deg_to_rad(lo.value_or(0));
  j.position_max_rad = deg_to_rad(hi.value_or(0));
  j.velocity_max_rad_s = deg_to_rad(v.value_or(0));
  j.torque_max_nm = t.value_or(0);
}

void read_inertial(YamlReader& r, const YAML::Node& node, const std::string& path, JointSpec& j) {
  if (!r.expect_map(node, path, {"mass_kg", "com_m", "inertia_kgm2"})) return;
  const auto m = r.number(node, "mass_kg", path);
  const auto c = r.numbers(node, "com_m", path, 3);
  const auto i = r.numbers(node, "inertia_kgm2", path, 6);
  if (m && !(*m > 0)) r.error(node["mass_kg"], YamlReader::join(path, "mass_kg"), Phrase(CAPEK_PHRASE("yaml", "must be positive")));
  if (!m || !c || !i) return;
  LinkInertial in;
  in.mass_kg = *m;
  in.com_m = Eigen::Vector3d((*c)[0], (*c)[1], (*c)[2]);
  const auto& v = *i;  // xx yy zz xy xz yz
  in.inertia_kgm2 << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  // A physical inertia is positive definite and its principal moments obey the triangle inequality.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.inertia_kgm2);
  const Eigen::Vector3d p = eig.eigenvalues();
  if (!(p.minCoeff() > 0) || p[0] + p[1] < p[2] * (1 - 1e-9))
    r.error(node["inertia_kgm2"], YamlReader::join(path, "inertia_kgm2"),
            Phrase(CAPEK_PHRASE("yaml", "not a physical inertia (must be positive definite, principal moments obeying the triangle inequality)")));
  j.inertial = in;
}

void read_joint(YamlReader& r, const YAML::Node& node, const std::string& path, JointSpec& j) {
  if (!r.expect_map(node, path, {"name", "dh", "limits"}, {"inertial"})) return;
  j.name = r.string(node, "name", path).value_or("");
  if (node["dh"]) read_dh(r, node["dh"], YamlReader::join(path, "dh"), j);
  if (node["limits"]) read_limits(r, node["limits"], YamlReader::join(path, "limits"), j);
  if (node["inertial"]) read_inertial(r, node["inertial"], YamlReader::join(path, "inertial"), j);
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
  if (!text) return {std::nullopt, {ConfigError::cannot_open(path)}};
  return load_robot_yaml_text(*text, path);
}

}  // namespace capek
