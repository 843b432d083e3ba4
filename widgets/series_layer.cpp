#include "series_layer.hpp"

#include <QChart>
#include <QPainter>

namespace capek::console {

SeriesLayer::SeriesLayer(QtCharts::QChart* chart) : QGraphicsItem(chart) {
  setZValue(100);
}

void SeriesLayer::setArea(const QRectF& area) {
  if (area == area_) return;
  prepareGeometryChange();
  area_ = area;
}

void SeriesLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  painter->save();
  painter->setClipRect(area_);
  painter->setRenderHint(QPainter::Antialiasing, false);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (!visible_[i] || lines_[i].size() < 2) continue;
    painter->setPen(pens_[i]);
    painter->drawPolyline(lines_[i]);
  }
  painter->restore();
}

}  // namespace capek::console
