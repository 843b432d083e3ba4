// Payload identification from synthetic static poses: exact on exact data, and refusing poses that
// cannot separate the unknowns.
#include <gtest/gtest.h>

#include <random>

#include "calibration/calibration_poses.hpp"
#include "calibration/payload_identification.hpp"
#include "config/named_poses.hpp"
#include "control/tool.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

PayloadObservation observe(const Eigen::Matrix3d& r, double m, const Eigen::Vector3d& c, const Wrench& offset) {
  const Eigen::Vector3d g(0, 0, kGravityZ);
  PayloadObservation o;
  o.r_base_flange = r;
  o.wrench.head<3>() = m * g + r * offset.head<3>();
  o.wrench.tail<3>() = (r * (m * c)).cross(g) + r * offset.tail<3>();
  return o;
}

TEST(PayloadIdentification, RecoversMassCentreAndOffsetFromPlannedPoses) {
  Phrase why;
  const auto poses = calibration_poses(RobotDescription::builtin(), {}, named_pose("P3").value(), &why);
  ASSERT_EQ(poses.size(), 8u) << to_string(why);
  const Wrench offset = (Wrench() << 0.3, -0.2, 0.5, 0.05, 0.02, -0.04).finished();
  const Eigen::Vector3d c(0.022, 0.021, 0.079);
  std::vector<PayloadObservation> obs;
  for (const auto& q : poses) {
    KinematicState fk;
    forward_kinematics(RobotDescription::builtin(), q, fk);
    EXPECT_LT((fk.F - CalibrationPoseSettings{}.flange_point_m).norm(), 1e-9);
    obs.push_back(observe(fk.flange.linear(), 2.991, c, offset));
  }
  const PayloadEstimate e = identify_payload(obs);
  ASSERT_TRUE(e.ok) << to_string(e.error);
  std::printf("planned poses: condition %.2f\n", e.condition);
  EXPECT_LE(e.condition, kMaxPayloadCondition);
  EXPECT_NEAR(e.mass_kg, 2.991, 1e-9);
  EXPECT_LT((e.com_m - c).norm(), 1e-9);
  EXPECT_LT((e.offset - offset).norm(), 1e-9);
  for (double r : e.residual_force_n) EXPECT_LT(r, 1e-9);
  EXPECT_LT((fit_wrench_offset(obs, 2.991, 2.991 * c) - offset).norm(), 1e-9);
}

TEST(PayloadIdentification, PosesTooAlikeAreRefusedWithTheConditionNumber) {
  std::vector<PayloadObservation> obs;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitX()).toRotationMatrix();
    obs.push_back(observe(r, 3, Eigen::Vector3d(0, 0, 0.1), Wrench::Zero()));
  }
  const PayloadEstimate e = identify_payload(obs);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(to_string(e.error).find("too alike"), std::string::npos) << to_string(e.error);
  EXPECT_GT(e.condition, kMaxPayloadCondition);
  obs.resize(5);
  EXPECT_NE(to_string(identify_payload(obs).error).find("at least 6"), std::string::npos);
  CalibrationPoseSettings few;
  few.count = 4;
  Phrase why;
  EXPECT_TRUE(calibration_poses(RobotDescription::builtin(), few, named_pose("P3").value(), &why).empty());
  EXPECT_NE(to_string(why).find("at least 6"), std::string::npos) << to_string(why);
}

}  // namespace
}  // namespace capek
