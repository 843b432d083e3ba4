#include "sim/cell_settings.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "capek/resources/embedded.hpp"
#include "config/yaml_reader.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

std::string num(double v) {
  return number_text(v);
}

class CellReader {
 public:
  explicit CellReader(YamlReader& r) : r_(r) {}

  // A number in [lo, hi], reported at its own place when outside.
  double ranged(const YAML::Node& map, const char* key, const std::string& path, double lo, double hi, double fb) {
    const auto v = r_.number(map, key, path);
    if (!v) return fb;
    if (*v < lo || *v > hi)
      r_.error(map[key], YamlReader::join(path, key), "must lie in [" + num(lo) + ", " + num(hi) + "], got " + num(*v));
    return *v;
  }

  JointVector joints(const YAML::Node& map, const char* key, const std::string& path, double lo, double hi) {
    JointVector out = JointVector::Zero();
    if (const auto v = r_.numbers(map, key, path, kJoints)) {
      for (int i = 0; i < kJoints; ++i) {
        out[i] = (*v)[i];
        if (out[i] < lo || out[i] > hi)
          r_.error(map[key][i], YamlReader::index(YamlReader::join(path, key), static_cast<std::size_t>(i)),
                   "must lie in [" + num(lo) + ", " + num(hi) + "], got " + num(out[i]));
      }
    }
    return out;
  }

  Eigen::Vector3d vec3(const YAML::Node& map, const char* key, const std::string& path) {
    if (const auto v = r_.numbers(map, key, path, 3)) return {(*v)[0], (*v)[1], (*v)[2]};
    return Eigen::Vector3d::Zero();
  }

  ToolPart part(const YAML::Node& node, const std::string& path) {
    ToolPart p;
    if (!r_.expect_map(node, path, {"mass_kg", "com_m"})) return p;
    p.mass_kg = ranged(node, "mass_kg", path, 1e-3, 20, 0);
    p.com_m = vec3(node, "com_m", path);
    return p;
  }

  // A named sub-map: present and a map, or an error and an undefined node.
  YAML::Node section(const YAML::Node& parent, const char* key, const std::string& path,
                     std::initializer_list<std::string_view> required,
                     std::initializer_list<std::string_view> optional = {}) {
    const YAML::Node n = parent[key];
    if (!n) return YAML::Node(YAML::NodeType::Undefined);
    if (!r_.expect_map(n, YamlReader::join(path, key), required, optional))
      return YAML::Node(YAML::NodeType::Undefined);
    return n;
  }

  // cell.shoe.shift: where the shoe really stands against where the plan expects it. Optional,
  // and so is each of its keys (zero).
  void shift(const YAML::Node& shoe, CellSettings& s) {
    const std::string path = "cell.shoe.shift";
    const auto p = section(shoe, "shift", "cell.shoe", {}, {"xyz_m", "yaw_deg"});
    if (!p.IsDefined()) return;
    if (p["xyz_m"]) {
      s.shoe_shift_m = vec3(p, "xyz_m", path);
      for (int k = 0; k < 3; ++k)
        if (std::abs(s.shoe_shift_m[k]) > kMaxShoeShiftM)
          r_.error(p["xyz_m"][k], YamlReader::index(YamlReader::join(path, "xyz_m"), static_cast<std::size_t>(k)),
                   "must lie within ±" + num(kMaxShoeShiftM) + " m, got " + num(s.shoe_shift_m[k]));
    }
    if (p["yaw_deg"])
      s.shoe_shift_yaw_rad = deg_to_rad(ranged(p, "yaw_deg", path, -kMaxShoeShiftYawDeg, kMaxShoeShiftYawDeg, 0));
  }

  void read(const YAML::Node& root, CellSettings& s) {
    if (!r_.expect_map(root, "", {"cell"})) return;
    const YAML::Node cell = root["cell"];
    if (!cell ||
        !r_.expect_map(cell, "cell", {"physics", "servo", "sensors", "controller_model", "tool", "brush", "shoe"}))
      return;
    if (const auto p = section(cell, "physics", "cell", {"timestep_s", "period_s"}); p.IsDefined()) {
      s.timestep_s = ranged(p, "timestep_s", "cell.physics", 1e-5, 1e-3, s.timestep_s);
      s.period_s = ranged(p, "period_s", "cell.physics", 1e-3, 1e-2, s.period_s);
      const double ratio = s.period_s / s.timestep_s;
      if (std::abs(ratio - std::round(ratio)) > 1e-6)
        r_.error(p["period_s"], "cell.physics.period_s", "must be a whole multiple of timestep_s");
    }
    if (const auto p =
            section(cell, "servo", "cell",
                    {"smoothing_s", "acceleration_max_rad_s2", "kp_nm_per_rad", "kd_nms_per_rad", "armature_kgm2"});
        p.IsDefined()) {
      s.smoothing_s = ranged(p, "smoothing_s", "cell.servo", 0, 0.1, s.smoothing_s);
      s.acceleration_max_rad_s2 = ranged(p, "acceleration_max_rad_s2", "cell.servo", 0.1, 1000, 15);
      s.kp_nm_per_rad = joints(p, "kp_nm_per_rad", "cell.servo", 1, 1e8);
      s.kd_nms_per_rad = joints(p, "kd_nms_per_rad", "cell.servo", 0, 1e6);
      s.armature_kgm2 = joints(p, "armature_kgm2", "cell.servo", 0, 100);
    }
    if (const auto p = section(cell, "sensors", "cell", {"torque_noise_nm"}); p.IsDefined())
      s.torque_noise_nm = joints(p, "torque_noise_nm", "cell.sensors", 0, 10);
    if (const auto p = section(cell, "controller_model", "cell", {"mass_scale", "com_offset_m"}); p.IsDefined()) {
      const JointVector scale = joints(p, "mass_scale", "cell.controller_model", 0.5, 2);
      for (int i = 0; i < kJoints; ++i) s.model_mass_scale[i] = scale[i];
      const YAML::Node offsets = p["com_offset_m"];
      const std::string op = "cell.controller_model.com_offset_m";
      if (offsets && r_.expect_sequence(offsets, op, kJoints)) {
        for (int i = 0; i < kJoints; ++i) {
          const std::string ip = YamlReader::index(op, static_cast<std::size_t>(i));
          if (!r_.expect_sequence(offsets[i], ip, 3)) continue;
          for (int k = 0; k < 3; ++k) {
            const auto v = r_.number(offsets[i][k], YamlReader::index(ip, static_cast<std::size_t>(k)));
            s.model_com_offset_m[i][k] = v.value_or(0);
          }
        }
      }
    }
    if (const auto p =
            section(cell, "tool", "cell",
                    {"flange", "brush_motor", "motor_axis_deg", "brush_centre_m", "brush_radius_m", "brush_length_m"});
        p.IsDefined()) {
      if (p["flange"]) s.flange = part(p["flange"], "cell.tool.flange");
      if (p["brush_motor"]) s.brush_motor = part(p["brush_motor"], "cell.tool.brush_motor");
      s.motor_axis_rad = deg_to_rad(ranged(p, "motor_axis_deg", "cell.tool", -180, 180, 45));
      s.brush_centre_m = vec3(p, "brush_centre_m", "cell.tool");
      s.brush_radius_m = ranged(p, "brush_radius_m", "cell.tool", 0.005, 0.2, s.brush_radius_m);
      s.brush_length_m = ranged(p, "brush_length_m", "cell.tool", 0.01, 0.5, s.brush_length_m);
    }
    if (const auto p = section(cell, "brush", "cell",
                               {"speed_rpm", "spinup_s", "unbalance_kgm", "reaction_torque_nm", "on_force_offset_n",
                                "bristle_stiffness_n_per_m", "friction"});
        p.IsDefined()) {
      s.brush_speed_rpm = ranged(p, "speed_rpm", "cell.brush", 100, 6000, s.brush_speed_rpm);
      s.brush_spinup_s = ranged(p, "spinup_s", "cell.brush", 0.01, 10, s.brush_spinup_s);
      s.brush_unbalance_kgm = ranged(p, "unbalance_kgm", "cell.brush", 0, 1e-2, 0);
      s.brush_reaction_torque_nm = ranged(p, "reaction_torque_nm", "cell.brush", -5, 5, 0);
      s.brush_on_force_offset_n = vec3(p, "on_force_offset_n", "cell.brush");
      s.bristle_stiffness_n_per_m = ranged(p, "bristle_stiffness_n_per_m", "cell.brush", 100, 1e6, 3000);
      s.brush_friction = ranged(p, "friction", "cell.brush", 0, 3, 0.6);
    }
    if (const auto p =
            section(cell, "shoe", "cell",
                    {"present", "xyz_m", "rpy_deg", "stiffness_n_per_m", "damping_ratio", "friction"}, {"shift"});
        p.IsDefined()) {
      const YAML::Node present = p["present"];
      bool b = true;
      if (present && !YAML::convert<bool>::decode(present, b))
        r_.error(present, "cell.shoe.present", "expected true or false");
      s.shoe_present = b;
      const Eigen::Vector3d xyz = vec3(p, "xyz_m", "cell.shoe");
      const Eigen::Vector3d rpy = vec3(p, "rpy_deg", "cell.shoe") * (kPi / 180);
      s.shoe_pose = Pose::Identity();
      s.shoe_pose.linear() =
          (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      s.shoe_pose.translation() = xyz;
      if (xyz.head<2>().norm() > 0.85 || xyz.z() < 0 || xyz.z() > 1.2)
        r_.error(p["xyz_m"], "cell.shoe.xyz_m",
                 "the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)");
      s.shoe_stiffness_n_per_m = ranged(p, "stiffness_n_per_m", "cell.shoe", 2000, 20000, s.shoe_stiffness_n_per_m);
      s.shoe_damping_ratio = ranged(p, "damping_ratio", "cell.shoe", 0, 2, s.shoe_damping_ratio);
      s.shoe_friction = ranged(p, "friction", "cell.shoe", 0, 3, s.shoe_friction);
      shift(p, s);
    }
  }

 private:
  YamlReader& r_;
};

}  // namespace

const char* to_string(ToolMount t) {
  switch (t) {
    case ToolMount::None: return "none";
    case ToolMount::Flange: return "flange";
    case ToolMount::Brush: return "brush";
  }
  return "?";
}

Eigen::Vector3d CellSettings::motor_axis() const {
  return {std::cos(motor_axis_rad), std::sin(motor_axis_rad), 0};
}

int CellSettings::substeps() const {
  return static_cast<int>(std::lround(period_s / timestep_s));
}

Pose CellSettings::actual_shoe_pose() const {
  return Eigen::Translation3d(shoe_shift_m) * shoe_pose *
         Eigen::AngleAxisd(shoe_shift_yaw_rad, Eigen::Vector3d::UnitZ());
}

std::optional<std::pair<Eigen::Vector3d, double>> parse_shoe_shift(std::string_view text, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = "--shoe-shift: " + why;
    return std::nullopt;
  };
  const std::string usage = "expected DX,DY,DZ[,YAW_DEG] in m and degrees, got '" + std::string(text) + "'";
  std::vector<double> v;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    std::string_view field =
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    double x = 0;
    const auto r = std::from_chars(field.data(), field.data() + field.size(), x);
    if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(x))
      return fail(usage);
    v.push_back(x);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (v.size() != 3 && v.size() != 4) return fail(usage);
  const char* names[] = {"DX", "DY", "DZ"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) > kMaxShoeShiftM)
      return fail(std::string(names[k]) + " must lie within ±" + num(kMaxShoeShiftM) + " m, got " + num(v[k]));
  const double yaw_deg = v.size() == 4 ? v[3] : 0.0;
  if (std::abs(yaw_deg) > kMaxShoeShiftYawDeg)
    return fail("YAW_DEG must lie within ±" + num(kMaxShoeShiftYawDeg) + "°, got " + num(yaw_deg));
  return std::pair<Eigen::Vector3d, double>{Eigen::Vector3d(v[0], v[1], v[2]), deg_to_rad(yaw_deg)};
}

Loaded<CellSettings> load_cell_yaml_text(std::string_view text, const std::string& file_label) {
  YamlReader r(file_label);
  Loaded<CellSettings> out;
  const auto root = r.parse(text);
  if (root) {
    CellSettings s;
    CellReader(r).read(*root, s);
    if (!r.failed()) out.value = std::move(s);
  }
  out.errors = r.errors();
  return out;
}

Loaded<CellSettings> load_cell_yaml_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return {std::nullopt, {ConfigError::cannot_open(path)}};
  return load_cell_yaml_text(*text, path);
}

std::vector<std::string> validate(const CellSettings& s) {
  std::vector<std::string> e;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) e.push_back(what);
  };
  need(s.timestep_s > 0 && s.timestep_s <= 1e-3, "timestep_s must lie in (0, 0.001]");
  need(s.period_s >= 1e-3 && s.period_s <= 1e-2, "period_s must lie in [0.001, 0.01]");
  need(std::abs(s.period_s / s.timestep_s - s.substeps()) < 1e-6, "period_s must be a whole multiple of timestep_s");
  need(s.flange.mass_kg > 0 && std::isfinite(s.flange.mass_kg), "tool.flange.mass_kg must be positive");
  need(s.brush_motor.mass_kg > 0 && std::isfinite(s.brush_motor.mass_kg), "tool.brush_motor.mass_kg must be positive");
  need(s.flange.com_m.allFinite() && s.brush_motor.com_m.allFinite(), "tool centres of mass must be finite");
  need(s.shoe_stiffness_n_per_m >= 2000 && s.shoe_stiffness_n_per_m <= 20000,
       "shoe.stiffness_n_per_m must lie in [2000, 20000]");
  need(s.shoe_shift_m.allFinite() && s.shoe_shift_m.cwiseAbs().maxCoeff() <= kMaxShoeShiftM,
       "shoe.shift.xyz_m must lie within ±" + num(kMaxShoeShiftM) + " m on each axis");
  need(std::isfinite(s.shoe_shift_yaw_rad) && std::abs(s.shoe_shift_yaw_rad) <= deg_to_rad(kMaxShoeShiftYawDeg) + 1e-12,
       "shoe.shift.yaw_deg must lie within ±" + num(kMaxShoeShiftYawDeg) + "°");
  // The parts become MJCF geoms "shoe_" + name: names unique and plain, sizes a real solid.
  need(!s.shoe_present || !s.shoe_parts.empty(), "shoe_parts: a present shoe needs at least one part");
  std::set<std::string> names;
  for (const ShoePrimitive& part : s.shoe_parts) {
    const bool plain = !part.name.empty() && part.name.find_first_not_of(
                                                 "abcdefghijklmnopqrstuvwxyz"
                                                 "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
    need(plain, "shoe_parts: part name '" + part.name + "' must be letters, digits and _");
    need(names.insert(part.name).second, "shoe_parts: part name '" + part.name + "' appears twice");
    need(part.half_size_m.allFinite() && part.half_size_m.minCoeff() > 0 && part.half_size_m.maxCoeff() <= 0.5,
         "shoe_parts: part '" + part.name + "' needs half sizes in (0, 0.5] m");
    need(part.centre_m.allFinite() && part.centre_m.norm() <= 0.5,
         "shoe_parts: part '" + part.name + "' must lie within 0.5 m of the shoe's origin");
  }
  return e;
}

const CellSettings& CellSettings::builtin() {
  static const CellSettings s = [] {
    auto loaded = load_cell_yaml_text(resources::builtin_cell_yaml(), "<built-in resources/sim/cell.yaml>");
    if (!loaded.ok()) throw std::logic_error("built-in cell settings invalid:\n" + loaded.error_text());
    return *loaded.value;
  }();
  return s;
}

}  // namespace capek
