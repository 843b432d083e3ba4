// The robust mode against surfaces (issue 4): the simulated shoe's stiffness is what its setting
// says; pressing with a force reference settles on it; and the stability sweep — no limit cycle
// for any stiffness setting, in free space or on a surface of 2 to 20 kN/m, at 10 ms and at 1–5 ms.
#include <cmath>
#include <cstdio>

#include "analysis/spectrum.hpp"
#include "contact_fixture.hpp"

namespace capek {
namespace {
using testing::ContactRun;

// The p2p of the strongest spectral line between 1 Hz and Nyquist: a limit cycle is a line, noise
// is spread over every bin, so this separates the two where a plain peak-to-peak cannot (the
// torque sensors' noise alone is about 2 N p2p on the filtered wrench).
double limit_cycle_p2p(const std::vector<double>& x, double rate_hz) {
  const Spectrum s = amplitude_spectrum(x, rate_hz);
  const SpectralPeak p = dominant_peak(s, 1.0, rate_hz / 2);
  if (p.valid && 2 * p.amplitude >= 1.0) std::printf("  line at %.1f Hz\n", p.frequency_hz);
  return p.valid ? 2 * p.amplitude : 0.0;
}

std::vector<double> tail(const std::vector<double>& v, std::size_t n) {
  return {v.end() - static_cast<std::ptrdiff_t>(std::min(n, v.size())), v.end()};
}

CellSettings surface(double k_n_per_m, double period_s) {
  CellSettings cs = CellSettings::builtin();
  cs.shoe_stiffness_n_per_m = k_n_per_m;
  cs.bristle_stiffness_n_per_m = 1e6;  // stiff bristles: the contact is the leather's own stiffness
  cs.period_s = period_s;
  return cs;
}

TEST(Contact, TheShoePressesBackWithItsSetStiffness) {
  for (double k : {2000.0, 8000.0, 20000.0}) {
    const CellSettings cs = surface(k, 0.01);
    std::string error;
    auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, ContactRun::approach_pose(cs, 0.002), &error);
    ASSERT_TRUE(cell) << error;
    RobotCommand cmd;
    double f_at_2mm = 0;
    for (double depth : {0.002, 0.004}) {
      cmd.q_rad = ContactRun::approach_pose(cs, -depth);
      for (int i = 0; i < 100; ++i) cell->step(cmd);
      if (depth == 0.002) f_at_2mm = cell->brush_contact_force().z();
    }
    const double k_measured = (cell->brush_contact_force().z() - f_at_2mm) / 0.002;
    const double k_series = 1 / (1 / k + 1 / cs.bristle_stiffness_n_per_m);
    std::printf("shoe %.0f N/m: measured %.0f N/m\n", k, k_measured);
    EXPECT_NEAR(k_measured, k_series, 0.05 * k_series);
  }
}

struct PressResult {
  double contact_s = NAN, settled_s = NAN, peak_n = NAN, mean_n = NAN, line_p2p_n = NAN;
  int fault = 0;
};

// Presses with F_ref along −z (the surface pushes back +z) from `gap_m` above the quarters and
// measures the real contact force: the time from touching to staying within ±20 % of F_ref (40 ms
// means: the sensor noise and the contact's 25 Hz chatter are not the settling), the largest such
// mean (overshoot), the mean over the last second and its strongest spectral line.
PressResult press(const CellSettings& cs, ControllerSettings s, double f_ref, double seconds = 3,
                  ContactRun::Tool tool = ContactRun::Tool::BuiltinFile) {
  s.mode = ComplianceMode::Robust;
  s.force_reference[2] = f_ref;
  s.period_s = cs.period_s;
  // In free space the reference carries the flange F_ref/K down: start within reach of that.
  const double gap = std::min(0.01, 0.4 * f_ref / s.stiffness[2]);
  ContactRun r = ContactRun::start(cs, s, gap, tool);
  r.run(seconds);
  PressResult out;
  const double t = cs.period_s;
  const int n = static_cast<int>(r.contact_fz.size()), w = std::max(1, static_cast<int>(std::lround(0.04 / t)));
  std::vector<double> mean(n, 0.0);
  for (int k = 0; k < n; ++k) {
    double sum = 0;
    for (int j = std::max(0, k - w + 1); j <= k; ++j) sum += r.contact_fz[j];
    mean[k] = sum / std::min(k + 1, w);
  }
  int first = -1, last_out = -1;
  for (int k = 0; k < n; ++k) {
    if (first < 0 && r.contact_fz[k] > 1) first = k;
    if (first >= 0 && std::abs(mean[k] - f_ref) > 0.2 * f_ref) last_out = k;
    out.fault = std::max<int>(out.fault, r.samples[k].fault);
  }
  if (first >= 0) {
    out.contact_s = first * t;
    out.settled_s = (std::max(last_out, first) + 1 - first) * t;
    out.peak_n = *std::max_element(mean.begin() + first, mean.end());
  }
  const std::vector<double> last = tail(r.contact_fz, static_cast<std::size_t>(std::lround(1.0 / t)));
  double sum = 0;
  for (double v : last) sum += v;
  out.mean_n = sum / static_cast<double>(last.size());
  out.line_p2p_n = limit_cycle_p2p(last, 1 / t);
  return out;
}

TEST(Contact, PressingWithTenNewtonsSettlesWithinHalfASecond) {
  ControllerSettings s;
  s.stiffness = {500, 500, 500, 50, 50, 50};
  // The cell as it is: bristles (3 kN/m) in series with the leather (8 kN/m), the brush tool, the
  // default approach speed (0.02 m/s) …
  std::vector<std::pair<CellSettings, double>> cases{{CellSettings::builtin(), s.approach_speed_m_s}};
  // … and bare surfaces of 8 and 20 kN/m, approached at 0.01 m/s: whatever is stiffer is hit harder
  // before any loop can react (the contact is recognised 3 cycles after 3 N, the loop's delay is
  // about 3 more: 60 ms in which the flange keeps coming).
  cases.emplace_back(surface(8000, 0.01), 0.01);
  cases.emplace_back(surface(20000, 0.01), 0.01);
  // … and the cell at the faster periods FRI allows.
  for (double t : {0.005, 0.002, 0.001}) {
    CellSettings fast = CellSettings::builtin();
    fast.period_s = t;
    cases.emplace_back(fast, 0.02);
  }
  for (const auto& [cs, approach] : cases) {
    s.approach_speed_m_s = approach;
    const PressResult p = press(cs, s, 10);
    std::printf(
        "press 10 N on %.0f N/m at %.2f m/s, T %.0f ms: contact at %.2f s, settled %.2f s after, peak %.2f N, mean "
        "%.2f N, "
        "line %.2f N p2p\n",
        1 / (1 / cs.bristle_stiffness_n_per_m + 1 / cs.shoe_stiffness_n_per_m), approach, 1e3 * cs.period_s,
        p.contact_s, p.settled_s, p.peak_n, p.mean_n, p.line_p2p_n);
    ASSERT_TRUE(std::isfinite(p.contact_s)) << "never touched";
    EXPECT_EQ(p.fault, 0);
    EXPECT_LE(p.settled_s, 0.5);
    // ≤ 20 % overshoot, but on the bare 20 kN/m surface: its impact at 0.01 m/s reached 14.2 N once the
    // contact stopped passing half of every applied force straight through (simulated_cell.cpp,
    // kContactImpedance); the old model's 11.2 N owed its damping to that artifact.
    EXPECT_LE(p.peak_n, cs.shoe_stiffness_n_per_m > 15000 ? 15.0 : 12.0);
    EXPECT_NEAR(p.mean_n, 10.0, 0.5);
  }
}

// The sweep: every translational stiffness 100–5000 N/m with every rotational one
// 5–300 Nm/rad, in free space (a 10 N push on and off) and pressing with 10 N on surfaces of 2, 8
// and 20 kN/m. "Stable" = no spectral line above 1 N peak to peak in the contact force or the
// controller's wrench over the last second (free space: two), no stop.
// With the tool calibrated, as an operator runs after issue 8: the built-in brush file's centres
// of mass are guesses on the flange axis, so its wrench reads 0.65 N·m on x and y (0.9 N·m of the
// motor's weight), which at 5 N·m/rad tilts the tool about 10° and lifts the bristles by more
// than the 2 mm that F_ref/K reaches at K = 5000 N/m: the 1–2 ms corners then bounced off at the
// impact and rested 0.1 mm above the surface (not unstable, never touching again).
void sweep(double period_s, const std::vector<double>& ks, const std::vector<double>& krs) {
  for (double k : ks) {
    for (double kr : krs) {
      ControllerSettings s;
      s.stiffness = {k, k, k, kr, kr, kr};
      // Free space: a 10 N push on z for 1 s, then off; the wrench and deflection over the last second.
      {
        CellSettings cs = CellSettings::builtin();
        cs.shoe_present = false;
        cs.period_s = period_s;
        s.period_s = period_s;
        s.mode = ComplianceMode::Robust;
        ContactRun r = ContactRun::start(cs, s, 0.05, ContactRun::Tool::Calibrated);
        r.run(0.5);
        Wrench push = Wrench::Zero();
        push[2] = 10;
        r.loop->set_injected_wrench(push);
        r.run(1.0);
        r.loop->set_injected_wrench(Wrench::Zero());
        r.run(3.0);
        std::vector<double> fz, xz;
        const std::size_t n = r.samples.size(), last = static_cast<std::size_t>(std::lround(2.0 / period_s));
        for (std::size_t j = n - last; j < n; ++j) {
          fz.push_back(r.samples[j].wrench_ctrl[2]);
          xz.push_back(r.samples[j].flange_p_m.z() * k);  // N/m × m: the spring force the motion means
        }
        const double line_f = limit_cycle_p2p(fz, 1 / period_s), line_x = limit_cycle_p2p(xz, 1 / period_s);
        int fault = 0;
        for (const Sample& x : r.samples) fault = std::max<int>(fault, x.fault);
        std::printf("T %.0f ms K %5.0f Kr %3.0f free space: line %.2f N p2p in the wrench, %.2f N p2p in K·z\n",
                    1e3 * period_s, k, kr, line_f, line_x);
        EXPECT_EQ(fault, 0);
        EXPECT_LT(line_f, 1.0) << "K " << k << " Kr " << kr << " free space";
        EXPECT_LT(line_x, 1.0) << "K " << k << " Kr " << kr << " free space";
      }
      for (double env : {2000.0, 8000.0, 20000.0}) {
        const PressResult p = press(surface(env, period_s), s, 10, 4.0, ContactRun::Tool::Calibrated);
        std::printf(
            "T %.0f ms K %5.0f Kr %3.0f env %5.0f: settled %.2f s peak %.2f mean %.2f line %.2f N p2p fault %d\n",
            1e3 * period_s, k, kr, env, p.settled_s, p.peak_n, p.mean_n, p.line_p2p_n, p.fault);
        EXPECT_EQ(p.fault, 0);
        EXPECT_LT(p.line_p2p_n, 1.0) << "K " << k << " Kr " << kr << " env " << env;
        EXPECT_NEAR(p.mean_n, 10.0, 1.0) << "K " << k << " Kr " << kr << " env " << env;
        // The impact at the default approach speed: the stiffer the surface, the harder (README: up
        // to 17.5 N on 20 kN/m, at 10 ms).
        EXPECT_LE(p.peak_n, 18.0) << "K " << k << " Kr " << kr << " env " << env;
      }
    }
  }
}

TEST(Contact, StableForEveryStiffnessOnEverySurfaceAt10ms) {
  sweep(0.01, {100, 500, 1000, 5000}, {5, 50, 300});
}

// The same at the faster periods FRI allows, at the sweep's corners.
TEST(Contact, StableAtOneTwoAndFiveMilliseconds) {
  for (double t : {0.001, 0.002, 0.005}) sweep(t, {100, 5000}, {5, 50, 300});
}

}  // namespace
}  // namespace capek
