#pragma once
#include <QColor>
#include <QString>
#include <QVector>
#include <QWidget>

class QLabel;
namespace QtCharts {
class QChartView;
}

namespace capek::console {

// One plot with its title and legend above it as wrapping labels. Qt Charts draws its own title
// and legend on one line and elides them ("x_…", "Síly a momenty na přírubě (kompe…") when the
// plot is narrow, as beside the docks on a 1280 px screen; labels wrap instead, and the layout
// test sees them like any other text.
class PlotFrame : public QWidget {
 public:
  struct LegendEntry {
    QString name;
    QColor color;
  };
  // Takes `view` into the frame; clears the chart's own title and hides its legend.
  PlotFrame(QtCharts::QChartView* view, QWidget* parent);
  void setTitle(const QString& title);
  void setLegend(const QVector<LegendEntry>& entries);
  QString title() const;
  QtCharts::QChartView* view() const { return view_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void keep_minimum_height();
  QLabel* title_;
  QLabel* legend_;
  QtCharts::QChartView* view_;
};

}  // namespace capek::console
