// The tool the controller believes is on the flange: the shipped files load with the thesis's
// masses, the gravity wrench has the sign the external-torque estimate reads, and every kind of
// bad tool file is refused with its file:line:column and key path.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "allocation_counter.hpp"
#include "control/filters.hpp"
#include "control/tool.hpp"
#include "model/forward_kinematics.hpp"
#include "model/pseudo_inverse.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

const std::string kTools = std::string(CAPEK_SOURCE_DIR) + "/resources/tools/";

std::string brush_text() {
  return read_text_file(kTools + "brush.yaml").value();
}

// Replaces the first occurrence of `from` in the shipped brush.yaml.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = brush_text();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The 1-based line of brush.yaml holding `needle`, so the tests survive edits of its comments.
int line_of(const std::string& needle) {
  const std::string s = brush_text();
  const auto at = s.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

bool has_error(const Loaded<ToolDescription>& l, const std::string& path, int line, const std::string& words) {
  for (const auto& e : l.errors)
    if (e.key_path == path && (line == 0 || e.line == line) && to_string(e.message).find(words) != std::string::npos)
      return true;
  return false;
}

// The thesis's working pose P3 = P4 (9.4): the flange faces down.
const JointVector kP3 = (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();
const Eigen::Matrix3d kFacingDown = Eigen::Vector3d(-1, 1, -1).asDiagonal();

TEST(Tool, ShippedFilesLoadWithTheThesisMasses) {
  const auto brush = load_tool_yaml_file(kTools + "brush.yaml");
  ASSERT_TRUE(brush.ok()) << brush.error_text();
  EXPECT_EQ(brush.value->name, "brush");
  ASSERT_EQ(brush.value->parts.size(), 2u);
  EXPECT_EQ(brush.value->parts[0].name, "flange");
  EXPECT_DOUBLE_EQ(brush.value->parts[0].mass_kg, 0.346);  // thesis 2.8
  EXPECT_DOUBLE_EQ(brush.value->parts[1].mass_kg, 2.645);  // thesis 6.2
  EXPECT_NEAR(brush.value->total_mass(), 2.991, 1e-12);
  EXPECT_TRUE(brush.value->brush_on_offset.isZero()) << "zero until calibrated";
  // The lab's first guesses lie on the flange axis (the simulated tool's true ones do not).
  EXPECT_NEAR(brush.value->com().head<2>().norm(), 0, 1e-15);
  EXPECT_NEAR(brush.value->com().z(), (0.346 * 0.015 + 2.645 * 0.09) / 2.991, 1e-12);

  const auto flange = load_tool_yaml_file(kTools + "flange.yaml");
  ASSERT_TRUE(flange.ok()) << flange.error_text();
  EXPECT_NEAR(flange.value->total_mass(), 0.346, 1e-12);
  EXPECT_NEAR(ToolCompensation(*flange.value).gravity_wrench(kFacingDown)[2], -3.394, 1e-3);  // thesis 2.8

  const auto none = load_tool_yaml_file(kTools + "none.yaml");
  ASSERT_TRUE(none.ok()) << none.error_text();
  EXPECT_TRUE(none.value->parts.empty());
  EXPECT_EQ(none.value->total_mass(), 0);
  EXPECT_TRUE(none.value->com().isZero());
}

TEST(Tool, TheBuiltInIsTheShippedBrushFile) {
  const ToolDescription& b = ToolDescription::builtin();
  const auto file = load_tool_yaml_file(kTools + "brush.yaml");
  ASSERT_TRUE(file.ok()) << file.error_text();
  EXPECT_EQ(b.name, file.value->name);
  ASSERT_EQ(b.parts.size(), file.value->parts.size());
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    EXPECT_EQ(b.parts[i].name, file.value->parts[i].name);
    EXPECT_EQ(b.parts[i].mass_kg, file.value->parts[i].mass_kg);
    EXPECT_EQ(b.parts[i].com_m, file.value->parts[i].com_m);
  }
  EXPECT_EQ(b.brush_on_offset, file.value->brush_on_offset);
  EXPECT_NEAR(b.total_mass(), 2.991, 1e-12);
  const ToolDescription n = ToolDescription::none();
  EXPECT_EQ(n.name, "none");
  EXPECT_TRUE(n.parts.empty());
}

TEST(Tool, TheThesisWorkingPoseFacesDown) {
  // So that the R used below is the flange orientation of thesis 9.4–9.6 (P3, P4; P5 adds q7).
  const KinematicState s = forward_kinematics(RobotDescription::builtin(), kP3);
  EXPECT_TRUE(s.flange.linear().isApprox(kFacingDown, 1e-3)) << s.flange.linear();
}

TEST(Tool, GravityWrenchFacingDown) {
  const ToolCompensation comp(ToolDescription::builtin());
  const Wrench g = comp.gravity_wrench(kFacingDown);
  // 3.394 N + 25.947 N on z (thesis 9.6): 2.991 kg · 9.81.
  EXPECT_NEAR(g[0], 0, 1e-12);
  EXPECT_NEAR(g[1], 0, 1e-12);
  EXPECT_NEAR(g[2], -29.34171, 1e-9);
  const Eigen::Vector3d expected_moment = (kFacingDown * ToolDescription::builtin().com()).cross(g.head<3>());
  EXPECT_TRUE(g.tail<3>().isApprox(expected_moment, 1e-12) || g.tail<3>().norm() < 1e-12) << g.transpose();
  EXPECT_LT(g.tail<3>().norm(), 1e-12) << "a centre of mass on the axis of a vertical flange has no lever";
}

TEST(Tool, GravityMomentIsTheSumOverPartsAtAnyOrientation) {
  // The simulated tool's true, off-axis centres of mass (resources/sim/cell.yaml), as a test case.
  ToolDescription t;
  t.name = "off-axis";
  t.parts = {{"flange", 0.346, {0.002, -0.001, 0.018}}, {"brush_motor", 2.645, {0.025, 0.025, 0.085}}};
  const ToolCompensation comp(t);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  for (const Eigen::Matrix3d& r :
       {Eigen::Matrix3d(kFacingDown),
        Eigen::Matrix3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix()),
        Eigen::Matrix3d(forward_kinematics(RobotDescription::builtin(), kP3).flange.linear())}) {
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const auto& p : t.parts) moment += (r * p.com_m).cross(p.mass_kg * gravity);
    const Wrench g = comp.gravity_wrench(r);
    EXPECT_TRUE(g.head<3>().isApprox(t.total_mass() * gravity, 1e-14));
    EXPECT_TRUE(g.tail<3>().isApprox(moment, 1e-12)) << g.tail<3>().transpose() << " vs " << moment.transpose();
    EXPECT_TRUE(g.tail<3>().isApprox((r * t.com()).cross(g.head<3>()), 1e-12));
  }
  // Facing down, the off-axis centre of mass has a lever: the moment is not zero.
  EXPECT_GT(comp.gravity_wrench(kFacingDown).tail<3>().norm(), 0.5);
}

TEST(Tool, CompensatingTheWeightAloneLeavesNothing) {
  ToolDescription t = ToolDescription::builtin();
  t.parts[1].com_m = {0.025, 0.025, 0.085};
  t.brush_on_offset << 0.35, 0.02, -0.25, 0.01, -0.02, 0.15;  // flange frame
  const ToolCompensation comp(t);
  const Eigen::Matrix3d r = forward_kinematics(RobotDescription::builtin(), kP3).flange.linear();

  EXPECT_LT(comp.compensate(comp.gravity_wrench(r), r, false).norm(), 1e-12);
  // Brush on: its offset turns with the flange.
  const Wrench on = comp.gravity_wrench(r) + rotate_wrench(r, t.brush_on_offset);
  EXPECT_LT(comp.compensate(on, r, true).norm(), 1e-12);
  EXPECT_TRUE(comp.compensate(on, r, false).isApprox(rotate_wrench(r, t.brush_on_offset), 1e-12));
  // Facing down, R flips x and z of the flange-frame offset; with the weight alone in the raw
  // wrench, switching the brush on leaves minus that rotated offset.
  const Wrench down = comp.compensate(comp.gravity_wrench(kFacingDown), kFacingDown, true);
  const Wrench expected = -(Wrench() << -0.35, 0.02, 0.25, -0.01, -0.02, -0.15).finished();
  EXPECT_TRUE(down.isApprox(expected, 1e-12)) << down.transpose();

  // No tool: the raw wrench passes unchanged.
  const ToolCompensation nothing(ToolDescription::none());
  const Wrench raw = (Wrench() << 1, 2, 3, 4, 5, 6).finished();
  EXPECT_EQ(nothing.compensate(raw, r, true), raw);
  EXPECT_EQ(ToolCompensation().compensate(raw, r, false), raw);
}

TEST(Tool, SignConventionMatchesTheExternalTorqueEstimate) {
  // A weight on the flange is an external force F = m·g; the joints feel τ_ext = Jᵀ F and the loop
  // estimates (Jᵀ)⁺ τ_ext. Subtracting the gravity wrench from that estimate leaves ~0.
  const ToolCompensation comp(ToolDescription::builtin());
  for (const JointVector& q : {kP3, JointVector((JointVector() << 0.3, 0.5, -0.2, -1.2, 0.4, 1.1, -0.7).finished())}) {
    const KinematicState s = forward_kinematics(RobotDescription::builtin(), q);
    const Jacobian j = flange_jacobian(s);
    const Eigen::Matrix3d r = s.flange.linear();
    const JointVector tau_ext = j.transpose() * comp.gravity_wrench(r);
    PseudoInverses p;
    damped_pseudo_inverses(j, DampingSettings{}, p);
    ASSERT_EQ(p.damping, 0) << "far from singularities the estimate is exact";
    const Wrench raw = p.jt_pinv * tau_ext;
    EXPECT_NEAR(raw[2], -29.34171, 1e-9);
    EXPECT_LT(comp.compensate(raw, r, false).norm(), 1e-9);
  }
}

TEST(Tool, CompensationDoesNotAllocate) {
  const ToolCompensation comp(ToolDescription::builtin());
  const Eigen::Matrix3d r = kFacingDown;
  Wrench sink = Wrench::Zero();
  const long before = test::allocation_count();
  for (int i = 0; i < 100; ++i) {
    sink += comp.gravity_wrench(r);
    sink += comp.compensate(sink, r, i % 2 == 0);
  }
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_TRUE(sink.allFinite());
}

// ----------------------------------------------------------------------------- bad tool files

TEST(ToolYaml, NegativeAndZeroMassesAreRefusedWithTheirPlace) {
  const auto l = load_tool_yaml_text(edited("mass_kg: 2.645", "mass_kg: -2.645"), "brush.yaml");
  ASSERT_FALSE(l.ok());
  ASSERT_EQ(l.errors.size(), 1u) << l.error_text();
  EXPECT_EQ(l.errors[0].key_path, "tool.parts[1].mass_kg");
  EXPECT_EQ(l.errors[0].line, line_of("mass_kg: 2.645"));
  EXPECT_EQ(l.errors[0].column, 16);
  EXPECT_EQ(l.errors[0].to_string(), "brush.yaml:" + std::to_string(line_of("mass_kg: 2.645")) +
                                         ":16: tool.parts[1].mass_kg: must be positive, got -2.645");
  const auto zero = load_tool_yaml_text(edited("mass_kg: 0.346", "mass_kg: 0"), "f");
  EXPECT_TRUE(has_error(zero, "tool.parts[0].mass_kg", line_of("mass_kg: 0.346"), "positive")) << zero.error_text();
}

TEST(ToolYaml, UnknownKeysAreRefused) {
  const auto part = load_tool_yaml_text(edited("      com_m: [0.0, 0.0, 0.09]",
                                               "      com_m: [0.0, 0.0, 0.09]\n"
                                               "      colour: red"),
                                        "f");
  EXPECT_TRUE(has_error(part, "tool.parts[1].colour", line_of("com_m: [0.0, 0.0, 0.09]") + 1, "unknown key"))
      << part.error_text();
  const auto top = load_tool_yaml_text(edited("  name: brush", "  name: brush\n  payload_kg: 3"), "f");
  EXPECT_TRUE(has_error(top, "tool.payload_kg", line_of("  name: brush") + 1, "unknown key")) << top.error_text();
  const auto offset = load_tool_yaml_text(edited("force_n:", "forces_n:"), "f");
  EXPECT_TRUE(has_error(offset, "tool.brush_on_offset.forces_n", line_of("force_n:"), "unknown key"))
      << offset.error_text();
  EXPECT_TRUE(has_error(offset, "tool.brush_on_offset.force_n", line_of("brush_on_offset:") + 1, "missing"))
      << offset.error_text();
  const auto root = load_tool_yaml_text("tools: {}\n", "f");
  EXPECT_TRUE(has_error(root, "tools", 1, "unknown key")) << root.error_text();
  EXPECT_TRUE(has_error(root, "tool", 0, "missing")) << root.error_text();
}

TEST(ToolYaml, NonFiniteAndMalformedNumbersAreRefused) {
  const auto nan = load_tool_yaml_text(edited("com_m: [0.0, 0.0, 0.09]", "com_m: [0.0, .nan, 0.09]"), "f");
  EXPECT_TRUE(has_error(nan, "tool.parts[1].com_m[1]", line_of("com_m: [0.0, 0.0, 0.09]"), "finite"))
      << nan.error_text();
  const auto inf = load_tool_yaml_text(edited("mass_kg: 0.346", "mass_kg: .inf"), "f");
  EXPECT_TRUE(has_error(inf, "tool.parts[0].mass_kg", line_of("mass_kg: 0.346"), "finite")) << inf.error_text();
  const auto text = load_tool_yaml_text(edited("mass_kg: 0.346", "mass_kg: heavy"), "f");
  EXPECT_TRUE(has_error(text, "tool.parts[0].mass_kg", line_of("mass_kg: 0.346"), "expected a number"))
      << text.error_text();
  const auto short_com = load_tool_yaml_text(edited("com_m: [0.0, 0.0, 0.015]", "com_m: [0.0, 0.015]"), "f");
  EXPECT_TRUE(has_error(short_com, "tool.parts[0].com_m", line_of("com_m: [0.0, 0.0, 0.015]"), "exactly 3"))
      << short_com.error_text();
  const auto mm = load_tool_yaml_text(edited("com_m: [0.0, 0.0, 0.09]", "com_m: [0.0, 0.0, 90]"), "f");
  EXPECT_TRUE(has_error(mm, "tool.parts[1].com_m", line_of("com_m: [0.0, 0.0, 0.09]"), "millimetres"))
      << mm.error_text();
  const auto offset = load_tool_yaml_text(edited("moment_nm: [0.0, 0.0, 0.0]", "moment_nm: [0.0, 0.0, .nan]"), "f");
  EXPECT_TRUE(has_error(offset, "tool.brush_on_offset.moment_nm[2]", line_of("moment_nm:"), "finite"))
      << offset.error_text();
}

TEST(ToolYaml, PartNamesMustBeUniqueAndPresent) {
  const auto dup = load_tool_yaml_text(edited("- name: brush_motor", "- name: flange"), "f");
  ASSERT_FALSE(dup.ok());
  EXPECT_TRUE(has_error(dup, "tool.parts[1].name", line_of("- name: brush_motor"), "duplicate part name 'flange'"))
      << dup.error_text();
  EXPECT_NE(dup.error_text().find("also tool.parts[0]"), std::string::npos) << dup.error_text();
  const auto empty = load_tool_yaml_text(edited("- name: brush_motor", "- name: ''"), "f");
  EXPECT_TRUE(has_error(empty, "tool.parts[1].name", line_of("- name: brush_motor"), "empty")) << empty.error_text();
  const auto missing = load_tool_yaml_text(edited("- name: brush_motor\n      mass_kg", "- mass_kg"), "f");
  EXPECT_TRUE(has_error(missing, "tool.parts[1].name", 0, "missing")) << missing.error_text();
  const auto no_tool_name = load_tool_yaml_text(edited("  name: brush", "  name: ''"), "f");
  EXPECT_TRUE(has_error(no_tool_name, "tool.name", line_of("  name: brush"), "empty")) << no_tool_name.error_text();
}

TEST(ToolYaml, PartCountAndTotalMassAreBounded) {
  std::string five = "tool:\n  name: many\n  parts:\n";
  for (int i = 0; i < 5; ++i) five += "    - {name: p" + std::to_string(i) + ", mass_kg: 0.1, com_m: [0, 0, 0]}\n";
  const auto many = load_tool_yaml_text(five, "f");
  EXPECT_TRUE(has_error(many, "tool.parts", 4, "at most 4 parts, got 5")) << many.error_text();
  const auto heavy = load_tool_yaml_text(edited("mass_kg: 2.645", "mass_kg: 6.9"), "f");
  EXPECT_TRUE(has_error(heavy, "tool.parts", line_of("- name: flange"), "payload")) << heavy.error_text();
  const auto not_list = load_tool_yaml_text("tool:\n  name: x\n  parts: {a: 1}\n", "f");
  EXPECT_TRUE(has_error(not_list, "tool.parts", 3, "expected a list")) << not_list.error_text();
}

TEST(ToolYaml, EveryErrorIsReportedAtOnceAndSyntaxAndFilesToo) {
  std::string s = edited("mass_kg: 2.645", "mass_kg: -1");
  s.replace(s.find("com_m: [0.0, 0.0, 0.015]"), 24, "com_m: [0.0, .nan, 0.015]");
  s.replace(s.find("- name: brush_motor"), 19, "- name: flange");
  const auto l = load_tool_yaml_text(s, "f");
  EXPECT_EQ(l.errors.size(), 3u) << l.error_text();
  EXPECT_FALSE(l.value.has_value());

  const auto syntax = load_tool_yaml_text("tool:\n  parts: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(syntax.ok());
  EXPECT_NE(to_string(syntax.errors[0].message).find("syntax"), std::string::npos);
  EXPECT_GT(syntax.errors[0].line, 0);
  const auto none = load_tool_yaml_file("/nonexistent/tool.yaml");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.errors[0].to_string().find("/nonexistent/tool.yaml: cannot open"), std::string::npos);
  EXPECT_FALSE(load_tool_yaml_text("", "e.yaml").ok());
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {
// d'Alembert: a tool accelerating with g (free fall) pulls on nothing; accelerating up at a reads
// as m(g − a), more weight.
TEST(ToolCompensation, AcceleratingToolReadsAsMoreOrLessWeight) {
  const ToolCompensation c(ToolDescription::builtin());
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  EXPECT_LT(c.load_wrench(r, Eigen::Vector3d(0, 0, kGravityZ)).norm(), 1e-12);
  const Wrench up = c.load_wrench(r, Eigen::Vector3d(0, 0, 2.0));
  EXPECT_NEAR(up[2], c.mass_kg() * (kGravityZ - 2.0), 1e-12);
  // The compensation of a reading taken while accelerating leaves nothing.
  const Eigen::Vector3d a(1.5, -0.5, 3.0);
  EXPECT_LT(c.compensate(c.load_wrench(r, a), r, false, a).norm(), 1e-12);
}

TEST(SecondDifference, AccelerationOfAParabolaAndBoundedAfterAJump) {
  SecondDifference d;
  const double t = 0.01;
  for (int k = 0; k < 5; ++k) d.push(Eigen::Vector3d(0.5 * 2.0 * (k * t) * (k * t), 0, 0), t);
  EXPECT_NEAR(d.value().x(), 2.0, 1e-9);
  d.push(Eigen::Vector3d(1.0, 0, 0), t);  // a 1 m jump in one period
  EXPECT_LE(d.value().x(), d.limit);
  d.push(Eigen::Vector3d(NAN, 0, 0), t);
  EXPECT_TRUE(d.value().isZero());
}
}  // namespace
}  // namespace capek
