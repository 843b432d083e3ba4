// The wrench filters of the control cycle: the Butterworth low-pass meets its cutoff and its stated
// delay, the notch removes the brush's 24.6 Hz and can be retuned every cycle, the tracker finds
// the brush in a noisy signal, and none of them allocates per sample.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "control/filters.hpp"

namespace capek {
namespace {

constexpr double kT = 0.01;  // the control period: 100 Hz
constexpr double kBrushHz = 24.6;

// Channel i carries (i + 1)·x, so one run also checks that the six channels are independent.
Wrench spread(double x) {
  Wrench w;
  for (int i = 0; i < 6; ++i) w[i] = (i + 1) * x;
  return w;
}

double sine(double f_hz, int n, double phase = 0) {
  return std::sin(2 * kPi * f_hz * n * kT + phase);
}

// Amplitude of the f_hz component of y[from, end), by least squares on [1, sin, cos].
double amplitude_at(const std::vector<double>& y, double f_hz, std::size_t from) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t n = from; n < y.size(); ++n) {
    const double w = 2 * kPi * f_hz * static_cast<double>(n) * kT;
    const Eigen::Vector3d phi(1, std::sin(w), std::cos(w));
    a += phi * phi.transpose();
    b += phi * y[n];
  }
  const Eigen::Vector3d c = a.ldlt().solve(b);
  return std::hypot(c[1], c[2]);
}

double db(double ratio) {
  return 20 * std::log10(ratio);
}

// Runs channel-spread input x[n] through a filter; returns channel 0 and checks channels 1…5.
template <class Filter>
std::vector<double> run(Filter& f, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    const Wrench out = f.process(spread(x[n]));
    y[n] = out[0];
    for (int i = 1; i < 6; ++i) EXPECT_NEAR(out[i], (i + 1) * out[0], 1e-9 * (1 + std::abs(out[0])));
  }
  return y;
}

std::vector<double> sine_record(double f_hz, int samples, double amplitude = 1) {
  std::vector<double> x(static_cast<std::size_t>(samples));
  for (int n = 0; n < samples; ++n) x[static_cast<std::size_t>(n)] = amplitude * sine(f_hz, n);
  return x;
}

// The steady-state lag of the output behind a ramp, in seconds: for a filter with unit DC gain
// it is exactly the group delay at DC.
template <class Filter>
double ramp_lag_s(Filter& f) {
  const double slope = 0.1;  // per sample
  double y = 0;
  const int samples = 3000;
  for (int n = 0; n < samples; ++n) y = f.process(Wrench::Constant(slope * n))[0];
  return (slope * (samples - 1) - y) / slope * kT;
}

// ----------------------------------------------------------------------------------- low-pass

TEST(LowPass2, UnityGainAtDcAndResetToAValueIsSteady) {
  LowPass2 lp({10, kT});
  EXPECT_NEAR(lp.coefficients().dc_gain(), 1.0, 1e-14);
  std::vector<double> x(400, 3.0);
  const auto y = run(lp, x);
  EXPECT_NEAR(y.back(), 3.0, 1e-12);

  lp.reset(spread(-2.0));
  const Wrench out = lp.process(spread(-2.0));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out[i], -2.0 * (i + 1), 1e-12) << "reset must be a steady state";
}

TEST(LowPass2, IsMinusThreeDbAtTheCutoff) {
  for (double fc : {2.0, 5.0, 10.0, 20.0, 40.0}) {
    LowPass2 lp({fc, kT});
    const auto y = run(lp, sine_record(fc, 2000));
    const double gain = amplitude_at(y, fc, 500);
    EXPECT_NEAR(db(gain), db(1 / std::sqrt(2.0)), 0.01) << fc << " Hz";
  }
  // A 10 Hz filter already takes 19 dB off the brush; the notch does the rest.
  LowPass2 lp({10, kT});
  const double brush_gain = amplitude_at(run(lp, sine_record(kBrushHz, 2000)), kBrushHz, 500);
  EXPECT_NEAR(db(brush_gain), -19.1, 0.3);
}

TEST(LowPass2, DelayIsTheStatedOne) {
  // 10 Hz at 100 Hz: T / (√2 tan(π f_c T)) = 21.76 ms, near the analog √2 / (2π f_c) = 22.5 ms.
  const double stated = LowPass2::group_delay_s(10, kT);
  EXPECT_NEAR(stated, 0.021763, 1e-6);
  EXPECT_NEAR(stated, std::sqrt(2.0) / (2 * kPi * 10), 0.05 * stated);
  for (double fc : {1.0, 5.0, 10.0, 20.0}) {
    LowPass2 lp({fc, kT});
    EXPECT_NEAR(lp.group_delay_s(), LowPass2::group_delay_s(fc, kT), 1e-12);
    EXPECT_NEAR(ramp_lag_s(lp), LowPass2::group_delay_s(fc, kT), 1e-3 * LowPass2::group_delay_s(fc, kT)) << fc;
  }
  // A slow sine lags by the same delay (phase / ω), within 10 %.
  LowPass2 lp({10, kT});
  const double f = 0.5;
  const auto y = run(lp, sine_record(f, 4000));
  // Phase of y's f component, from the same least-squares fit.
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t n = 1000; n < y.size(); ++n) {
    const double w = 2 * kPi * f * static_cast<double>(n) * kT;
    const Eigen::Vector2d phi(std::sin(w), std::cos(w));
    a += phi * phi.transpose();
    b += phi * y[n];
  }
  const Eigen::Vector2d c = a.ldlt().solve(b);  // y ≈ c0 sin(w) + c1 cos(w) = |c| sin(w − lag)
  const double lag_s = -std::atan2(c[1], c[0]) / (2 * kPi * f);
  EXPECT_NEAR(lag_s, stated, 0.1 * stated);
}

TEST(LowPass2, ABadSampleDoesNotPoisonTheState) {
  LowPass2 lp({10, kT});
  lp.reset(spread(1.0));
  Wrench bad = spread(1.0);
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(lp.process(bad).array().isNaN().all());
  EXPECT_NEAR(lp.process(spread(1.0))[0], 1.0, 1e-12);
  EXPECT_NEAR(lp.output()[5], 6.0, 1e-12);
}

TEST(LowPass2, RefusesCutoffsOutsideTheBand) {
  EXPECT_FALSE(LowPass2::problem({10, kT}).has_value());
  for (double fc : {0.0, -1.0, 50.0, 60.0, std::nan("")}) {
    EXPECT_TRUE(LowPass2::problem({fc, kT}).has_value()) << fc;
    EXPECT_THROW(LowPass2({fc, kT}), std::invalid_argument) << fc;
  }
  EXPECT_THROW(LowPass2({10, 0.0}), std::invalid_argument);
  LowPass2 lp({10, kT});
  EXPECT_THROW(lp.configure({55, kT}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(lp.settings().cutoff_hz, 10) << "a refused configuration changes nothing";
}

// -------------------------------------------------------------------------------------- notch

TEST(TrackingNotch, RemovesTheBrushAndPassesFiveHz) {
  TrackingNotch notch({kBrushHz, 2.0, kT, true});
  const double brush = amplitude_at(run(notch, sine_record(kBrushHz, 3000)), kBrushHz, 1000);
  EXPECT_LT(db(brush), -30) << "steady-state gain at 24.6 Hz: " << db(brush) << " dB";

  notch.reset();
  const double five = amplitude_at(run(notch, sine_record(5, 3000)), 5, 1000);
  EXPECT_GT(db(five), -1.0);
  EXPECT_LT(db(five), 0.01);

  notch.reset();
  const auto dc = run(notch, std::vector<double>(500, 1.5));
  EXPECT_NEAR(dc.back(), 1.5, 1e-12);
  EXPECT_NEAR(notch.coefficients().dc_gain(), 1.0, 1e-14);
}

TEST(TrackingNotch, ATrackingErrorStillLosesMostOfTheBrush) {
  // The tracker's worst error in noise is about 0.1 Hz (below), its bound 0.3 Hz.
  for (const auto& [error, at_least_db] : {std::pair{-0.1, 30.0}, {0.1, 30.0}, {-0.3, 20.0}, {0.3, 20.0}}) {
    TrackingNotch notch({kBrushHz + error, 2.0, kT, true});
    const double g = amplitude_at(run(notch, sine_record(kBrushHz, 3000)), kBrushHz, 1000);
    EXPECT_LT(db(g), -at_least_db) << error;
  }
}

TEST(TrackingNotch, StatedDelayAtDc) {
  // cot(π f₀ T) / (2q) samples: 0.256 samples = 2.56 ms for 24.6 Hz, q = 2 at 100 Hz.
  const double stated = TrackingNotch::group_delay_dc_s(kBrushHz, 2.0, kT);
  EXPECT_NEAR(stated, 0.002564, 5e-6);
  TrackingNotch notch({kBrushHz, 2.0, kT, true});
  EXPECT_NEAR(notch.group_delay_dc_s(), stated, 1e-12);
  EXPECT_NEAR(ramp_lag_s(notch), stated, 1e-3 * stated);
}

TEST(TrackingNotch, RetuningMidSignalStaysBounded) {
  // The brush runs at 24.6 Hz; the notch starts at 20 Hz and is moved there in one step.
  TrackingNotch notch({20.0, 2.0, kT, true});
  const int samples = 6000;
  std::vector<double> y(samples);
  double peak_after_retune = 0;
  for (int n = 0; n < samples; ++n) {
    if (n == 3000) {
      ASSERT_TRUE(notch.set_centre_hz(kBrushHz));
    }
    y[static_cast<std::size_t>(n)] = notch.process(spread(sine(kBrushHz, n)))[0];
    if (n >= 3000) peak_after_retune = std::max(peak_after_retune, std::abs(y[static_cast<std::size_t>(n)]));
  }
  EXPECT_LT(peak_after_retune, 2.0) << "input amplitude is 1";
  EXPECT_LT(db(amplitude_at(y, kBrushHz, 4000)), -30);

  // Moved every cycle, following a chirp from 15 to 35 Hz and back, it stays bounded too.
  notch.reset();
  double phase = 0, peak = 0;
  for (int n = 0; n < 4000; ++n) {
    const double f = 25 - 10 * std::cos(2 * kPi * n / 4000.0);
    phase += 2 * kPi * f * kT;
    ASSERT_TRUE(notch.set_centre_hz(f));
    peak = std::max(peak, std::abs(notch.process(Wrench::Constant(std::sin(phase)))[0]));
  }
  EXPECT_LT(peak, 2.0);
}

TEST(TrackingNotch, RefusesImpossibleCentresAndKeepsItsOwn) {
  TrackingNotch notch({kBrushHz, 2.0, kT, true});
  for (double f : {0.0, -3.0, 50.0, 70.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_FALSE(notch.set_centre_hz(f)) << f;
  EXPECT_DOUBLE_EQ(notch.centre_hz(), kBrushHz);
  EXPECT_THROW(notch.set_q(0), std::invalid_argument);
  EXPECT_THROW(TrackingNotch({kBrushHz, -1, kT, true}), std::invalid_argument);
  EXPECT_TRUE(TrackingNotch::problem({60, 2, kT, true}).has_value());
}

TEST(TrackingNotch, DisabledPassesThroughAndReEnablesWithoutAJump) {
  TrackingNotch notch({kBrushHz, 2.0, kT, false});
  for (int n = 0; n < 300; ++n) {
    const double x = 2.0 + sine(kBrushHz, n);
    EXPECT_DOUBLE_EQ(notch.process(Wrench::Constant(x))[0], x);
  }
  notch.set_enabled(true);
  double worst = 0;
  std::vector<double> y;
  for (int n = 300; n < 1500; ++n) {
    const double x = 2.0 + sine(kBrushHz, n);
    y.push_back(notch.process(Wrench::Constant(x))[0]);
    worst = std::max(worst, std::abs(y.back() - 2.0));
  }
  EXPECT_LT(worst, 1.5) << "no more than the tone that was passing already";
  EXPECT_NEAR(y.back(), 2.0, 0.05);
}

// ------------------------------------------------------------------------------------ tracker

// A brush-like force component: offset, a slow 5 Hz sway, the brush tone and white noise.
struct BrushSignal {
  double offset = 3.0, sway = 1.0, tone = 0.2, tone_hz = kBrushHz, noise = 0.1;
  std::mt19937 rng{7};
  std::normal_distribution<double> gauss{0.0, 1.0};
  double phase = 0.4;

  double operator()(int n) {
    phase += 2 * kPi * tone_hz * kT;
    return offset + sway * sine(5, n, 1.0) + tone * std::sin(phase) + noise * gauss(rng);
  }
};

TEST(FrequencyTracker, FindsTheBrushInANoisySignal) {
  FrequencyTracker tracker;  // 2 s window at 100 Hz, 15–35 Hz
  EXPECT_EQ(tracker.window_samples(), 200);
  EXPECT_DOUBLE_EQ(tracker.resolution_hz(), 0.5);
  BrushSignal signal;
  double worst = 0, amplitude_sum = 0;
  int valid = 0;
  for (int n = 0; n < 1200; ++n) {
    const FrequencyEstimate& e = tracker.process(signal(n));
    if (n < 199) {
      EXPECT_FALSE(e.valid) << "the window fills first";
      continue;
    }
    ASSERT_TRUE(e.valid) << n;
    ++valid;
    worst = std::max(worst, std::abs(e.frequency_hz - kBrushHz));
    amplitude_sum += e.amplitude;
  }
  EXPECT_LT(worst, 0.3) << "worst error over 10 s of estimates";
  EXPECT_NEAR(amplitude_sum / valid, 0.2, 0.03);
}

TEST(FrequencyTracker, FollowsAChangeWithinOneWindowAndSteersTheNotch) {
  FrequencyTracker tracker;
  TrackingNotch notch({20.0, 2.0, kT, true});
  BrushSignal signal;
  signal.tone = 1.0;
  signal.tone_hz = 20.0;
  std::vector<double> out;
  for (int n = 0; n < 1400; ++n) {
    if (n == 600) signal.tone_hz = kBrushHz;  // the motor speeds up
    const double x = signal(n);
    const FrequencyEstimate& e = tracker.process(x);
    if (n == 590) {
      EXPECT_NEAR(e.frequency_hz, 20.0, 0.3);
    }
    if (e.valid) notch.set_centre_hz(e.frequency_hz);
    out.push_back(notch.process(Wrench::Constant(x))[0]);
  }
  EXPECT_NEAR(tracker.estimate().frequency_hz, kBrushHz, 0.3);
  EXPECT_NEAR(notch.centre_hz(), kBrushHz, 0.3);
  const std::vector<double> tail(out.begin() + 1000, out.end());
  EXPECT_LT(db(amplitude_at(tail, kBrushHz, 0) / signal.tone), -25);
}

TEST(FrequencyTracker, NoToneNoEstimateWithAThreshold) {
  FrequencyTrackerSettings s;
  s.min_amplitude = 0.1;
  FrequencyTracker tracker(s);
  BrushSignal signal;
  signal.tone = 0;  // motor off: offset, sway and noise only
  int valid = 0;
  for (int n = 0; n < 1000; ++n) valid += tracker.process(signal(n)).valid ? 1 : 0;
  EXPECT_EQ(valid, 0);
  signal.tone = 0.3;
  for (int n = 1000; n < 1300; ++n) tracker.process(signal(n));
  EXPECT_TRUE(tracker.estimate().valid);
  EXPECT_NEAR(tracker.estimate().frequency_hz, kBrushHz, 0.3);
}

TEST(FrequencyTracker, StaysExactOverHoursOfSamplesAndRestartsAfterABadOne) {
  FrequencyTracker tracker;
  BrushSignal signal;
  signal.offset = 500;  // a large offset stresses the rounding of the recurrence
  for (int n = 0; n < 400000; ++n) tracker.process(signal(n));  // 67 minutes at 100 Hz
  ASSERT_TRUE(tracker.estimate().valid);
  EXPECT_NEAR(tracker.estimate().frequency_hz, kBrushHz, 0.3);
  EXPECT_NEAR(tracker.estimate().amplitude, 0.2, 0.05);

  EXPECT_FALSE(tracker.process(std::numeric_limits<double>::quiet_NaN()).valid);
  for (int n = 0; n < 199; ++n) EXPECT_FALSE(tracker.process(signal(n)).valid);
  EXPECT_TRUE(tracker.process(signal(199)).valid);
}

TEST(FrequencyTracker, RefusesBandsItCannotResolve) {
  FrequencyTrackerSettings s;
  EXPECT_FALSE(FrequencyTracker::problem(s).has_value());
  s.band_min_hz = 40, s.band_max_hz = 49.5;  // too close to Nyquist
  EXPECT_TRUE(FrequencyTracker::problem(s).has_value());
  s = {};
  s.band_min_hz = 24, s.band_max_hz = 24.5;  // two bins only
  EXPECT_TRUE(FrequencyTracker::problem(s).has_value());
  s = {};
  s.band_min_hz = 35, s.band_max_hz = 15;
  EXPECT_THROW(FrequencyTracker{s}, std::invalid_argument);
}

// ------------------------------------------------------------------------------ no allocation

TEST(ControlFilters, PerSampleCallsDoNotAllocate) {
  LowPass2 lp({10, kT});
  TrackingNotch notch({kBrushHz, 2.0, kT, true});
  FrequencyTracker tracker;
  BrushSignal signal;
  std::vector<double> xs(600);
  for (int n = 0; n < 600; ++n) xs[static_cast<std::size_t>(n)] = signal(n);
  Wrench sink = Wrench::Zero();
  const long before = test::allocation_count();
  for (int n = 0; n < 600; ++n) {
    const double x = xs[static_cast<std::size_t>(n)];
    const FrequencyEstimate& e = tracker.process(x);
    if (e.valid) notch.set_centre_hz(e.frequency_hz);
    sink += lp.process(notch.process(Wrench::Constant(x)));
    if (n == 300) notch.set_enabled(false);
    if (n == 400) notch.set_enabled(true);
  }
  tracker.process(std::nan(""));  // the reset path too
  lp.reset(sink);
  notch.reset(sink);
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_TRUE(sink.allFinite());
}

}  // namespace
}  // namespace capek
