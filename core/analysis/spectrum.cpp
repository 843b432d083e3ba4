#include "analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <tuple>
#include <utility>

#include "model/types.hpp"

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinSamples = 4;

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// In-place iterative radix-2 decimation-in-time FFT; a.size() must be a power of two.
void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2;
    // Twiddles from cos/sin of each index rather than by repeated multiplication: the recurrence
    // accumulates rounding over the ~n/2 steps of the last stage.
    for (std::size_t k = 0; k < half; ++k) {
      const double angle = -2.0 * kPi * static_cast<double>(k) / static_cast<double>(len);
      const std::complex<double> w(std::cos(angle), std::sin(angle));
      for (std::size_t start = 0; start < n; start += len) {
        const std::complex<double> even = a[start + k];
        const std::complex<double> odd = w * a[start + k + half];
        a[start + k] = even + odd;
        a[start + k + half] = even - odd;
      }
    }
  }
}

// Vertex of the parabola through (−1, a), (0, b), (1, c): offset in bins and value there.
std::pair<double, double> parabola_vertex(double a, double b, double c) {
  const double denominator = a - 2.0 * b + c;
  if (!(denominator < 0)) return {0.0, b};  // flat or not a maximum: keep the bin
  const double offset = std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
  return {offset, b - 0.25 * (a - c) * offset};
}

// sin(nω/2) / sin(ω/2): the transform of n ones, without its linear phase.
double dirichlet(double omega, double n) {
  const double denominator = std::sin(0.5 * omega);
  if (std::abs(denominator) < 1e-12) return n;
  return std::sin(0.5 * n * omega) / denominator;
}

// |transform| of the length-n symmetric Hann window at ω, relative to its value at 0. Exact: the
// window is ½ − ½·cos(Δ·i), three shifted Dirichlet kernels whose phases line up (Δ(n−1)/2 = π).
double hann_kernel(double omega, double n) {
  const double delta = 2.0 * kPi / (n - 1);
  const auto w = [&](double o) {
    return 0.5 * dirichlet(o, n) + 0.25 * dirichlet(o - delta, n) + 0.25 * dirichlet(o + delta, n);
  };
  return std::abs(w(omega)) / w(0.0);
}

// Offset of an isolated sine from bin k (towards the higher neighbour, in bins) for which the Hann
// kernel reproduces the ratio of that neighbour to bin k; the ratio rises monotonically across the
// main lobe, so bisection finds it.
double hann_offset(double ratio, double samples, double fft_size) {
  const double bin_omega = 2.0 * kPi / fft_size;
  const auto model_ratio = [&](double d) {
    return hann_kernel((1 - d) * bin_omega, samples) / hann_kernel(d * bin_omega, samples);
  };
  if (ratio <= model_ratio(0.0)) return 0.0;
  double lo = 0, hi = 0.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (model_ratio(mid) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SpectralPeak refine(const Spectrum& s, std::size_t k) {
  SpectralPeak peak;
  peak.bin = static_cast<int>(k);
  peak.valid = true;
  peak.frequency_hz = s.frequency_hz[k];
  peak.amplitude = s.amplitude[k];
  if (k == 0 || k + 1 >= s.amplitude.size()) return peak;
  const double a = s.amplitude[k - 1], b = s.amplitude[k], c = s.amplitude[k + 1];
  double offset = 0, value = b;
  if (s.samples >= 4 && s.fft_size >= s.samples) {
    // The window is known, so its own kernel, not a parabola: a parabola through the log amplitudes
    // (exact for a Gaussian lobe) reads up to 3.8 % high half-way between bins, one through the
    // amplitudes 6.6 % low.
    const double d = hann_offset(std::max(a, c) / b, s.samples, s.fft_size);
    offset = c > a ? d : -d;
    value = b / hann_kernel(d * 2.0 * kPi / s.fft_size, s.samples);
  } else if (a > 0 && b > 0 && c > 0) {
    const auto [o, log_value] = parabola_vertex(std::log(a), std::log(b), std::log(c));
    offset = o;
    value = std::exp(log_value);
  } else {
    std::tie(offset, value) = parabola_vertex(a, b, c);
  }
  peak.frequency_hz = (static_cast<double>(k) + offset) * s.bin_width_hz;
  peak.amplitude = value;
  return peak;
}

bool is_local_max(const std::vector<double>& a, std::size_t k) {
  if (!(a[k] > 0)) return false;
  const bool left = k == 0 || a[k] >= a[k - 1];
  const bool right = k + 1 >= a.size() || a[k] > a[k + 1];  // strict on one side: a plateau counts once
  return left && right;
}

// Local-maximum bins inside [f_min, f_max], highest first.
std::vector<std::size_t> candidate_bins(const Spectrum& s, double f_min, double f_max) {
  std::vector<std::size_t> bins;
  if (s.empty() || !(f_min <= f_max)) return bins;
  for (std::size_t k = 0; k < s.amplitude.size(); ++k) {
    const double f = s.frequency_hz[k];
    if (f < f_min || f > f_max) continue;
    if (is_local_max(s.amplitude, k)) bins.push_back(k);
  }
  std::stable_sort(bins.begin(), bins.end(),
                   [&](std::size_t i, std::size_t j) { return s.amplitude[i] > s.amplitude[j]; });
  return bins;
}

}  // namespace

Spectrum amplitude_spectrum(std::span<const double> x, double sample_rate_hz) {
  Spectrum s;
  s.samples = static_cast<int>(x.size());
  s.sample_rate_hz = sample_rate_hz;
  if (x.size() < kMinSamples || !std::isfinite(sample_rate_hz) || !(sample_rate_hz > 0)) return s;
  if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) return s;

  const std::size_t n = x.size();
  const std::size_t n_fft = next_power_of_two(n);
  const double m = mean(x);
  std::vector<std::complex<double>> buffer(n_fft, 0.0);
  double window_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n - 1));
    window_sum += w;
    buffer[i] = w * (x[i] - m);
  }
  fft(buffer);

  const std::size_t bins = n_fft / 2 + 1;
  s.fft_size = static_cast<int>(n_fft);
  s.bin_width_hz = sample_rate_hz / static_cast<double>(n_fft);
  s.frequency_hz.resize(bins);
  s.amplitude.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    // A sine's power splits between k and n_fft − k; DC and Nyquist have no mirror bin.
    const double one_sided = (k == 0 || k == n_fft / 2) ? 1.0 : 2.0;
    s.frequency_hz[k] = static_cast<double>(k) * s.bin_width_hz;
    s.amplitude[k] = one_sided * std::abs(buffer[k]) / window_sum;
  }
  return s;
}

SpectralPeak dominant_peak(const Spectrum& spectrum, double f_min_hz, double f_max_hz) {
  const std::vector<std::size_t> bins = candidate_bins(spectrum, f_min_hz, f_max_hz);
  if (bins.empty()) return {};
  return refine(spectrum, bins.front());
}

std::vector<SpectralPeak> peaks(const Spectrum& spectrum, int max_peaks, double f_min_hz, double f_max_hz,
                                double min_separation_hz) {
  std::vector<SpectralPeak> found;
  if (max_peaks <= 0) return found;
  for (const std::size_t k : candidate_bins(spectrum, f_min_hz, f_max_hz)) {
    const SpectralPeak candidate = refine(spectrum, k);
    const bool separated = std::all_of(found.begin(), found.end(), [&](const SpectralPeak& p) {
      return std::abs(p.frequency_hz - candidate.frequency_hz) >= min_separation_hz;
    });
    if (!separated) continue;
    found.push_back(candidate);
    if (static_cast<int>(found.size()) == max_peaks) break;
  }
  return found;
}

double mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double sum = 0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double rms(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double sum = 0;
  for (const double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double stddev(std::span<const double> x) {
  // Two passes: subtracting the mean first keeps a large offset from cancelling the variance away.
  const double m = mean(x);
  if (std::isnan(m)) return kNaN;
  double sum = 0;
  for (const double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double peak_to_peak(std::span<const double> x) {
  if (x.empty()) return kNaN;
  // std::minmax_element would skip a NaN silently depending on where it sits.
  if (std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); })) return kNaN;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

}  // namespace capek
