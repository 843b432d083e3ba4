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
