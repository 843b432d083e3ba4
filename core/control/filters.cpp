#include "control/filters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool positive_finite(double v) {
  return std::isfinite(v) && v > 0;
}

std::optional<std::string> period_problem(double sample_period_s) {
  if (!positive_finite(sample_period_s)) return "sample_period_s must be positive and finite";
  return std::nullopt;
}

// Strictly inside (0, Nyquist): at either end the bilinear transform maps the frequency to 0 or ∞
// and the sections degenerate.
std::optional<std::string> frequency_problem(double f_hz, double sample_period_s, const char* what) {
  if (!positive_finite(f_hz) || !(f_hz < 0.5 / sample_period_s))
    return std::string(what) + " must lie strictly between 0 and the Nyquist frequency " +
           std::to_string(0.5 / sample_period_s) + " Hz";
  return std::nullopt;
}

void throw_if(const std::optional<std::string>& problem) {
  if (problem) throw std::invalid_argument(*problem);
}

}  // namespace

Biquad butterworth_lowpass2(double cutoff_hz, double sample_period_s) {
  // Pre-warping: the analog prototype's cutoff is (2/T)·tan(π f_c T), so after s = (2/T)(1 − z⁻¹)/(1 + z⁻¹)
  // the digital response is −3 dB at f_c itself. With K = tan(π f_c T) and
  // H(s) = 1 / (s²/ω² + √2 s/ω + 1):
  const double k = std::tan(kPi * cutoff_hz * sample_period_s);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k2);
  Biquad c;
  c.b0 = k2 * norm;
  c.b1 = 2 * c.b0;
  c.b2 = c.b0;
  c.a1 = 2 * (k2 - 1) * norm;
  c.a2 = (1 - std::sqrt(2.0) * k + k2) * norm;
  return c;
}

Biquad rbj_notch(double centre_hz, double q, double sample_period_s) {
  // Robert Bristow-Johnson, "Cookbook formulae for audio EQ biquad filter coefficients":
  // w0 = 2π f0 T, α = sin(w0) / (2Q); b = [1, −2cos w0, 1], a = [1 + α, −2cos w0, 1 − α].
  const double w0 = 2 * kPi * centre_hz * sample_period_s;
  const double cw = std::cos(w0);
  const double alpha = std::sin(w0) / (2 * q);
  const double inv_a0 = 1.0 / (1 + alpha);
  Biquad c;
  c.b0 = inv_a0;
  c.b1 = -2 * cw * inv_a0;
  c.b2 = inv_a0;
  c.a1 = c.b1;
  c.a2 = (1 - alpha) * inv_a0;
  return c;
}

void WrenchBiquadState::reset(const Wrench& value, double dc_gain) {
  x1_ = x2_ = value;
  y1_ = y2_ = value * dc_gain;
}

Wrench WrenchBiquadState::step(const Biquad& c, const Wrench& x) {
  const Wrench y = c.b0 * x + c.b1 * x1_ + c.b2 * x2_ - c.a1 * y1_ - c.a2 * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

void WrenchBiquadState::follow(const Wrench& x) {
  x2_ = x1_;
  x1_ = x;
  y2_ = x2_;
  y1_ = x1_;
}

// ---------------------------------------------------------------------------------------------

LowPass2::LowPass2(const LowPassSettings& settings) {
  configure(settings);
  reset();
}

std::optional<std::string> LowPass2::problem(const LowPassSettings& s) {
  if (auto p = period_problem(s.sample_period_s)) return p;
  return frequency_problem(s.cutoff_hz, s.sample_period_s, "cutoff_hz");
}

double LowPass2::group_delay_s(double cutoff_hz, double sample_period_s) {
  // From Biquad::dc_group_delay_samples with the coefficients above: the numerator [1, 2, 1]
  // contributes 1 sample, the denominator 1 − 1/(√2 K), so the delay is 1/(√2 K) samples.
  return sample_period_s / (std::sqrt(2.0) * std::tan(kPi * cutoff_hz * sample_period_s));
}

void LowPass2::configure(const LowPassSettings& settings) {
  throw_if(problem(settings));
  settings_ = settings;
  c_ = butterworth_lowpass2(settings.cutoff_hz, settings.sample_period_s);
}

void LowPass2::reset(const Wrench& value) {
  state_.reset(value, 1.0);
  y_ = value;
}

Wrench LowPass2::process(const Wrench& x) {
  if (!x.allFinite()) return Wrench::Constant(kNaN);
  y_ = state_.step(c_, x);
  return y_;
}

// ---------------------------------------------------------------------------------------------

TrackingNotch::TrackingNotch(const NotchSettings& settings) {
  throw_if(problem(settings));
  settings_ = settings;
  c_ = rbj_notch(settings.centre_hz, settings.q, settings.sample_period_s);
  reset();
}

std::optional<std::string> TrackingNotch::problem(const NotchSettings& s) {
  if (auto p = period_problem(s.sample_period_s)) return p;
  if (!positive_finite(s.q)) return "q must be positive and finite";
  return frequency_problem(s.centre_hz, s.sample_period_s, "centre_hz");
}

double TrackingNotch::group_delay_dc_s(double centre_hz, double q, double sample_period_s) {
  // From Biquad::dc_group_delay_samples: the numerator [1, −2cos w0, 1] contributes 1 sample, the
  // denominator 1 − α/(1 − cos w0); so α/(1 − cos w0) = cot(w0/2)/(2Q) samples.
  return sample_period_s / (2 * q * std::tan(kPi * centre_hz * sample_period_s));
}

bool TrackingNotch::set_centre_hz(double centre_hz) {
  if (frequency_problem(centre_hz, settings_.sample_period_s, "centre_hz")) return false;
  settings_.centre_hz = centre_hz;
  c_ = rbj_notch(centre_hz, settings_.q, settings_.sample_period_s);
  return true;
}

void TrackingNotch::set_q(double q) {
  if (!positive_finite(q)) throw std::invalid_argument("q must be positive and finite");
  settings_.q = q;
  c_ = rbj_notch(settings_.centre_hz, q, settings_.sample_period_s);
}

void TrackingNotch::set_enabled(bool enabled) {
  settings_.enabled = enabled;
}

void TrackingNotch::reset(const Wrench& value) {
  state_.reset(value, 1.0);  // unity gain at DC
  y_ = value;
}

Wrench TrackingNotch::process(const Wrench& x) {
  if (!x.allFinite()) return Wrench::Constant(kNaN);
  if (settings_.enabled) {
    y_ = state_.step(c_, x);
  } else {
    state_.follow(x);
    y_ = x;
  }
  return y_;
}

// ---------------------------------------------------------------------------------------------

std::optional<std::string> FrequencyTracker::problem(const FrequencyTrackerSettings& s) {
  if (auto p = period_problem(s.sample_period_s)) return p;
  if (!positive_finite(s.window_s)) return "window_s must be positive and finite";
  const double n = std::round(s.window_s / s.sample_period_s);
  if (!(n >= 8 && n <= 1e6)) return "window_s must hold between 8 and 10⁶ samples";
  if (!std::isfinite(s.min_amplitude) || s.min_amplitude < 0) return "min_amplitude must be finite and not negative";
  if (!std::isfinite(s.band_min_hz) || !std::isfinite(s.band_max_hz) || !(s.band_min_hz < s.band_max_hz))
    return "band_min_hz must be less than band_max_hz, both finite";
  const double res = 1.0 / (n * s.sample_period_s);
  const double k_lo = std::ceil(s.band_min_hz / res - 1e-9);
  const double k_hi = std::floor(s.band_max_hz / res + 1e-9);
  if (k_lo < 2 || k_hi + 2 > std::floor(n / 2))
    return "the band must stay two DFT bins (" + std::to_string(2 * res) + " Hz) clear of 0 Hz and of Nyquist";
  if (k_hi - k_lo < 2) return "the band must hold at least three DFT bins: widen it or lengthen window_s";
  return std::nullopt;
}

FrequencyTracker::FrequencyTracker(const FrequencyTrackerSettings& settings) : settings_(settings) {
  throw_if(problem(settings));
  n_ = static_cast<int>(std::round(settings.window_s / settings.sample_period_s));
  const double res = resolution_hz();
  k_lo_ = static_cast<int>(std::ceil(settings.band_min_hz / res - 1e-9));
  k_hi_ = static_cast<int>(std::floor(settings.band_max_hz / res + 1e-9));
  k_first_ = k_lo_ - 2;
  const int kept = k_hi_ + 2 - k_first_ + 1;
  window_.assign(static_cast<std::size_t>(n_), 0.0);
  bins_.assign(static_cast<std::size_t>(kept), {0.0, 0.0});
  rotate_.resize(static_cast<std::size_t>(kept));
  for (int i = 0; i < kept; ++i) rotate_[static_cast<std::size_t>(i)] = std::polar(1.0, 2 * kPi * (k_first_ + i) / n_);
  twiddle_.resize(static_cast<std::size_t>(n_));
  for (int m = 0; m < n_; ++m) twiddle_[static_cast<std::size_t>(m)] = std::polar(1.0, -2 * kPi * m / n_);
  power_.assign(static_cast<std::size_t>(k_hi_ - k_lo_ + 3), 0.0);
}

void FrequencyTracker::reset() {
  std::fill(window_.begin(), window_.end(), 0.0);
  std::fill(bins_.begin(), bins_.end(), std::complex<double>(0.0, 0.0));
  filled_ = head_ = refresh_ = 0;
  estimate_ = FrequencyEstimate{};
}

const FrequencyEstimate& FrequencyTracker::process(double x) {
  if (!std::isfinite(x)) {
    reset();
    return estimate_;
  }
  const std::size_t head = static_cast<std::size_t>(head_);
  const double leaving = window_[head];
  window_[head] = x;
  head_ = head_ + 1 == n_ ? 0 : head_ + 1;
  if (filled_ < n_) ++filled_;

  const double change = x - leaving;
  for (std::size_t i = 0; i < bins_.size(); ++i) bins_[i] = (bins_[i] + change) * rotate_[i];

  // The exact DFT of one bin over the window, oldest sample first (the phase the recurrence keeps).
  const int k = k_first_ + refresh_;
  std::complex<double> exact(0.0, 0.0);
  int m_idx = 0;      // k·m mod N
  int w_idx = head_;  // the oldest sample
  for (int m = 0; m < n_; ++m) {
    exact += window_[static_cast<std::size_t>(w_idx)] * twiddle_[static_cast<std::size_t>(m_idx)];
    m_idx += k;
    if (m_idx >= n_) m_idx -= n_;
    if (++w_idx == n_) w_idx = 0;
  }
  bins_[static_cast<std::size_t>(refresh_)] = exact;
  refresh_ = refresh_ + 1 == static_cast<int>(bins_.size()) ? 0 : refresh_ + 1;

  update_estimate();
  return estimate_;
}

void FrequencyTracker::update_estimate() {
  estimate_ = FrequencyEstimate{};
  if (filled_ < n_) return;
  // power_[j] is the Hann-windowed bin k_lo_ − 1 + j; its raw neighbours sit at raw index j .. j + 2.
  for (std::size_t j = 0; j < power_.size(); ++j) {
    const std::complex<double> w = 0.5 * bins_[j + 1] - 0.25 * (bins_[j] + bins_[j + 2]);
    power_[j] = std::norm(w);
  }
  std::size_t best = 0;
  for (std::size_t j = 1; j + 1 < power_.size(); ++j) {
    const bool local_max = power_[j] >= power_[j - 1] && power_[j] > power_[j + 1];
    if (local_max && (best == 0 || power_[j] > power_[best])) best = j;
  }
  if (best == 0 || !(power_[best - 1] > 0) || !(power_[best + 1] > 0)) return;
  // A Hann main lobe is close to a Gaussian, whose log is a parabola: the vertex is the tone.
  const double la = std::log(power_[best - 1]);
  const double lb = std::log(power_[best]);
  const double lc = std::log(power_[best + 1]);
  const double curvature = la - 2 * lb + lc;
  const double delta = curvature < 0 ? 0.5 * (la - lc) / curvature : 0.0;
  const double peak_log_power = lb - 0.25 * (la - lc) * delta;
  const double k = static_cast<double>(k_lo_ - 1 + static_cast<int>(best)) + delta;
  const double f = k * resolution_hz();
  // A sine of amplitude A reads A·N/2 in its raw bin and A·N/4 after the Hann window.
  const double amplitude = 4.0 * std::exp(0.5 * peak_log_power) / n_;
  if (f < settings_.band_min_hz || f > settings_.band_max_hz || amplitude < settings_.min_amplitude) return;
  estimate_.frequency_hz = f;
  estimate_.amplitude = amplitude;
  estimate_.valid = true;
}

}  // namespace capek
