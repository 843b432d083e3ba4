#pragma once
#include <QGraphicsItem>
#include <QPen>
#include <QPolygonF>
#include <vector>

namespace QtCharts {
class QChart;
}

namespace capek::console {

// The plots' curves without QLineSeries' geometry: a QLineSeries recomputes a stroked outline
// of the whole curve (its hover shape) on every replace(), which cost most of the CPU of a
// 25 Hz redraw. This item sits over the chart's plot area and draws each curve as one
// polyline with a 1 px cosmetic pen, Qt's fast line path; the chart keeps the axes, the grid,
// the legend and the title. The polylines arrive in scene coordinates, built by the redraw, so
// paint() only draws.
class SeriesLayer : public QGraphicsItem {
 public:
  explicit SeriesLayer(QtCharts::QChart* chart);
  QRectF boundingRect() const override { return area_; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  void setArea(const QRectF& area);
  std::vector<QPolygonF>& lines() { return lines_; }  // one per curve, filled by the owner
  std::vector<QPen>& pens() { return pens_; }
  std::vector<bool>& visible() { return visible_; }

 private:
  QRectF area_;
  std::vector<QPolygonF> lines_;
  std::vector<QPen> pens_;
  std::vector<bool> visible_;
};

}  // namespace capek::console
