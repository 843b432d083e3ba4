// FK and the flange Jacobian against KDL, an independent implementation of the same DH chain,
// and the Jacobian against finite differences of our own FK (which checks the [v; ω] layout and
// the reference point without trusting either library's Jacobian).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <string>

#include "kdl_chain.hpp"
#include "model/forward_kinematics.hpp"
#include "random_joints.hpp"

namespace capek {
namespace {

constexpr int kSamples = 10000;
constexpr std::uint64_t kSeed = 20240611;

// Both as a gtest property (in the XML report) and on stdout (in ctest -V).
void report(const char* name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("[ measured ] %s = %.3e\n", name, value);
}

class KdlOracle : public ::testing::Test {
 protected:
  const RobotDescription& robot = RobotDescription::builtin();
  KDL::Chain chain = kdl::make_chain(robot);
};

TEST_F(KdlOracle, ChainHasOneJointPerAxisAndAFixedFlange) {
  EXPECT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(kJoints));
  EXPECT_EQ(chain.getNrOfSegments(), static_cast<unsigned>(kJoints + 1));
}

TEST_F(KdlOracle, ConversionsRoundTrip) {
  std::mt19937_64 rng(kSeed);
  const JointVector q = testing::random_joints(robot, rng);
  EXPECT_EQ(kdl::from_kdl(kdl::to_kdl(q)), q);
  const Pose pose = forward_kinematics(robot, q).flange;
  EXPECT_EQ(kdl::from_kdl(kdl::to_kdl(pose)).matrix(), pose.matrix());
}

TEST_F(KdlOracle, FlangePoseMatchesKdl) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937_64 rng(kSeed);
  double max_error = 0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    KDL::Frame frame;
    ASSERT_GE(fk.JntToCart(kdl::to_kdl(q), frame), 0);
    // All 16 numbers, the constant last row included: a broken makeAffine would show there.
    const double error =
        (forward_kinematics(robot, q).flange.matrix() - kdl::from_kdl(frame).matrix()).cwiseAbs().maxCoeff();
    max_error = std::max(max_error, error);
    ASSERT_LE(error, 1e-12) << "q = " << q.transpose();
  }
  report("fk_max_abs_error", max_error);
}

TEST_F(KdlOracle, FlangeJacobianMatchesKdl) {
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::Jacobian kdl_j(kJoints);
  std::mt19937_64 rng(kSeed);
  double max_error = 0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    ASSERT_GE(jac_solver.JntToJac(kdl::to_kdl(q), kdl_j), 0);
    const Jacobian ours = flange_jacobian(forward_kinematics(robot, q));
    const double error = (ours - kdl::from_kdl(kdl_j)).cwiseAbs().maxCoeff();
    max_error = std::max(max_error, error);
    ASSERT_LE(error, 1e-12) << "q = " << q.transpose();
  }
  report("jacobian_kdl_max_abs_error", max_error);
}

// Central differences: truncation error O(h²) ≈ 1e-12 and rounding ≈ ε/h ≈ 1e-10, far below 1e-7.
TEST_F(KdlOracle, FlangeJacobianMatchesFiniteDifferences) {
  constexpr double h = 1e-6;
  std::mt19937_64 rng(kSeed);
  double max_v_error = 0, max_w_error = 0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    const Jacobian j = flange_jacobian(forward_kinematics(robot, q));
    Jacobian fd;
    for (int i = 0; i < kJoints; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Pose tp = forward_kinematics(robot, qp).flange;
      const Pose tm = forward_kinematics(robot, qm).flange;
      fd.block<3, 1>(0, i) = (tp.translation() - tm.translation()) / (2 * h);
      // ω is the log of the rotation increment expressed in the base frame: R(q+h) R(q−h)ᵀ.
      const Eigen::AngleAxisd step(Eigen::Matrix3d(tp.linear() * tm.linear().transpose()));
      fd.block<3, 1>(3, i) = step.angle() * step.axis() / (2 * h);
    }
    const double v_error = (j.topRows<3>() - fd.topRows<3>()).cwiseAbs().maxCoeff();
    const double w_error = (j.bottomRows<3>() - fd.bottomRows<3>()).cwiseAbs().maxCoeff();
    max_v_error = std::max(max_v_error, v_error);
    max_w_error = std::max(max_w_error, w_error);
    ASSERT_LE(v_error, 1e-7) << "translation rows, q = " << q.transpose();
    ASSERT_LE(w_error, 1e-7) << "rotation rows, q = " << q.transpose();
  }
  report("jacobian_fd_max_abs_error_v", max_v_error);
  report("jacobian_fd_max_abs_error_w", max_w_error);
}

// The built-in flange is the identity, which would hide a flange applied on the wrong side.
TEST(KdlOracleFlangeOffset, NonTrivialFlangeMatchesKdl) {
  RobotDescription robot = RobotDescription::builtin();
  robot.flange_from_frame7 =
      Eigen::Translation3d(0.01, -0.02, 0.05) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const KDL::Chain chain = kdl::make_chain(robot);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::Jacobian kdl_j(kJoints);
  std::mt19937_64 rng(kSeed + 1);
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = testing::random_joints(robot, rng);
    KDL::Frame frame;
    ASSERT_GE(fk.JntToCart(kdl::to_kdl(q), frame), 0);
    ASSERT_GE(jac_solver.JntToJac(kdl::to_kdl(q), kdl_j), 0);
    const KinematicState state = forward_kinematics(robot, q);
    ASSERT_LE((state.flange.matrix() - kdl::from_kdl(frame).matrix()).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LE((flange_jacobian(state) - kdl::from_kdl(kdl_j)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace capek
