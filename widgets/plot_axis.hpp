#pragma once
#include <QString>
#include <vector>

namespace QtCharts {
class QCategoryAxis;
}

namespace capek::console {

// Round tick values for a plot's value axis: a step of 1, 2 or 5 × 10^k, the range widened to
// whole steps, and each tick computed as an integer multiple of the step (so zero is 0, never
// 5.55e-17). Qt Charts' own ticks (min + i·span/n, printf-formatted) show rounding noise and
// exponents near zero, and ignore the decimal comma.
struct AxisTicks {
  double lo = 0, hi = 1, step = 1;
  int decimals = 0;            // enough for the step: 0.05 → 2
  std::vector<double> values;  // lo, lo + step, …, hi
};
AxisTicks nice_ticks(double lo, double hi, int target_ticks = 6);

// Sets `axis` to the ticks' range with one label per tick, in the current language's numbers
// (Texts::number: "0,05" in Czech).
void apply_ticks(QtCharts::QCategoryAxis* axis, const AxisTicks& t);

}  // namespace capek::console
