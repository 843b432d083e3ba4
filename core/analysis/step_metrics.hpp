#pragma once
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace capek {

struct StepMetricsOptions {
  std::optional<double> initial_value;   // y0; unset (or not finite): mean of the samples before t0
  std::optional<double> final_value;     // target; unset (or not finite): the measured final value
  double final_window_fraction = 0.1;    // tail of [t0, t_end] averaged for the final value, checked for `settled`
  double settling_band_fraction = 0.02;  // band half-width as a fraction of |final − initial| …
  double settling_band_min = 0.0;        // … but at least this (absolute, the signal's unit): noise or quantisation
};

// Classical step-response figures. Times are durations after t0 [s]; fractions are of the change
// final − initial, taken in the direction of the step, so a negative step reads like a positive one.
struct StepMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool valid = false;  // false: too few usable samples, unordered times, or no change; figures are NaN
  int samples = 0;     // finite (t, y) pairs used; pairs with a NaN are dropped
  double initial_value = kNaN;
  double final_value = kNaN;           // reference for everything below: the target if given, else measured
  double measured_final_value = kNaN;  // mean over the final window
  double amplitude = kNaN;             // final_value − initial_value, signed
  double time_constant_63 = kNaN;      // first reaching 1 − 1/e ≈ 63.2 % of the change
  double rise_time_10_90 = kNaN;       // from first reaching 10 % to first reaching 90 %
  double peak_value = kNaN;            // furthest excursion in the step's direction
  double peak_time = kNaN;
  double overshoot = kNaN;      // (peak − final) as a fraction of |change|, clamped at 0
  double settling_band = kNaN;  // the half-width used
  double settling_time = kNaN;  // entry into the band after the last exit; NaN unless settled
  bool settled = false;         // inside the band over the whole final window
  // From the residual y − final's crossings of zero, counted with the settling band as hysteresis;
  // the first counted one leads into the overshoot peak, so peak and undershoot beyond the band give
  // a half period. NaN if fewer than two crossings.
  double oscillation_frequency_hz = kNaN;
};

// t must be increasing; samples need not be uniform. Linear interpolation between samples for every
// threshold crossing. Never throws.
StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double t0,
                         const StepMetricsOptions& options = {});

// The order of a linear model fitted to a step response (u: commanded, y: measured), among
// discrete models of ARX structure y[k] = Σᵢ aᵢ y[k−i] + Σᵢ bᵢ u[k−i] + c, i = 1…n.
//
// Fit: each order minimises the simulation error — the model run from u alone — not the one-step
// equation error of plain least squares, which measurement noise biases (the more, the faster the
// sampling) and which a too-high order always wins by predicting the noise. Least squares (Eigen
// QR) supplies the starting poles, with Steiglitz–McBride refinement and a Hankel-SVD (Kung)
// estimate beside it; Levenberg–Marquardt finishes. The record is first decimated on a grid through
// the step so the 10–90 % rise spans ~8 samples, keeping at least 400: at 1 kHz a 0.66 s lag has
// its pole 0.0015 from 1, where polynomial coefficients are ill-conditioned.
//
// Criterion: σ̂ₙ = √(SSEₙ / (N − pₙ)), pₙ = 3n + 1 (a, b, c and n initial outputs), relative to the
// standard deviation of y; the order is the smallest with σ̂ₙ ≤ 1.05 · min σ̂ + 1e-6 (the floor
// keeps noise-free data from choosing on rounding). With fewer than ~400 samples the spread of
// σ̂ from fitting the noise nears 5 % and an order too many can slip through.
//
// t must increase; samples are taken as uniform. Only the longest run of finite samples is used.
// max_order is capped at 12. Order 0: nothing to fit (too short, or u or y constant).
struct ModelOrderFit {
  int order = 0;
  std::vector<double> relative_rms;  // [n − 1]: σ̂ₙ of the order-n model; infinite if it failed
  int decimation = 1;                // every how many samples were used
  int n_rows = 0;                    // N, the residuals each order was judged on
};
ModelOrderFit fit_model_order(std::span<const double> t, std::span<const double> u, std::span<const double> y,
                              int max_order);
int fitted_model_order(std::span<const double> t, std::span<const double> u, std::span<const double> y, int max_order);

}  // namespace capek
