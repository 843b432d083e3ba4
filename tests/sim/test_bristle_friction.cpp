// The rotating bristles' friction on the shoe (the cleaning issue): its reaction reaches the
// flange, along the roller's surface velocity, about μ·F_n at the motor's speed, growing and
// fading with the motor, and a stopped motor leaves MuJoCo's ordinary friction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brush_fixture.hpp"
#include "sim_fixture.hpp"

namespace capek {
namespace {

using testing::average;
using testing::brush_on_the_vamp;
using testing::flange_moved;
using testing::SimRun;

const CellSettings& cell() {
  return CellSettings::builtin();
}
// The brush's contact pairs' friction (mjcf_builder.cpp: the larger of the two materials').
double mu() {
  return std::max(cell().brush_friction, cell().shoe_friction);
}

SimRun hold(const JointVector& q) {
  SimRun r;
  std::string error;
  r.cell = SimulatedCell::create(RobotDescription::builtin(), cell(), q, &error);
  EXPECT_TRUE(r.cell) << error;
  r.hold = q;
  return r;
}

Eigen::Vector3d tangential(const Eigen::Vector3d& f, const Eigen::Vector3d& n) {
  return f - f.dot(n) * n;
}

// The direction the running roller drags the brush at a contact of normal n (out of the shoe):
// its bristles' surface moves at ω·a × (p − c) = −ω·r·(a × n) there, the friction on the brush
// is against that.
Eigen::Vector3d drag_direction(const JointVector& q, const Eigen::Vector3d& n) {
  const Pose flange = forward_kinematics(RobotDescription::builtin(), q).flange;
  return (flange.linear() * cell().motor_axis()).cross(n).normalized();
}

Eigen::Vector3d mean_force(const SimRun& r, double t0, double t1) {
  const auto f = [&](int k) { return r.column([k](const Sample& s) { return s.wrench_raw[k]; }, t0, t1); };
  return {average(f(0)), average(f(1)), average(f(2))};
}

// The motor off (0–2 s), on (2–6 s), off again (6–10 s): the flange wrench (Jᵀ)⁺τ_ext as the loop
// sees it, its change when the motor runs and once it has stopped again.
struct OnOff {
  Eigen::Vector3d off, on, stopped, normal;
  double contact_n = NAN;
};
OnOff switch_on_and_off(const JointVector& q) {
  SimRun r = hold(q);
  r.run(10.0, [](double t, RobotCommand& c) { c.brush_on = t >= 2 - 1e-9 && t < 6 - 1e-9; });
  EXPECT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  OnOff o;
  o.off = mean_force(r, 1, 2);
  o.on = mean_force(r, 3.5, 6);
  o.stopped = mean_force(r, 9, 10);
  o.contact_n = average(r.column([](const Sample& s) { return s.contact_n; }, 3.5, 6));
  const auto contacts = r.cell->brush_contacts();
  o.normal = contacts.empty() ? Eigen::Vector3d::UnitZ() : contacts.front().normal;
  return o;
}

TEST(BristleFriction, TheFlangeFeelsMuTimesTheNormalForceAlongTheRollersDragAtTwoPressDepths) {
  const JointVector deep = brush_on_the_vamp();
  const JointVector shallow = flange_moved(deep, {0, 0, 0.004});
  // The running motor's own wrench (its offset, the unbalance's mean) in free space, at the same
  // orientation: what the flange would see change without any shoe.
  const OnOff air = switch_on_and_off(flange_moved(deep, {0, 0, 0.06}));
  ASSERT_EQ(air.contact_n, 0.0);
  double drag[2] = {0, 0}, normal[2] = {0, 0};
  int i = 0;
  for (const JointVector& q : {shallow, deep}) {
    const OnOff o = switch_on_and_off(q);
    const Eigen::Vector3d n = o.normal;
    const Eigen::Vector3d d = drag_direction(q, n);
    const Eigen::Vector3d change = tangential((o.on - o.off) - (air.on - air.off), n);
    const Eigen::Vector3d left = tangential((o.stopped - o.off) - (air.stopped - air.off), n);
    std::printf(
        "F_n %.2f N: flange tangential change %.3f N on (mu F_n %.3f N, cos to the drag %.4f), %.3f N stopped\n",
        o.contact_n, change.norm(), mu() * o.contact_n, change.normalized().dot(d), left.norm());
    ASSERT_GT(o.contact_n, 3.0) << "the brush must press the vamp";
    EXPECT_NEAR(change.norm(), mu() * o.contact_n, 0.05 * mu() * o.contact_n);
    EXPECT_GT(change.normalized().dot(d), 0.99);
    EXPECT_LT(left.norm(), 0.05 * mu() * o.contact_n);
    drag[i] = change.norm();
    normal[i] = o.contact_n;
    ++i;
  }
  // Pressed deeper, more normal force and in proportion more drag.
  ASSERT_GT(normal[1] / normal[0], 1.4);
  EXPECT_NEAR(drag[1] / drag[0], normal[1] / normal[0], 0.05 * normal[1] / normal[0]);
}

TEST(BristleFriction, TheDragGrowsAndFadesWithTheMotorsSpeed) {
  SimRun r = hold(brush_on_the_vamp());
  const double rated = cell().brush_frequency_hz();
  double worst = 0, worst_cos = 1, before = 0;
  int spinning_up = 0, spinning_down = 0;
  r.run(5.0, [&](double t, RobotCommand& c) {
    c.brush_on = t >= 1 - 1e-9 && t < 2.5 - 1e-9;
    const auto contacts = r.cell->brush_contacts();
    if (t < 0.5 || contacts.size() != 1) return;
    const double speed = r.cell->brush_speed_hz() / rated;
    const Eigen::Vector3d n = contacts[0].normal;
    const Eigen::Vector3d f = tangential(r.cell->brush_contact_force(), n);
    const double share = f.norm() / (mu() * r.cell->state().contact_n);
    // Whether the bristles slide is decided for a whole period from the speed at its start: the
    // first period after switching on still had MuJoCo's friction, so only periods that began spinning count.
    const bool counted = speed > 0.02 && speed < 0.98 && before > 0.02;
    before = speed;
    if (counted) {
      (t < 2.5 ? spinning_up : spinning_down) += 1;
      worst = std::max(worst, std::abs(share - speed));
      worst_cos = std::min(worst_cos, f.normalized().dot(drag_direction(r.cell->state().q_rad, n)));
    }
  });
  std::printf("while spinning up (%d cycles) and down (%d): |F_t/(mu F_n) - speed/rated| <= %.4f, cos >= %.4f\n",
              spinning_up, spinning_down, worst, worst_cos);
  ASSERT_GT(spinning_up, 50);
  ASSERT_GT(spinning_down, 50);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(worst_cos, 0.99);
}

// Sliding the brush along the shoe: the friction against the motion, as MuJoCo gives it with the
// motor off, before it ever ran and after it has run and stopped; while it runs, the bristles'
// drag instead, not on top.
TEST(BristleFriction, AStoppedMotorLeavesMuJoCosOrdinaryFriction) {
  const JointVector q0 = brush_on_the_vamp();
  const double v = 0.01;  // m/s along the shoe (+x), the vamp's top barely tilting over 1 cm
  // One stroke: 1 s out along +x, 1 s held, 1 s back, starting at t0.
  auto stroke = [&](double t0, double t) -> JointVector {
    const double s = t - t0;
    if (s < 0 || s >= 3) return q0;
    const double x = s < 1 ? v * s : s < 2 ? v : v * (3 - s);
    return flange_moved(q0, {x, 0, 0});
  };
  SimRun r = hold(q0);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> friction, drag;
  std::vector<double> normal;
  r.run(19.0, [&](double now, RobotCommand& c) {
    c.brush_on = now >= 4 - 1e-9 && now < 9 - 1e-9;
    c.q_rad = now < 4 ? stroke(1, now) : now < 9 ? stroke(5.5, now) : stroke(15, now);
    const auto contacts = r.cell->brush_contacts();
    const Eigen::Vector3d n = contacts.empty() ? Eigen::Vector3d::UnitZ() : contacts[0].normal;
    t.push_back(now);
    friction.push_back(tangential(r.cell->brush_contact_force(), n));
    drag.push_back(drag_direction(r.cell->state().q_rad, n));
    normal.push_back(r.cell->state().contact_n);
  });
  ASSERT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  // Over the out stroke's last 0.7 s: the mean tangential force, normal force, and drag direction.
  struct Stroke {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), drag = Eigen::Vector3d::Zero();
    double n = 0;
  };
  auto out_stroke = [&](double t0) {
    Stroke s;
    int count = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t0 + 0.3 - 1e-9 && t[k] < t0 + 1 - 1e-9)
        s.f += friction[k], s.drag += drag[k], s.n += normal[k], ++count;
    s.f /= count;
    s.drag = s.drag.normalized();
    s.n /= count;
    return s;
  };
  const Stroke before = out_stroke(1), running = out_stroke(5.5), after = out_stroke(15);
  const Eigen::Vector3d motion = Eigen::Vector3d::UnitX();
  std::printf(
      "sliding +x: before the motor ran %.2f N (mu F_n %.2f N, cos to the motion %.3f); running %.2f N "
      "(mu F_n %.2f N, cos to the drag %.3f); after it stopped %.2f N (mu F_n %.2f N, cos %.3f)\n",
      before.f.norm(), mu() * before.n, before.f.normalized().dot(motion), running.f.norm(), mu() * running.n,
      running.f.normalized().dot(running.drag), after.f.norm(), mu() * after.n, after.f.normalized().dot(motion));
  ASSERT_GT(before.n, 5.0);
  // Motor off: MuJoCo's friction against the motion, within its cone. Its contacts are soft (the
  // pair's solref, set for the normal stiffness, holds for the friction too), so at 1 cm/s it acts
  // as a viscous drag well inside μ·F_n rather than at it: MuJoCo's ordinary friction, as it was.
  EXPECT_LT(before.f.normalized().dot(motion), -0.98);
  EXPECT_LE(before.f.norm(), mu() * before.n * 1.02);
  EXPECT_GT(before.f.norm(), mu() * before.n * 0.1);
  // Running: the bristles' drag replaces it (the brush's own 1 cm/s against 6 m/s of bristles).
  EXPECT_GT(running.f.normalized().dot(running.drag), 0.99);
  EXPECT_LE(running.f.norm(), mu() * running.n * 1.02);
  // Stopped again: the same friction as before the motor ever ran.
  EXPECT_LT(after.f.normalized().dot(motion), -0.98);
  EXPECT_NEAR(after.f.norm() / after.n, before.f.norm() / before.n, 0.03 * before.f.norm() / before.n);
}

}  // namespace
}  // namespace capek
