#pragma once
#include <memory>
#include <string>
#include <vector>

#include "chart.hpp"
#include "experiments/plot_spec.hpp"
#include "record/csv_reader.hpp"

class QGuiApplication;

namespace capek::report {

// A QGuiApplication on the "offscreen" platform (unless QT_QPA_PLATFORM names one) when the process
// has none, so plots render without a display; null when one already exists. Keep it while drawing.
std::unique_ptr<QGuiApplication> ensure_gui_application();

// The spec's numbers from samples.csv: windows cut, origins subtracted, scaled, spectra computed
// (analysis/spectrum.hpp). False and *error ("column 'x' not in samples.csv") when it cannot.
bool resolve_plot(const PlotSpec& spec, const CsvTable& samples, Chart& chart, std::string* error);

// Every spec drawn from out_dir/samples.csv into out_dir/spec.file: the files written. The ones that
// could not be drawn are named in *error ("; "-separated). The ExperimentHooks::render_plots hook.
std::vector<std::string> render_plots(const std::string& out_dir, const std::vector<PlotSpec>& specs,
                                      std::string* error);

}  // namespace capek::report
