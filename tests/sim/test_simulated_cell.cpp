// The simulated cell, closed loop on MuJoCo: it must behave like the lab's cell in the ways
// the controller depends on (thesis chapters 2, 6 and 9).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <cmath>
#include <cstdio>

#include "analysis/spectrum.hpp"
#include "analysis/step_metrics.hpp"
#include "brush_fixture.hpp"
#include "model/forward_kinematics.hpp"
#include "sim/sim_link.hpp"
#include "sim_fixture.hpp"

namespace capek {
namespace {

using testing::average;
using testing::SimRun;

CellSettings with_tool(ToolMount tool) {
  CellSettings s = CellSettings::builtin();
  s.tool = tool;
  return s;
}

TEST(SimulatedCell, ToolWeightShowsInTheFlangeWrenchAtP3) {
  SimRun brush = SimRun::start("P3", with_tool(ToolMount::Brush));
  brush.run(2.0);
  const double fz = average(brush.column([](const Sample& s) { return s.wrench_raw[2]; }, 0.5));
  EXPECT_NEAR(fz, -(0.346 + 2.645) * 9.81, 0.5);  // −29.34 N (thesis 2.8 + 6.2)

  // Without a tool only the controller model's error remains: about 0.3 N (README).
  SimRun bare = SimRun::start("P3", with_tool(ToolMount::None));
  bare.run(2.0);
  double error[3];
  for (int k = 0; k < 3; ++k) {
    error[k] = average(bare.column([k](const Sample& s) { return s.wrench_raw[k]; }, 0.5));
    EXPECT_LT(std::abs(error[k]), 0.6) << k;
  }
  std::printf("P3: brush tool f_z %.2f N (its weight %.2f N); no tool, the model's error f [%.2f %.2f %.2f] N\n", fz,
              -(0.346 + 2.645) * 9.81, error[0], error[1], error[2]);
  SimRun flange = SimRun::start("P3", with_tool(ToolMount::Flange));
  flange.run(2.0);
  const double fz_flange = average(flange.column([](const Sample& s) { return s.wrench_raw[2]; }, 0.5));
  const double fz_bare = average(bare.column([](const Sample& s) { return s.wrench_raw[2]; }, 0.5));
  EXPECT_NEAR(fz_flange - fz_bare, -0.346 * 9.81, 0.05);
}

struct StepRun {
  std::vector<double> t, u, q, tau;
};

StepRun joint1_step(const std::string& pose) {
  SimRun r = SimRun::start(pose, with_tool(ToolMount::None));
  const double q0 = r.cell->state().q_rad[0];
  r.run(1.5, [&](double t, RobotCommand& c) {
    if (t >= 0.2 - 1e-9) c.q_rad[0] = q0 + 0.017;  // one period's maximum travel, 0.01 s · 98 °/s
  });
  StepRun s;
  for (const auto& x : r.samples) {
    s.t.push_back(x.t_s);
    s.u.push_back(x.qc_rad[0] - q0);
    s.q.push_back(x.q_rad[0] - q0);
    s.tau.push_back(x.tau_m_nm[0]);
  }
  EXPECT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  return s;
}

TEST(SimulatedCell, JointOneStepSettlesAsymptoticallyDiffersByPoseAndRingsAtP2) {
  const StepRun p1 = joint1_step("P1"), p2 = joint1_step("P2");
  for (const auto& [pose, s] : {std::pair{"P1", &p1}, std::pair{"P2", &p2}}) {
    const StepMetrics m = step_metrics(s->t, s->q, 0.2, {});
    ASSERT_TRUE(m.valid);
    std::printf("joint-1 step at %s: overshoot %.3f %%, τ63 %.3f s, final %.6f rad\n", pose, 100 * m.overshoot,
                m.time_constant_63, s->q.back());
    EXPECT_NEAR(s->q.back(), 0.017, 2e-5);
    EXPECT_LT(m.overshoot, 0.03);  // reached asymptotically: the servo follows its braking reference within 3 %
    EXPECT_GT(m.time_constant_63, 0.02);
    EXPECT_GE(fitted_model_order(s->t, s->u, s->q, 6), 3);  // of order above two
  }
  double diff = 0;
  for (std::size_t i = 0; i < p1.q.size(); ++i) diff = std::max(diff, std::abs(p1.q[i] - p2.q[i]));
  EXPECT_GT(diff, 0.017 * 0.002) << "the responses at P1 and P2 must differ";  // q is noise-free
  // Ringing of the heavily loaded joint: sampled at 100 Hz its ~45 Hz alternates cycle by
  // cycle (the thesis's "50 Hz"). A second difference passes it and removes the slow motion.
  auto ringing = [](const StepRun& s) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 22; k < 60; ++k, ++n) {
      const double d2 = (s.tau[k] - 2 * s.tau[k - 1] + s.tau[k - 2]) / 4;
      sum += d2 * d2;
    }
    return std::sqrt(sum / n);
  };
  std::printf("joint-1 step: P1/P2 max difference %.3g rad; ringing P2 %.3g, P1 %.3g N·m\n", diff, ringing(p2),
              ringing(p1));
  EXPECT_GT(ringing(p2), 1.0);  // N·m
  EXPECT_GT(ringing(p2), 20 * ringing(p1));
}

TEST(SimulatedCell, RunningBrushShakesAt24_6HzAndShiftsTheOffset) {
  SimRun r = SimRun::start("P5", with_tool(ToolMount::Brush));
  r.run(14.0, [](double t, RobotCommand& c) { c.brush_on = t >= 7 - 1e-9; });
  const auto fx_on = r.column([](const Sample& s) { return s.wrench_raw[0]; }, 8, 14);
  const SpectralPeak peak = dominant_peak(amplitude_spectrum(fx_on, 100.0), 2, 49);
  EXPECT_NEAR(peak.frequency_hz, 24.6, 0.3);
  EXPECT_GT(peak.amplitude, 0.5);
  const auto fx_off = r.column([](const Sample& s) { return s.wrench_raw[0]; }, 2, 7);
  const auto fz_off = r.column([](const Sample& s) { return s.wrench_raw[2]; }, 2, 7);
  const auto fz_on = r.column([](const Sample& s) { return s.wrench_raw[2]; }, 8, 14);
  EXPECT_GT(std::abs(average(fx_on) - average(fx_off)), 0.15);
  EXPECT_GT(std::abs(average(fz_on) - average(fz_off)), 0.1);
  EXPECT_TRUE(r.states.back().brush_output);
  EXPECT_TRUE(r.states.back().io[20]);  // signal 21, the brush relay
  // Without the brush running the spectrum has no such peak.
  EXPECT_LT(dominant_peak(amplitude_spectrum(fx_off, 100.0), 20, 30).amplitude, 0.2);
}

TEST(SimulatedCell, APushReadsBackInTheFlangeWrenchWithinFivePercent) {
  for (int axis = 0; axis < 3; ++axis) {
    SimRun r = SimRun::start("P3");
    Wrench push = Wrench::Zero();
    push[axis] = 25;
    r.run(3.0, [&](double t, RobotCommand&) { r.cell->set_push(t >= 1 - 1e-9 ? push : Wrench::Zero()); });
    const auto f = [axis](const Sample& s) { return s.wrench_raw[axis]; };
    const double delta = average(r.column(f, 1.5, 3)) - average(r.column(f, 0.3, 1));
    EXPECT_NEAR(delta, 25, 25 * 0.05) << "axis " << axis;
  }
}

using testing::brush_on_the_vamp;

TEST(SimulatedCell, RunningBrushDragsTheShoeAlongItsBristlesAndOnlyWhileRunning) {
  SimRun r;
  std::string error;
  r.cell = SimulatedCell::create(RobotDescription::builtin(), with_tool(ToolMount::Brush), brush_on_the_vamp(), &error);
  ASSERT_TRUE(r.cell) << error;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> contact;  // the environment's force on the brush, each cycle
  r.run(13.0, [&](double now, RobotCommand& c) {
    c.brush_on = now >= 3 - 1e-9 && now < 8 - 1e-9;
    t.push_back(now);
    contact.push_back(r.cell->brush_contact_force());
  });
  ASSERT_TRUE(r.cell->stop_reason().empty()) << r.cell->stop_reason();
  auto mean = [&](const std::vector<Eigen::Vector3d>& v, double t0, double t1) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
      if (t[k] >= t0 - 1e-9 && t[k] < t1 - 1e-9) sum += v[k], ++n;
    return Eigen::Vector3d(sum / n);
  };
  std::vector<Eigen::Vector3d> wrench;
  for (std::size_t k = 1; k < r.samples.size(); ++k)  // sample k is the state at t[k − 1] + T
    wrench.push_back(
        Eigen::Vector3d(r.samples[k].wrench_raw[0], r.samples[k].wrench_raw[1], r.samples[k].wrench_raw[2]));

  // With the roller still, the force is the press along the surface normal n. The bristles'
  // surface velocity at the bottom of the roller, which turns about the motor axis a, is
  // +ω·a × (p − c) with p − c = −r·n; the friction on the brush is against it: along a × n.
  const Pose flange = forward_kinematics(RobotDescription::builtin(), brush_on_the_vamp()).flange;
  const Eigen::Vector3d axis = flange.linear() * CellSettings::builtin().motor_axis();
  const Eigen::Vector3d off = mean(contact, 1.5, 3), on = mean(contact, 5, 8), stopped = mean(contact, 11, 13);
  const Eigen::Vector3d n = off.normalized();
  const Eigen::Vector3d drag_direction = axis.cross(n).normalized();
  auto tangential = [&n](const Eigen::Vector3d& f) { return Eigen::Vector3d(f - f.dot(n) * n); };
  const double mu = std::max(CellSettings::builtin().brush_friction, CellSettings::builtin().shoe_friction);
  const Eigen::Vector3d w_drag = tangential(mean(wrench, 5, 8) - mean(wrench, 1.5, 3));
  const Eigen::Vector3d w_back = tangential(mean(wrench, 11, 13) - mean(wrench, 1.5, 3));
  std::printf(
      "bristle friction: F_n %.2f N off, %.2f N on; tangential %.2f N on (mu F_n %.2f N), %.2f N stopped "
      "again; flange wrench tangential change %.2f N on (cos to the drag direction %.3f), %.2f N stopped\n",
      off.dot(n), on.dot(n), tangential(on).norm(), mu * on.dot(n), tangential(stopped).norm(), w_drag.norm(),
      w_drag.normalized().dot(drag_direction), w_back.norm());
  ASSERT_GT(off.dot(n), 5.0) << "the brush must be pressed on the shoe";
  ASSERT_GT(on.dot(n), 5.0);
  // Running: kinetic friction μ·F_n (bounded by it), along the drag direction, about 6 m/s of
  // bristle speed being far above the slip speed where the force fades.
  EXPECT_LE(tangential(on).norm(), mu * on.dot(n) * 1.02);
  EXPECT_GT(tangential(on).norm(), mu * on.dot(n) * 0.9);
  EXPECT_GT(tangential(on).normalized().dot(drag_direction), 0.99);
  // The flange wrench, from the joint torques alone, shows it: its tangential change when the
  // motor runs is the drag, within the model error and the motor's own offset (under 1 N).
  EXPECT_NEAR(w_drag.norm(), tangential(on).norm(), 0.1 * tangential(on).norm() + 1.0);
  EXPECT_GT(w_drag.normalized().dot(drag_direction), 0.95);
  // Stopped again, the drag is gone: what remains tangentially is under a twentieth of it.
  EXPECT_LT(tangential(stopped).norm(), 0.05 * tangential(on).norm());
  EXPECT_LT(w_back.norm(), 0.05 * w_drag.norm() + 0.5);
}

TEST(SimulatedCell, EveryEStopSourceDropsTheDrivesWithinOneCycleAndLatchesUntilReset) {
  for (EStopSource src :
       {EStopSource::SmartPad, EStopSource::ExternalA, EStopSource::ExternalB, EStopSource::Partner}) {
    SimRun r = SimRun::start("P3");
    r.run(0.5);
    EXPECT_TRUE(r.states.back().drives_active());
    r.cell->set_estop(src, true);
    r.run(0.01);  // exactly one cycle
    const RobotState& s = r.states.back();
    EXPECT_FALSE(s.drives_active()) << to_string(src);
    EXPECT_EQ(s.safety, SafetyState::StopLevel1);
    EXPECT_TRUE(s.estop.any());
    EXPECT_NE(r.cell->stop_reason().find("emergency stop"), std::string::npos);
    switch (src) {
      case EStopSource::SmartPad: EXPECT_TRUE(s.estop.smartpad); break;
      case EStopSource::ExternalA: EXPECT_TRUE(s.estop.external_channel_a && !s.io[0] && !s.io[1]); break;
      case EStopSource::ExternalB: EXPECT_TRUE(s.estop.external_channel_b && !s.io[9] && !s.io[10]); break;
      case EStopSource::Partner: EXPECT_TRUE(s.estop.partner && !s.io[2] && !s.io[11]); break;
    }
    // The arm is held where it stopped, whatever is commanded.
    const JointVector stopped = s.q_rad;
    r.run(0.5, [](double, RobotCommand& c) { c.q_rad[0] += 0.01; });
    EXPECT_LT((r.states.back().q_rad - stopped).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_FALSE(r.cell->reset()) << "reset refused while the e-stop is pressed";
    r.cell->set_estop(src, false);
    r.run(0.05);
    EXPECT_FALSE(r.states.back().drives_active()) << "released is not reset: still stopped";
    EXPECT_TRUE(r.cell->reset());
    r.run(0.05);
    EXPECT_TRUE(r.states.back().drives_active());
    EXPECT_EQ(r.states.back().safety, SafetyState::Normal);
  }
}

TEST(SimulatedCell, PartnerCircuitNeedsTheJumperWhenTheRobotsAreApart) {
  SimRun r = SimRun::start("P3");
  r.cell->set_partner_jumper(false);
  r.run(0.02);
  EXPECT_FALSE(r.states.back().drives_active());
  EXPECT_TRUE(r.states.back().estop.partner);
  EXPECT_FALSE(r.cell->reset());
  r.cell->set_partner_jumper(true);
  EXPECT_TRUE(r.cell->reset());
}

TEST(SimulatedCell, CabinetRefusesACommandJumpingBeyondVmaxT) {
  SimRun r = SimRun::start("P3");
  r.run(0.2);
  r.run(0.01, [](double, RobotCommand& c) { c.q_rad[3] += 0.05; });  // v_max,4·T = 0.0227 rad
  EXPECT_FALSE(r.states.back().drives_active());
  EXPECT_NE(r.cell->stop_reason().find("joint 4"), std::string::npos) << r.cell->stop_reason();
  // A jump within the limit is accepted.
  SimRun ok = SimRun::start("P3");
  ok.run(0.01, [](double, RobotCommand& c) { c.q_rad[3] += 0.02; });
  EXPECT_TRUE(ok.states.back().drives_active()) << ok.cell->stop_reason();
}

TEST(SimulatedCell, SameSeedSameBitsOtherSeedOtherNoise) {
  auto run = [](std::uint64_t seed) {
    CellSettings s = CellSettings::builtin();
    s.seed = seed;
    SimRun r = SimRun::start("P5", s);
    r.run(1.5, [](double t, RobotCommand& c) { c.brush_on = t > 0.5; });
    return r.states;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  bool same = true, differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].q_rad == b[i].q_rad && a[i].tau_measured_nm == b[i].tau_measured_nm;
    differs = differs || a[i].tau_measured_nm != c[i].tau_measured_nm;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

TEST(SimulatedCell, BadSettingsAreRefusedWithAReason) {
  std::string error;
  CellSettings s = CellSettings::builtin();
  s.brush_motor.mass_kg = -1;
  EXPECT_FALSE(SimulatedCell::create(RobotDescription::builtin(), s, named_pose("P3").value(), &error));
  EXPECT_NE(error.find("brush_motor.mass_kg"), std::string::npos) << error;
  JointVector outside = named_pose("P3").value();
  outside[1] = 2.5;  // beyond ±120°
  EXPECT_FALSE(SimulatedCell::create(RobotDescription::builtin(), CellSettings::builtin(), outside, &error));
  EXPECT_NE(error.find("limits"), std::string::npos) << error;
  RobotDescription no_inertia = RobotDescription::builtin();
  no_inertia.joints[3].inertial.reset();
  EXPECT_FALSE(SimulatedCell::create(no_inertia, CellSettings::builtin(), named_pose("P3").value(), &error));
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {

TEST(SimLink, OneExchangePerCycleBehindTheRobotLinkContract) {
  std::string error;
  auto cell =
      SimulatedCell::create(RobotDescription::builtin(), CellSettings::builtin(), named_pose("P3").value(), &error);
  ASSERT_TRUE(cell) << error;
  SimLink link(*cell, false);
  RobotLink& robot = link;
  EXPECT_DOUBLE_EQ(robot.period_s(), 0.01);
  RobotState s;
  ASSERT_TRUE(robot.receive(s));
  EXPECT_EQ(s.session, SessionState::CommandingActive);
  EXPECT_DOUBLE_EQ(s.time_s, 0);
  RobotCommand c;
  c.q_rad = s.q_rad;
  c.q_rad[0] += 0.01;
  for (int k = 0; k < 50; ++k) {
    robot.send(c);
    ASSERT_TRUE(robot.receive(s));
  }
  EXPECT_NEAR(s.time_s, 0.5, 1e-12);
  EXPECT_NEAR(s.q_rad[0], named_pose("P3").value()[0] + 0.01, 1e-4);
  EXPECT_EQ(s.q_commanded_rad[0], c.q_rad[0]);
}

// A paced cell that fell behind (a dialog, a slow disk held its client) keeps the wall clock's pace
// from then on instead of running the missed periods flat out. Asserted as a lower bound on the
// time the next periods take, which a loaded machine can only lengthen.
TEST(SimLink, APacedCellKeepsItsPaceAfterAStallInsteadOfCatchingUp) {
  std::string error;
  auto cell =
      SimulatedCell::create(RobotDescription::builtin(), CellSettings::builtin(), named_pose("P3").value(), &error);
  ASSERT_TRUE(cell) << error;
  SimLink link(*cell, true);
  RobotState s;
  ASSERT_TRUE(link.receive(s));
  RobotCommand hold;
  hold.q_rad = s.q_commanded_rad;
  for (int k = 0; k < 5; ++k) {
    link.send(hold);
    ASSERT_TRUE(link.receive(s));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // 30 periods without an exchange
  const auto start = std::chrono::steady_clock::now();
  constexpr int kPeriods = 20;
  for (int k = 0; k < kPeriods; ++k) {
    link.send(hold);
    ASSERT_TRUE(link.receive(s));
  }
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(took_s, (kPeriods - 2) * 0.01) << "caught up flat out";
  EXPECT_GE(link.late_restarts(), 1u);
}

}  // namespace
}  // namespace capek
