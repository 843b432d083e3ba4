// The robot description loader: the built-in file is the shipped file, and every kind of
// bad input is reported with file:line:column and key path, changing nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "config/robot_yaml.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

const std::string kShipped = std::string(CAPEK_SOURCE_DIR) + "/resources/robots/iiwa7.yaml";

std::string shipped_text() {
  return read_text_file(kShipped).value();
}

// Replaces the first occurrence of `from` in the shipped file.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = shipped_text();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The 1-based line of the shipped file holding `needle` (its n-th occurrence), so the tests
// need no line numbers of their own and survive edits of the file's comments.
int line_of(const std::string& needle, int occurrence = 1) {
  const std::string s = shipped_text();
  std::size_t at = std::string::npos;
  for (int i = 0; i < occurrence; ++i) at = s.find(needle, at == std::string::npos ? 0 : at + 1);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

bool has_error(const Loaded<RobotDescription>& l, const std::string& path, int line, const std::string& words) {
  for (const auto& e : l.errors)
    if (e.key_path == path && (line == 0 || e.line == line) && to_string(e.message).find(words) != std::string::npos)
      return true;
  return false;
}

TEST(RobotYaml, ShippedFileLoadsAndEqualsTheBuiltIn) {
  const auto l = load_robot_yaml_file(kShipped);
  ASSERT_TRUE(l.ok()) << l.error_text();
  const RobotDescription& b = RobotDescription::builtin();
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(l.value->joints[i].d_m, b.joints[i].d_m);
    EXPECT_EQ(l.value->joints[i].alpha_rad, b.joints[i].alpha_rad);
    EXPECT_EQ(l.value->joints[i].position_max_rad, b.joints[i].position_max_rad);
    EXPECT_EQ(l.value->joints[i].velocity_max_rad_s, b.joints[i].velocity_max_rad_s);
    EXPECT_EQ(l.value->joints[i].torque_max_nm, b.joints[i].torque_max_nm);
  }
  // The thesis's table 2.2/2.3, as a reading check of the file.
  EXPECT_DOUBLE_EQ(b.joints[0].d_m, 0.34);
  EXPECT_DOUBLE_EQ(b.joints[6].d_m, 0.126);
  EXPECT_NEAR(b.joints[0].velocity_max_rad_s, 98 * kPi / 180, 1e-15);
  EXPECT_NEAR(b.joints[6].position_max_rad, 175 * kPi / 180, 1e-15);
  EXPECT_TRUE(b.flange_from_frame7.isApprox(Pose::Identity()));
  ASSERT_TRUE(b.has_inertials());
  EXPECT_DOUBLE_EQ(b.joints[0].inertial->mass_kg, 3.394011);
  EXPECT_DOUBLE_EQ(b.joints[1].inertial->inertia_kgm2(1, 2), 0.005889);  // yz lands off the diagonal
  EXPECT_DOUBLE_EQ(b.joints[6].inertial->com_m.z(), -0.021218);
}

TEST(RobotYaml, NegativeVelocityLimitIsReportedWithItsPlace) {
  const auto l = load_robot_yaml_text(edited("velocity_max_deg_s: 100", "velocity_max_deg_s: -100"), "robot.yaml");
  EXPECT_FALSE(l.ok());
  ASSERT_EQ(l.errors.size(), 1u) << l.error_text();
  EXPECT_EQ(l.errors[0].key_path, "robot.joints[2].limits.velocity_max_deg_s");
  const int line = line_of("velocity_max_deg_s: 100");
  EXPECT_EQ(l.errors[0].line, line);
  EXPECT_EQ(l.errors[0].column, 83);
  const std::string expected =
      "robot.yaml:" + std::to_string(line) + ":83: robot.joints[2].limits.velocity_max_deg_s: must be positive";
  EXPECT_EQ(l.errors[0].to_string(), expected);
}

TEST(RobotYaml, EveryErrorIsReportedAtOnce) {
  std::string s = edited("d_m: 0.40, ", "d_m: .nan, ");
  s.replace(s.find("torque_max_nm: 40}"), 18, "torque_max_nm: 0}");
  s.replace(s.find("a_m: 0.0, alpha_deg: 90"), 23, "a_m: abc, alpha_deg: 90");
  s.replace(s.find("mass_kg: 1.529239"), 17, "mass_kg: -1.529239");
  const auto l = load_robot_yaml_text(s, "f.yaml");
  EXPECT_FALSE(l.value.has_value());
  EXPECT_TRUE(has_error(l, "robot.joints[2].dh.d_m", line_of("d_m: 0.40"), "finite")) << l.error_text();
  EXPECT_TRUE(has_error(l, "robot.joints[5].limits.torque_max_nm", line_of("torque_max_nm: 40}"), "positive"))
      << l.error_text();
  EXPECT_TRUE(has_error(l, "robot.joints[1].dh.a_m", line_of("a_m: 0.0, alpha_deg: 90"), "expected a number"))
      << l.error_text();
  EXPECT_TRUE(has_error(l, "robot.joints[4].inertial.mass_kg", line_of("mass_kg: 1.529239"), "positive"))
      << l.error_text();
  EXPECT_EQ(l.errors.size(), 4u) << l.error_text();
}

TEST(RobotYaml, UnknownAndMissingKeys) {
  const auto unknown = load_robot_yaml_text(edited("torque_max_nm: 176}", "torque_max_nm: 176, colour: red}"), "f");
  EXPECT_TRUE(has_error(unknown, "robot.joints[0].limits.colour", line_of("torque_max_nm: 176}"), "unknown key"))
      << unknown.error_text();
  const auto missing = load_robot_yaml_text(edited("a_m: 0.0, alpha_deg: -90, theta", "alpha_deg: -90, theta"), "f");
  EXPECT_TRUE(has_error(missing, "robot.joints[0].dh.a_m", line_of("d_m: 0.34"), "missing")) << missing.error_text();
  // The inertial block is optional (kinematics need none), but never half there.
  const auto no_inertia = load_robot_yaml_text(edited("com_m: [0, 0.069201, -0.034819], ", ""), "f");
  EXPECT_TRUE(has_error(no_inertia, "robot.joints[0].inertial.com_m", line_of("mass_kg: 3.394011"), "missing"))
      << no_inertia.error_text();
  const auto unphysical = load_robot_yaml_text(
      edited("[0.021383, 0.007563, 0.020403, 0, 0, -0.003797]", "[0.021383, 0.007563, 0.09, 0, 0, 0]"), "f");
  EXPECT_TRUE(has_error(unphysical, "robot.joints[0].inertial.inertia_kgm2", line_of("mass_kg: 3.394011"), "triangle"))
      << unphysical.error_text();
  const auto top = load_robot_yaml_text("robots: {}\n", "f");
  EXPECT_TRUE(has_error(top, "robots", 1, "unknown key")) << top.error_text();
  EXPECT_TRUE(has_error(top, "robot", 0, "missing")) << top.error_text();
}

TEST(RobotYaml, WrongJointCountAndLimits) {
  std::string s = shipped_text();
  const auto a7 = s.find("    - name: A7");
  s.erase(a7, s.find("  # The flange") - a7);
  const auto six = load_robot_yaml_text(s, "f");
  EXPECT_TRUE(has_error(six, "robot.joints", line_of("- name: A1"), "exactly 7 entries, got 6")) << six.error_text();
  const auto inverted = load_robot_yaml_text(
      edited("position_min_deg: -170, position_max_deg: 170", "position_min_deg: 170, position_max_deg: -170"), "f");
  EXPECT_TRUE(has_error(inverted, "robot.joints[0].limits.position_max_deg", line_of("torque_max_nm: 176}"), "greater"))
      << inverted.error_text();
  const auto flange = load_robot_yaml_text(edited("xyz_m: [0, 0, 0]", "xyz_m: [0, 0]"), "f");
  EXPECT_TRUE(has_error(flange, "robot.flange.xyz_m", line_of("xyz_m:"), "exactly 3")) << flange.error_text();
}

TEST(RobotYaml, SyntaxErrorsAndUnreadableFiles) {
  const auto syntax = load_robot_yaml_text("robot:\n  joints: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(syntax.ok());
  EXPECT_NE(to_string(syntax.errors[0].message).find("syntax"), std::string::npos);
  EXPECT_GT(syntax.errors[0].line, 0);
  const auto none = load_robot_yaml_file("/nonexistent/robot.yaml");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.errors[0].to_string().find("/nonexistent/robot.yaml: cannot open"), std::string::npos);
  const auto scalar = load_robot_yaml_text("42\n", "s.yaml");
  EXPECT_FALSE(scalar.ok());
  const auto empty = load_robot_yaml_text("", "e.yaml");
  EXPECT_FALSE(empty.ok());
}

TEST(RobotYaml, AFlangeOffsetMovesTheFlangeFrame) {
  const auto l = load_robot_yaml_text(edited("xyz_m: [0, 0, 0]", "xyz_m: [0, 0, 0.05]"), "f");
  ASSERT_TRUE(l.ok()) << l.error_text();
  EXPECT_DOUBLE_EQ(l.value->flange_from_frame7.translation().z(), 0.05);
}

}  // namespace
}  // namespace capek
