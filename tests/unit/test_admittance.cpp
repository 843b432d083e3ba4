// The robust mode's admittance and the controller settings file.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Eigenvalues>

#include "control/admittance.hpp"
#include "control/controller_settings.hpp"
#include "util/number_text.hpp"

namespace capek {
namespace {

TEST(Admittance, ExactDiscretisationMatchesTheContinuousStepResponse) {
  // Critically damped: x(t) = F/K (1 − (1 + ωt) e^{−ωt}), ω = √(K/M).
  const double m = 1.0, k = 500, w = std::sqrt(k / m), f = 25, t_s = 0.01;
  const AxisModel a = AxisModel::discretise(m, 2 * std::sqrt(k * m), k, t_s);
  Eigen::Vector2d x(0, 0);
  for (int n = 1; n <= 200; ++n) {
    x = a.phi * x + a.gamma * f;
    const double t = n * t_s;
    EXPECT_NEAR(x[0], f / k * (1 - (1 + w * t) * std::exp(-w * t)), 1e-12) << n;
  }
}

TEST(Admittance, StableForEveryStiffnessMassAndPeriod) {
  for (double k : {100.0, 500.0, 5000.0, 25000.0})
    for (double m : {0.01, 0.1, 1.0, 100.0})
      for (double t : {0.001, 0.005, 0.01})
        for (double zeta : {0.3, 1.0, 3.0}) {
          const AxisModel a = AxisModel::discretise(m, 2 * zeta * std::sqrt(k * m), k, t);
          const Eigen::EigenSolver<Eigen::Matrix2d> eig(a.phi);
          for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(eig.eigenvalues()[i]), 1.0) << k << " " << m << " " << t;
        }
}

TEST(Admittance, ContactIsASurfaceThatPushesBackNotAForce) {
  ControllerSettings s;
  s.stiffness = {500, 500, 500, 50, 50, 50};
  CartesianAdmittance a;
  a.configure(s);
  // A constant 25 N while the flange moves freely (a simulated force, or a hand): free space.
  Wrench f = Wrench::Zero();
  f[2] = 25;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < 100; ++i) {
    p.z() += 5e-4;
    a.step(f, p);
  }
  EXPECT_FALSE(a.in_contact()) << "K̂ = " << a.environment_stiffness_estimate();
  // Moving down into an 8 kN/m surface: the force grows with the penetration.
  CartesianAdmittance b;
  b.configure(s);
  p.setZero();
  for (int i = 0; i < 30 && !b.in_contact(); ++i) {
    p.z() -= 5e-4;
    Wrench w = Wrench::Zero();
    w[2] = 8000 * std::max(0.0, -p.z());
    b.step(w, p);
  }
  EXPECT_TRUE(b.in_contact()) << "K̂ = " << b.environment_stiffness_estimate();
  EXPECT_NEAR(b.environment_stiffness_estimate(), 8000, 2500);
  // Lifted off: contact ends only after the force has been gone for 0.2 s.
  Wrench zero = Wrench::Zero();
  for (int i = 0; i < 15; ++i) b.step(zero, p);
  EXPECT_TRUE(b.in_contact());
  for (int i = 0; i < 10; ++i) b.step(zero, p);
  EXPECT_FALSE(b.in_contact());
}

TEST(Admittance, ForceReferenceAndDeadBand) {
  ControllerSettings s;
  s.force_reference[2] = 10;  // press with 10 N: in free space the flange moves −F_ref/K
  s.dead_band[0] = 1;
  CartesianAdmittance a;
  a.configure(s);
  Wrench f = Wrench::Zero();
  f[0] = 0.8;  // inside the dead band
  for (int i = 0; i < 300; ++i) a.step(f, Eigen::Vector3d::Zero());
  EXPECT_NEAR(a.deflection()[0], 0, 1e-12);
  EXPECT_NEAR(a.deflection()[2], -10.0 / s.stiffness[2], 1e-5);
}

TEST(Admittance, TheForceReferenceApproachesAtBoundedSpeedTheWrenchDoesNot) {
  ControllerSettings s;
  s.stiffness = {500, 500, 500, 50, 50, 50};
  s.force_reference[2] = 10;  // seek 10 N: in free space 2 cm down
  s.approach_speed_m_s = 0.05;
  CartesianAdmittance a;
  a.configure(s);
  double fastest = 0, previous = 0;
  for (int i = 0; i < 200; ++i) {
    a.step(Wrench::Zero(), Eigen::Vector3d::Zero());
    fastest = std::max(fastest, std::abs(a.deflection()[2] - previous) / s.period_s);
    previous = a.deflection()[2];
  }
  EXPECT_LE(fastest, 0.05 + 1e-12);
  EXPECT_NEAR(a.deflection()[2], -10.0 / 500, 1e-4);
  // An external force of the same size moves the flange at the admittance's own speed.
  ControllerSettings free = s;
  free.force_reference[2] = 0;
  CartesianAdmittance b;
  b.configure(free);
  Wrench push = Wrench::Zero();
  push[2] = -10;
  previous = fastest = 0;
  for (int i = 0; i < 200; ++i) {
    b.step(push, Eigen::Vector3d::Zero());
    fastest = std::max(fastest, std::abs(b.deflection()[2] - previous) / s.period_s);
    previous = b.deflection()[2];
  }
  EXPECT_GT(fastest, 0.2);
  EXPECT_NEAR(b.deflection()[2], -10.0 / 500, 1e-4);
}

TEST(Admittance, ANewTaskFrameKeepsTheDeflectionWhereItIs) {
  ControllerSettings s;
  s.stiffness = {500, 500, 100, 50, 50, 50};
  s.force_reference[2] = 10;  // seek along the task frame's z: 10 cm out in free space
  s.approach_speed_m_s = 0.05;
  // The task frame of a press on a wall: its z along the base's −x.
  Eigen::Matrix3d wall;
  wall << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  CartesianAdmittance a;
  a.configure(s);
  for (int i = 0; i < 100; ++i) a.step(Wrench::Zero(), Eigen::Vector3d::Zero(), wall);
  const Eigen::Vector3d before = a.deflection().head<3>();
  ASSERT_GT(before.norm(), 0.03);
  ASSERT_NEAR(before.normalized().dot(Eigen::Vector3d::UnitX()), 1, 1e-9);  // −z of the wall frame
  // A joint move back in the base frame, no force reference: the deflection returns from where it
  // is, along where it is, never turned onto the base's z in one cycle.
  ControllerSettings free = s;
  free.force_reference[2] = 0;
  a.configure(free);
  a.change_frame(wall, Eigen::Matrix3d::Identity());
  a.step(Wrench::Zero(), Eigen::Vector3d::Zero());
  const Eigen::Vector3d after = a.deflection().head<3>();
  EXPECT_LT((after - before).norm(), 0.05 * s.period_s + 1e-9) << after.transpose();
  EXPECT_LT(std::abs(after.z()), 1e-9);
}

TEST(ControllerSettings, ValidationNamesTheField) {
  ControllerSettings s;
  EXPECT_TRUE(s.validate().empty());
  s.stiffness[1] = -5;
  s.virtual_mass[4] = NAN;
  const auto e = s.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("stiffness (translation)[1]"), std::string::npos) << e[0];
  EXPECT_NE(e[1].find("virtual_mass[4]"), std::string::npos) << e[1];
}

// The same problems as data, for front ends to word (the console: "stiffness ry: … is above …"):
// the YAML key, the element across the whole list (the rotations are stiffness[3..5]), the range.
TEST(ControllerSettings, ProblemsAsDataMatchTheText) {
  ControllerSettings s;
  s.stiffness[4] = 2e5;
  s.kp[2] = -1;
  s.lowpass_hz = 1e4;
  const auto p = s.problems();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].key, "stiffness");
  EXPECT_EQ(p[0].index, 4);
  EXPECT_EQ(p[0].min, 0.1);
  EXPECT_EQ(p[0].max, 1e5);
  EXPECT_EQ(p[0].value, 2e5);
  EXPECT_NE(to_string(p[0].phrase()).find("stiffness (rotation)[1]"), std::string::npos) << to_string(p[0].phrase());
  EXPECT_EQ(p[1].key, "kp");
  EXPECT_EQ(p[1].index, 2);
  EXPECT_EQ(p[2].key, "lowpass_hz");
  EXPECT_EQ(p[2].index, -1);
  const auto text = s.validate();
  ASSERT_EQ(text.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(text[i], to_string(p[i].phrase()));
    EXPECT_EQ(to_string(p[i].phrase()), p[i].name + ": " + to_string(p[i].message));
  }
  EXPECT_EQ(to_string(p[0].phrase()), "stiffness (rotation)[1]: must lie in [0.1, 1e+05], got 2e+05");
  // A file's range error: the same message, at the key path.
  const auto file = load_controller_yaml_text("controller:\n  lowpass_hz: 1e4\n", "c.yaml");
  ASSERT_EQ(file.errors.size(), 1u);
  EXPECT_EQ(file.errors[0].to_string(), "c.yaml:2:3: controller.lowpass_hz: must lie in [0, 50], got 10000");
}

// The settings' figures as phrase arguments write exactly what number_text() writes (the messages'
// English unchanged), in every form to_chars chooses: fixed, exponent, and the one %g cannot write.
TEST(ControllerSettings, NumberArgumentsWriteTheShortestForm) {
  for (double v : {0.0, -0.0, 1.0, 0.1, 0.3, 0.1 + 0.2, 50.0, 80.5, 1000.0, 1e5, 1.2e5, 1e6, 1.2e6, 1e7, 1e-3, 1e-4,
                   2e-4, 1.5e-4, 1e-5, 1e-6, -200.0, 123456789.0, 1.0 / 3, 6.02e23, 5e-324,
                   std::numeric_limits<double>::infinity(), std::nan("")})
    EXPECT_EQ(to_string(number_arg(v)), number_text(v)) << number_text(v);
  EXPECT_EQ(number_arg(1e6).kind(), Phrase::Arg::Kind::Number);
  EXPECT_EQ(number_arg(1e-4).kind(), Phrase::Arg::Kind::Text);  // "1e-04": no decimal point to localise
}

TEST(ControllerSettings, YamlRoundTripAndErrors) {
  ControllerSettings s;
  s.mode = ComplianceMode::Thesis;
  s.stiffness[0] = 750;
  const auto back = load_controller_yaml_text(controller_yaml(s), "saved.yaml");
  ASSERT_TRUE(back.ok()) << back.error_text();
  EXPECT_EQ(back.value->fingerprint(), s.fingerprint());
  EXPECT_NE(ControllerSettings().fingerprint(), s.fingerprint());

  const auto count = load_controller_yaml_text("controller:\n  stiffness: [1, 2, 3]\n", "c.yaml");
  ASSERT_FALSE(count.ok());
  EXPECT_EQ(count.errors[0].key_path, "controller.stiffness");
  EXPECT_EQ(count.errors[0].line, 2);
  const auto unknown = load_controller_yaml_text("controller:\n  stifness: [1, 2, 3, 4, 5, 6]\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.errors[0].key_path, "controller.stifness");
  const auto zero = load_controller_yaml_text("controller:\n  stiffness: [0, 1000, 1000, 5000, 5000, 5000]\n", "c");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.errors[0].to_string().find("stiffness"), std::string::npos);
  const auto mode = load_controller_yaml_text("controller:\n  mode: fast\n", "c");
  ASSERT_FALSE(mode.ok());
  EXPECT_EQ(mode.errors[0].key_path, "controller.mode");
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {
// K = 0 (a force-controlled axis in contact) is discretised exactly too: a mass and a damper
// driven by a constant force reach v = F/D (1 − e^(−D t/M)) and x = ∫v.
TEST(Admittance, MassDamperWithoutSpringIsExact) {
  const double m = 10, d = 250, f = 10, t = 0.01;
  const AxisModel a = AxisModel::discretise(m, d, 0, t);
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int k = 0; k < 50; ++k) s = a.phi * s + a.gamma * f;
  const double tt = 50 * t, tau = m / d;
  EXPECT_NEAR(s[1], f / d * (1 - std::exp(-tt / tau)), 1e-12);
  EXPECT_NEAR(s[0], f / d * (tt - tau * (1 - std::exp(-tt / tau))), 1e-12);
}
}  // namespace
}  // namespace capek
