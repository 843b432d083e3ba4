// The shoe as data and displaced (the cleaning issue): the cell builds the shoe from its parts,
// and a shifted shoe really stands elsewhere — its geoms in the compiled model, and under the
// brush — while the plan's shoe_pose stays where it was.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "brush_fixture.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/mujoco_model.hpp"
#include "sim/simulated_cell.hpp"

namespace capek {
namespace {

using testing::brush_bottom_at;

CellSettings shifted(const Eigen::Vector3d& xyz, double yaw_deg) {
  CellSettings s = CellSettings::builtin();
  s.shoe_shift_m = xyz;
  s.shoe_shift_yaw_rad = deg_to_rad(yaw_deg);
  return s;
}

std::unique_ptr<MujocoModel> compile(const CellSettings& s) {
  std::string error;
  auto model = MujocoModel::from_xml(generate_mjcf(RobotDescription::builtin(), s, {}), &error);
  EXPECT_TRUE(model) << error;
  return model;
}

Eigen::Vector3d geom_pos(const MujocoModel& model, const std::string& name) {
  const int g = model.geom(name.c_str());
  EXPECT_GE(g, 0) << name;
  return g < 0 ? Eigen::Vector3d::Constant(NAN) : Eigen::Vector3d(model.m()->geom_pos + 3 * g);
}

Eigen::Matrix3d geom_rotation(const MujocoModel& model, const std::string& name) {
  const mjtNum* q = model.m()->geom_quat + 4 * model.geom(name.c_str());
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

TEST(ShoeShift, TheCompiledShoeAndStandStandWhereTheShiftSays) {
  const CellSettings s = shifted({0.03, -0.02, 0.01}, 20);
  const auto model = compile(s);
  ASSERT_TRUE(model);
  const Pose actual = s.actual_shoe_pose();
  for (const ShoePrimitive& part : s.shoe_parts) {
    const std::string name = "shoe_" + part.name;
    const Eigen::Vector3d pos = geom_pos(*model, name);
    EXPECT_LT((pos - actual * part.centre_m).norm(), 1e-9) << name;
    // Really moved: away from where the plan expects the part.
    EXPECT_GT((pos - s.shoe_pose * part.centre_m).norm(), 0.02) << name;
    EXPECT_LT((geom_rotation(*model, name) - actual.linear()).norm(), 1e-9) << name;
    const int g = model->geom(name.c_str());
    EXPECT_EQ(model->m()->geom_type[g], part.type == ShoePrimitive::Type::Box ? mjGEOM_BOX : mjGEOM_ELLIPSOID);
    EXPECT_LT((Eigen::Vector3d(model->m()->geom_size + 3 * g) - part.half_size_m).norm(), 1e-12) << name;
  }
  // The stand goes with it: the plate under the sole, the post under the sole's centre.
  EXPECT_LT((geom_pos(*model, "stand_plate") - actual * Eigen::Vector3d(0, 0, -0.005)).norm(), 1e-9);
  EXPECT_LT((geom_pos(*model, "stand_post").head<2>() - actual.translation().head<2>()).norm(), 1e-9);
  const int origin = model->site("shoe_origin");
  ASSERT_GE(origin, 0);
  EXPECT_LT((Eigen::Vector3d(model->m()->site_pos + 3 * origin) - actual.translation()).norm(), 1e-9);

  // Unshifted, the parts are at the plan's shoe_pose.
  const auto plain = compile(CellSettings::builtin());
  ASSERT_TRUE(plain);
  for (const ShoePrimitive& part : CellSettings::builtin().shoe_parts)
    EXPECT_LT((geom_pos(*plain, "shoe_" + part.name) - CellSettings::builtin().shoe_pose * part.centre_m).norm(),
              1e-12);
}

TEST(ShoeShift, TheContactPairsFollowTheShoesParts) {
  CellSettings s = CellSettings::builtin();
  s.shoe_parts.push_back(
      {"tongue", ShoePrimitive::Type::Ellipsoid, {0.03, 0.03, 0.01}, {0.0, 0, 0.11}, ShoeRegion::Vamp});
  s.shoe_parts.erase(s.shoe_parts.begin() + 4);  // no heel
  ASSERT_TRUE(validate(s).empty());
  const auto model = compile(s);
  ASSERT_TRUE(model);
  const mjModel* m = model->m();
  std::vector<std::string> touched;
  const int brush = model->geom("brush");
  for (int p = 0; p < m->npair; ++p)  // MuJoCo orders a pair's geoms its own way
    touched.push_back(mj_id2name(m, mjOBJ_GEOM, m->pair_geom1[p] == brush ? m->pair_geom2[p] : m->pair_geom1[p]));
  EXPECT_EQ(touched, (std::vector<std::string>{"stand_post", "stand_plate", "shoe_sole", "shoe_toe", "shoe_vamp",
                                               "shoe_quarters", "shoe_tongue"}));
  EXPECT_EQ(model->geom("shoe_heel"), -1);
  EXPECT_GE(model->geom("shoe_tongue"), 0);
}

// The brush pressed `depth_m` into the nominal quarters' top, held for a second: the force the
// shoe really presses back with.
double press_quarters(const CellSettings& s, double depth_m, std::vector<BrushContact>* contacts = nullptr) {
  // The quarters' top in the plan's frame: the part's centre and half height (builtin_shoe_primitives).
  const Eigen::Vector3d top = CellSettings::builtin().shoe_pose * Eigen::Vector3d(-0.067, 0, 0.057 + 0.045);
  const JointVector q = brush_bottom_at(s, top - Eigen::Vector3d(0, 0, depth_m));
  std::string error;
  auto cell = SimulatedCell::create(RobotDescription::builtin(), s, q, &error);
  EXPECT_TRUE(cell) << error;
  if (!cell) return NAN;
  RobotCommand cmd;
  cmd.q_rad = q;
  for (int k = 0; k < 100; ++k) cell->step(cmd);
  EXPECT_TRUE(cell->stop_reason().empty()) << cell->stop_reason();
  if (contacts) *contacts = cell->brush_contacts();
  return cell->state().contact_n;
}

TEST(ShoeShift, TheBrushTouchesTheShoeWhereItReallyStands) {
  const CellSettings& b = CellSettings::builtin();
  const double k = 1 / (1 / b.bristle_stiffness_n_per_m + 1 / b.shoe_stiffness_n_per_m);
  std::vector<BrushContact> contacts;
  const double nominal = press_quarters(b, 0.004, &contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].part, "quarters");
  EXPECT_NEAR(nominal, k * 0.004, 0.15 * k * 0.004);
  // Raised by 3 mm, the same arm pose presses 3 mm deeper.
  const double raised = press_quarters(shifted({0, 0, 0.003}, 0), 0.004);
  EXPECT_NEAR(raised - nominal, k * 0.003, 0.1 * k * 0.003);
  // Lowered by a centimetre, or moved 10 cm towards the toe, the brush is in the air.
  EXPECT_EQ(press_quarters(shifted({0, 0, -0.01}, 0), 0.004, &contacts), 0.0);
  EXPECT_TRUE(contacts.empty());
  EXPECT_EQ(press_quarters(shifted({0.1, 0, 0}, 0), 0.004, &contacts), 0.0);
  EXPECT_TRUE(contacts.empty());
  // Turned by 30° about the sole's centre the quarters still lie under the brush (it is 6.7 cm
  // behind that centre, within the box's half width): the same press.
  EXPECT_NEAR(press_quarters(shifted({0, 0, 0}, 30), 0.004), nominal, 0.02 * nominal);
}

}  // namespace
}  // namespace capek
