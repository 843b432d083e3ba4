#include "control/tool.hpp"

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

// A centre of mass or a roller's centre too far out: most often written in millimetres.
Phrase within_of_flange() {
  return Phrase(CAPEK_PHRASE("tool", "must lie within %1 m of the flange (metres, not millimetres)"),
                {number_arg(kMaxToolComDistanceM)});
}

std::optional<Eigen::Vector3d> vec3(YamlReader& r, const YAML::Node& map, const char* key, const std::string& path) {
  if (const auto v = r.numbers(map, key, path, 3)) return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  return std::nullopt;
}

void read_part(YamlReader& r, const YAML::Node& node, const std::string& path, ToolPartSpec& p) {
  if (!r.expect_map(node, path, {"name", "mass_kg", "com_m"})) return;
  p.name = r.string(node, "name", path).value_or("");
  if (node["name"] && node["name"].IsScalar() && p.name.empty())
    r.error(node["name"], YamlReader::join(path, "name"), Phrase(CAPEK_PHRASE("tool", "must not be empty")));
  if (const auto m = r.number(node, "mass_kg", path)) {
    if (!(*m > 0))
      r.error(node["mass_kg"], YamlReader::join(path, "mass_kg"),
              Phrase(CAPEK_PHRASE("tool", "must be positive, got %1"), {number_arg(*m)}));
    p.mass_kg = *m;
  }
  if (const auto c = vec3(r, node, "com_m", path)) {
    if (!(c->norm() <= kMaxToolComDistanceM))
      r.error(node["com_m"], YamlReader::join(path, "com_m"), within_of_flange());
    p.com_m = *c;
  }
}

void read_roller(YamlReader& r, const YAML::Node& node, const std::string& path, RollerGeometry& g) {
  if (!r.expect_map(node, path, {"centre_m", "axis_deg", "radius_m", "length_m"})) return;
  if (const auto c = vec3(r, node, "centre_m", path)) {
    if (!(c->norm() <= kMaxToolComDistanceM))
      r.error(node["centre_m"], YamlReader::join(path, "centre_m"), within_of_flange());
    g.centre_m = *c;
  }
  if (const auto a = r.number(node, "axis_deg", path)) {
    if (!(std::abs(*a) <= 360)) r.error(node["axis_deg"], YamlReader::join(path, "axis_deg"), Phrase(CAPEK_PHRASE("tool", "must be within ±360°")));
    g.axis_deg = *a;
  }
  auto size = [&](const char* key, double& out) {
    if (const auto v = r.number(node, key, path)) {
      if (!(*v > 0 && *v <= 0.5))
        r.error(node[key], YamlReader::join(path, key),
                Phrase(CAPEK_PHRASE("tool", "must be positive and at most 0.5 m, got %1"), {number_arg(*v)}));
      out = *v;
    }
  };
  size("radius_m", g.radius_m);
  size("length_m", g.length_m);
}

void read_parts(YamlReader& r, const YAML::Node& node, const std::string& path, ToolDescription& tool) {
  if (!node.IsSequence()) {
    r.error(node, path, Phrase(CAPEK_PHRASE("tool", "expected a list of parts (empty for no tool)")));
    return;
  }
  if (node.size() > kMaxToolParts) {
    r.error(node, path, Phrase(CAPEK_PHRASE("tool", "at most %1 parts, got %2"), {kMaxToolParts, node.size()}));
    return;
  }
  tool.parts.resize(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) read_part(r, node[i], YamlReader::index(path, i), tool.parts[i]);
  // Names key the calibration's results back to the parts, so two parts may not share one.
  for (std::size_t i = 0; i < tool.parts.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (!tool.parts[i].name.empty() && tool.parts[i].name == tool.parts[j].name) {
        r.error(node[i]["name"], YamlReader::join(YamlReader::index(path, i), "name"),
                Phrase(CAPEK_PHRASE("tool", "duplicate part name '%1' (also %2)"),
                       {tool.parts[i].name, YamlReader::index(path, j)}));
        break;
      }
    }
  }
  const double mass = tool.total_mass();
  if (mass > kMaxToolMassKg)
    r.error(node, path,
            Phrase(CAPEK_PHRASE("tool", "total mass %1 kg exceeds the iiwa 7's payload of %2 kg"),
                   {number_arg(mass), number_arg(kMaxToolMassKg)}));
}

void read_offset(YamlReader& r, const YAML::Node& node, const std::string& path, Wrench& offset) {
  if (!r.expect_map(node, path, {"force_n", "moment_nm"})) return;
  if (const auto f = vec3(r, node, "force_n", path)) offset.head<3>() = *f;
  if (const auto m = vec3(r, node, "moment_nm", path)) offset.tail<3>() = *m;
}

std::string list3(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

}  // namespace

double ToolDescription::total_mass() const {
  double m = 0;
  for (const auto& p : parts) m += p.mass_kg;
  return m;
}

Eigen::Vector3d ToolDescription::com() const {
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& p : parts) first += p.mass_kg * p.com_m;
  const double m = total_mass();
  return m > 0 ? Eigen::Vector3d(first / m) : Eigen::Vector3d::Zero();
}

ToolDescription ToolDescription::none() {
  ToolDescription t;
  t.name = "none";
  return t;
}

const ToolDescription& ToolDescription::builtin() {
  static const ToolDescription tool = [] {
    auto loaded = load_tool_yaml_text(resources::builtin_brush_tool_yaml(), "<built-in resources/tools/brush.yaml>");
    // The embedded file is checked by the test suite; failing here is a build defect.
    if (!loaded.ok()) throw std::logic_error("built-in tool invalid:\n" + loaded.error_text());
    return *loaded.value;
  }();
  return tool;
}

Loaded<ToolDescription> load_tool_yaml_text(std::string_view text, const std::string& file_label) {
  YamlReader r(file_label);
  Loaded<ToolDescription> out;
  const auto root = r.parse(text);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  ToolDescription tool;
  if (r.expect_map(*root, "", {"tool"})) {
    const YAML::Node t = (*root)["tool"];
    if (t && r.expect_map(t, "tool", {"name", "parts"}, {"brush_on_offset", "wrench_offset", "roller"})) {
      tool.name = r.string(t, "name", "tool").value_or("");
      if (t["name"] && t["name"].IsScalar() && tool.name.empty()) r.error(t["name"], "tool.name", Phrase(CAPEK_PHRASE("tool", "must not be empty")));
      if (t["parts"]) read_parts(r, t["parts"], "tool.parts", tool);
      if (t["brush_on_offset"]) read_offset(r, t["brush_on_offset"], "tool.brush_on_offset", tool.brush_on_offset);
      if (t["wrench_offset"]) read_offset(r, t["wrench_offset"], "tool.wrench_offset", tool.wrench_offset);
      if (t["roller"]) read_roller(r, t["roller"], "tool.roller", tool.roller.emplace());
    }
  }
  out.errors = r.errors();
  if (out.errors.empty()) out.value = std::move(tool);
  return out;
}

Loaded<ToolDescription> load_tool_yaml_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return {std::nullopt, {ConfigError::cannot_open(path)}};
  return load_tool_yaml_text(*text, path);
}

std::string tool_yaml(const ToolDescription& tool, const std::string& comment) {
  std::string y;
  std::size_t start = 0;
  while (start < comment.size()) {  // each line of the comment as a YAML comment
    const std::size_t end = std::min(comment.find('\n', start), comment.size());
    y += "# " + comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (char c : text) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
  };
  y += "tool:\n  name: " + quoted(tool.name) + "\n  parts:" + (tool.parts.empty() ? " []\n" : "\n");
  for (const auto& p : tool.parts)
    y += "    - name: " + quoted(p.name) + "\n      mass_kg: " + num(p.mass_kg) + "\n      com_m: " + list3(p.com_m) +
         "\n";
  auto offset = [&](const char* key, const Wrench& w) {
    y += std::string("  ") + key + ":\n    force_n: " + list3(w.head<3>()) + "\n    moment_nm: " + list3(w.tail<3>()) +
         "\n";
  };
  offset("brush_on_offset", tool.brush_on_offset);
  offset("wrench_offset", tool.wrench_offset);
  if (tool.roller)
    y += "  roller:\n    centre_m: " + list3(tool.roller->centre_m) + "\n    axis_deg: " + num(tool.roller->axis_deg) +
         "\n    radius_m: " + num(tool.roller->radius_m) + "\n    length_m: " + num(tool.roller->length_m) + "\n";
  return y;
}

ToolCompensation::ToolCompensation(const ToolDescription& tool)
    : mass_kg_(tool.total_mass()), brush_on_offset_(tool.brush_on_offset), wrench_offset_(tool.wrench_offset) {
  for (const auto& p : tool.parts) {
    first_moment_kgm_ += p.mass_kg * p.com_m;
    second_moment_kgm2_ += p.mass_kg * p.com_m.squaredNorm();
  }
}

Wrench ToolCompensation::gravity_wrench(const Eigen::Matrix3d& r_base_flange) const {
  return load_wrench(r_base_flange, Eigen::Vector3d::Zero());
}

Wrench ToolCompensation::load_wrench(const Eigen::Matrix3d& r_base_flange, const Eigen::Vector3d& a) const {
  const Eigen::Vector3d g = Eigen::Vector3d(0, 0, kGravityZ) - a;
  Wrench w;
  w.head<3>() = mass_kg_ * g;
  w.tail<3>() = (r_base_flange * first_moment_kgm_).cross(g);
  return w;
}

Eigen::Vector3d ToolCompensation::com_position(const Eigen::Vector3d& p, const Eigen::Matrix3d& r) const {
  if (mass_kg_ <= 0) return p;
  return p + r * (first_moment_kgm_ / mass_kg_);
}

Wrench ToolCompensation::compensate(const Wrench& raw_base, const Eigen::Matrix3d& r_base_flange, bool brush_on,
                                    const Eigen::Vector3d& com_acceleration) const {
  Wrench out = raw_base - load_wrench(r_base_flange, com_acceleration) - rotate_wrench(r_base_flange, wrench_offset_);
  if (brush_on) out -= rotate_wrench(r_base_flange, brush_on_offset_);
  return out;
}

}  // namespace capek
