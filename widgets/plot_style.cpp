#include "plot_style.hpp"

#include <QChart>
#include <QGraphicsLayout>

namespace capek::console {
namespace {

const QColor kColors[7] = {QColor(214, 39, 40),   QColor(44, 160, 44), QColor(31, 119, 180), QColor(255, 127, 14),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(23, 190, 207)};

const char* const kNames[kChannelCount] = {"fx",    "fy", "fz", "mx", "my",    "mz",    "τ1",    "τ2",    "τ3",
                                           "τ4",    "τ5", "τ6", "τ7", "x_d,x", "x_d,y", "x_d,z", "p−r x", "p−r y",
                                           "p−r z", "q1", "q2", "q3", "q4",    "q5",    "q6",    "q7",    "fx raw"};

}  // namespace

const char* channel_name(int channel) {
  return kNames[channel];
}

QPen curve_pen(int plot, int k) {
  QPen pen(kColors[k % 7], 1);
  pen.setCosmetic(true);
  if (plot == 2) pen.setColor(k < 3 ? kColors[k].lighter(160) : kColors[k - 3]);
  return pen;
}

void style_plot_chart(QtCharts::QChart* chart) {
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setBackgroundRoundness(0);
}

}  // namespace capek::console
