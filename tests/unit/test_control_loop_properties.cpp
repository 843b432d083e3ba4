// The control loop against hand-built states (no simulated cell): a random property test over
// a million cycles of plausible and implausible states and requests (the command is always
// finite, inside the joint limits and within v_max·T of the previous one), the allocation-free
// cycle, and the all-or-nothing settings swap at a cycle boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"
#include "control/builtin_tools.hpp"
#include "control/controller_settings.hpp"
#include "link/robot_state.hpp"
#include "loop/control_loop.hpp"
#include "model/forward_kinematics.hpp"
#include "model/robot_description.hpp"
#include "safety/supervisor.hpp"

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kSeed = 20240612;

const RobotDescription& robot() {
  return RobotDescription::builtin();
}

const ToolDescription& brush_tool() {
  const ToolDescription* t = builtin_tool("brush");
  EXPECT_NE(t, nullptr);
  return t ? *t : ToolDescription::builtin();
}

// The thesis's working pose P3, well inside every limit.
JointVector p3() {
  return (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();
}

// The joint torques the brush tool's weight causes at q, τ = Jᵀ w: what τ_ext reads with the
// tool mounted and nothing else touching it (the loop's compensation then leaves about zero).
JointVector tool_weight_torques(const JointVector& q) {
  static const ToolCompensation tool(brush_tool());
  KinematicState fk;
  forward_kinematics(robot(), q, fk);
  return flange_jacobian(fk).transpose() * tool.gravity_wrench(fk.flange.linear());
}

// A healthy cell: commanding, drives on, no e-stop, the robot where it was commanded, the tool
// hanging on the flange.
RobotState healthy(const JointVector& q, double time_s) {
  RobotState s;
  s.time_s = time_s;
  s.q_rad = q;
  s.q_commanded_rad = q;
  if (q.allFinite()) s.tau_ext_nm = s.tau_measured_nm = tool_weight_torques(q);
  s.session = SessionState::CommandingActive;
  s.quality = ConnectionQuality::Excellent;
  s.safety = SafetyState::Normal;
  s.drives.fill(DriveState::Active);
  return s;
}

// Every field of the settings, one by one; the YAML text as well, which carries every field
// the format has (so a field added later is compared too).
void expect_same_settings(const ControllerSettings& a, const ControllerSettings& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.kp, b.kp);
  EXPECT_EQ(a.virtual_mass, b.virtual_mass);
  EXPECT_EQ(a.damping_ratio, b.damping_ratio);
  EXPECT_EQ(a.force_reference, b.force_reference);
  EXPECT_EQ(a.dead_band, b.dead_band);
  EXPECT_EQ(a.max_bandwidth_rad_s, b.max_bandwidth_rad_s);
  EXPECT_EQ(a.contact_force_n, b.contact_force_n);
  EXPECT_EQ(a.environment_stiffness_n_per_m, b.environment_stiffness_n_per_m);
  EXPECT_EQ(a.nullspace_gain, b.nullspace_gain);
  EXPECT_EQ(a.lowpass_hz, b.lowpass_hz);
  EXPECT_EQ(a.notch, b.notch);
  EXPECT_EQ(a.dls.singular_threshold, b.dls.singular_threshold);
  EXPECT_EQ(a.dls.max_damping, b.dls.max_damping);
  EXPECT_EQ(a.period_s, b.period_s);
  EXPECT_EQ(controller_yaml(a), controller_yaml(b));
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
}

// A valid settings set that differs from the defaults in every field.
ControllerSettings different_settings() {
  ControllerSettings s;
  s.mode = ComplianceMode::Thesis;
  s.stiffness = {800, 900, 1100, 4000, 4500, 5500};
  s.kp = (JointVector() << 0.03, 0.02, 0.04, 0.02, 0.04, 0.02, 0.04).finished();
  s.virtual_mass = {0.4, 0.5, 0.6, 0.03, 0.04, 0.05};
  s.damping_ratio = {0.9, 1.1, 1.2, 0.8, 1.3, 1.4};
  s.force_reference = {1, -2, 3, 0.1, -0.2, 0.3};
  s.dead_band = {0.1, 0.2, 0.3, 0.01, 0.02, 0.03};
  s.max_bandwidth_rad_s = 15;
  s.contact_force_n = 4;
  s.environment_stiffness_n_per_m = 15000;
  s.nullspace_gain = 0.2;
  s.lowpass_hz = 15;
  s.notch = false;
  s.dls.singular_threshold = 0.05;
  s.dls.max_damping = 0.08;
  s.period_s = 0.005;
  EXPECT_TRUE(s.validate().empty());
  return s;
}

// ---------------------------------------------------------------------------------------------
// The random property test.

// What the random run goes through, so the test shows it covered both running and stopped cycles.
struct Coverage {
  long cycles = 0, running = 0, stopped = 0, thesis = 0, robust = 0, brush = 0;
  long settings_valid = 0, settings_invalid = 0, moves = 0, sessions = 0, steps = 0, brush_commanded = 0;
  std::array<long, kStopReasonCount> latched{};
};

class RandomCell {
 public:
  explicit RandomCell(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double non_finite() {
    const int k = pick(3);
    return k == 0 ? kNaN : k == 1 ? kInf : -kInf;
  }

  // A joint vector near a limit of one joint: within a few degrees inside, exactly at, or beyond it.
  JointVector near_limit(JointVector q) {
    const int i = pick(kJoints);
    const JointSpec& j = robot().joints[i];
    const double limit = chance(0.5) ? j.position_min_rad : j.position_max_rad;
    const double inward = limit == j.position_min_rad ? 1 : -1;
    const int k = pick(4);
    const double offset = k == 0 ? 0.0 : k == 1 ? uniform(0, deg_to_rad(4)) : uniform(-deg_to_rad(3), 0);
    q[i] = limit + inward * offset;
    return q;
  }

  // Uniform within the limits; near a limit (as near_limit) with probability `p_near`.
  JointVector random_target(double p_near) {
    JointVector q;
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& j = robot().joints[i];
      q[i] = uniform(j.position_min_rad, j.position_max_rad);
    }
    if (chance(p_near)) q = near_limit(q);
    return q;
  }

  // Random settings: mostly valid (random mode, gains, period, filters), sometimes with one
  // field broken.
  ControllerSettings random_settings() {
    ControllerSettings s;
    s.mode = chance(0.5) ? ComplianceMode::Thesis : ComplianceMode::Robust;
    for (int i = 0; i < 3; ++i) s.stiffness[i] = std::exp(uniform(std::log(100.0), std::log(1e5)));
    for (int i = 3; i < 6; ++i) s.stiffness[i] = std::exp(uniform(std::log(5.0), std::log(1e4)));
    for (int i = 0; i < kJoints; ++i) s.kp[i] = uniform(0, 1);
    for (int i = 0; i < 6; ++i) {
      s.virtual_mass[i] = std::exp(uniform(std::log(0.01), std::log(10.0)));
      s.damping_ratio[i] = uniform(0.3, 3);
      s.force_reference[i] = chance(0.8) ? 0 : uniform(-20, 20);
      s.dead_band[i] = chance(0.8) ? 0 : uniform(0, 5);
    }
    s.max_bandwidth_rad_s = uniform(2, 50);
    s.nullspace_gain = uniform(0, 1);
    const double periods[] = {0.01, 0.005, 0.002, 0.001};
    s.period_s = chance(0.8) ? periods[pick(4)] : uniform(1e-3, 1e-2);
    s.lowpass_hz = chance(0.2) ? 0 : uniform(1, 0.45 / s.period_s);
    s.notch = chance(0.7);
    s.dls.singular_threshold = uniform(0, 0.2);
    s.dls.max_damping = uniform(0.01, 0.2);
    if (chance(0.3)) {
      switch (pick(8)) {
        case 0: s.stiffness[pick(6)] = chance(0.5) ? 0 : non_finite(); break;
        case 1: s.kp[pick(kJoints)] = chance(0.5) ? -0.1 : non_finite(); break;
        case 2: s.period_s = chance(0.5) ? 0 : non_finite(); break;
        case 3: s.lowpass_hz = 0.6 / s.period_s; break;
        case 4: s.virtual_mass[pick(6)] = chance(0.5) ? 0 : non_finite(); break;
        case 5: s.dls.max_damping = chance(0.5) ? 0 : non_finite(); break;
        case 6: s.damping_ratio[pick(6)] = non_finite(); break;
        default: s.period_s = 0.5; break;
      }
    }
    return s;
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

TEST(ControlLoopProperties, CommandIsAlwaysFiniteInsideTheLimitsAndRateLimited) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr long kCycles = 200'000;  // about ten times slower under AddressSanitizer
#else
  constexpr long kCycles = 1'000'000;  // about 4 s in Release
#endif
  RandomCell r(kSeed);
  const JointVector q_min = robot().position_min(), q_max = robot().position_max(), v_max = robot().velocity_max();
  std::unique_ptr<ControlLoop> loop;
  JointVector previous = p3();  // the command returned last
  double t = 0;
  Coverage cov;

  // A session: a new loop with random valid settings, its first cycle on a clean state where the
  // robot stands. A stop that lasts (inside a joint limit margin nothing but jogging the arm out
  // helps; a non-finite simulated force stays until replaced) ends the session: the operator jogs
  // the arm clear of the limits and starts a new one.
  auto start_session = [&]() {
    ControllerSettings settings;
    do settings = r.random_settings();
    while (!settings.validate().empty());
    loop = std::make_unique<ControlLoop>(robot(), settings, SupervisorSettings{}, brush_tool());
    const double clear = deg_to_rad(10);
    for (int i = 0; i < kJoints; ++i) previous[i] = std::clamp(previous[i], q_min[i] + clear, q_max[i] - clear);
    const RobotCommand& first = loop->cycle(healthy(previous, t += settings.period_s));
    ASSERT_TRUE(first.q_rad.allFinite());
    for (int i = 0; i < kJoints; ++i)  // the command starts where the robot stands
      ASSERT_LE(std::abs(first.q_rad[i] - previous[i]), v_max[i] * settings.period_s + 1e-12) << "joint " << i + 1;
    previous = first.q_rad;
    ++cov.sessions;
  };
  start_session();
  ASSERT_FALSE(::testing::Test::HasFatalFailure());

  // The world the loop sees: the robot follows the command with a tracking error of up to 0.3
  // v_max·T, and now and then something goes wrong for a while (an episode of some length).
  int estop_left = 0, drives_left = 0, safety_left = 0, quality_left = 0, push_left = 0, teleport_left = 0;
  int brush_left = 0, stopped_for = 0;
  EStopInputs estop;
  bool brush = false;
  double push_scale = 2;
  const auto start = std::chrono::steady_clock::now();

  for (long k = 1; k <= kCycles; ++k) {
    if (stopped_for > 500) {
      start_session();
      ASSERT_FALSE(::testing::Test::HasFatalFailure());
      stopped_for = 0;
      continue;
    }
    ControlLoop& l = *loop;
    // --- requests from "other threads", between cycles
    if (r.chance(0.0005)) {
      const ControllerSettings next = r.random_settings();
      Phrase reason;
      const bool ok = l.submit_settings(next, &reason);
      ASSERT_EQ(ok, next.validate().empty()) << to_string(reason);
      ASSERT_EQ(ok, reason.empty()) << to_string(reason);
      ++(ok ? cov.settings_valid : cov.settings_invalid);
    }
    if (r.chance(0.002)) {
      Wrench w;
      for (int i = 0; i < 6; ++i) w[i] = r.uniform(-1, 1) * (i < 3 ? 40 : 4);
      if (r.chance(0.1)) w[r.pick(6)] = r.chance(0.5) ? 1e4 : r.non_finite();
      if (r.chance(0.3)) w.setZero();
      l.set_injected_wrench(w);
    }
    if (r.chance(0.001)) l.set_compliance(r.chance(0.8));
    if (r.chance(0.004)) {
      JointTrajectory::Limits limits;
      limits.velocity_fraction = r.uniform(0.05, 1.0);
      limits.acceleration_rad_s2 = r.uniform(0.5, 20);
      JointVector target = r.random_target(0.1);
      if (r.chance(0.02)) target[r.pick(kJoints)] += r.chance(0.5) ? 1.0 : -1.0;  // beyond a limit
      l.move_to(target, limits);
      ++cov.moves;
    }
    if (r.chance(0.003)) {
      // A step input (joint-step's): half of them beyond one period's travel, which the loop refuses.
      JointVector target = previous;
      const int j = r.pick(kJoints);
      target[j] += r.uniform(-2, 2) * v_max[j] * l.settings().period_s;
      l.step_to(target);
      ++cov.steps;
    }
    if (r.chance(0.003)) l.request_brush(r.chance(0.7));
    if (r.chance(0.0005)) l.request_stop();
    if (r.chance(0.02)) l.request_acknowledge();

    // --- the state of this cycle
    const double period = l.settings().period_s;
    t += period;
    JointVector q;
    for (int i = 0; i < kJoints; ++i) q[i] = previous[i] + r.uniform(-0.3, 0.3) * v_max[i] * period;
    if (teleport_left > 0) {
      --teleport_left;  // the measurement is somewhere else for a while (e.g. near a limit)
      q = r.chance(0.9) ? r.near_limit(q) : r.random_target(0);
    } else if (r.chance(0.0002)) {
      teleport_left = r.pick(20);
    }
    RobotState s = healthy(q, t);
    s.cycle = static_cast<std::uint64_t>(k);
    s.q_commanded_rad = r.chance(0.99) ? previous : r.random_target(0.3);
    for (int i = 0; i < kJoints; ++i) {
      s.tau_commanded_nm[i] = r.uniform(-60, 60);
      s.tau_ext_nm[i] += r.uniform(-1, 1) * push_scale;  // on top of the tool's weight
      s.tau_measured_nm[i] = s.tau_commanded_nm[i] + s.tau_ext_nm[i];
    }
    if (push_left > 0) {
      --push_left;
    } else if (r.chance(0.002)) {
      push_left = r.pick(300);
      push_scale = r.uniform(0, 50);  // up to ±50 Nm on every joint
    } else {
      push_scale = 2;
    }
    if (brush_left > 0) {
      --brush_left;
    } else if (r.chance(0.002)) {
      brush_left = r.pick(2000);
      brush = !brush;
    }
    s.brush_output = brush;
    // E-stops, drives, safety, quality: episodes.
    if (estop_left > 0) {
      --estop_left;
    } else if (r.chance(0.0005)) {
      estop_left = r.pick(300);
      estop = EStopInputs{};
      switch (r.pick(5)) {
        case 0: estop.smartpad = true; break;
        case 1: estop.external_channel_a = true; break;
        case 2: estop.external_channel_b = true; break;
        case 3: estop.partner = true; break;
        default: estop.external_channel_a = estop.external_channel_b = estop.partner = true; break;
      }
    } else {
      estop = EStopInputs{};
    }
    s.estop = estop;
    if (drives_left > 0) {
      --drives_left;
      s.drives[r.pick(kJoints)] = r.chance(0.5) ? DriveState::Off : DriveState::Transitioning;
    } else if (r.chance(0.0005)) {
      drives_left = r.pick(100);
    }
    if (safety_left > 0) {
      --safety_left;
      s.safety = SafetyState::StopLevel1;
    } else if (r.chance(0.0003)) {
      safety_left = r.pick(100);
    }
    if (quality_left > 0) {
      --quality_left;
      s.quality = ConnectionQuality::Fair;
    } else if (r.chance(0.0003)) {
      quality_left = r.pick(50);
    }
    // Occasional NaN or Inf in any field.
    if (r.chance(0.001)) {
      const int i = r.pick(kJoints);
      const double bad = r.non_finite();
      switch (r.pick(6)) {
        case 0: s.q_rad[i] = bad; break;
        case 1: s.q_commanded_rad[i] = bad; break;
        case 2: s.tau_measured_nm[i] = bad; break;
        case 3: s.tau_commanded_nm[i] = bad; break;
        case 4: s.tau_ext_nm[i] = bad; break;
        default: s.time_s = bad; break;
      }
    }

    // --- the cycle and its properties
    const RobotCommand& cmd = l.cycle(s);
    const double active_period = l.settings().period_s;
    const Sample& sample = l.sample();
    ASSERT_TRUE(cmd.q_rad.allFinite()) << "cycle " << k << ": " << cmd.q_rad.transpose() << "; "
                                       << code_name(l.supervisor().reason()) << " " << l.supervisor().detail();
    for (int i = 0; i < kJoints; ++i) {
      ASSERT_GE(cmd.q_rad[i], q_min[i]) << "cycle " << k << " joint " << i + 1 << " "
                                        << code_name(l.supervisor().reason());
      ASSERT_LE(cmd.q_rad[i], q_max[i]) << "cycle " << k << " joint " << i + 1 << " "
                                        << code_name(l.supervisor().reason());
      ASSERT_LE(std::abs(cmd.q_rad[i] - previous[i]), v_max[i] * active_period + 1e-12)
          << "cycle " << k << " joint " << i + 1 << ": " << previous[i] << " → " << cmd.q_rad[i] << " ("
          << code_name(l.supervisor().reason()) << " " << l.supervisor().detail() << ")";
    }
    ASSERT_EQ(sample.fault, static_cast<std::uint16_t>(l.supervisor().reason())) << "cycle " << k;
    ASSERT_EQ(sample.qc_rad, cmd.q_rad) << "cycle " << k;
    // The brush by its one rule: never in a cycle with a stop latched or a drive not active.
    if (l.supervisor().stopped() || !s.drives_active()) {
      ASSERT_FALSE(cmd.brush_on) << "cycle " << k << " " << code_name(l.supervisor().reason());
    }
    if (cmd.brush_on) ++cov.brush_commanded;
    previous = cmd.q_rad;

    ++cov.cycles;
    if (l.supervisor().stopped()) {
      ++cov.stopped;
      ++stopped_for;
      ++cov.latched[static_cast<int>(l.supervisor().reason())];
    } else {
      ++cov.running;
      stopped_for = 0;
    }
    ++(l.settings().mode == ComplianceMode::Thesis ? cov.thesis : cov.robust);
    if (s.brush_output) ++cov.brush;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%ld cycles in %.2f s (%.2f us/cycle), %ld sessions: %ld running, %ld stopped; thesis %ld, robust %ld, "
      "brush on %ld\n",
      cov.cycles, seconds, 1e6 * seconds / static_cast<double>(cov.cycles), cov.sessions, cov.running, cov.stopped,
      cov.thesis, cov.robust, cov.brush);
  std::printf("settings submitted: %ld valid, %ld refused; %ld moves\n", cov.settings_valid, cov.settings_invalid,
              cov.moves);
  for (int i = 1; i < kStopReasonCount; ++i)
    if (cov.latched[i] > 0)
      std::printf("  stopped cycles with %s: %ld\n", code_name(static_cast<StopReason>(i)), cov.latched[i]);
  // The run has to have exercised both sides of the loop, and every kind of stop, or the property says little.
  EXPECT_GT(cov.running, kCycles / 4);
  EXPECT_GT(cov.stopped, kCycles / 10);
  EXPECT_GT(cov.thesis, kCycles / 10);
  EXPECT_GT(cov.robust, kCycles / 10);
  EXPECT_GT(cov.settings_valid, 10);
  EXPECT_GT(cov.settings_invalid, 10);
  EXPECT_GT(cov.steps, kCycles / 1000);  // ~3 per 1000 cycles
  EXPECT_GT(cov.brush_commanded, kCycles / 20);
  for (StopReason reason :
       {StopReason::SoftwareStop, StopReason::EStopSmartPad, StopReason::EStopExternal, StopReason::EStopPartner,
        StopReason::RobotSafetyStop, StopReason::DrivesOff, StopReason::NonFiniteState, StopReason::JointLimitMargin,
        StopReason::WrenchLimit, StopReason::ConnectionQuality})
    EXPECT_GT(cov.latched[static_cast<int>(reason)], 0) << code_name(reason);
}

// The cycle after a stop that caught the robot far from the last command, or with a position that
// is not a number, still keeps the command continuous, finite and inside the limits.
TEST(ControlLoopProperties, StopHoldsWithoutJumpingEvenOnABadMeasurement) {
  const JointVector v_max = robot().velocity_max(), q_min = robot().position_min(), q_max = robot().position_max();
  struct Case {
    const char* name;
    void (*spoil)(RobotState&);
    StopReason reason;
  };
  const Case cases[] = {
      {"NaN position", [](RobotState& s) { s.q_rad[3] = kNaN; }, StopReason::NonFiniteState},
      {"Inf position", [](RobotState& s) { s.q_rad[0] = kInf; }, StopReason::NonFiniteState},
      {"position beyond the limit",
       [](RobotState& s) { s.q_rad[3] = RobotDescription::builtin().joints[3].position_min_rad - 0.01; },
       StopReason::JointLimitMargin},
      {"position 5 steps away", [](RobotState& s) { s.q_rad[0] += 0.09; }, StopReason::SoftwareStop},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
    double t = 0;
    JointVector previous = loop.cycle(healthy(p3(), t)).q_rad;
    for (int k = 0; k < 5; ++k) previous = loop.cycle(healthy(previous, t += 0.01)).q_rad;
    if (c.reason == StopReason::SoftwareStop) loop.request_stop();
    for (int k = 0; k < 20; ++k) {
      RobotState s = healthy(p3(), t += 0.01);
      c.spoil(s);
      const JointVector cmd = loop.cycle(s).q_rad;
      ASSERT_TRUE(loop.supervisor().stopped());
      EXPECT_EQ(loop.supervisor().reason(), c.reason) << loop.supervisor().detail();
      bool ok = cmd.allFinite();
      EXPECT_TRUE(ok) << "cycle " << k << ": " << cmd.transpose();
      for (int i = 0; i < kJoints && ok; ++i) {
        EXPECT_LE(std::abs(cmd[i] - previous[i]), v_max[i] * 0.01 + 1e-12) << "cycle " << k << " joint " << i + 1;
        EXPECT_GE(cmd[i], q_min[i]) << "cycle " << k << " joint " << i + 1;
        EXPECT_LE(cmd[i], q_max[i]) << "cycle " << k << " joint " << i + 1;
        ok = std::abs(cmd[i] - previous[i]) <= v_max[i] * 0.01 + 1e-12 && cmd[i] >= q_min[i] && cmd[i] <= q_max[i];
      }
      if (!ok) break;  // one report per case
      previous = cmd;
    }
  }
}

// After an acknowledged stop the command resumes from what was sent, not from wherever the
// robot was measured: continuous with the previous command.
TEST(ControlLoopProperties, ResumeAfterAcknowledgeIsContinuousWithTheLastCommand) {
  const JointVector v_max = robot().velocity_max();
  ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
  double t = 0;
  JointVector previous = loop.cycle(healthy(p3(), t)).q_rad;
  loop.request_stop();
  previous = loop.cycle(healthy(p3(), t += 0.01)).q_rad;
  ASSERT_TRUE(loop.supervisor().stopped());
  // The robot is found elsewhere (pushed while stopped, a stale command, …), by 5 steps on A1.
  JointVector moved = p3();
  moved[0] += 5 * v_max[0] * 0.01;
  loop.request_acknowledge();
  for (int k = 0; k < 20; ++k) {
    const JointVector cmd = loop.cycle(healthy(moved, t += 0.01)).q_rad;
    ASSERT_FALSE(loop.supervisor().stopped()) << loop.last_acknowledge_refusal();
    for (int i = 0; i < kJoints; ++i)
      EXPECT_LE(std::abs(cmd[i] - previous[i]), v_max[i] * 0.01 + 1e-12) << "cycle " << k << " joint " << i + 1;
    previous = cmd;
  }
}

// A link that sent the robot its own command instead of the loop's (a late reply's hold) says so:
// the next command is limited from what the robot took, not from the loop's own last one. At
// 0.9 v_max, a hold followed by the next command was 1.8 v_max·T from what the robot held.
TEST(ControlLoopProperties, ALinksHoldIsWhereTheNextCommandIsLimitedFrom) {
  const JointVector v_max = robot().velocity_max();
  ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
  double t = 0;
  JointVector taken = loop.cycle(healthy(p3(), t)).q_rad;  // what the robot last accepted
  JointVector target = p3();
  target[0] += 1.0;
  loop.move_to(target, JointTrajectory::Limits{0.9, 50.0});
  bool replaced = false;
  int holds = 0;
  double fastest = 0;
  for (int k = 0; k < 80; ++k) {
    RobotState s = healthy(taken, t += 0.01);
    s.q_commanded_rad = taken;
    s.command_replaced = replaced;
    const JointVector cmd = loop.cycle(s).q_rad;
    ASSERT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
    replaced = k % 7 == 6;  // every 7th reply is late: the link holds `taken` instead
    if (replaced) {
      ++holds;
      continue;
    }
    for (int i = 0; i < kJoints; ++i) {
      fastest = std::max(fastest, std::abs(cmd[i] - taken[i]) / (v_max[i] * 0.01));
      EXPECT_LE(std::abs(cmd[i] - taken[i]), v_max[i] * 0.01 + 1e-12) << "cycle " << k << " joint " << i + 1;
    }
    taken = cmd;
  }
  EXPECT_EQ(holds, 11);
  EXPECT_GT(fastest, 0.85);  // the move ran near the limit: a step lost would have shown
}

// T1 (manual reduced speed): every command keeps the flange within 250 mm/s of the one before,
// and the move still gets there, later. In AUT the same move runs the flange above 0.5 m/s, so
// the limit is what holds it.
TEST(ControlLoopProperties, InT1TheFlangeStaysBelow250MillimetresPerSecond) {
  for (const OperationMode mode : {OperationMode::Automatic, OperationMode::Test1}) {
    SCOPED_TRACE(to_string(mode));
    ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
    double t = 0;
    auto state = [&](const JointVector& q) {
      RobotState s = healthy(q, t);
      s.operation_mode = mode;
      t += 0.01;
      return s;
    };
    JointVector q = loop.cycle(state(p3())).q_rad;
    JointVector target = p3();
    target[0] += 1.0;
    loop.move_to(target, JointTrajectory::Limits{0.9, 50.0});
    double fastest = 0;
    int cycles = 0, limited = 0;
    Eigen::Vector3d flange = forward_kinematics(robot(), q).F;
    for (; cycles < 800; ++cycles) {
      const JointVector next = loop.cycle(state(q)).q_rad;
      const Eigen::Vector3d f = forward_kinematics(robot(), next).F;
      fastest = std::max(fastest, (f - flange).norm() / 0.01);
      limited += loop.speed_limited();
      flange = f;
      q = next;
    }
    ASSERT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
    EXPECT_TRUE(loop.trajectory_done());
    EXPECT_NEAR((q - target).cwiseAbs().maxCoeff(), 0, 0.02);
    if (mode == OperationMode::Test1) {
      EXPECT_LE(fastest, ControlLoop::kTest1FlangeSpeedMps + 1e-9);
      EXPECT_GT(fastest, 0.9 * ControlLoop::kTest1FlangeSpeedMps);
      EXPECT_GT(limited, 50);
    } else {
      EXPECT_GT(fastest, 0.5);
      EXPECT_EQ(limited, 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// No allocation in the cycle.

// A brush-like force on the flange as joint torques: a 24.6 Hz sine, enough for the tracker.
JointVector brush_torques(double t) {
  const double a = 1.5 * std::sin(2 * kPi * 24.6 * t);
  return (JointVector() << 0.3 * a, a, 0.2 * a, -a, 0.1 * a, 0.5 * a, 0.05 * a).finished();
}

void expect_cycles_do_not_allocate(ComplianceMode mode) {
  ControllerSettings settings;
  settings.mode = mode;
  settings.notch = true;
  settings.lowpass_hz = 20;
  ControlLoop loop(robot(), settings, SupervisorSettings{}, brush_tool());
  double t = 0;
  JointVector q = p3();
  auto state = [&](double time) {
    RobotState s = healthy(q, time);
    s.brush_output = true;
    s.tau_ext_nm += brush_torques(time);
    s.tau_measured_nm = s.tau_ext_nm;
    return s;
  };
  q = loop.cycle(state(t)).q_rad;  // warm-up
  JointVector target = p3();
  target[6] += 0.5;
  target[1] += 0.1;
  Wrench push = Wrench::Zero();
  push[0] = 5;

  const long before = test::allocation_count();
  for (int k = 0; k < 3000; ++k) {
    // Requests too (their slots are plain data): a move, a simulated force, a stop and its acknowledge.
    if (k == 100) loop.move_to(target);
    if (k == 500) loop.set_injected_wrench(push);
    if (k == 1000) loop.set_injected_wrench(Wrench::Zero());
    if (k == 1500) loop.request_stop();
    if (k == 1600) loop.request_acknowledge();
    if (k == 1700) loop.move_to(p3());
    q = loop.cycle(state(t += settings.period_s)).q_rad;
  }
  const long allocations = test::allocation_count() - before;
  EXPECT_EQ(allocations, 0) << to_string(mode);
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
  EXPECT_TRUE(loop.trajectory_done());
  EXPECT_NEAR((q - p3()).norm(), 0, 0.01);
}

TEST(ControlLoopProperties, CycleDoesNotAllocateInRobustMode) {
  expect_cycles_do_not_allocate(ComplianceMode::Robust);
}

TEST(ControlLoopProperties, CycleDoesNotAllocateInThesisMode) {
  expect_cycles_do_not_allocate(ComplianceMode::Thesis);
}

// The notch's state as the console shows it: inactive before the brush runs, then centred on the
// brush's frequency (here 23 Hz, away from the 24.6 Hz the notch starts at), inactive again after.
TEST(ControlLoopProperties, NotchStatusFollowsTheBrush) {
  ControllerSettings settings;
  settings.notch = true;
  ControlLoop loop(robot(), settings, SupervisorSettings{}, brush_tool());
  EXPECT_FALSE(loop.notch_status().running);  // no cycle yet
  double t = 0;
  JointVector q = p3();
  auto state = [&](double time, bool brush) {
    RobotState s = healthy(q, time);
    s.brush_output = brush;
    if (brush) {
      const double a = 1.5 * std::sin(2 * kPi * 23.0 * time);
      s.tau_ext_nm += (JointVector() << 0.3 * a, a, 0.2 * a, -a, 0.1 * a, 0.5 * a, 0.05 * a).finished();
    }
    s.tau_measured_nm = s.tau_ext_nm;
    return s;
  };
  for (int k = 0; k < 100; ++k) q = loop.cycle(state(t += settings.period_s, false)).q_rad;
  EXPECT_TRUE(loop.notch_status().running);
  EXPECT_FALSE(loop.notch_status().active);
  EXPECT_FALSE(loop.notch_status().tracking);
  EXPECT_DOUBLE_EQ(loop.notch_status().centre_hz, 24.6);
  for (int k = 0; k < 100; ++k) q = loop.cycle(state(t += settings.period_s, true)).q_rad;
  EXPECT_TRUE(loop.notch_status().active);
  EXPECT_FALSE(loop.notch_status().tracking);  // the tracker's 2 s window is not full yet
  for (int k = 0; k < 250; ++k) q = loop.cycle(state(t += settings.period_s, true)).q_rad;
  const NotchStatus& on = loop.notch_status();
  EXPECT_TRUE(on.active);
  ASSERT_TRUE(on.tracking);
  EXPECT_NEAR(on.tracked_hz, 23.0, 0.1);
  EXPECT_NEAR(on.centre_hz, on.tracked_hz, 1e-9);
  EXPECT_GT(on.tracked_amplitude, 0.2);
  EXPECT_NEAR(on.delay_s, TrackingNotch::group_delay_dc_s(on.centre_hz, 2.0, settings.period_s), 1e-12);
  for (int k = 0; k < 10; ++k) q = loop.cycle(state(t += settings.period_s, false)).q_rad;
  EXPECT_FALSE(loop.notch_status().active);
  EXPECT_FALSE(loop.notch_status().tracking);
  EXPECT_TRUE(std::isnan(loop.notch_status().tracked_hz));
  EXPECT_NEAR(loop.notch_status().centre_hz, 23.0, 0.1);  // it stays where it was
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
}

// Taking over new settings at a cycle boundary (same period) happens in the cycle too.
TEST(ControlLoopProperties, SettingsSwapAtTheCycleBoundaryDoesNotAllocate) {
  ControllerSettings a;
  ControllerSettings b = a;
  b.mode = ComplianceMode::Thesis;
  b.stiffness[0] = 700;
  b.lowpass_hz = 10;
  ControlLoop loop(robot(), a, SupervisorSettings{}, brush_tool());
  double t = 0;
  RobotState s = healthy(p3(), t);
  s.brush_output = true;
  loop.cycle(s);
  ASSERT_TRUE(loop.submit_settings(b));  // the submission itself may allocate: it is not the cycle
  s.time_s = t += a.period_s;
  const long before = test::allocation_count();
  loop.cycle(s);
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_EQ(loop.settings().fingerprint(), b.fingerprint());
  // A new period too (the notch's and the tracker's buffers are sized by it).
  ControllerSettings c = b;
  c.period_s = 0.004;
  ASSERT_TRUE(loop.submit_settings(c));
  s.time_s = t += b.period_s;
  const long before_period = test::allocation_count();
  loop.cycle(s);
  EXPECT_EQ(test::allocation_count() - before_period, 0);
  EXPECT_EQ(loop.settings().period_s, 0.004);
}

// A calibrated tool replaces the compensation whole at the next cycle boundary, without allocating:
// before it the brush tool's weight reads as an external force, after it nothing does.
TEST(ControlLoopProperties, ToolSwapAtTheCycleBoundaryCompensatesTheNewToolWithoutAllocating) {
  ControllerSettings settings;
  ControlLoop loop(robot(), settings, SupervisorSettings{}, ToolDescription::none());
  loop.set_compliance(false);  // the uncompensated weight must not move the command
  double t = 0;
  auto run = [&](int cycles) {
    for (int k = 0; k < cycles; ++k) loop.cycle(healthy(p3(), t += settings.period_s));
  };
  run(200);
  EXPECT_EQ(loop.tool_mass_kg(), 0.0);
  const double weight = brush_tool().total_mass() * 9.81;
  EXPECT_NEAR(loop.sample().wrench_ctrl.head<3>().norm(), weight, 0.05 * weight);  // the tool's weight, uncompensated
  loop.submit_tool(brush_tool());       // the submission may allocate: it is not the cycle
  EXPECT_EQ(loop.tool_mass_kg(), 0.0);  // not before the next cycle
  const long before = test::allocation_count();
  run(1);
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_DOUBLE_EQ(loop.tool_mass_kg(), brush_tool().total_mass());
  EXPECT_DOUBLE_EQ(loop.tool().mass_kg(), brush_tool().total_mass());
  run(200);  // the filters settle on the compensated wrench
  EXPECT_LT(loop.sample().wrench_ctrl.head<3>().norm(), 0.05);
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
}

// ---------------------------------------------------------------------------------------------
// The settings swap: all or nothing, at a cycle boundary.

struct InvalidCase {
  const char* name;
  void (*spoil)(ControllerSettings&);
  const char* field;  // what the error must name
};

const InvalidCase kInvalid[] = {
    {"K = 0", [](ControllerSettings& s) { s.stiffness[0] = 0; }, "stiffness (translation)[0]"},
    {"K NaN", [](ControllerSettings& s) { s.stiffness[4] = kNaN; }, "stiffness (rotation)[1]"},
    {"K Inf", [](ControllerSettings& s) { s.stiffness[2] = kInf; }, "stiffness (translation)[2]"},
    {"kp NaN", [](ControllerSettings& s) { s.kp[2] = kNaN; }, "kp[2]"},
    {"kp > 1", [](ControllerSettings& s) { s.kp[6] = 1.5; }, "kp[6]"},
    {"virtual mass 0", [](ControllerSettings& s) { s.virtual_mass[1] = 0; }, "virtual_mass[1]"},
    {"damping ratio -Inf", [](ControllerSettings& s) { s.damping_ratio[5] = -kInf; }, "damping_ratio[5]"},
    {"force reference huge", [](ControllerSettings& s) { s.force_reference[0] = 1e9; }, "force_reference[0]"},
    {"dead band negative", [](ControllerSettings& s) { s.dead_band[2] = -1; }, "dead_band[2]"},
    {"bandwidth 0", [](ControllerSettings& s) { s.max_bandwidth_rad_s = 0; }, "max_bandwidth_rad_s"},
    {"null-space gain NaN", [](ControllerSettings& s) { s.nullspace_gain = kNaN; }, "nullspace_gain"},
    {"low-pass above Nyquist", [](ControllerSettings& s) { s.lowpass_hz = 0.6 / s.period_s; }, "lowpass_hz"},
    {"DLS damping 0", [](ControllerSettings& s) { s.dls.max_damping = 0; }, "dls.max_damping"},
    {"DLS threshold NaN", [](ControllerSettings& s) { s.dls.singular_threshold = kNaN; }, "dls.singular_threshold"},
    {"period 0", [](ControllerSettings& s) { s.period_s = 0; }, "period_s"},
    {"period NaN", [](ControllerSettings& s) { s.period_s = kNaN; }, "period_s"},
    {"period 0.1 s", [](ControllerSettings& s) { s.period_s = 0.1; }, "period_s"},
    {"contact force NaN", [](ControllerSettings& s) { s.contact_force_n = kNaN; }, "contact_force_n"},
    {"environment stiffness negative", [](ControllerSettings& s) { s.environment_stiffness_n_per_m = -1; },
     "environment_stiffness_n_per_m"},
};

TEST(ControlLoopSettingsSwap, InvalidSubmissionIsRefusedNamesTheFieldAndChangesNothing) {
  const ControllerSettings active;
  for (const InvalidCase& c : kInvalid) {
    SCOPED_TRACE(c.name);
    ControlLoop loop(robot(), active, SupervisorSettings{}, brush_tool());
    double t = 0;
    loop.cycle(healthy(p3(), t));
    const std::string before = loop.settings().fingerprint();
    // Broken on top of settings that differ everywhere: a half-applied swap would show.
    ControllerSettings bad = different_settings();
    c.spoil(bad);
    Phrase reason;
    EXPECT_FALSE(loop.submit_settings(bad, &reason));
    EXPECT_NE(to_string(reason).find(c.field), std::string::npos) << to_string(reason);
    EXPECT_EQ(loop.settings().fingerprint(), before);
    for (int k = 0; k < 5; ++k) loop.cycle(healthy(p3(), t += 0.01));
    EXPECT_EQ(loop.settings().fingerprint(), before);
    expect_same_settings(loop.settings(), active);
    EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
  }
}

TEST(ControlLoopSettingsSwap, EveryProblemIsNamedWhenSeveralFieldsAreInvalid) {
  ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
  ControllerSettings bad;
  bad.stiffness[0] = 0;
  bad.kp[1] = kNaN;
  bad.period_s = 0;
  Phrase reason;
  EXPECT_FALSE(loop.submit_settings(bad, &reason));
  for (const char* field : {"stiffness (translation)[0]", "kp[1]", "period_s"})
    EXPECT_NE(to_string(reason).find(field), std::string::npos) << field << " in:\n" << to_string(reason);
}

// A refused submission does not cancel a valid one that is still pending.
TEST(ControlLoopSettingsSwap, RefusedSubmissionLeavesAPendingValidOne) {
  const ControllerSettings a, b = different_settings();
  ControlLoop loop(robot(), a, SupervisorSettings{}, brush_tool());
  double t = 0;
  loop.cycle(healthy(p3(), t));
  ASSERT_TRUE(loop.submit_settings(b));
  ControllerSettings bad = b;
  bad.stiffness[0] = 0;
  EXPECT_FALSE(loop.submit_settings(bad));
  EXPECT_EQ(loop.settings().fingerprint(), a.fingerprint());
  loop.cycle(healthy(p3(), t += 0.01));
  expect_same_settings(loop.settings(), b);
}

TEST(ControlLoopSettingsSwap, ValidSubmissionAppliesWholeAtTheNextCycleBoundary) {
  const ControllerSettings a;
  const ControllerSettings b = different_settings();
  ASSERT_NE(a.fingerprint(), b.fingerprint());
  ControlLoop loop(robot(), a, SupervisorSettings{}, brush_tool());
  double t = 0;
  JointVector q = loop.cycle(healthy(p3(), t)).q_rad;
  // A fast move is under way, so the rate limit is active in every cycle.
  JointVector target = p3();
  target[0] += 1.0;
  loop.move_to(target, {1.0, 50.0});
  for (int k = 0; k < 30; ++k) q = loop.cycle(healthy(q, t += a.period_s)).q_rad;

  Phrase reason;
  ASSERT_TRUE(loop.submit_settings(b, &reason)) << to_string(reason);
  EXPECT_TRUE(reason.empty());
  // Submitted, not applied: the active settings are still a, in every field.
  EXPECT_EQ(loop.settings().fingerprint(), a.fingerprint());
  expect_same_settings(loop.settings(), a);
  // The next cycle runs on b whole: its period already bounds this cycle's step.
  const JointVector before = q;
  q = loop.cycle(healthy(q, t += b.period_s)).q_rad;
  EXPECT_EQ(loop.settings().fingerprint(), b.fingerprint());
  expect_same_settings(loop.settings(), b);
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
  const JointVector v_max = robot().velocity_max();
  for (int i = 0; i < kJoints; ++i) EXPECT_LE(std::abs(q[i] - before[i]), v_max[i] * b.period_s + 1e-12);
  // And stays b.
  for (int k = 0; k < 10; ++k) q = loop.cycle(healthy(q, t += b.period_s)).q_rad;
  expect_same_settings(loop.settings(), b);
}

// Submissions from another thread while the loop runs: after every cycle the active settings
// are one of the submitted sets whole, never a mix, and the last submission is the one that stays.
TEST(ControlLoopSettingsSwap, ConcurrentSubmissionsAreNeverSeenHalfApplied) {
  const ControllerSettings a;
  const ControllerSettings b = different_settings();
  const std::string yaml_a = controller_yaml(a), yaml_b = controller_yaml(b);
  ControlLoop loop(robot(), a, SupervisorSettings{}, brush_tool());
  std::atomic<bool> done{false};
  std::atomic<int> submitted{0};
  std::thread submitter([&] {
    for (int k = 0; !done; ++k) {
      EXPECT_TRUE(loop.submit_settings(k % 2 ? a : b));
      ++submitted;
      // Yield after both kinds of submission: yielding only after b's would, on a busy machine where
      // the loop runs only while this thread yields, show the loop b every time.
      if (k % 8 == 0 || k % 8 == 5) std::this_thread::yield();
    }
  });
  double t = 0;
  JointVector q = p3();
  int cycles = 0, seen_a = 0, seen_b = 0;
  // At least 20,000 cycles and 200 submissions: the submitter may start late on a busy machine.
  for (; cycles < 20000 || (submitted < 200 && cycles < 2000000); ++cycles) {
    q = loop.cycle(healthy(q, t += loop.settings().period_s)).q_rad;
    const std::string yaml = controller_yaml(loop.settings());
    if (yaml != yaml_a && yaml != yaml_b) {
      ADD_FAILURE() << "cycle " << cycles << ", neither a nor b:\n" << yaml;
      break;
    }
    ++(yaml == yaml_a ? seen_a : seen_b);
  }
  done = true;
  submitter.join();
  // The last submission is what the next cycle takes over.
  EXPECT_TRUE(loop.submit_settings(b));
  loop.cycle(healthy(q, t += loop.settings().period_s));
  expect_same_settings(loop.settings(), b);
  EXPECT_GT(seen_a, 0);
  EXPECT_GT(seen_b, 0);
  std::printf("%d cycles, %d submissions: settings a seen %d times, b %d times\n", cycles, submitted.load(), seen_a,
              seen_b);
}

}  // namespace
}  // namespace capek

namespace capek {
namespace {
// The caller's receive() returned false: the loop latches LinkLost at once, holds, and resumes on a
// new session only after an acknowledge.
// A step is a loop request like a move: one within v_max·T of the period in force is commanded as
// it is, one beyond is refused whole (the joint and the limit named) and nothing moves — at 1, 2, 5
// and 10 ms.
TEST(ControlLoopProperties, AStepBeyondOnePeriodsTravelIsRefusedAndOneWithinIsCommandedAsItIs) {
  for (const double period : {0.001, 0.002, 0.005, 0.01}) {
    ControllerSettings settings;
    settings.period_s = period;
    ControlLoop loop(robot(), settings, SupervisorSettings{}, brush_tool());
    double t = 0;
    JointVector q = p3();
    loop.cycle(healthy(q, t));
    const double limit = ControlLoop::step_limit_rad(robot().joints[0], period);
    JointVector beyond = q;
    beyond[0] += 1.5 * limit;
    loop.step_to(beyond);
    const RobotCommand& refused = loop.cycle(healthy(q, t += period));
    EXPECT_TRUE(loop.last_move_refused()) << period;
    EXPECT_NE(to_string(loop.last_move_refusal()).find("A1"), std::string::npos) << to_string(loop.last_move_refusal());
    EXPECT_NE(to_string(loop.last_move_refusal()).find("v_max·T"), std::string::npos) << to_string(loop.last_move_refusal());
    EXPECT_LT(std::abs(refused.q_rad[0] - q[0]), 1e-9) << period;
    EXPECT_FALSE(loop.supervisor().stopped());
    JointVector within = q;
    within[0] += 0.9 * limit;
    loop.step_to(within);
    const RobotCommand& stepped = loop.cycle(healthy(q, t += period));
    EXPECT_FALSE(loop.last_move_refused()) << to_string(loop.last_move_refusal());
    EXPECT_DOUBLE_EQ(stepped.q_rad[0], within[0]) << period;
    EXPECT_FALSE(loop.supervisor().stopped()) << loop.supervisor().detail();
    // Held there (the robot following), until a move gives the loop its trajectory back.
    for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(loop.cycle(healthy(within, t += period)).q_rad[0], within[0]);
  }
}

// The brush: on only while requested, drives on and no stop; a stop drops the request in the same
// cycle, a request to switch on while stopped is refused with its reason, and after Acknowledge
// the motor stays off until asked again.
TEST(ControlLoopProperties, TheBrushIsOffInTheCycleOfAStopAndARequestWhileStoppedIsRefused) {
  ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
  double t = 0;
  const JointVector q = p3();
  loop.request_brush(true);
  EXPECT_TRUE(loop.cycle(healthy(q, t += 0.01)).brush_on);
  RobotState drives_off = healthy(q, t += 0.01);
  drives_off.drives[3] = DriveState::Off;
  EXPECT_FALSE(loop.cycle(drives_off).brush_on);  // the cycle that latches DrivesOff
  EXPECT_TRUE(loop.supervisor().stopped());
  EXPECT_FALSE(loop.brush_requested());
  loop.request_brush(true);  // asked while stopped
  EXPECT_FALSE(loop.cycle(healthy(q, t += 0.01)).brush_on);
  EXPECT_NE(loop.last_brush_refusal().find("acknowledge"), std::string::npos) << loop.last_brush_refusal();
  loop.request_acknowledge();
  const RobotCommand& after = loop.cycle(healthy(q, t += 0.01));
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.last_acknowledge_refusal();
  EXPECT_FALSE(after.brush_on);  // the refused request was not kept
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(loop.cycle(healthy(q, t += 0.01)).brush_on);
  loop.request_brush(true);
  EXPECT_TRUE(loop.cycle(healthy(q, t += 0.01)).brush_on);
  loop.request_stop();
  EXPECT_FALSE(loop.cycle(healthy(q, t += 0.01)).brush_on);  // the software stop's own cycle
}

TEST(ControlLoopProperties, ALostLinkLatchesLinkLostUntilAcknowledged) {
  ControlLoop loop(robot(), ControllerSettings{}, SupervisorSettings{}, brush_tool());
  double t = 0;
  loop.cycle(healthy(p3(), t));
  loop.notify_link_lost();
  loop.cycle(healthy(p3(), t += 0.01));
  EXPECT_EQ(loop.supervisor().reason(), StopReason::LinkLost);
  EXPECT_EQ(loop.sample().fault, static_cast<std::uint16_t>(StopReason::LinkLost));
  for (int k = 0; k < 5; ++k) {  // lost again in each new session before anyone acknowledged: the same latch
    loop.notify_link_lost();
    loop.cycle(healthy(p3(), t += 0.01));
  }
  EXPECT_EQ(loop.supervisor().reason(), StopReason::LinkLost);
  EXPECT_EQ(loop.supervisor().further_causes(), 0u);
  for (int k = 0; k < 5; ++k) loop.cycle(healthy(p3(), t += 0.01));
  EXPECT_TRUE(loop.supervisor().stopped()) << "a new session does not clear it by itself";
  loop.request_acknowledge();
  loop.cycle(healthy(p3(), t += 0.01));
  EXPECT_FALSE(loop.supervisor().stopped()) << loop.last_acknowledge_refusal();
}
}  // namespace
}  // namespace capek
