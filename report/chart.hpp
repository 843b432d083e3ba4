#pragma once
#include <QColor>
#include <QImage>
#include <QRect>
#include <string>
#include <vector>

#include "experiments/plot_spec.hpp"

namespace capek::report {

// A chart with its numbers resolved, in the axes' units.
struct ChartSeries {
  std::string label;
  std::vector<double> x, y;  // same length; NaN breaks the line
  bool markers = false;
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  std::vector<PlotReference> references;
  int width = 1200, height = 700;
};

// Series i's colour (a fixed palette, distinguishable in print), for the legend and for tests.
QColor series_color(int i);

// Draws the chart: title, axes with ticks and labels, the series (min/max decimated per pixel
// column when longer than twice the plot's width), dashed reference lines and a legend right of the
// plot. Needs a QGuiApplication (fonts). `plot_area`, when given, receives the data rectangle.
QImage render_chart(const Chart& chart, QRect* plot_area = nullptr);

// render_chart, saved as PNG; false and *error on failure.
bool save_chart_png(const Chart& chart, const std::string& path, std::string* error);

}  // namespace capek::report
