// The cell settings file: validated whole, every error at its place, nothing half-applied.
#include <gtest/gtest.h>

#include "config/io_box.hpp"
#include "sim/cell_settings.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

const std::string kShipped = std::string(CAPEK_SOURCE_DIR) + "/resources/sim/cell.yaml";

std::string edited(const std::string& from, const std::string& to) {
  std::string s = read_text_file(kShipped).value();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

const ConfigError* find(const Loaded<CellSettings>& l, const std::string& path) {
  for (const auto& e : l.errors)
    if (e.key_path == path) return &e;
  return nullptr;
}

TEST(CellSettings, ShippedFileIsTheBuiltIn) {
  const auto l = load_cell_yaml_file(kShipped);
  ASSERT_TRUE(l.ok()) << l.error_text();
  const CellSettings& b = CellSettings::builtin();
  EXPECT_EQ(l.value->kp_nm_per_rad, b.kp_nm_per_rad);
  EXPECT_DOUBLE_EQ(b.flange.mass_kg, 0.346);       // thesis 2.8
  EXPECT_DOUBLE_EQ(b.brush_motor.mass_kg, 2.645);  // thesis 6.2
  EXPECT_NEAR(b.brush_frequency_hz(), 24.6, 1e-12);
  EXPECT_EQ(b.substeps(), 10);
  EXPECT_NEAR(b.motor_axis().norm(), 1, 1e-15);
}

TEST(CellSettings, NegativeMassIsRefusedAtItsPlace) {
  const auto l = load_cell_yaml_text(edited("brush_motor: {mass_kg: 2.645", "brush_motor: {mass_kg: -2.645"), "c.yaml");
  EXPECT_FALSE(l.ok());
  const ConfigError* e = find(l, "cell.tool.brush_motor.mass_kg");
  ASSERT_NE(e, nullptr) << l.error_text();
  EXPECT_GT(e->line, 0);
  EXPECT_NE(e->to_string().find("c.yaml:"), std::string::npos);
}

TEST(CellSettings, EveryKindOfMistakeIsReported) {
  std::string s = edited("period_s: 0.01 ", "period_s: 0.0015 ");
  s.replace(s.find("stiffness_n_per_m: 8000"), 23, "stiffness_n_per_m: 50000");
  s.replace(s.find("spinup_s: 0.3"), 13, "spinup_s: 0.3\n    colour: blue");
  s.replace(s.find("[0.08, 0.08,"), 12, "[0.08, nan,");
  const auto l = load_cell_yaml_text(s, "c.yaml");
  EXPECT_FALSE(l.ok());
  EXPECT_NE(find(l, "cell.physics.period_s"), nullptr) << l.error_text();
  EXPECT_NE(find(l, "cell.shoe.stiffness_n_per_m"), nullptr) << l.error_text();
  EXPECT_NE(find(l, "cell.brush.colour"), nullptr) << l.error_text();
  EXPECT_NE(find(l, "cell.sensors.torque_noise_nm[1]"), nullptr) << l.error_text();
}

TEST(CellSettings, ShoeOutOfReachAndMissingSections) {
  const auto far = load_cell_yaml_text(edited("xyz_m: [0.62, 0.0, 0.20]", "xyz_m: [1.5, 0.0, 0.20]"), "c");
  EXPECT_NE(find(far, "cell.shoe.xyz_m"), nullptr) << far.error_text();
  const auto missing = load_cell_yaml_text("cell:\n  physics: {timestep_s: 0.001, period_s: 0.01}\n", "c");
  EXPECT_NE(find(missing, "cell.servo"), nullptr) << missing.error_text();
  EXPECT_FALSE(load_cell_yaml_file("/nonexistent.yaml").ok());
}

TEST(CellSettings, ShoeShiftIsReadAndTheActualPoseMovesAndTurnsAboutTheSolesCentre) {
  EXPECT_EQ(CellSettings::builtin().shoe_shift_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(CellSettings::builtin().shoe_shift_yaw_rad, 0.0);
  EXPECT_TRUE(CellSettings::builtin().actual_shoe_pose().isApprox(CellSettings::builtin().shoe_pose, 1e-15));
  const auto l = load_cell_yaml_text(
      edited("shift: {xyz_m: [0, 0, 0], yaw_deg: 0}", "shift: {xyz_m: [0.03, -0.02, 0.01], yaw_deg: 20}"), "c.yaml");
  ASSERT_TRUE(l.ok()) << l.error_text();
  const CellSettings& s = *l.value;
  EXPECT_TRUE(s.shoe_shift_m.isApprox(Eigen::Vector3d(0.03, -0.02, 0.01)));
  EXPECT_NEAR(s.shoe_shift_yaw_rad, deg_to_rad(20), 1e-15);
  // The plan's pose is untouched; the actual one has the sole's centre moved by the shift …
  EXPECT_TRUE(s.shoe_pose.translation().isApprox(Eigen::Vector3d(0.62, 0, 0.2)));
  const Pose actual = s.actual_shoe_pose();
  EXPECT_TRUE(actual.translation().isApprox(Eigen::Vector3d(0.65, -0.02, 0.21), 1e-12));
  // … and the toe (+x of the shoe) turned 20° about the vertical through it.
  const Eigen::Vector3d toe = actual * Eigen::Vector3d(0.1, 0, 0) - actual.translation();
  EXPECT_NEAR(std::atan2(toe.y(), toe.x()), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(toe.z(), 0, 1e-15);
  // Each key alone is enough.
  const auto yaw_only =
      load_cell_yaml_text(edited("shift: {xyz_m: [0, 0, 0], yaw_deg: 0}", "shift: {yaw_deg: -5}"), "c");
  ASSERT_TRUE(yaw_only.ok()) << yaw_only.error_text();
  EXPECT_EQ(yaw_only.value->shoe_shift_m, Eigen::Vector3d::Zero());
  EXPECT_NEAR(yaw_only.value->shoe_shift_yaw_rad, deg_to_rad(-5), 1e-15);
}

TEST(CellSettings, ShoeShiftBeyondItsLimitsIsRefusedAtItsPlace) {
  const std::string zero = "shift: {xyz_m: [0, 0, 0], yaw_deg: 0}";
  const auto far = load_cell_yaml_text(edited(zero, "shift: {xyz_m: [0, 0.15, 0], yaw_deg: 0}"), "c.yaml");
  EXPECT_FALSE(far.ok());
  const ConfigError* e = find(far, "cell.shoe.shift.xyz_m[1]");
  ASSERT_NE(e, nullptr) << far.error_text();
  EXPECT_NE(e->to_string().find("c.yaml:"), std::string::npos);
  EXPECT_GT(e->line, 0);
  EXPECT_GT(e->column, 0);
  EXPECT_NE(to_string(e->message).find("0.1"), std::string::npos) << to_string(e->message);

  const auto turned = load_cell_yaml_text(edited(zero, "shift: {xyz_m: [0, 0, 0], yaw_deg: 31}"), "c.yaml");
  EXPECT_NE(find(turned, "cell.shoe.shift.yaw_deg"), nullptr) << turned.error_text();
  const auto unknown = load_cell_yaml_text(edited(zero, "shift: {xyz_m: [0, 0, 0], roll_deg: 3}"), "c.yaml");
  EXPECT_NE(find(unknown, "cell.shoe.shift.roll_deg"), nullptr) << unknown.error_text();
  const auto short_list = load_cell_yaml_text(edited(zero, "shift: {xyz_m: [0, 0]}"), "c.yaml");
  EXPECT_NE(find(short_list, "cell.shoe.shift.xyz_m"), nullptr) << short_list.error_text();
  const auto not_a_map = load_cell_yaml_text(edited(zero, "shift: 0.05"), "c.yaml");
  EXPECT_NE(find(not_a_map, "cell.shoe.shift"), nullptr) << not_a_map.error_text();
  for (const auto* l : {&far, &turned, &unknown, &short_list, &not_a_map}) EXPECT_FALSE(l->value.has_value());

  // Settings changed in code get the same limits.
  CellSettings s = CellSettings::builtin();
  s.shoe_shift_m.z() = -0.11;
  EXPECT_FALSE(validate(s).empty());
  s.shoe_shift_m.z() = 0.1;
  EXPECT_TRUE(validate(s).empty());
  s.shoe_shift_yaw_rad = deg_to_rad(-30.5);
  EXPECT_FALSE(validate(s).empty());
}

TEST(CellSettings, ShoePartsThatCannotBecomeGeomsAreRefused) {
  CellSettings s = CellSettings::builtin();
  ASSERT_EQ(s.shoe_parts.size(), builtin_shoe_primitives().size());
  EXPECT_TRUE(validate(s).empty());
  s.shoe_parts.push_back(s.shoe_parts.front());  // "sole" twice: two geoms of one name
  EXPECT_FALSE(validate(s).empty());
  s = CellSettings::builtin();
  s.shoe_parts[1].name = "toe cap";
  EXPECT_FALSE(validate(s).empty());
  s = CellSettings::builtin();
  s.shoe_parts[2].half_size_m.y() = 0;
  EXPECT_FALSE(validate(s).empty());
  s = CellSettings::builtin();
  s.shoe_parts.clear();
  EXPECT_FALSE(validate(s).empty());
  s.shoe_present = false;
  EXPECT_TRUE(validate(s).empty());
}

TEST(ParseShoeShift, ReadsMetresAndDegrees) {
  std::string error;
  const auto a = parse_shoe_shift("0.01,-0.02,0.005", &error);
  ASSERT_TRUE(a) << error;
  EXPECT_TRUE(a->first.isApprox(Eigen::Vector3d(0.01, -0.02, 0.005)));
  EXPECT_EQ(a->second, 0.0);
  const auto b = parse_shoe_shift("0, 0, 0, -12.5", &error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(b->first, Eigen::Vector3d::Zero());
  EXPECT_NEAR(b->second, deg_to_rad(-12.5), 1e-15);
}

TEST(ParseShoeShift, BadSpellingsSayWhatWasExpected) {
  const std::string usage = "--shoe-shift: expected DX,DY,DZ[,YAW_DEG] in m and degrees, got ";
  for (const char* bad : {"", "0.01,0.02", "0.01,0.02,0.03,4,5", "a,b,c", "0.01,,0.02", "0.01,0.02,0.03,", "1e-2,2cm,0",
                          "nan,0,0", "0,0,inf"}) {
    std::string error;
    EXPECT_FALSE(parse_shoe_shift(bad, &error)) << bad;
    EXPECT_EQ(error, usage + "'" + bad + "'");
  }
  std::string error;
  EXPECT_FALSE(parse_shoe_shift("0,0.2,0", &error));
  EXPECT_EQ(error, "--shoe-shift: DY must lie within ±0.1 m, got 0.2");
  EXPECT_FALSE(parse_shoe_shift("0,0,0,45", &error));
  EXPECT_EQ(error, "--shoe-shift: YAW_DEG must lie within ±30°, got 45");
  EXPECT_TRUE(parse_shoe_shift("0,0,0", nullptr).has_value());  // the error text is optional
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {

TEST(IoBox, FortyNamedSignalsWithTheThesisEStopWiring) {
  const IoBox& box = IoBox::builtin();
  for (int i = 0; i < kIoSignals; ++i) {
    EXPECT_EQ(box.signals[i].number, i + 1);
    EXPECT_FALSE(box.signals[i].name.empty()) << i;
  }
  EXPECT_EQ(box.indexes_of(IoRole::EStopExternalA), (std::vector<int>{0, 1}));   // signals 1, 2
  EXPECT_EQ(box.indexes_of(IoRole::EStopExternalB), (std::vector<int>{9, 10}));  // signals 10, 11
  EXPECT_EQ(box.indexes_of(IoRole::BrushOutput).size(), 1u);
  EXPECT_TRUE(box.signals[0].normally_closed);
}

TEST(IoBox, BadFilesAreRefused) {
  std::string s = read_text_file(std::string(CAPEK_SOURCE_DIR) + "/resources/io/io-box.yaml").value();
  s.replace(s.find("role: brush_output"), 18, "role: coffee");
  const auto l = load_io_box_yaml_text(s, "io.yaml");
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.errors[0].key_path, "io_box.signals[20].role");
}

}  // namespace
}  // namespace capek
