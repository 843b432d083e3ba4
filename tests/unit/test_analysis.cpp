// Recording analysis against signals whose answers are known in closed form: sines for the spectrum,
// first- and second-order step responses for the step figures and the fitted model order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "analysis/spectrum.hpp"
#include "analysis/step_metrics.hpp"
#include "model/types.hpp"

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint64_t kSeed = 4711;

struct Sine {
  double frequency_hz, amplitude, phase;
};

std::vector<double> sines(const std::vector<Sine>& parts, double fs, double duration, double offset = 0,
                          double noise = 0, std::uint64_t seed = kSeed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto n = static_cast<std::size_t>(std::lround(duration * fs));
  std::vector<double> x(n, offset);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    for (const Sine& s : parts) x[i] += s.amplitude * std::sin(2 * kPi * s.frequency_hz * t + s.phase);
    x[i] += noise * gauss(rng);
  }
  return x;
}

// A step record: `pre` seconds before the step at t = 0, `post` after, sampled exactly at t = 0.
struct StepRecord {
  std::vector<double> t, u, y;
};

StepRecord time_base(double fs, double pre, double post) {
  StepRecord r;
  const long first = -std::lround(pre * fs), last = std::lround(post * fs);
  for (long k = first; k < last; ++k) r.t.push_back(static_cast<double>(k) / fs);
  r.u.assign(r.t.size(), 0.0);
  r.y.assign(r.t.size(), 0.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) r.u[i] = r.t[i] >= 0 ? 1.0 : 0.0;
  return r;
}

StepRecord first_order_step(double tau, double fs, double y0, double y1, double pre = 1, double post = 10) {
  StepRecord r = time_base(fs, pre, post);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    r.y[i] = r.t[i] < 0 ? y0 : y0 + (y1 - y0) * (1 - std::exp(-r.t[i] / tau));
  }
  return r;
}

StepRecord second_order_step(double zeta, double wn, double fs, double y0, double y1, double pre = 0.5,
                             double post = 4) {
  StepRecord r = time_base(fs, pre, post);
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double t = r.t[i];
    const double s =
        1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    r.y[i] = t < 0 ? y0 : y0 + (y1 - y0) * s;
  }
  return r;
}

// Unit-gain sections in series; τ > 0 is a first-order lag, otherwise (ωn, ζ) a second-order one.
struct Section {
  double tau = 0, wn = 0, zeta = 0;
};

// The cascade's response to the record's u, held constant over each sample (as a controller's
// setpoint is), integrated by RK4 with substeps far finer than any time constant.
void simulate(const std::vector<Section>& sections, StepRecord& r, double fs) {
  std::vector<double> x;
  for (const Section& s : sections) x.resize(x.size() + (s.tau > 0 ? 1 : 2), 0.0);
  const auto derivative = [&](const std::vector<double>& state, double input) {
    std::vector<double> dx(state.size());
    std::size_t j = 0;
    for (const Section& s : sections) {
      if (s.tau > 0) {
        dx[j] = (input - state[j]) / s.tau;
        input = state[j];
        j += 1;
      } else {
        dx[j] = state[j + 1];
        dx[j + 1] = s.wn * s.wn * (input - state[j]) - 2 * s.zeta * s.wn * state[j + 1];
        input = state[j];
        j += 2;
      }
    }
    return dx;
  };
  const auto output = [&](const std::vector<double>& state) {
    return sections.back().tau > 0 ? state.back() : state[state.size() - 2];
  };
  constexpr int kSubsteps = 20;
  const double h = 1.0 / fs / kSubsteps;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    r.y[i] = output(x);
    for (int s = 0; s < kSubsteps; ++s) {
      const auto add = [&](const std::vector<double>& a, const std::vector<double>& b, double f) {
        std::vector<double> c(a);
        for (std::size_t j = 0; j < c.size(); ++j) c[j] += f * b[j];
        return c;
      };
      const auto k1 = derivative(x, r.u[i]);
      const auto k2 = derivative(add(x, k1, h / 2), r.u[i]);
      const auto k3 = derivative(add(x, k2, h / 2), r.u[i]);
      const auto k4 = derivative(add(x, k3, h), r.u[i]);
      for (std::size_t j = 0; j < x.size(); ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
}

void add_noise(std::vector<double>& y, double sigma, std::uint64_t seed = kSeed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, sigma);
  for (double& v : y) v += gauss(rng);
}

// --- spectrum ---------------------------------------------------------------------------------

void expect_sine_found(double fs) {
  constexpr double kF = 24.6, kA = 1.4;
  const std::vector<double> x = sines({{kF, kA, 0.3}}, fs, 10.0, 0.25, 0.2);
  const Spectrum s = amplitude_spectrum(x, fs);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.fft_size, s.samples == 1000 ? 1024 : 16384);
  EXPECT_DOUBLE_EQ(s.frequency_hz.back(), fs / 2);
  const SpectralPeak p = dominant_peak(s, 1.0, fs / 2);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.frequency_hz, kF, 0.1);
  EXPECT_NEAR(p.amplitude, kA, 0.05 * kA);
}

TEST(Spectrum, NoisySineAt100Hz) {
  expect_sine_found(100.0);
}

TEST(Spectrum, NoisySineAt1000Hz) {
  expect_sine_found(1000.0);
}

// Between bins the raw reading loses up to 15 % (Hann scalloping); the interpolation gets it back,
// exactly with the window's kernel, to within 4 % with the parabola a spectrum of unknown origin gets.
TEST(Spectrum, OffBinSineInterpolated) {
  constexpr double kFs = 100.0, kA = 1.4;
  const double bin = kFs / 1024;
  double frequency_error = 0, amplitude_error = 0, parabola_frequency_error = 0, parabola_amplitude_error = 0;
  double min_raw = kA;
  for (double offset = 0; offset <= 1.0; offset += 0.05) {
    const double f = (250 + offset) * bin;
    Spectrum s = amplitude_spectrum(sines({{f, kA, 0.3}}, kFs, 10.0), kFs);
    const SpectralPeak p = dominant_peak(s, 1.0, 50.0);
    ASSERT_TRUE(p.valid);
    frequency_error = std::max(frequency_error, std::abs(p.frequency_hz - f));
    amplitude_error = std::max(amplitude_error, std::abs(p.amplitude - kA) / kA);
    min_raw = std::min(min_raw, s.amplitude[static_cast<std::size_t>(p.bin)]);
    s.samples = s.fft_size = 0;
    const SpectralPeak q = dominant_peak(s, 1.0, 50.0);
    parabola_frequency_error = std::max(parabola_frequency_error, std::abs(q.frequency_hz - f));
    parabola_amplitude_error = std::max(parabola_amplitude_error, std::abs(q.amplitude - kA) / kA);
  }
  std::printf("[ measured ] off-bin, kernel: %.1e bin, %.1e rel; parabola: %.3f bin, %.2f %%; raw min %.3f\n",
              frequency_error / bin, amplitude_error, parabola_frequency_error / bin, 100 * parabola_amplitude_error,
              min_raw);
  EXPECT_LT(min_raw, 0.9 * kA);  // the sweep does cross the scalloping minimum
  EXPECT_LT(frequency_error, 1e-4 * bin);
  EXPECT_LT(amplitude_error, 1e-4);
  EXPECT_LT(parabola_frequency_error, 0.05 * bin);
  EXPECT_LT(parabola_amplitude_error, 0.04);
}

TEST(Spectrum, BinCentredSineReadsItsAmplitude) {
  constexpr double kFs = 200.0;
  constexpr int kN = 1024;
  const double f = 100 * kFs / kN;  // exactly bin 100
  const std::vector<double> x = sines({{f, 0.7, 1.0}}, kFs, kN / kFs, -3.0);
  const Spectrum s = amplitude_spectrum(x, kFs);
  ASSERT_EQ(s.fft_size, kN);
  EXPECT_NEAR(s.amplitude[100], 0.7, 1e-3);
  EXPECT_LT(s.amplitude[0], 1e-6);  // the offset of −3 is removed before windowing
  const SpectralPeak p = dominant_peak(s, 0, kFs / 2);
  EXPECT_EQ(p.bin, 100);
  EXPECT_NEAR(p.frequency_hz, f, 1e-6);
}

TEST(Spectrum, TwoSinesBothFound) {
  constexpr double kFs = 100.0;
  const std::vector<double> x = sines({{8.0, 1.0, 0.0}, {17.0, 0.45, 2.0}}, kFs, 12.0, 0.0, 0.05);
  const Spectrum s = amplitude_spectrum(x, kFs);
  const std::vector<SpectralPeak> found = peaks(s, 2, 0.5, 50.0, 1.0);
  ASSERT_EQ(found.size(), 2U);
  EXPECT_NEAR(found[0].frequency_hz, 8.0, 0.05);
  EXPECT_NEAR(found[0].amplitude, 1.0, 0.03);
  EXPECT_NEAR(found[1].frequency_hz, 17.0, 0.05);
  EXPECT_NEAR(found[1].amplitude, 0.45, 0.03);
  // The stronger sine dominates; restricting the range finds the weaker one on its own.
  EXPECT_NEAR(dominant_peak(s, 0.5, 50).frequency_hz, 8.0, 0.05);
  EXPECT_NEAR(dominant_peak(s, 12, 50).frequency_hz, 17.0, 0.05);
}

TEST(Spectrum, MinSeparationSuppressesNeighbours) {
  constexpr double kFs = 100.0;
  const std::vector<double> x = sines({{8.0, 1.0, 0.0}, {17.0, 0.45, 2.0}}, kFs, 12.0);
  const Spectrum s = amplitude_spectrum(x, kFs);
  // Within 10 Hz of 8 Hz there is only room for 8 Hz itself: the next peak taken is beyond it.
  const std::vector<SpectralPeak> found = peaks(s, 3, 0.5, 50.0, 10.0);
  ASSERT_GE(found.size(), 2U);
  EXPECT_NEAR(found[0].frequency_hz, 8.0, 0.05);
  for (std::size_t i = 1; i < found.size(); ++i) EXPECT_GE(std::abs(found[i].frequency_hz - 8.0), 10.0);
  EXPECT_TRUE(peaks(s, 0, 0.5, 50.0, 1.0).empty());
}

// The FFT against a direct DFT of the same windowed, zero-padded record, every bin.
TEST(Spectrum, MatchesDirectDft) {
  constexpr double kFs = 50.0;
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> x(300);
  for (double& v : x) v = uniform(rng);
  const Spectrum s = amplitude_spectrum(x, kFs);
  ASSERT_EQ(s.fft_size, 512);
  ASSERT_EQ(s.amplitude.size(), 257U);
  double m = 0;
  for (const double v : x) m += v;
  m /= static_cast<double>(x.size());
  double window_sum = 0;
  std::vector<double> windowed(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / static_cast<double>(x.size() - 1));
    window_sum += w;
    windowed[i] = w * (x[i] - m);
  }
  double max_error = 0;
  for (std::size_t k = 0; k < s.amplitude.size(); ++k) {
    std::complex<double> sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      sum += windowed[i] * std::polar(1.0, -2 * kPi * static_cast<double>(k * i) / 512.0);
    }
    const double scale = (k == 0 || k == 256) ? 1.0 : 2.0;
    max_error = std::max(max_error, std::abs(s.amplitude[k] - scale * std::abs(sum) / window_sum));
  }
  EXPECT_LT(max_error, 1e-12);
}

TEST(Spectrum, DegenerateInputGivesEmptySpectrum) {
  EXPECT_TRUE(amplitude_spectrum({}, 100.0).empty());
  const std::vector<double> three{1, 2, 3};
  EXPECT_TRUE(amplitude_spectrum(three, 100.0).empty());
  std::vector<double> x = sines({{5.0, 1.0, 0.0}}, 100.0, 2.0);
  EXPECT_TRUE(amplitude_spectrum(x, 0.0).empty());
  EXPECT_TRUE(amplitude_spectrum(x, kNaN).empty());
  x[40] = kNaN;
  const Spectrum s = amplitude_spectrum(x, 100.0);
  EXPECT_TRUE(s.empty());
  EXPECT_FALSE(dominant_peak(s, 0, 50).valid);
  EXPECT_TRUE(peaks(s, 3, 0, 50, 1).empty());
}

TEST(Spectrum, RangeWithoutLocalMaximumHasNoPeak) {
  const std::vector<double> x = sines({{10.0, 1.0, 0.0}}, 100.0, 10.0);
  const Spectrum s = amplitude_spectrum(x, 100.0);
  EXPECT_FALSE(dominant_peak(s, 10.3, 10.6).valid);  // on the main lobe's flank
  EXPECT_FALSE(dominant_peak(s, 20, 10).valid);      // empty range
  EXPECT_TRUE(dominant_peak(s, 9.5, 10.5).valid);
}

TEST(AnalysisStatistics, KnownValues) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6};
  EXPECT_DOUBLE_EQ(mean(x), 3.5);
  EXPECT_DOUBLE_EQ(rms(x), std::sqrt(91.0 / 6));
  EXPECT_DOUBLE_EQ(stddev(x), std::sqrt(17.5 / 6));
  EXPECT_DOUBLE_EQ(peak_to_peak(x), 5.0);
  // A large offset must not cancel the spread away.
  const std::vector<double> offset{1e9 + 1, 1e9 - 1, 1e9 + 1, 1e9 - 1};
  EXPECT_DOUBLE_EQ(stddev(offset), 1.0);
  const std::vector<double> sine = sines({{3.0, 2.0, 0.0}}, 100.0, 1.0);
  EXPECT_NEAR(rms(sine), 2.0 / std::sqrt(2.0), 1e-12);
}

TEST(AnalysisStatistics, EmptyAndNaNGiveNaN) {
  EXPECT_TRUE(std::isnan(mean({})));
  EXPECT_TRUE(std::isnan(rms({})));
  EXPECT_TRUE(std::isnan(stddev({})));
  EXPECT_TRUE(std::isnan(peak_to_peak({})));
  for (std::size_t at = 0; at < 3; ++at) {
    std::vector<double> x{1, 2, 3};
    x[at] = kNaN;
    EXPECT_TRUE(std::isnan(mean(x)));
    EXPECT_TRUE(std::isnan(rms(x)));
    EXPECT_TRUE(std::isnan(stddev(x)));
    EXPECT_TRUE(std::isnan(peak_to_peak(x))) << "NaN at " << at;
  }
}

// --- step metrics -----------------------------------------------------------------------------

constexpr double kTau = 0.66;

TEST(StepMetrics, FirstOrder) {
  const StepRecord r = first_order_step(kTau, 100.0, 0.2, 1.2);
  const StepMetrics m = step_metrics(r.t, r.y, 0.0);
  ASSERT_TRUE(m.valid);
  EXPECT_EQ(m.samples, 1100);
  EXPECT_NEAR(m.initial_value, 0.2, 1e-12);
  EXPECT_NEAR(m.final_value, 1.2, 1e-5);
  EXPECT_NEAR(m.amplitude, 1.0, 1e-5);
  EXPECT_NEAR(m.time_constant_63, kTau, 0.01 * kTau);
  EXPECT_NEAR(m.rise_time_10_90, kTau * std::log(9.0), 0.01 * kTau);
  EXPECT_NEAR(m.overshoot, 0.0, 1e-5);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.settling_band, 0.02, 1e-6);
  EXPECT_NEAR(m.settling_time, kTau * std::log(50.0), 0.01 * kTau);
  EXPECT_TRUE(std::isnan(m.oscillation_frequency_hz));
}

TEST(StepMetrics, FirstOrderNegativeStep) {
  const StepRecord r = first_order_step(kTau, 100.0, 1.0, -0.5);
  const StepMetrics m = step_metrics(r.t, r.y, 0.0);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.amplitude, -1.5, 1e-5);
  EXPECT_NEAR(m.time_constant_63, kTau, 0.01 * kTau);
  EXPECT_NEAR(m.rise_time_10_90, kTau * std::log(9.0), 0.01 * kTau);
  EXPECT_NEAR(m.overshoot, 0.0, 1e-5);
  EXPECT_NEAR(m.peak_value, -0.5, 1e-5);
  EXPECT_NEAR(m.settling_time, kTau * std::log(50.0), 0.01 * kTau);
  EXPECT_TRUE(std::isnan(m.oscillation_frequency_hz));
}

// A step between samples: the 63 % time is still measured from t0, not from the next sample.
TEST(StepMetrics, StepBetweenSamples) {
  constexpr double kFs = 100.0, kT0 = 0.004;
  StepRecord r = first_order_step(kTau, kFs, 0.0, 1.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) r.y[i] = r.t[i] < kT0 ? 0.0 : 1 - std::exp(-(r.t[i] - kT0) / kTau);
  const StepMetrics m = step_metrics(r.t, r.y, kT0);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.time_constant_63, kTau, 0.01 * kTau);
}

void expect_underdamped(double fs, double y0, double y1) {
  constexpr double kZeta = 0.3, kWn = 2 * kPi * 5;
  const StepRecord r = second_order_step(kZeta, kWn, fs, y0, y1);
  const StepMetrics m = step_metrics(r.t, r.y, 0.0);
  ASSERT_TRUE(m.valid);
  const double overshoot = std::exp(-kPi * kZeta / std::sqrt(1 - kZeta * kZeta));
  EXPECT_NEAR(m.overshoot, overshoot, 0.02);
  EXPECT_NEAR(m.peak_value, y0 + (y1 - y0) * (1 + overshoot), 0.02 * std::abs(y1 - y0));
  const double fd = kWn * std::sqrt(1 - kZeta * kZeta) / (2 * kPi);
  EXPECT_NEAR(m.peak_time, 0.5 / fd, 1.0 / fs);
  EXPECT_NEAR(m.oscillation_frequency_hz, fd, 0.05 * fd);
  EXPECT_TRUE(m.settled);
  EXPECT_GT(m.settling_time, m.peak_time);
}

TEST(StepMetrics, UnderdampedSecondOrderAt1000Hz) {
  expect_underdamped(1000.0, 0.0, 0.3);
}

TEST(StepMetrics, UnderdampedSecondOrderAt100Hz) {
  expect_underdamped(100.0, 0.0, 0.3);
}

TEST(StepMetrics, UnderdampedNegativeStep) {
  expect_underdamped(1000.0, 1.5, 1.2);
}

TEST(StepMetrics, SustainedOscillationFrequency) {
  // A lightly damped mode rings through the whole window: many crossings, and it never settles.
  constexpr double kZeta = 0.01, kWn = 2 * kPi * 3;
  const StepRecord r = second_order_step(kZeta, kWn, 500.0, 0.0, 1.0, 0.5, 6.0);
  const StepMetrics m = step_metrics(r.t, r.y, 0.0);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.oscillation_frequency_hz, 3.0 * std::sqrt(1 - kZeta * kZeta), 0.01);
  EXPECT_FALSE(m.settled);
  EXPECT_TRUE(std::isnan(m.settling_time));
}

TEST(StepMetrics, GivenInitialAndTargetValues) {
  // The response stops 5 % short of the target (say, friction): overshoot and settling are judged
  // against the target, the measured final value is still reported.
  StepRecord r = first_order_step(kTau, 100.0, 0.0, 0.95);
  StepMetricsOptions options;
  options.initial_value = 0.0;
  options.final_value = 1.0;
  const StepMetrics m = step_metrics(r.t, r.y, 0.0, options);
  ASSERT_TRUE(m.valid);
  EXPECT_DOUBLE_EQ(m.final_value, 1.0);
  EXPECT_NEAR(m.measured_final_value, 0.95, 1e-5);
  EXPECT_DOUBLE_EQ(m.overshoot, 0.0);
  EXPECT_FALSE(m.settled);
  EXPECT_TRUE(std::isnan(m.time_constant_63) == false);
}

TEST(StepMetrics, NoisyResponseSettlesWithinBandFloor) {
  constexpr double kSigma = 0.001;
  StepRecord r = first_order_step(kTau, 1000.0, 0.0, 0.1);
  add_noise(r.y, kSigma);
  StepMetricsOptions options;
  EXPECT_FALSE(step_metrics(r.t, r.y, 0.0, options).settled);  // the 2 % band is 0.002, only 2σ
  options.settling_band_min = 0.01;
  const StepMetrics m = step_metrics(r.t, r.y, 0.0, options);
  ASSERT_TRUE(m.valid);
  EXPECT_TRUE(m.settled);
  EXPECT_DOUBLE_EQ(m.settling_band, 0.01);
  // The last exit is a noise excursion across the band edge: between the noise-free entry and the
  // time the noise-free response is 5σ inside.
  EXPECT_GT(m.settling_time, kTau * std::log(0.1 / 0.01));
  EXPECT_LT(m.settling_time, kTau * std::log(0.1 / (0.01 - 5 * kSigma)));
  // First crossings come early on noise, by a few σ over the slope: 0.001 / 0.056 s⁻¹ ≈ 18 ms per σ.
  EXPECT_LT(m.time_constant_63, kTau + 0.005);
  EXPECT_GT(m.time_constant_63, kTau - 5 * kSigma / (0.1 * std::exp(-1.0) / kTau));
  EXPECT_TRUE(std::isnan(m.oscillation_frequency_hz));  // noise inside the band is not oscillation
}

TEST(StepMetrics, EmptyAndDegenerateInputAreInvalid) {
  const std::vector<double> none;
  StepMetrics m = step_metrics(none, none, 0.0);
  EXPECT_FALSE(m.valid);
  EXPECT_TRUE(std::isnan(m.time_constant_63));
  EXPECT_TRUE(std::isnan(m.overshoot));
  EXPECT_TRUE(std::isnan(m.oscillation_frequency_hz));
  EXPECT_FALSE(m.settled);

  const std::vector<double> t{0.0, 0.1, 0.2}, y{0.0, 1.0, 1.0};
  EXPECT_FALSE(step_metrics(t, y, 0.0).valid);  // too short
  const StepRecord r = first_order_step(kTau, 100.0, 0.0, 1.0);
  EXPECT_FALSE(step_metrics(r.t, std::span(r.y).first(50), 0.0).valid);  // sizes differ
  EXPECT_FALSE(step_metrics(r.t, r.y, 20.0).valid);                      // step after the record
  EXPECT_FALSE(step_metrics(r.t, r.y, kNaN).valid);
  const std::vector<double> flat(r.t.size(), 0.5);
  EXPECT_FALSE(step_metrics(r.t, flat, 0.0).valid);  // no change
  std::vector<double> backwards(r.t.rbegin(), r.t.rend());
  EXPECT_FALSE(step_metrics(backwards, r.y, 0.0).valid);
}

TEST(StepMetrics, NaNSamplesAreSkipped) {
  StepRecord r = first_order_step(kTau, 100.0, 0.0, 1.0);
  for (std::size_t i = 37; i < r.y.size(); i += 97) r.y[i] = kNaN;
  r.t[500] = kNaN;
  r.y[r.y.size() - 1] = std::numeric_limits<double>::infinity();
  const StepMetrics m = step_metrics(r.t, r.y, 0.0);
  ASSERT_TRUE(m.valid);
  EXPECT_LT(m.samples, 1100);
  EXPECT_NEAR(m.time_constant_63, kTau, 0.01 * kTau);
  EXPECT_NEAR(m.final_value, 1.0, 1e-4);

  std::vector<double> all_nan(r.y.size(), kNaN);
  const StepMetrics bad = step_metrics(r.t, all_nan, 0.0);
  EXPECT_FALSE(bad.valid);
  EXPECT_EQ(bad.samples, 0);
  StepMetricsOptions nan_options;
  nan_options.final_window_fraction = kNaN;
  nan_options.settling_band_fraction = kNaN;
  nan_options.settling_band_min = kNaN;
  nan_options.initial_value = kNaN;
  nan_options.final_value = kNaN;
  EXPECT_TRUE(step_metrics(r.t, r.y, 0.0, nan_options).valid);  // NaN options fall back to defaults
}

// --- fitted model order -----------------------------------------------------------------------

constexpr int kMaxOrder = 6;

// A joint commanded from 0.4 rad by `step`, measured with noise of `noise`·|step| (σ).
int order_of(const std::vector<Section>& sections, double fs, double noise, double post, double step = 0.25) {
  StepRecord r = time_base(fs, 0.2, post);
  simulate(sections, r, fs);
  for (double& v : r.u) v = 0.4 + step * v;
  for (double& v : r.y) v = 0.4 + step * v;
  add_noise(r.y, noise * std::abs(step));
  const ModelOrderFit fit = fit_model_order(r.t, r.u, r.y, kMaxOrder);
  std::printf("[ measured ] %.0f Hz, noise %.0e: order %d (every %d samples, N = %d), relative σ̂", fs, noise, fit.order,
              fit.decimation, fit.n_rows);
  for (const double e : fit.relative_rms) std::printf(" %.2e", e);
  std::printf("\n");
  EXPECT_EQ(fit.order, fitted_model_order(r.t, r.u, r.y, kMaxOrder));
  return fit.order;
}

const std::vector<Section> kFirstOrder{{kTau, 0, 0}};
const std::vector<Section> kSecondOrder{{0, 2 * kPi * 5, 0.3}};
const std::vector<Section> kThirdOrder{{0.3, 0, 0}, {0, 2 * kPi * 8, 0.15}};  // a lag and a resonance
const std::vector<Section> kFourthOrder{{0, 2 * kPi * 1.5, 0.5}, {0, 2 * kPi * 6, 0.2}};

TEST(AnalysisModelOrder, FirstOrder) {
  EXPECT_EQ(order_of(kFirstOrder, 100.0, 0.0, 5.0), 1);
  EXPECT_EQ(order_of(kFirstOrder, 100.0, 1e-3, 5.0), 1);
  EXPECT_EQ(order_of(kFirstOrder, 1000.0, 1e-3, 5.0), 1);
  EXPECT_EQ(order_of(kFirstOrder, 1000.0, 1e-2, 5.0), 1);
  EXPECT_EQ(order_of(kFirstOrder, 1000.0, 1e-3, 5.0, -0.3), 1);
}

TEST(AnalysisModelOrder, SecondOrderUnderdamped) {
  EXPECT_EQ(order_of(kSecondOrder, 100.0, 0.0, 4.0), 2);
  EXPECT_EQ(order_of(kSecondOrder, 100.0, 1e-3, 4.0), 2);
  EXPECT_EQ(order_of(kSecondOrder, 1000.0, 1e-3, 2.0), 2);
  EXPECT_EQ(order_of(kSecondOrder, 1000.0, 1e-2, 2.0), 2);
  EXPECT_EQ(order_of(kSecondOrder, 1000.0, 1e-3, 2.0, -0.3), 2);
}

TEST(AnalysisModelOrder, ThirdOrder) {
  EXPECT_EQ(order_of(kThirdOrder, 500.0, 0.0, 3.0), 3);
  EXPECT_EQ(order_of(kThirdOrder, 500.0, 1e-3, 3.0), 3);
}

TEST(AnalysisModelOrder, FourthOrder) {
  EXPECT_EQ(order_of(kFourthOrder, 100.0, 0.0, 4.0), 4);
  EXPECT_GE(order_of(kFourthOrder, 100.0, 1e-3, 4.0), 3);
  EXPECT_GE(order_of(kFourthOrder, 1000.0, 1e-3, 4.0), 3);
}

TEST(AnalysisModelOrder, DegenerateInput) {
  const std::vector<double> none;
  EXPECT_EQ(fitted_model_order(none, none, none, 4), 0);
  StepRecord r = time_base(100.0, 0.2, 2.0);
  simulate(kSecondOrder, r, 100.0);
  EXPECT_EQ(fitted_model_order(r.t, r.u, r.y, 0), 0);
  EXPECT_EQ(fitted_model_order(r.t, std::span(r.u).first(10), r.y, 4), 0);
  const std::vector<double> flat(r.t.size(), 1.0);
  EXPECT_EQ(fitted_model_order(r.t, flat, r.y, 4), 0);  // no input change: nothing to identify
  // A NaN splits the record; the longer finite part, with the step, is still fitted.
  r.y[200] = kNaN;
  EXPECT_EQ(fitted_model_order(r.t, r.u, r.y, 4), 2);
  std::vector<double> all_nan(r.y.size(), kNaN);
  EXPECT_EQ(fitted_model_order(r.t, r.u, all_nan, 4), 0);
}

}  // namespace
}  // namespace capek
