#pragma once
#include <QPolygonF>
#include <QWidget>
#include <array>
#include <memory>
#include <vector>

#include "plot/decimation.hpp"
#include "replay_data.hpp"

namespace QtCharts {
class QChart;
class QChartView;
class QValueAxis;
}  // namespace QtCharts
class QGraphicsLineItem;

namespace capek::console {

class PlotFrame;
class SeriesLayer;

// The live console's four plots over a recording: the same channels (sample_history's Channel),
// units and colours, the same min/max reduction per pixel column (core/plot/decimation), on the
// recording's own time axis [t0, t1] with the replay's cursor as a vertical line. A second
// recording is drawn over the first, lighter, shifted by an offset (its time + offset is the
// first's time).
class ReplayPlots : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayPlots(QWidget* parent = nullptr);

  void setRecording(std::shared_ptr<const LoadedRecording> r);
  void setOverlay(std::shared_ptr<const LoadedRecording> r, double offset_s);
  bool hasOverlay() const { return overlay_ != nullptr; }
  double overlayOffset() const { return overlay_offset_s_; }
  void setRange(double t0, double t1);
  double rangeStart() const { return t0_; }
  double rangeEnd() const { return t1_; }
  void setCursor(double t);
  double cursor() const { return cursor_; }
  // The first recording's value of `channel` at the cursor, in the plots' units.
  double valueAtCursor(int channel) const;
  // The curve as drawn, in the chart view's viewport pixels (as PlotPanel::drawnPoints).
  QPolygonF drawnPoints(int channel, bool overlay = false) const;
  // The cursor line's x in the viewport of the chart showing `channel`.
  double cursorX(int channel) const;
  QWidget* chartArea() const { return charts_area_; }
  void redraw();

 protected:
  void resizeEvent(QResizeEvent* e) override;
  void changeEvent(QEvent* e) override;

 private:
  struct Chart {
    QtCharts::QChart* chart = nullptr;
    QtCharts::QChartView* view = nullptr;
    PlotFrame* frame = nullptr;  // the view with its title and legend
    QtCharts::QValueAxis *x = nullptr, *y = nullptr;
    SeriesLayer* layer = nullptr;  // first the recording's curves, then the overlay's
    QGraphicsLineItem* cursor = nullptr;
    int first = 0, count = 0;
  };
  void retranslate();
  const Chart* chart_of(int channel) const;

  QWidget* charts_area_;
  std::array<Chart, 4> charts_;
  std::shared_ptr<const LoadedRecording> rec_, overlay_;
  double overlay_offset_s_ = 0;
  double t0_ = 0, t1_ = 1, cursor_ = 0;
  std::vector<PlotPoint> scratch_;
};

}  // namespace capek::console
