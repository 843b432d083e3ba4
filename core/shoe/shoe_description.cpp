#include "shoe/shoe_description.hpp"

#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "capek/resources/embedded.hpp"
#include "config/yaml_reader.hpp"
#include "shoe/mesh_files.hpp"
#include "shoe/shoe_regions.hpp"
#include "shoe/tessellation.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

// Half a shoe's largest size (mesh_problems' 0.6 m): a bigger part is a size in millimetres.
constexpr double kMaxHalfSizeM = 0.3;

std::optional<ShoeRegion> region_named(const std::string& s) {
  for (int r = 0; r < kShoeRegions; ++r)
    if (s == to_string(static_cast<ShoeRegion>(r))) return static_cast<ShoeRegion>(r);
  return std::nullopt;
}

bool geom_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

class ShoeReader {
 public:
  ShoeReader(YamlReader& r, std::string base_dir) : r_(r), base_dir_(std::move(base_dir)) {}

  void read(const YAML::Node& root, ShoeDescription& shoe) {
    if (!r_.expect_map(root, "", {"shoe"})) return;
    const YAML::Node s = root["shoe"];
    if (!s || !r_.expect_map(s, "shoe", {"name", "pose"}, {"primitives", "mesh"})) return;
    shoe.name = r_.string(s, "name", "shoe").value_or("");
    if (s["name"] && s["name"].IsScalar() && shoe.name.empty()) r_.error(s["name"], "shoe.name", Phrase(CAPEK_PHRASE("shoe", "must not be empty")));
    if (s["pose"]) shoe.pose = pose(s["pose"], "shoe.pose");
    const bool primitives = s["primitives"].IsDefined(), mesh = s["mesh"].IsDefined();
    if (primitives == mesh) {
      r_.error(s, "shoe",
               primitives ? Phrase(CAPEK_PHRASE("shoe", "has both primitives and mesh: give one of them"))
                          : Phrase(CAPEK_PHRASE("shoe", "needs primitives (boxes and ellipsoids) or a mesh (a scan's file)")));
      return;
    }
    if (primitives)
      read_primitives(s["primitives"], "shoe.primitives", shoe);
    else
      read_mesh(s["mesh"], "shoe.mesh", shoe);
  }

 private:
  Pose pose(const YAML::Node& node, const std::string& path) {
    Pose p = Pose::Identity();
    if (!r_.expect_map(node, path, {"xyz_m", "rpy_deg"})) return p;
    const auto xyz = r_.numbers(node, "xyz_m", path, 3);
    const auto rpy = r_.numbers(node, "rpy_deg", path, 3);
    if (xyz) {
      p.translation() = Eigen::Vector3d((*xyz)[0], (*xyz)[1], (*xyz)[2]);
      // The cell's own rule for where a shoe can stand (cell_settings.cpp).
      if (p.translation().head<2>().norm() > 0.85 || p.translation().z() < 0 || p.translation().z() > 1.2)
        r_.error(node["xyz_m"], YamlReader::join(path, "xyz_m"),
                 Phrase(CAPEK_PHRASE("shoe", "the shoe must stand within the arm's reach (|xy| ≤ 0.85 m, 0 ≤ z ≤ 1.2 m)")));
    }
    if (rpy)
      p.linear() = (Eigen::AngleAxisd(deg_to_rad((*rpy)[2]), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(deg_to_rad((*rpy)[1]), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(deg_to_rad((*rpy)[0]), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    return p;
  }

  std::optional<Eigen::Vector3d> vec3(const YAML::Node& map, const char* key, const std::string& path) {
    if (const auto v = r_.numbers(map, key, path, 3)) return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    return std::nullopt;
  }

  bool read_primitive(const YAML::Node& node, const std::string& path, ShoePrimitive& p) {
    if (!r_.expect_map(node, path, {"name", "type", "half_size_m", "centre_m", "region"})) return false;
    const std::size_t errors = r_.errors().size();
    if (const auto name = r_.string(node, "name", path)) {
      p.name = *name;
      if (!geom_name(p.name))
        r_.error(node["name"], YamlReader::join(path, "name"),
                 Phrase(CAPEK_PHRASE("shoe", "must be letters, digits, _ or - (the cell's geom is shoe_<name>), got '%1'"),
                        {p.name}));
    }
    if (const auto type = r_.string(node, "type", path)) {
      if (*type == "box")
        p.type = ShoePrimitive::Type::Box;
      else if (*type == "ellipsoid")
        p.type = ShoePrimitive::Type::Ellipsoid;
      else
        r_.error(node["type"], YamlReader::join(path, "type"),
                 Phrase(CAPEK_PHRASE("shoe", "expected box or ellipsoid, got '%1'"), {*type}));
    }
    if (const auto h = vec3(node, "half_size_m", path)) {
      p.half_size_m = *h;
      for (int k = 0; k < 3; ++k) {
        const std::string at = YamlReader::index(YamlReader::join(path, "half_size_m"), static_cast<std::size_t>(k));
        if (!((*h)[k] > 0))
          r_.error(node["half_size_m"][k], at, Phrase(CAPEK_PHRASE("shoe", "must be positive, got %1"), {number_arg((*h)[k])}));
        else if ((*h)[k] > kMaxHalfSizeM)
          r_.error(node["half_size_m"][k], at,
                   Phrase(CAPEK_PHRASE("shoe", "must be at most %1 m (metres, not millimetres), got %2"),
                          {number_arg(kMaxHalfSizeM), number_arg((*h)[k])}));
      }
    }
    if (const auto c = vec3(node, "centre_m", path)) {
      p.centre_m = *c;
      if (c->norm() > kMaxHalfSizeM)
        r_.error(node["centre_m"], YamlReader::join(path, "centre_m"),
                 Phrase(CAPEK_PHRASE("shoe", "must lie within %1 m of the shoe's origin (metres, not millimetres)"),
                        {number_arg(kMaxHalfSizeM)}));
    }
    if (const auto region = r_.string(node, "region", path)) {
      if (const auto r = region_named(*region))
        p.region = *r;
      else
        r_.error(node["region"], YamlReader::join(path, "region"),
                 Phrase(CAPEK_PHRASE("shoe", "unknown region '%1' (expected sole, toe, vamp, quarters or heel)"), {*region}));
    }
    return r_.errors().size() == errors;
  }

  void read_primitives(const YAML::Node& node, const std::string& path, ShoeDescription& shoe) {
    if (!node.IsSequence() || node.size() == 0) {
      r_.error(node, path, Phrase(CAPEK_PHRASE("shoe", "expected a list of at least one primitive")));
      return;
    }
    bool ok = true;
    shoe.primitives.resize(node.size());
    for (std::size_t i = 0; i < node.size(); ++i)
      ok = read_primitive(node[i], YamlReader::index(path, i), shoe.primitives[i]) && ok;
    for (std::size_t i = 0; i < shoe.primitives.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (!shoe.primitives[i].name.empty() && shoe.primitives[i].name == shoe.primitives[j].name) {
          r_.error(
              node[i]["name"], YamlReader::join(YamlReader::index(path, i), "name"),
              Phrase(CAPEK_PHRASE("shoe", "duplicate primitive name '%1' (also %2)"),
                     {shoe.primitives[i].name, YamlReader::index(path, j)}));
          ok = false;
          break;
        }
      }
    }
    if (!ok) return;
    shoe.mesh = tessellate_shoe(shoe.primitives);
    bool upper = false;
    for (const auto r : shoe.mesh.regions) upper = upper || r != ShoeRegion::Sole;
    if (!upper)
      r_.error(node, path,
               Phrase(CAPEK_PHRASE("shoe",
                                   "leave nothing but the sole to brush: no visible primitive outside the sole region")));
  }

  void read_mesh(const YAML::Node& node, const std::string& path, ShoeDescription& shoe) {
    if (!r_.expect_map(node, path, {"file"}, {"scale"})) return;
    double scale = 1;
    if (node["scale"]) {
      const auto s = r_.number(node, "scale", path);
      if (s && !(*s > 0))
        r_.error(node["scale"], YamlReader::join(path, "scale"),
                 Phrase(CAPEK_PHRASE("shoe", "must be positive, got %1"), {number_arg(*s)}));
      if (!s || !(*s > 0)) return;
      scale = *s;
    }
    const auto file = r_.string(node, "file", path);
    if (!file) return;
    if (file->empty()) {
      r_.error(node["file"], YamlReader::join(path, "file"), Phrase(CAPEK_PHRASE("shoe", "must not be empty")));
      return;
    }
    const std::filesystem::path p(*file);
    const std::string resolved =
        p.is_absolute() || base_dir_.empty() ? *file : (std::filesystem::path(base_dir_) / p).string();
    std::string error;
    auto mesh = load_mesh_file(resolved, &error, scale);
    if (!mesh) {
      r_.error(node["file"], YamlReader::join(path, "file"), error);
      return;
    }
    assign_regions(*mesh);
    shoe.mesh = std::move(*mesh);
    shoe.mesh_file = resolved;
  }

  YamlReader& r_;
  std::string base_dir_;
};

}  // namespace

Loaded<ShoeDescription> load_shoe_yaml_text(std::string_view text, const std::string& label,
                                            const std::string& base_dir) {
  YamlReader r(label);
  Loaded<ShoeDescription> out;
  if (const auto root = r.parse(text)) {
    ShoeDescription shoe;
    shoe.source = label;
    ShoeReader(r, base_dir).read(*root, shoe);
    if (!r.failed()) out.value = std::move(shoe);
  }
  out.errors = r.errors();
  return out;
}

Loaded<ShoeDescription> load_shoe_yaml_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return {std::nullopt, {ConfigError::cannot_open(path)}};
  return load_shoe_yaml_text(*text, path, std::filesystem::path(path).parent_path().string());
}

const ShoeDescription& builtin_shoe() {
  static const ShoeDescription shoe = [] {
    auto loaded = load_shoe_yaml_text(resources::builtin_shoe_yaml(), "<built-in resources/shoes/builtin.yaml>", "");
    // The embedded file is checked by the test suite; failing here is a build defect.
    if (!loaded.ok()) throw std::logic_error("built-in shoe invalid:\n" + loaded.error_text());
    loaded.value->source = "built-in";
    return *loaded.value;
  }();
  return shoe;
}

}  // namespace capek
