#include "plot/decimation.hpp"

#include <algorithm>

namespace capek {

std::size_t decimate_min_max(std::span<const double> t, std::span<const float> y, double t0, double t1, int columns,
                             std::vector<PlotPoint>& out, double y_resolution) {
  out.clear();
  const std::size_t n = std::min(t.size(), y.size());
  if (n == 0 || !(t1 > t0) || columns < 1) return 0;
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.begin() + n, t0) - t.begin());
  const std::size_t last = static_cast<std::size_t>(std::upper_bound(t.begin(), t.begin() + n, t1) - t.begin());
  if (first >= last) return 0;
  // One formula decides every sample's column, so a sample on a boundary cannot start a
  // second group in the same column.
  const double scale = columns / (t1 - t0);
  auto column_of = [&](std::size_t k) { return std::min(columns - 1, static_cast<int>((t[k] - t0) * scale)); };
  std::size_t i = first;
  while (i < last) {
    const int column = column_of(i);
    std::size_t lo = i, hi = i, j = i + 1;
    for (; j < last && column_of(j) == column; ++j) {
      if (y[j] < y[lo]) lo = j;
      if (y[j] > y[hi]) hi = j;
    }
    if (j - i <= 2) {
      for (std::size_t k = i; k < j; ++k) out.push_back({t[k], y[k]});
    } else if (lo == hi) {
      out.push_back({t[lo], y[lo]});
    } else if (static_cast<double>(y[hi]) - y[lo] <= y_resolution) {
      out.push_back({t[i], 0.5 * (static_cast<double>(y[lo]) + y[hi])});
    } else {
      const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
      out.push_back({t[a], y[a]});
      out.push_back({t[b], y[b]});
    }
    i = j;
  }
  return out.size();
}

}  // namespace capek
