#include "report_plots.hpp"

#include <QCoreApplication>
#include <QGuiApplication>
#include <algorithm>
#include <cmath>

#include "analysis/spectrum.hpp"

namespace capek::report {

std::unique_ptr<QGuiApplication> ensure_gui_application() {
  if (QCoreApplication::instance()) return nullptr;
  // No display is needed to draw into a QImage; a platform the user chose is kept.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "capek";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QGuiApplication>(argc, argv);
}

bool resolve_plot(const PlotSpec& spec, const CsvTable& samples, Chart& chart, std::string* error) {
  chart.title = spec.title;
  chart.x_label = spec.x_label;
  chart.y_label = spec.y_label;
  chart.references = spec.references;
  chart.series.clear();
  auto column = [&](const std::string& name) -> const std::vector<double>* {
    const auto* c = samples.column(name);
    if (!c && error) *error = spec.file + ": column '" + name + "' not in samples.csv";
    return c;
  };
  for (const PlotSeries& s : spec.series) {
    ChartSeries out;
    out.label = s.label;
    out.markers = s.markers;
    if (s.y_column.empty()) {
      out.x = s.xs;
      out.y = s.ys;
      chart.series.push_back(std::move(out));
      continue;
    }
    const auto* t = column("t_s");
    const auto* x = column(s.x_column);
    const auto* y = column(s.y_column);
    const auto* minus = s.y_minus.empty() ? nullptr : column(s.y_minus);
    if (!t || !x || !y || (!s.y_minus.empty() && !minus)) return false;
    std::vector<double> tw;
    for (std::size_t i = 0; i < samples.rows(); ++i) {
      if ((*t)[i] < s.t0 - 1e-9 || (*t)[i] >= s.t1 - 1e-9) continue;  // [t0, t1), as ExperimentContext::column
      tw.push_back((*t)[i]);
      out.x.push_back(((*x)[i] - s.x_origin) * s.x_scale);
      out.y.push_back(((*y)[i] - (minus ? (*minus)[i] : 0.0) - s.y_origin) * s.y_scale);
    }
    if (spec.kind == PlotSpec::Kind::Spectrum) {
      // The record's own rate: the recorder writes every cycle.
      const double rate = tw.size() >= 2 ? (tw.size() - 1) / (tw.back() - tw.front()) : 0;
      const Spectrum sp = amplitude_spectrum(out.y, rate);
      out.x.clear();
      out.y.clear();
      for (std::size_t k = 1; k < sp.amplitude.size(); ++k) {  // bin 0 is the removed mean
        if (spec.f_max_hz > 0 && sp.frequency_hz[k] > spec.f_max_hz) break;
        out.x.push_back(sp.frequency_hz[k]);
        out.y.push_back(sp.amplitude[k]);
      }
    }
    chart.series.push_back(std::move(out));
  }
  return true;
}

std::vector<std::string> render_plots(const std::string& out_dir, const std::vector<PlotSpec>& specs,
                                      std::string* error) {
  std::vector<std::string> written, problems;
  if (specs.empty()) return written;
  CsvReadOptions options;
  options.only_columns = {"t_s"};
  for (const auto& spec : specs)
    for (const auto& s : spec.series)
      for (const auto* c : {&s.y_column, &s.y_minus, &s.x_column})
        if (!c->empty() &&
            std::find(options.only_columns.begin(), options.only_columns.end(), *c) == options.only_columns.end())
          options.only_columns.push_back(*c);
  const CsvTable samples = read_csv_file(out_dir + "/samples.csv", options);
  if (!samples.ok()) {
    if (error) *error = samples.error;
    return written;
  }
  const auto app = ensure_gui_application();
  for (const auto& spec : specs) {
    Chart chart;
    std::string why;
    if (!resolve_plot(spec, samples, chart, &why) || !save_chart_png(chart, out_dir + "/" + spec.file, &why)) {
      problems.push_back(why);
      continue;
    }
    written.push_back(spec.file);
  }
  if (error) {
    error->clear();
    for (const auto& p : problems) *error += (error->empty() ? "" : "; ") + p;
  }
  return written;
}

}  // namespace capek::report
