#pragma once
#include <limits>
#include <string>
#include <vector>

// What an experiment's report plots, declared by the procedure (Procedure::plots) and drawn by
// whoever can draw: the report/ library renders these to PNG. Plain data, no Qt, so the core
// decides what a figure shows and the renderer only how it looks.
namespace capek {

// One line of a plot. Either columns of samples.csv (y against x, over a window of t_s) or, when
// `y_column` is empty, the points given in xs/ys (a metric per level, from evaluate()).
struct PlotSeries {
  std::string label;     // the legend's text
  std::string y_column;  // "q1_rad"
  std::string y_minus;   // optional: minus this column ("rx_m" for a deflection px_m − rx_m)
  std::string x_column = "t_s";
  double t0 = -std::numeric_limits<double>::infinity();  // the window [t0, t1), in t_s
  double t1 = std::numeric_limits<double>::infinity();
  double x_origin = 0, y_origin = 0;  // subtracted before scaling: time since the step, change from the start
  double x_scale = 1, y_scale = 1;    // into the axis's unit: rad → mrad is 1000
  std::vector<double> xs, ys;         // the inline points
  bool markers = false;               // draw each point (a handful of levels), not only the line
};

// A reference line: the thesis's value, a target, the measured frequency.
struct PlotReference {
  std::string label;
  double value = 0;       // in the axis's unit
  bool vertical = false;  // at x = value (a frequency in a spectrum), else at y = value
};

struct PlotSpec {
  enum class Kind {
    Lines,    // the series as they are
    Spectrum  // each series' y over its window → amplitude spectrum (analysis/spectrum.hpp), x in Hz
  };
  std::string file;  // "joint_step_P1.png", in the output directory
  std::string title;
  std::string x_label, y_label;  // with units: "t − t_step [s]", "Δq₁ [mrad]"
  Kind kind = Kind::Lines;
  double f_max_hz = 0;  // Spectrum: the highest frequency shown (0: Nyquist)
  std::vector<PlotSeries> series;
  std::vector<PlotReference> references;
};

// A samples.csv series over [t0, t1) of t_s, scaled.
inline PlotSeries column_series(std::string label, std::string y_column, double t0, double t1, double y_scale = 1) {
  PlotSeries s;
  s.label = std::move(label);
  s.y_column = std::move(y_column);
  s.t0 = t0;
  s.t1 = t1;
  s.y_scale = y_scale;
  return s;
}

}  // namespace capek
