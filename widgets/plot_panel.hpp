#pragma once
#include <QPolygonF>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <QWidget>
#include <array>
#include <vector>

#include "plot/decimation.hpp"

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QCategoryAxis;
class QValueAxis;
}  // namespace QtCharts

class QComboBox;
class QLabel;
class QPushButton;
class QScrollBar;
class QToolButton;

namespace capek::console {

class ControllerFacade;
class PlotFrame;
class SeriesLayer;

// Live plots: wrench, τ_ext, deflection against the reference, joint positions. The data comes
// at the loop's rate into the facade's history; this panel redraws on its own timer (25–40 Hz),
// each visible channel reduced to min/max per pixel column, so the cost of a redraw depends on
// the plot's width, not on the window's length.
class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  PlotPanel(ControllerFacade* facade, int redraw_hz, bool opengl_series, QWidget* parent = nullptr);

  void setWindowSeconds(int seconds);  // 10, 30 or 60
  int windowSeconds() const { return window_s_; }
  void setPaused(bool paused);
  bool paused() const { return paused_; }
  void setChannelVisible(int channel, bool visible);
  bool channelVisible(int channel) const;
  void setChartVisible(int chart, bool visible);  // 0 wrench, 1 τ_ext, 2 deflection, 3 joints
  int visibleChannels() const;
  std::uint64_t redraws() const { return redraws_; }
  double shownEnd() const { return shown_end_; }  // the right edge of the last redraw, history time
  int pointsShown(int channel) const;             // for tests and the benchmark
  // The curve of `channel` as it is drawn: the vertices of its polyline in the chart view's
  // viewport pixels. Empty for a hidden channel, and with OpenGL series (Qt Charts draws those).
  QPolygonF drawnPoints(int channel) const;
  QWidget* chartArea() const { return charts_area_; }
  QStringList valueAxisLabels(int chart) const;  // the y axis's tick labels, for tests
  QStringList timeAxisLabels(int chart) const;   // the time axis's, as Qt lays them out from its range

 Q_SIGNALS:
  void windowSecondsChanged(int seconds);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Chart {
    QtCharts::QChart* chart = nullptr;
    QtCharts::QChartView* view = nullptr;
    PlotFrame* frame = nullptr;  // the view with its title and legend
    QtCharts::QValueAxis* x = nullptr;
    QtCharts::QCategoryAxis* y = nullptr;  // labels at round ticks (plot_axis.hpp)
    QToolButton* channels = nullptr;
    SeriesLayer* layer = nullptr;  // the curves, unless OpenGL series are used
    int first = 0, count = 0;
    int ticks = 0;  // the y ticks aimed at for the plot's height (fewer on a short plot, else elided)
  };
  void retranslate();
  void redraw();
  void rebuild_channel_menus();

  ControllerFacade* facade_;
  QTimer timer_;
  QWidget* charts_area_;
  std::array<Chart, 4> charts_;
  std::vector<QtCharts::QLineSeries*> series_;  // by Channel
  std::vector<bool> visible_;
  std::vector<int> shown_points_;
  QComboBox* window_;
  QPushButton* pause_;
  QLabel* paused_mark_;
  QScrollBar* scroll_;
  QLabel* window_label_;
  QLabel* scroll_label_;
  bool opengl_ = false;
  int window_s_ = 30;
  bool paused_ = false;
  double paused_end_ = 0, shown_end_ = 0;
  std::uint64_t redraws_ = 0;
  std::vector<PlotPoint> scratch_;
  QVector<QPointF> points_;
};

}  // namespace capek::console
