#include "analysis/step_metrics.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <utility>

namespace capek {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMinSamplesAfterStep = 4;

double value_or_nan(const std::optional<double>& v) {
  return v.has_value() && std::isfinite(*v) ? *v : kNaN;
}

double average(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  double sum = 0;
  for (std::size_t i = begin; i < end; ++i) sum += v[i];
  return sum / static_cast<double>(end - begin);
}

// Time at which a linear ramp from (t0, v0) to (t1, v1) reaches level.
double interpolate_time(double t0, double v0, double t1, double v1, double level) {
  if (v1 == v0) return t1;
  return t0 + (level - v0) / (v1 - v0) * (t1 - t0);
}

struct Record {
  std::vector<double> t, y;
};

// Drops pairs with a NaN or infinity; a hole leaves a longer gap, which interpolation spans.
Record finite_pairs(std::span<const double> t, std::span<const double> y) {
  Record r;
  const std::size_t n = std::min(t.size(), y.size());
  r.t.reserve(n);
  r.y.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) continue;
    r.t.push_back(t[i]);
    r.y.push_back(y[i]);
  }
  return r;
}

}  // namespace

StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double t0,
                         const StepMetricsOptions& options) {
  StepMetrics m;
  if (t.size() != y.size() || !std::isfinite(t0)) return m;
  const Record r = finite_pairs(t, y);
  const std::size_t n = r.t.size();
  m.samples = static_cast<int>(n);
  for (std::size_t i = 1; i < n; ++i) {
    if (!(r.t[i] > r.t[i - 1])) return m;
  }
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), t0) - r.t.begin());
  if (n - first < kMinSamplesAfterStep) return m;

  // Final window: the tail of [t0, t_end], never empty.
  const double t_end = r.t.back();
  const double fraction =
      std::clamp(std::isfinite(options.final_window_fraction) ? options.final_window_fraction : 0.1, 0.0, 1.0);
  const double window_start = t_end - fraction * (t_end - t0);
  std::size_t window = static_cast<std::size_t>(
      std::lower_bound(r.t.begin() + static_cast<std::ptrdiff_t>(first), r.t.end(), window_start) - r.t.begin());
  window = std::min(window, n - 1);
  m.measured_final_value = average(r.y, window, n);

  m.initial_value = value_or_nan(options.initial_value);
  if (std::isnan(m.initial_value)) m.initial_value = first > 0 ? average(r.y, 0, first) : r.y[first];
  m.final_value = value_or_nan(options.final_value);
  if (std::isnan(m.final_value)) m.final_value = m.measured_final_value;
  m.amplitude = m.final_value - m.initial_value;
  if (!(std::abs(m.amplitude) > 0)) return m;  // no step: every fraction below would divide by zero
  m.valid = true;

  const double change = m.amplitude;
  const auto progress = [&](std::size_t i) { return (r.y[i] - m.initial_value) / change; };
  // First time the response covers `level` of the change. The sample before t0 takes part in the
  // interpolation, so a step between samples is timed from where the ramp crosses t0.
  const auto first_reaching = [&](double level) {
    for (std::size_t i = first; i < n; ++i) {
      if (progress(i) < level) continue;
      if (i == 0) return 0.0;
      const double tc = interpolate_time(r.t[i - 1], progress(i - 1), r.t[i], progress(i), level);
      return std::max(tc, t0) - t0;
    }
    return kNaN;
  };
  m.time_constant_63 = first_reaching(1.0 - std::exp(-1.0));
  m.rise_time_10_90 = first_reaching(0.9) - first_reaching(0.1);

  std::size_t peak = first;
  for (std::size_t i = first; i < n; ++i) {
    if (progress(i) > progress(peak)) peak = i;
  }
  m.peak_value = r.y[peak];
  m.peak_time = r.t[peak] - t0;
  m.overshoot = std::max(0.0, progress(peak) - 1.0);

  const double band_min = std::isfinite(options.settling_band_min) ? options.settling_band_min : 0.0;
  const double band_fraction = std::isfinite(options.settling_band_fraction) ? options.settling_band_fraction : 0.02;
  m.settling_band = std::max(std::abs(band_fraction * change), band_min);
  const auto deviation = [&](std::size_t i) { return r.y[i] - m.final_value; };
  std::size_t last_outside = n;  // n: never outside
  for (std::size_t i = n; i-- > first;) {
    if (std::abs(deviation(i)) > m.settling_band) {
      last_outside = i;
      break;
    }
  }
  m.settled = last_outside == n || last_outside < window;
  if (last_outside == n) {
    m.settling_time = 0;
  } else if (m.settled) {
    const std::size_t i = last_outside;
    const double edge = std::copysign(m.settling_band, deviation(i));
    m.settling_time = interpolate_time(r.t[i], deviation(i), r.t[i + 1], deviation(i + 1), edge) - t0;
  }

  // Zero crossings of the residual with hysteresis: one counts only once the residual is beyond the
  // band on the other side, so noise around the final value cannot count; its time is the last
  // sign change before that.
  const double h = m.settling_band;
  int side = 0;
  double last_zero = kNaN, first_crossing = kNaN, last_crossing = kNaN;
  int crossings = 0;
  for (std::size_t i = first; i < n; ++i) {
    const double d = deviation(i);
    if (i > first) {
      const double d_prev = deviation(i - 1);
      if ((d_prev < 0 && d >= 0) || (d_prev > 0 && d <= 0)) {
        last_zero = interpolate_time(r.t[i - 1], d_prev, r.t[i], d, 0.0);
      }
    }
    const int now = d > h ? 1 : (d < -h ? -1 : 0);
    if (now == 0 || now == side) continue;
    if (side != 0 && std::isfinite(last_zero)) {
      if (crossings == 0) first_crossing = last_zero;
      last_crossing = last_zero;
      ++crossings;
    }
    side = now;
  }
  if (crossings >= 2 && last_crossing > first_crossing) {
    m.oscillation_frequency_hz = static_cast<double>(crossings - 1) / (2.0 * (last_crossing - first_crossing));
  }
  return m;
}

namespace {

// Rows are samples, and the simulation's recursion runs along them.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Index of the largest input change: the step.
std::size_t largest_change(const std::vector<double>& u) {
  std::size_t step = 0;
  double largest = 0;
  for (std::size_t i = 1; i < u.size(); ++i) {
    if (std::abs(u[i] - u[i - 1]) > largest) largest = std::abs(u[i] - u[i - 1]), step = i;
  }
  return step;
}

// Output-error fits of ARX structures. Parameters of an order-n model: a₁…aₙ, b₁…bₙ, c, then the n
// simulated outputs that seed the run (so a record that starts moving is no worse off than one at rest).
class OutputErrorFitter {
 public:
  struct Model {
    Eigen::VectorXd theta;
    double cost = kInf;  // sum of squared simulation errors
  };

  OutputErrorFitter(std::vector<double> u, std::vector<double> y, int max_order)
      : u_(std::move(u)), y_(std::move(y)), start_(static_cast<std::size_t>(max_order)) {
    hankel_basis_ = hankel_singular_vectors(largest_change(u_) + start_, max_order);
  }

  std::size_t rows() const { return y_.size() - start_; }

  // The best order-n model found. The simulation error is not convex in the poles, so the search
  // starts from three guesses and keeps the best: least squares refined by Steiglitz–McBride; a
  // Hankel (Kung) fit of the response after the step; and `lower`, the order n − 1 optimum with a
  // pole at zero added, which can only do better than `lower` and so keeps the errors from rising
  // with the order. Given the poles, the rest enters the simulated output linearly and is solved for.
  Model fit(int order, const Model* lower) const {
    std::vector<Eigen::VectorXd> guesses{steiglitz_mcbride(order), hankel_poles(order)};
    if (lower && std::isfinite(lower->cost)) {
      Eigen::VectorXd a = Eigen::VectorXd::Zero(order);
      a.head(order - 1) = lower->theta.head(order - 1);
      guesses.push_back(a);
    }
    Model best;
    for (const Eigen::VectorXd& a : guesses) {
      Model model = complete(a, order);
      if (!std::isfinite(model.cost)) continue;
      levenberg_marquardt(model, order);
      if (model.cost < best.cost) best = std::move(model);
    }
    return best;
  }

 private:
  static constexpr int kSmIterations = 20;
  static constexpr int kLmIterations = 200;
  static constexpr Eigen::Index kMaxHankelRows = 80;
  static constexpr double kDivergence = 1e3;  // the data are scaled to unit spread: beyond this it is unstable

  Eigen::Index parameters(int order) const { return 3 * order + 1; }

  // Rows k ≥ max_order of the regression output[k] ~ output[k−1…k−n], input[k−1…k−n], 1.
  Eigen::MatrixXd regressors(const std::vector<double>& output, const std::vector<double>& input, int order) const {
    Eigen::MatrixXd phi(static_cast<Eigen::Index>(rows()), 2 * order + 1);
    for (Eigen::Index r = 0; r < phi.rows(); ++r) {
      const std::size_t k = start_ + static_cast<std::size_t>(r);
      for (int i = 1; i <= order; ++i) {
        phi(r, i - 1) = output[k - static_cast<std::size_t>(i)];
        phi(r, order + i - 1) = input[k - static_cast<std::size_t>(i)];
      }
      phi(r, 2 * order) = 1.0;
    }
    return phi;
  }

  Eigen::VectorXd targets(const std::vector<double>& output) const {
    return Eigen::Map<const Eigen::VectorXd>(output.data() + start_, static_cast<Eigen::Index>(rows()));
  }

  // Poles of the least-squares ARX fit, then Steiglitz–McBride: least squares again on u and y
  // filtered by 1/Â, which turns the equation error Â·y − B̂·u (its noise amplified by Â) into
  // nearly the simulation error. The iteration need not converge, so the best iterate is kept.
  Eigen::VectorXd steiglitz_mcbride(int order) const {
    Eigen::VectorXd a = regressors(y_, u_, order).colPivHouseholderQr().solve(targets(y_)).head(order);
    Eigen::VectorXd best = a;
    double best_cost = complete(a, order).cost;
    std::vector<double> uf(u_.size()), yf(y_.size());
    for (int iteration = 0; iteration < kSmIterations; ++iteration) {
      // Relative to the first sample, so the filters start from the rest a step response starts from.
      for (std::size_t k = 0; k < y_.size(); ++k) {
        double fu = u_[k] - u_.front(), fy = y_[k] - y_.front();
        for (int i = 1; i <= order && static_cast<std::size_t>(i) <= k; ++i) {
          fu += a[i - 1] * uf[k - static_cast<std::size_t>(i)];
          fy += a[i - 1] * yf[k - static_cast<std::size_t>(i)];
        }
        if (!(std::abs(fy) < kFilterDivergence && std::abs(fu) < kFilterDivergence)) return best;  // Â unstable
        uf[k] = fu;
        yf[k] = fy;
      }
      a = regressors(yf, uf, order).colPivHouseholderQr().solve(targets(yf)).head(order);
      const double cost = complete(a, order).cost;
      if (cost < best_cost) best = a, best_cost = cost;
    }
    return best;
  }
  static constexpr double kFilterDivergence = 1e12;

  // Kung's method: after the step the input is constant, so the increments of y are a sum of n
  // modes λᵏ; the n dominant singular vectors of their Hankel matrix are shift-invariant, and the
  // shift's eigenvalues are the poles. An SVD, so noise lands in the discarded singular values
  // instead of biasing the poles.
  Eigen::VectorXd hankel_poles(int order) const {
    if (hankel_basis_.cols() < order) return Eigen::VectorXd::Constant(order, kNaN);
    const Eigen::MatrixXd u = hankel_basis_.leftCols(order);
    const Eigen::Index m = u.rows();
    const Eigen::MatrixXd shift = u.topRows(m - 1).colPivHouseholderQr().solve(u.bottomRows(m - 1));
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(shift, false).eigenvalues();
    // Π (1 − λ q⁻¹) = 1 − Σ aᵢ q⁻ⁱ; noise can push a pole outside the unit circle, so pull it in.
    Eigen::VectorXcd polynomial = Eigen::VectorXcd::Zero(order + 1);
    polynomial[0] = 1.0;
    for (Eigen::Index j = 0; j < poles.size(); ++j) {
      std::complex<double> pole = poles[j];
      if (std::abs(pole) > kMaxPoleRadius) pole *= kMaxPoleRadius / std::abs(pole);
      for (Eigen::Index i = j + 1; i > 0; --i) polynomial[i] -= pole * polynomial[i - 1];
    }
    return -polynomial.tail(order).real();
  }
  static constexpr double kMaxPoleRadius = 0.999;

  // Left singular vectors, the max_order dominant ones, of the Hankel matrix of y's increments from
  // `first` on (shared by every order: the SVD is the costly part).
  Eigen::MatrixXd hankel_singular_vectors(std::size_t first, int max_order) const {
    if (first + 1 >= y_.size()) return {};
    const Eigen::Index length = static_cast<Eigen::Index>(y_.size() - first - 1);
    const Eigen::Index m = std::min(length / 2, kMaxHankelRows);
    if (m <= max_order + 1) return {};
    Eigen::MatrixXd hankel(m, length - m + 1);
    for (Eigen::Index i = 0; i < hankel.rows(); ++i) {
      for (Eigen::Index j = 0; j < hankel.cols(); ++j) {
        const std::size_t k = first + static_cast<std::size_t>(i + j);
        hankel(i, j) = y_[k + 1] - y_[k];
      }
    }
    return Eigen::BDCSVD<Eigen::MatrixXd>(hankel, Eigen::ComputeThinU).matrixU().leftCols(max_order);
  }

  // With the poles fixed, the simulated output is linear in b, c and the seeds: the Jacobian at zero
  // holds their unit responses, and least squares solves for them exactly.
  Model complete(const Eigen::VectorXd& a, int order) const {
    Model model{Eigen::VectorXd::Zero(parameters(order))};
    if (!a.allFinite()) return model;
    model.theta.head(order) = a;
    RowMatrix jacobian;
    simulate(model.theta, order, nullptr, &jacobian);
    const auto linear = jacobian.bottomRows(static_cast<Eigen::Index>(rows())).rightCols(2 * order + 1);
    if (!linear.allFinite() || linear.cwiseAbs().maxCoeff() > kDivergence * static_cast<double>(y_.size())) {
      return model;  // unstable poles
    }
    model.theta.tail(2 * order + 1) = linear.colPivHouseholderQr().solve(targets(y_));
    model.cost = simulate(model.theta, order, nullptr, nullptr);
    return model;
  }

  // Runs the model from u alone and returns the sum of squared errors (infinite if it diverges);
  // with `jacobian`, also ∂ŷ/∂θ for every sample, by differentiating the recursion itself.
  double simulate(const Eigen::VectorXd& theta, int order, std::vector<double>* out, RowMatrix* jacobian) const {
    if (!theta.allFinite()) return kInf;
    const std::size_t n = static_cast<std::size_t>(order);
    const std::size_t first = start_ - n;
    std::vector<double> local;
    std::vector<double>& yh = out ? *out : local;
    yh.assign(y_.size(), 0.0);
    const Eigen::Index p = parameters(order);
    if (jacobian) jacobian->setZero(static_cast<Eigen::Index>(y_.size()), p);
    for (std::size_t j = 0; j < n; ++j) {
      yh[first + j] = theta[2 * order + 1 + static_cast<Eigen::Index>(j)];
      if (jacobian) (*jacobian)(static_cast<Eigen::Index>(first + j), 2 * order + 1 + static_cast<Eigen::Index>(j)) = 1;
    }
    double cost = 0;
    for (std::size_t k = start_; k < y_.size(); ++k) {
      double v = theta[2 * order];
      for (int i = 1; i <= order; ++i) {
        const std::size_t ki = k - static_cast<std::size_t>(i);
        v += theta[i - 1] * yh[ki] + theta[order + i - 1] * u_[ki];
      }
      if (!(std::abs(v) < kDivergence)) return kInf;
      yh[k] = v;
      cost += (y_[k] - v) * (y_[k] - v);
      if (!jacobian) continue;
      auto row = jacobian->row(static_cast<Eigen::Index>(k));
      for (int i = 1; i <= order; ++i) {
        const std::size_t ki = k - static_cast<std::size_t>(i);
        row[i - 1] += yh[ki];
        row[order + i - 1] += u_[ki];
        row += theta[i - 1] * jacobian->row(static_cast<Eigen::Index>(ki));
      }
      row[2 * order] += 1.0;
    }
    return cost;
  }

  // Minimises the simulation error itself: the criterion the order is judged by.
  void levenberg_marquardt(Model& model, int order) const {
    const Eigen::VectorXd y = targets(y_);
    RowMatrix jacobian;
    std::vector<double> simulated;
    double lambda = 1e-3;
    bool fresh = false;
    for (int iteration = 0; iteration < kLmIterations; ++iteration) {
      if (!fresh) {
        simulate(model.theta, order, &simulated, &jacobian);
        fresh = true;
      }
      const auto j = jacobian.bottomRows(static_cast<Eigen::Index>(rows()));
      const Eigen::VectorXd residual =
          y - Eigen::Map<const Eigen::VectorXd>(simulated.data() + start_, static_cast<Eigen::Index>(rows()));
      // The step from a QR of the stacked system [J; √λ·D] rather than the normal equations, whose
      // squared condition number loses the near-collinear directions. D: the column norms
      // (Marquardt's scaling), floored so a direction the data do not excite still gets damped.
      const Eigen::Index p = j.cols();
      const Eigen::VectorXd norms = j.colwise().norm();
      const Eigen::VectorXd scale = norms.array() + 1e-9 * (1.0 + norms.maxCoeff());
      Eigen::MatrixXd stacked(j.rows() + p, p);
      stacked.topRows(j.rows()) = j;
      stacked.bottomRows(p) = (std::sqrt(lambda) * scale).asDiagonal();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(j.rows() + p);
      rhs.head(j.rows()) = residual;
      const Eigen::VectorXd candidate = model.theta + stacked.colPivHouseholderQr().solve(rhs);
      const double candidate_cost = simulate(candidate, order, nullptr, nullptr);
      if (candidate_cost < model.cost) {
        const bool converged = model.cost - candidate_cost <= 1e-7 * model.cost;  // far below the 5 % that matters
        model.theta = candidate;
        model.cost = candidate_cost;
        fresh = false;
        lambda = std::max(lambda / 3, 1e-12);
        if (converged) break;
      } else {
        lambda *= 4;
        if (lambda > 1e10) break;
      }
    }
  }

  std::vector<double> u_, y_;
  std::size_t start_;
  Eigen::MatrixXd hankel_basis_;
};

constexpr double kOrderTolerance = 0.05;
constexpr double kOrderFloor = 1e-6;
constexpr int kMaxOrder = 12;
constexpr std::size_t kSamplesPerRise = 8;
// Fewer rows than this and the spread of the residuals between orders, from fitting the noise, nears
// the 5 % tolerance.
constexpr std::size_t kKeptSamples = 400;

// Every `factor`-th sample, the grid through the step. Sampled fast, a lag's poles crowd towards 1
// (0.9985 for 0.66 s at 1 kHz), where polynomial coefficients are ill-conditioned and measurement
// noise dominates the regression; spreading the step's 10–90 % rise over ~8 samples keeps every mode
// resolved, but at least `keep` samples are kept. Picking samples rather than averaging them keeps the
// model exact: with the step on the grid, the input is still held constant between the samples kept.
std::pair<std::size_t, std::size_t> decimation(const std::vector<double>& u, const std::vector<double>& y,
                                               std::size_t keep) {
  const std::size_t n = y.size();
  const std::size_t step = largest_change(u);
  if (step == 0) return {1, 0};
  const double before = average(y, 0, step);
  const double after = average(y, n - std::max<std::size_t>(1, (n - step) / 10), n);
  const double change = after - before;
  std::size_t at10 = 0, at90 = 0;
  for (std::size_t i = step; i < n && at90 == 0; ++i) {
    const double progress = (y[i] - before) / change;
    if (at10 == 0 && progress >= 0.1) at10 = i;
    if (progress >= 0.9) at90 = i;
  }
  if (at10 == 0 || at90 <= at10) return {1, 0};
  const std::size_t factor =
      std::clamp<std::size_t>((at90 - at10) / kSamplesPerRise, 1, std::max<std::size_t>(1, n / keep));
  return {factor, step % factor};
}

}  // namespace

ModelOrderFit fit_model_order(std::span<const double> t, std::span<const double> u, std::span<const double> y,
                              int max_order) {
  ModelOrderFit fit;
  if (max_order < 1 || t.size() != u.size() || t.size() != y.size()) return fit;
  max_order = std::min(max_order, kMaxOrder);
  fit.relative_rms.assign(static_cast<std::size_t>(max_order), kInf);

  // The longest run of finite samples: a dropped sample would break the regression's time shifts.
  std::size_t run_begin = 0, run_length = 0;
  const auto usable = [&](std::size_t i) { return std::isfinite(t[i]) && std::isfinite(u[i]) && std::isfinite(y[i]); };
  for (std::size_t i = 0; i < t.size();) {
    if (!usable(i)) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < t.size() && usable(j) && t[j] > t[j - 1]) ++j;
    if (j - i > run_length) run_begin = i, run_length = j - i;
    i = j;
  }
  // Enough rows to overdetermine the largest model several times over.
  const std::size_t min_samples =
      static_cast<std::size_t>(max_order) + 5 * (3 * static_cast<std::size_t>(max_order) + 1);
  if (run_length < min_samples) return fit;
  const auto run = [&](std::span<const double> x) {
    return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(run_begin),
                               x.begin() + static_cast<std::ptrdiff_t>(run_begin + run_length));
  };
  const std::vector<double> u_run = run(u), y_run = run(y);
  const auto [factor, phase] = decimation(u_run, y_run, std::max(kKeptSamples, min_samples));

  // Scaled to zero mean and unit spread: the residuals then read relative to y's spread.
  const auto decimated = [&, factor = factor, phase = phase](const std::vector<double>& x, double& spread) {
    std::vector<double> v;
    for (std::size_t i = phase; i < x.size(); i += factor) v.push_back(x[i]);
    const double m = average(v, 0, v.size());
    double s = 0;
    for (const double e : v) s += (e - m) * (e - m);
    spread = std::sqrt(s / static_cast<double>(v.size()));
    for (double& e : v) e = spread > 0 ? (e - m) / spread : 0.0;
    return v;
  };
  double u_spread = 0, y_spread = 0;
  std::vector<double> us = decimated(u_run, u_spread), ys = decimated(y_run, y_spread);
  if (!(u_spread > 0) || !(y_spread > 0) || ys.size() < min_samples) return fit;  // nothing excited, nothing to fit

  const OutputErrorFitter fitter(std::move(us), std::move(ys), max_order);
  const double rows = static_cast<double>(fitter.rows());
  fit.decimation = static_cast<int>(factor);
  fit.n_rows = static_cast<int>(fitter.rows());
  double best = kInf;
  OutputErrorFitter::Model lower;
  for (int order = 1; order <= max_order; ++order) {
    lower = fitter.fit(order, order > 1 ? &lower : nullptr);
    // Per degree of freedom, so extra parameters do not win by fitting the noise.
    const double dof = rows - static_cast<double>(3 * order + 1);
    const double e = std::sqrt(lower.cost / dof);
    fit.relative_rms[static_cast<std::size_t>(order - 1)] = e;
    best = std::min(best, e);
  }
  if (!std::isfinite(best)) return fit;
  for (int order = 1; order <= max_order; ++order) {
    if (fit.relative_rms[static_cast<std::size_t>(order - 1)] <= (1.0 + kOrderTolerance) * best + kOrderFloor) {
      fit.order = order;
      break;
    }
  }
  return fit;
}

int fitted_model_order(std::span<const double> t, std::span<const double> u, std::span<const double> y, int max_order) {
  return fit_model_order(t, u, y, max_order).order;
}

}  // namespace capek
