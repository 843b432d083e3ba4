#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace capek {

struct PlotPoint {
  double t = 0, y = 0;
};

// Reduces the samples with t0 ≤ t ≤ t1 to at most two points per pixel column — the column's
// minimum and maximum, in time order — so a one-sample spike survives however long the window
// (a plain stride would drop it). A column of one or two samples keeps them as they are, so
// sparse data passes through untouched; the bound holds however the samples crowd (the first
// second of a 30 s window is 100 samples in a thirtieth of its columns). A column of more samples
// whose values span no more than `y_resolution` (one pixel's worth of y) is drawn as one point at
// the middle of its span instead: on screen the two would coincide, and every point costs the
// chart a stroke. `t` is non-decreasing; `t` and `y` have the same length. Replaces
// `out`'s contents; returns how many points it wrote. Plain C++, no Qt: the console's live plots
// (widgets/plot_panel.cpp) and the experiments' report plots (report/chart.cpp) both draw through it.
std::size_t decimate_min_max(std::span<const double> t, std::span<const float> y, double t0, double t1, int columns,
                             std::vector<PlotPoint>& out, double y_resolution = 0);

}  // namespace capek
