#pragma once
#include <QPen>

#include "sample_history.hpp"

namespace QtCharts {
class QChart;
}

namespace capek::console {

// The four plots as the live console draws them and a replay draws them again, so a replay reads
// like the console did: which channels each plot shows, their names, their pens, the charts' look.
struct PlotGroup {
  int first;  // Channel
  int count;
};
inline constexpr PlotGroup kPlotGroups[4] = {{kFx, 6}, {kTau1, 7}, {kXdX, 6}, {kQ1, 7}};

// A channel's name: a symbol (fx, τ1, q1), the same in every language.
const char* channel_name(int channel);
// The pen of curve k of plot `plot`: width 1, solid, cosmetic (Qt's fast line path; a wider or
// dashed pen goes through the general stroker and costs several times more per point); in the
// deflection plot x_d lighter than the measured p − r, the same hue per axis.
QPen curve_pen(int plot, int k);
// Thin margins, square corners (the title and legend are the frame's: plot_frame.hpp).
void style_plot_chart(QtCharts::QChart* chart);

}  // namespace capek::console
