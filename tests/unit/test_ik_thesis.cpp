// The thesis's own IK tests (5.4, 5.27): from valid joints compute 0T7 and δ, solve, and
// require a column that reproduces every joint to 1e−10.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "random_joints.hpp"

namespace capek {
namespace {

constexpr double kRecover = 1e-10;
constexpr double kNeighbourhood = 1e-3;  // thesis 5.28, 5.29

// Thesis (5.28): joints 2, 4 or 6 near zero; (5.29): A on the base axis, which for θ3 = 0
// happens exactly when θ4 = 2θ2 modulo 2π (the only way the grid reaches it). The thesis
// prints |2Θ2 − Θ4| < 1e−3; the grid also holds Θ2 = ∓120°, Θ4 = ±120°, where
// 2Θ2 − Θ4 = ∓360°: the same point on the axis, so the angle is taken modulo 2π.
bool thesis_singular(const JointVector& q) {
  const double a = std::remainder(2 * q[1] - q[3], 2 * kPi);
  return std::abs(q[1]) < kNeighbourhood || std::abs(q[3]) < kNeighbourhood || std::abs(q[5]) < kNeighbourhood ||
         std::abs(a) < kNeighbourhood;
}

// For random configurations (5.29) generalised: W within d·1e−3 of the base axis, d = 0.4 m,
// the same angular neighbourhood seen from the shoulder.
bool random_singular(const RobotDescription& robot, const JointVector& q) {
  if (std::abs(q[1]) < kNeighbourhood || std::abs(q[3]) < kNeighbourhood || std::abs(q[5]) < kNeighbourhood)
    return true;
  const KinematicState k = forward_kinematics(robot, q);
  return std::hypot(k.W.x(), k.W.y()) < robot.joints[2].d_m * kNeighbourhood;
}

struct Recovery {
  bool recovered = false;
  bool in_own_configuration = false;
  double best_error = INFINITY;
};

Recovery recover(const RobotDescription& robot, const JointVector& q) {
  Recovery r;
  const Pose t = forward_kinematics(robot, q).flange;
  const IkResult ik = solve_ik(robot, t, arm_angle(robot, q));
  for (int c = 0; c < 8; ++c) {
    if (!ik.columns[c].valid()) continue;
    const double err = (ik.columns[c].q - q).cwiseAbs().maxCoeff();
    if (err < r.best_error) r.best_error = err;
    if (err < kRecover) {
      r.recovered = true;
      if (c == configuration_of(robot, q).column()) r.in_own_configuration = true;
    }
  }
  return r;
}

TEST(IkThesis, TwoThousandRandomValidConfigurationsAreRecovered) {
  const RobotDescription& robot = RobotDescription::builtin();
  std::mt19937_64 rng(20261214);
  int tested = 0, failed = 0;
  double worst = 0;
  while (tested < 2000) {
    const JointVector q = testing::random_joints(robot, rng);
    if (random_singular(robot, q)) continue;
    ++tested;
    const Recovery r = recover(robot, q);
    worst = std::max(worst, r.best_error);
    if (!r.recovered || !r.in_own_configuration) {
      ++failed;
      if (failed < 5) ADD_FAILURE() << "not recovered: q = " << q.transpose() << " best error " << r.best_error;
    }
  }
  std::printf("random: %d configurations, worst joint error %.3g rad\n", tested, worst);
  RecordProperty("worst_error_rad", std::to_string(worst));
  EXPECT_EQ(failed, 0);
}

// 7 values across the range of each of joints 1–6 (6 equal parts, ends included): 7⁶ = 117,649
// combinations. Joint 7 walks through its own 7 grid values with the flat index, so every
// value of joint 7 meets every other joint's values many times over.
TEST(IkThesis, GridOf117649ConfigurationsIsRecovered) {
  const RobotDescription& robot = RobotDescription::builtin();
  auto grid_value = [&](int joint, int k) {
    const JointSpec& j = robot.joints[joint];
    return j.position_min_rad + (j.position_max_rad - j.position_min_rad) * k / 6.0;
  };
  int combos = 0, tested = 0, excluded = 0, failed = 0;
  double worst = 0;
  int idx[6] = {0, 0, 0, 0, 0, 0};
  for (int flat = 0; flat < 117649; ++flat) {
    int rest = flat;
    for (int j = 5; j >= 0; --j) {
      idx[j] = rest % 7;
      rest /= 7;
    }
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = grid_value(j, idx[j]);
    q[6] = grid_value(6, flat % 7);
    ++combos;
    if (thesis_singular(q)) {
      ++excluded;
      continue;
    }
    ++tested;
    const Recovery r = recover(robot, q);
    worst = std::max(worst, r.best_error);
    if (!r.recovered) {
      ++failed;
      if (failed < 5) ADD_FAILURE() << "grid point not recovered: q = " << q.transpose() << " best " << r.best_error;
    }
  }
  std::printf("grid: %d combinations, %d in singular neighbourhoods, %d tested, worst error %.3g rad\n", combos,
              excluded, tested, worst);
  EXPECT_EQ(combos, 117649);
  EXPECT_EQ(failed, 0);
  EXPECT_GT(tested, 60000);
}

}  // namespace
}  // namespace capek
