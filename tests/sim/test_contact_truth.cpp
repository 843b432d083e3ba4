// The physics' own contact truth (the cleaning issue): the brush's contacts with their parts and
// normal forces, RobotState::contact_n as the loop sees it, and its column in the records.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "brush_fixture.hpp"
#include "contact_fixture.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "sim_fixture.hpp"

namespace capek {
namespace {

using testing::brush_bottom_at;
using testing::brush_on_the_vamp;
using testing::SimRun;

SimRun hold(const JointVector& q, CellSettings s = CellSettings::builtin()) {
  SimRun r;
  std::string error;
  r.cell = SimulatedCell::create(RobotDescription::builtin(), s, q, &error);
  EXPECT_TRUE(r.cell) << error;
  return r;
}

TEST(ContactTruth, ZeroInFreeSpace) {
  SimRun r = SimRun::start("P3");
  r.brush = true;
  r.run(1.0);
  ASSERT_FALSE(r.states.empty());
  for (const RobotState& s : r.states) ASSERT_EQ(s.contact_n, 0.0) << s.time_s;
  EXPECT_TRUE(r.cell->brush_contacts().empty());
  for (const Sample& s : r.samples) ASSERT_EQ(s.contact_n, 0.0);
  // Nobody knows it on a real robot: a state that no cell filled says so.
  EXPECT_TRUE(std::isnan(RobotState{}.contact_n));
  EXPECT_TRUE(std::isnan(Sample{}.contact_n));
}

TEST(ContactTruth, IsTheNormalPartOfTheContactForceWhileTheBrushPressesTheVamp) {
  SimRun r = hold(brush_on_the_vamp());
  std::vector<double> contact_n, normal_part;
  std::vector<std::size_t> counts;
  r.run(6.0, [&](double t, RobotCommand& c) {
    c.brush_on = t >= 2 - 1e-9 && t < 4 - 1e-9;  // the running bristles change nothing of it
    if (t < 0.5) return;                         // settled
    const std::vector<BrushContact> contacts = r.cell->brush_contacts();
    counts.push_back(contacts.size());
    if (contacts.size() != 1) return;
    contact_n.push_back(r.cell->state().contact_n);
    normal_part.push_back(r.cell->brush_contact_force().dot(contacts[0].normal));
  });
  ASSERT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  for (std::size_t n : counts) ASSERT_EQ(n, 1u) << "the sphere of the bristles meets the vamp in one contact";
  ASSERT_FALSE(contact_n.empty());
  for (std::size_t k = 0; k < contact_n.size(); ++k) {
    ASSERT_GT(contact_n[k], 5.0) << k;
    ASSERT_NEAR(contact_n[k], normal_part[k], 0.02 * normal_part[k]) << k;
  }

  const std::vector<BrushContact> contacts = r.cell->brush_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  const BrushContact& c = contacts[0];
  EXPECT_EQ(c.part, "vamp");
  EXPECT_TRUE(c.shoe);
  EXPECT_NEAR(c.normal.norm(), 1, 1e-9);
  EXPECT_GT(c.normal.z(), 0.9);  // out of the vamp's top, up towards the brush
  EXPECT_DOUBLE_EQ(c.normal_force_n, r.cell->state().contact_n);
  // The point lies at the bristles' surface, between the brush centre and the leather.
  const Pose flange = forward_kinematics(RobotDescription::builtin(), r.cell->state().q_rad).flange;
  const Eigen::Vector3d centre = flange * CellSettings::builtin().brush_centre_m;
  EXPECT_NEAR((c.point - centre).norm(), CellSettings::builtin().brush_radius_m, 0.01);
  EXPECT_LT(c.point.z(), centre.z());
}

TEST(ContactTruth, TheStandIsNotTheShoe) {
  // A shoe of one small part at its toe end, and the brush pressed on the bare plate behind it.
  CellSettings s = CellSettings::builtin();
  s.shoe_parts = {{"toe", ShoePrimitive::Type::Box, {0.02, 0.02, 0.02}, {0.12, 0, 0.02}, ShoeRegion::Toe}};
  const Eigen::Vector3d plate_top = s.shoe_pose * Eigen::Vector3d(-0.06, 0, 0);
  SimRun r = hold(brush_bottom_at(s, plate_top - Eigen::Vector3d(0, 0, 0.004)), s);
  r.run(1.0);
  ASSERT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  const std::vector<BrushContact> contacts = r.cell->brush_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].part, "stand_plate");
  EXPECT_FALSE(contacts[0].shoe);
  EXPECT_GT(contacts[0].normal_force_n, 5.0);
  EXPECT_GT(r.cell->brush_contact_force().z(), 5.0);
  EXPECT_EQ(r.cell->state().contact_n, 0.0);
}

std::string temp_file(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("capek_contact_" + std::string(info->name()) + "_" +
                    std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Writes the samples as a record would and reads them back.
CsvTable round_trip(const std::vector<Sample>& samples, bool controller_columns) {
  const std::string path = temp_file("samples.csv");
  {
    CsvSampleWriter w(path, controller_columns);
    for (const Sample& s : samples) EXPECT_TRUE(w.write(s)) << to_string(w.error());
    EXPECT_TRUE(w.close()) << to_string(w.error());
    EXPECT_TRUE(w.contact_column());
  }
  CsvTable t = read_csv_file(path);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
  return t;
}

TEST(ContactTruth, SimRecordsCarryTheColumnAndItReadsBack) {
  // As capek sim records: no controller.
  SimRun r = hold(brush_on_the_vamp());
  r.run(1.0);
  const CsvTable t = round_trip(r.samples, false);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(false, true));
  EXPECT_EQ(t.names.back(), "contact_n");
  const std::vector<double>* col = t.column("contact_n");
  ASSERT_NE(col, nullptr);
  ASSERT_EQ(col->size(), r.samples.size());
  for (std::size_t k = 0; k < col->size(); ++k) ASSERT_EQ((*col)[k], r.samples[k].contact_n) << k;
  EXPECT_GT(col->back(), 5.0);

  // As the loop records: after the controller columns, from the state the loop was given.
  ControllerSettings settings;
  settings.mode = ComplianceMode::Robust;
  settings.force_reference[2] = 10;
  testing::ContactRun c = testing::ContactRun::start(CellSettings::builtin(), settings, 0.005);
  c.run(2.0);
  ASSERT_GT(c.samples.back().contact_n, 5.0) << "pressing with 10 N";
  const CsvTable tc = round_trip(c.samples, true);
  ASSERT_TRUE(tc.ok()) << tc.error;
  EXPECT_EQ(tc.names, CsvSampleWriter::header(true, true));
  const std::vector<double>* colc = tc.column("contact_n");
  ASSERT_NE(colc, nullptr);
  for (std::size_t k = 0; k < colc->size(); ++k) ASSERT_EQ((*colc)[k], c.samples[k].contact_n) << k;
  // The truth agrees with the force the fixture reads off the physics directly.
  EXPECT_NEAR(colc->back(), c.contact_fz.back(), 0.05 * c.contact_fz.back());
}

}  // namespace
}  // namespace capek
