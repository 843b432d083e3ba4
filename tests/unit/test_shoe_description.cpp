// The shoe file: the built-in one is the primitives the cell builds, a scanned shoe loads with
// its regions, and each kind of bad file is refused with file:line:column and key path.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "mesh_bytes.hpp"
#include "shoe/shoe_description.hpp"
#include "shoe/tessellation.hpp"
#include "util/text_file.hpp"
#include "temp_dir.hpp"

namespace capek {
namespace {

const std::string kShipped = std::string(CAPEK_SOURCE_DIR) + "/resources/shoes/builtin.yaml";

const std::string kMeshShoe =
    "shoe:\n"
    "  name: scan\n"
    "  pose: {xyz_m: [0.6, 0.1, 0.2], rpy_deg: [0, 0, 90]}\n"
    "  mesh: {file: scan.ply, scale: 0.001}\n";

std::string mesh_edited(const std::string& from, const std::string& to) {
  std::string s = kMeshShoe;
  return s.replace(s.find(from), from.size(), to);
}

std::string shipped() {
  return read_text_file(kShipped).value();
}

std::string edited(const std::string& from, const std::string& to) {
  std::string s = shipped();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

Loaded<ShoeDescription> load(const std::string& text, const std::string& base_dir = "") {
  return load_shoe_yaml_text(text, "shoe.yaml", base_dir);
}

// The one error a bad file gives, checked for its key path, line and words.
void expect_error(const Loaded<ShoeDescription>& l, const std::string& path, int line, const std::string& words) {
  ASSERT_FALSE(l.ok());
  ASSERT_EQ(l.errors.size(), 1u) << l.error_text();
  EXPECT_EQ(l.errors[0].file, "shoe.yaml");
  EXPECT_EQ(l.errors[0].key_path, path) << l.error_text();
  if (line > 0) {
    EXPECT_EQ(l.errors[0].line, line) << l.error_text();
  }
  EXPECT_GT(l.errors[0].column, 0);
  EXPECT_NE(to_string(l.errors[0].message).find(words), std::string::npos) << l.error_text();
}

bool has_error(const Loaded<ShoeDescription>& l, const std::string& path, const std::string& words) {
  for (const auto& e : l.errors)
    if (e.key_path == path && to_string(e.message).find(words) != std::string::npos) return true;
  return false;
}

// A folder of its own for files a test writes, removed afterwards.
using test::TempDir;

TEST(ShoeDescription, TheBuiltinIsTheCellsPrimitives) {
  const ShoeDescription& s = builtin_shoe();
  EXPECT_EQ(s.name, "builtin");
  EXPECT_EQ(s.source, "built-in");
  EXPECT_TRUE(s.mesh_file.empty());
  EXPECT_TRUE(s.pose.translation().isApprox(Eigen::Vector3d(0.58, 0, 0.20)));
  // Toe to +y (builtin.yaml says why).
  EXPECT_TRUE(s.pose.linear().isApprox(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  const auto& expected = builtin_shoe_primitives();
  ASSERT_EQ(s.primitives.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(expected[i].name);
    EXPECT_EQ(s.primitives[i].name, expected[i].name);
    EXPECT_EQ(s.primitives[i].type, expected[i].type);
    EXPECT_EQ(s.primitives[i].half_size_m, expected[i].half_size_m);
    EXPECT_EQ(s.primitives[i].centre_m, expected[i].centre_m);
    EXPECT_EQ(s.primitives[i].region, expected[i].region);
  }
  // Its mesh is the primitives' tessellation, regions and all.
  const TriangleMesh m = tessellate_shoe(expected);
  EXPECT_EQ(s.mesh.triangles.size(), m.triangles.size());
  EXPECT_EQ(s.mesh.regions, m.regions);
  EXPECT_NEAR(s.mesh.total_area(), m.total_area(), 1e-12);

  // The file on disk is the one compiled in.
  const auto file = load_shoe_yaml_file(kShipped);
  ASSERT_TRUE(file.ok()) << file.error_text();
  EXPECT_EQ(file.value->source, kShipped);
  EXPECT_EQ(file.value->primitives.size(), expected.size());
}

TEST(ShoeDescription, AScannedShoeLoadsRelativeToItsFileWithRegions) {
  const TempDir dir;
  TriangleMesh mm = test::closed_box({140, 50, 50}, {0, 0, 50});  // a shoe-sized box in millimetres
  dir.write("scan.ply", test::ply_binary(mm, false));
  dir.write("shoe.yaml", kMeshShoe);
  const auto l = load_shoe_yaml_file((dir.path() / "shoe.yaml").string());
  ASSERT_TRUE(l.ok()) << l.error_text();
  const ShoeDescription& s = *l.value;
  EXPECT_EQ(s.name, "scan");
  EXPECT_TRUE(s.primitives.empty());
  EXPECT_EQ(s.mesh_file, (dir.path() / "scan.ply").string());
  EXPECT_NEAR(s.mesh.total_area(), 2 * (0.28 * 0.1 + 0.28 * 0.1 + 0.1 * 0.1), 1e-6) << "scaled to metres";
  ASSERT_EQ(s.mesh.regions.size(), s.mesh.triangles.size());
  EXPECT_NE(std::find(s.mesh.regions.begin(), s.mesh.regions.end(), ShoeRegion::Sole), s.mesh.regions.end());
  EXPECT_NE(std::find(s.mesh.regions.begin(), s.mesh.regions.end(), ShoeRegion::Heel), s.mesh.regions.end());
  EXPECT_TRUE((s.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY())) << "yaw 90°";
}

TEST(ShoeDescription, ABadMeshFileIsNamedAtTheFileKey) {
  const TempDir dir;
  const std::string yaml = kMeshShoe;
  const int line = line_of(yaml, "file:");
  // Missing.
  auto l = load(yaml, dir.str());
  expect_error(l, "shoe.mesh.file", line, (dir.path() / "scan.ply").string() + ": file not found");
  // Broken: the mesh loader's message, with the mesh file and its line.
  dir.write("scan.ply", "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nend_header\n");
  l = load(yaml, dir.str());
  expect_error(l, "shoe.mesh.file", line,
               (dir.path() / "scan.ply").string() + ":3: bad header: the vertex element has no scalar property 'y'");
  EXPECT_EQ(l.errors[0].to_string().rfind("shoe.yaml:" + std::to_string(line) + ":", 0), 0u) << l.error_text();
  // Wrong units: the loader's problem and the scale to write.
  dir.write("scan.ply", test::ply_ascii(test::closed_box({140, 50, 50}, {0, 0, 50})));
  l = load("shoe:\n  name: scan\n  pose: {xyz_m: [0.6, 0, 0.2], rpy_deg: [0, 0, 0]}\n  mesh: {file: scan.ply}\n",
           dir.str());
  expect_error(l, "shoe.mesh.file", 4, "scale: 0.001 would make it 0.28 m long");
  expect_error(load(mesh_edited("scale: 0.001", "scale: -1"), dir.str()), "shoe.mesh.scale", line,
               "must be positive, got -1");
  expect_error(load(mesh_edited("scale: 0.001", "scale: 0.001, units: mm"), dir.str()), "shoe.mesh.units", line,
               "unknown key");
  expect_error(load(mesh_edited("file: scan.ply", "file: ''"), dir.str()), "shoe.mesh.file", line,
               "must not be empty");
}

TEST(ShoeDescription, PrimitivesOrAMeshNeverBothNorNeither) {
  const std::string both = edited("  # mesh: {file: scan.ply, scale: 0.001}", "  mesh: {file: scan.ply}");
  expect_error(load(both), "shoe", line_of(shipped(), "  name: builtin"), "has both primitives and mesh");
  std::string neither = shipped();
  const auto from = neither.find("  primitives:");
  neither.erase(from, neither.find("  # Or, instead") - from);
  expect_error(load(neither), "shoe", 0, "needs primitives (boxes and ellipsoids) or a mesh");
  expect_error(load(edited("  primitives:\n", "  unused: 1\n  primitives:\n")), "shoe.unused",
               line_of(shipped(), "  primitives:"), "unknown key");
  std::string empty = shipped();
  const auto list = empty.find("  primitives:");
  empty.replace(list, empty.find("  # Or, instead") - list, "  primitives: []\n");
  expect_error(load(empty), "shoe.primitives", line_of(empty, "  primitives:"), "expected a list of at least one");
}

TEST(ShoeDescription, BadPrimitivesAreRefusedAtTheirPlace) {
  const std::string toe = "    - {name: toe, type: ellipsoid, half_size_m: [0.05, 0.045, 0.046]";
  const int toe_line = line_of(shipped(), toe);
  expect_error(load(edited("name: toe, type: ellipsoid", "name: toe, type: cylinder")), "shoe.primitives[1].type",
               toe_line, "expected box or ellipsoid, got 'cylinder'");
  expect_error(load(edited("half_size_m: [0.05, 0.045, 0.046]", "half_size_m: [0.05, 0, 0.046]")),
               "shoe.primitives[1].half_size_m[1]", toe_line, "must be positive, got 0");
  expect_error(load(edited("half_size_m: [0.05, 0.045, 0.046]", "half_size_m: [50, 0.045, 0.046]")),
               "shoe.primitives[1].half_size_m[0]", toe_line, "metres, not millimetres");
  expect_error(load(edited("half_size_m: [0.05, 0.045, 0.046]", "half_size_m: [0.05, 0.045]")),
               "shoe.primitives[1].half_size_m", toe_line, "expected exactly 3 entries, got 2");
  expect_error(load(edited("half_size_m: [0.05, 0.045, 0.046]", "half_size_m: [0.05, wide, 0.046]")),
               "shoe.primitives[1].half_size_m[1]", toe_line, "expected a number, got 'wide'");
  expect_error(load(edited("centre_m: [0.09, 0, 0.024], region: toe", "centre_m: [0.09, 0, 0.024], region: tongue")),
               "shoe.primitives[1].region", toe_line,
               "unknown region 'tongue' (expected sole, toe, vamp, quarters or heel)");
  expect_error(load(edited("centre_m: [0.09, 0, 0.024]", "centre_m: [90, 0, 35]")), "shoe.primitives[1].centre_m",
               toe_line, "metres, not millimetres");
  expect_error(load(edited("{name: toe, type", "{name: toe, colour: red, type")), "shoe.primitives[1].colour", toe_line,
               "unknown key");
  expect_error(load(edited("{name: toe, type", "{type")), "shoe.primitives[1].name", toe_line, "missing required key");
  expect_error(load(edited("{name: toe,", "{name: vamp,")), "shoe.primitives[2].name",
               line_of(shipped(), "    - {name: vamp"), "duplicate primitive name 'vamp' (also shoe.primitives[1])");
  expect_error(load(edited("{name: toe,", "{name: big toe,")), "shoe.primitives[1].name", toe_line,
               "must be letters, digits, _ or -");
  // Only a sole: nothing to brush.
  std::string sole_only = shipped();
  const auto second = sole_only.find("    - {name: toe");
  sole_only.erase(second, sole_only.find("  # Or, instead") - second);
  expect_error(load(sole_only), "shoe.primitives", 0, "nothing but the sole to brush");
}

TEST(ShoeDescription, BadNamesPosesAndDocumentsAreRefused) {
  const int pose_line = line_of(shipped(), "  pose:");
  expect_error(load(edited("xyz_m: [0.58, 0.0, 0.20]", "xyz_m: [620, 0, 200]")), "shoe.pose.xyz_m", pose_line,
               "within the arm's reach");
  const auto rpy = load(edited("rpy_deg: [0, 0, 90]", "rpy: [0, 0, 90]"));
  EXPECT_TRUE(has_error(rpy, "shoe.pose.rpy", "unknown key")) << rpy.error_text();
  EXPECT_TRUE(has_error(rpy, "shoe.pose.rpy_deg", "missing required key")) << rpy.error_text();
  expect_error(load(edited("name: builtin", "name: ''")), "shoe.name", line_of(shipped(), "  name: builtin"),
               "must not be empty");
  expect_error(load("shoe: [1, 2]\n"), "shoe", 1, "expected a map of keys");
  const auto shoes = load("shoes: {}\n");
  EXPECT_TRUE(has_error(shoes, "shoes", "unknown key")) << shoes.error_text();
  EXPECT_TRUE(has_error(shoes, "shoe", "missing required key")) << shoes.error_text();
  const auto syntax = load("shoe: {name: a\n");
  ASSERT_FALSE(syntax.ok());
  EXPECT_NE(to_string(syntax.errors[0].message).find("YAML syntax error"), std::string::npos);
  const auto missing = load_shoe_yaml_file("/nowhere/shoe.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.errors[0].to_string(), "/nowhere/shoe.yaml: cannot open the file");
}

}  // namespace
}  // namespace capek
