#include "plot_axis.hpp"

#include <QCategoryAxis>
#include <algorithm>
#include <cmath>

#include "texts.hpp"

namespace capek::console {

AxisTicks nice_ticks(double lo, double hi, int target_ticks) {
  AxisTicks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -1, hi = 1;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
  const double raw = (hi - lo) / std::max(1, target_ticks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  t.step = nice * magnitude;
  const long first = static_cast<long>(std::floor(lo / t.step + 1e-9));
  const long last = static_cast<long>(std::ceil(hi / t.step - 1e-9));
  t.lo = static_cast<double>(first) * t.step;
  t.hi = static_cast<double>(last) * t.step;
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  for (long k = first; k <= last; ++k) t.values.push_back(static_cast<double>(k) * t.step);
  return t;
}

void apply_ticks(QtCharts::QCategoryAxis* axis, const AxisTicks& t) {
  for (const QString& label : axis->categoriesLabels()) axis->remove(label);
  axis->setLabelsPosition(QtCharts::QCategoryAxis::AxisLabelsPositionOnValue);
  axis->setStartValue(t.lo);
  axis->setRange(t.lo, t.hi);
  for (double v : t.values) {
    // k·step rounded to the step's decimals; zero as "0", never "-0.00" or "5.55e-17".
    const bool zero = std::abs(v) < 0.5 * t.step;
    axis->append(zero ? QStringLiteral("0") : Texts::number(v, t.decimals), v);
  }
}

}  // namespace capek::console
