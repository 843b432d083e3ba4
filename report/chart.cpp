#include "chart.hpp"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <span>

#include "plot/decimation.hpp"

namespace capek::report {
namespace {

constexpr int kMarginLeft = 96, kMarginTop = 56, kMarginBottom = 72, kLegendGap = 24, kLegendMax = 340;

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// 1, 2 or 5 × 10^k, about `target` ticks over the range.
double nice_step(double span, int target) {
  const double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw))), f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

QString tick_text(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;  // no "-0" or "1e-17"
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return QString::number(v, 'f', std::min(decimals, 9));
}

QColor reference_color(int i) {
  static const QColor c[] = {QColor(40, 40, 40), QColor(150, 0, 0), QColor(0, 90, 0), QColor(90, 0, 140)};
  return c[i % 4];
}

}  // namespace

QColor series_color(int i) {
  // Tableau 10: distinguishable, also for the common colour-vision deficiencies.
  static const QColor c[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
                             QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
                             QColor(188, 189, 34),  QColor(23, 190, 207)};
  return c[i % 10];
}

QImage render_chart(const Chart& chart, QRect* plot_area) {
  QImage image(chart.width, chart.height, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font("DejaVu Sans");
  font.setPixelSize(15);
  QFont title_font = font;
  title_font.setPixelSize(20);
  title_font.setBold(true);
  p.setFont(font);
  const QFontMetrics fm(font);

  // The legend's width from its longest entry, so no label is cut.
  int legend_w = 0;
  for (const auto& s : chart.series)
    legend_w = std::max(legend_w, fm.horizontalAdvance(QString::fromStdString(s.label)));
  for (const auto& r : chart.references)
    legend_w = std::max(legend_w, fm.horizontalAdvance(QString::fromStdString(r.label)));
  legend_w = std::min(kLegendMax, legend_w + 44);
  const QRect area(kMarginLeft, kMarginTop, chart.width - kMarginLeft - kLegendGap - legend_w - 16,
                   chart.height - kMarginTop - kMarginBottom);
  if (plot_area) *plot_area = area;

  Range xr, yr;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) xr.add(s.x[i]), yr.add(s.y[i]);
  const bool empty = !xr.valid();
  for (const auto& r : chart.references) (r.vertical ? xr : yr).add(r.value);
  if (!xr.valid()) xr = {0, 1};
  if (!yr.valid()) yr = {0, 1};
  if (xr.hi - xr.lo <= 0) xr = {xr.lo - 0.5, xr.hi + 0.5};
  if (yr.hi - yr.lo <= 0)
    yr = {yr.lo - std::max(0.5, std::abs(yr.lo) * 0.1), yr.hi + std::max(0.5, std::abs(yr.hi) * 0.1)};
  // Markers at the ends would be cut in half by the frame: room for them.
  if (std::any_of(chart.series.begin(), chart.series.end(), [](const ChartSeries& s) { return s.markers; })) {
    const double xpad = 0.03 * (xr.hi - xr.lo);
    xr = {xr.lo - xpad, xr.hi + xpad};
  }
  const double pad = 0.06 * (yr.hi - yr.lo);
  yr = {yr.lo - pad, yr.hi + pad};
  auto px = [&](double x) { return area.left() + (x - xr.lo) / (xr.hi - xr.lo) * area.width(); };
  auto py = [&](double y) { return area.bottom() - (y - yr.lo) / (yr.hi - yr.lo) * area.height(); };

  // Grid, ticks and their labels.
  const double xs = nice_step(xr.hi - xr.lo, 10), ys = nice_step(yr.hi - yr.lo, 8);
  p.setPen(QPen(QColor(225, 225, 225), 1));
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs)
    p.drawLine(QPointF(px(v), area.top()), QPointF(px(v), area.bottom()));
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys)
    p.drawLine(QPointF(area.left(), py(v)), QPointF(area.right(), py(v)));
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(area);
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
    p.drawLine(QPointF(px(v), area.bottom()), QPointF(px(v), area.bottom() + 5));
    p.drawText(QRectF(px(v) - 60, area.bottom() + 7, 120, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
               tick_text(v, xs));
  }
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    p.drawLine(QPointF(area.left() - 5, py(v)), QPointF(area.left(), py(v)));
    p.drawText(QRectF(0, py(v) - fm.height() / 2.0, area.left() - 8, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               tick_text(v, ys));
  }
  p.drawText(QRect(area.left(), chart.height - fm.height() - 14, area.width(), fm.height() + 4), Qt::AlignHCenter,
             QString::fromStdString(chart.x_label));
  p.save();
  p.translate(18, area.center().y());
  p.rotate(-90);
  p.drawText(QRect(-area.height() / 2, 0, area.height(), fm.height() + 4), Qt::AlignHCenter,
             QString::fromStdString(chart.y_label));
  p.restore();
  p.setFont(title_font);
  p.drawText(QRect(0, 10, chart.width, 34), Qt::AlignHCenter | Qt::AlignVCenter, QString::fromStdString(chart.title));
  p.setFont(font);
  if (empty) p.drawText(area, Qt::AlignCenter, "no data recorded");

  // The series: each finite run decimated to min/max per pixel column, so a one-sample spike stays.
  p.setClipRect(area.adjusted(1, 1, -1, -1));
  std::vector<PlotPoint> reduced;
  std::vector<double> rx;
  std::vector<float> ry;
  const double y_pixel = (yr.hi - yr.lo) / area.height();
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const ChartSeries& s = chart.series[k];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    p.setPen(QPen(series_color(static_cast<int>(k)), 2.0));
    const bool monotone = std::is_sorted(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(n));
    std::size_t i = 0;
    while (i < n) {
      while (i < n && !(std::isfinite(s.x[i]) && std::isfinite(s.y[i]))) ++i;
      rx.clear();
      ry.clear();
      for (; i < n && std::isfinite(s.x[i]) && std::isfinite(s.y[i]); ++i)
        rx.push_back(s.x[i]), ry.push_back(static_cast<float>(s.y[i]));
      if (rx.empty()) continue;
      QPolygonF line;
      if (monotone && !s.markers) {  // a marker series draws each of its (few) points
        decimate_min_max(std::span<const double>(rx), std::span<const float>(ry), xr.lo, xr.hi, area.width(), reduced,
                         y_pixel);
        for (const auto& q : reduced) line << QPointF(px(q.t), py(q.y));
      } else {
        for (std::size_t j = 0; j < rx.size(); ++j) line << QPointF(px(rx[j]), py(ry[j]));
      }
      if (line.size() == 1 && !s.markers) p.drawPoint(line.front());
      p.drawPolyline(line);
      if (s.markers) {
        p.setBrush(series_color(static_cast<int>(k)));
        for (const auto& q : line) p.drawEllipse(q, 4, 4);
        p.setBrush(Qt::NoBrush);
      }
    }
  }
  for (std::size_t k = 0; k < chart.references.size(); ++k) {
    const auto& r = chart.references[k];
    p.setPen(QPen(reference_color(static_cast<int>(k)), 1.4, Qt::DashLine));
    if (r.vertical)
      p.drawLine(QPointF(px(r.value), area.top()), QPointF(px(r.value), area.bottom()));
    else
      p.drawLine(QPointF(area.left(), py(r.value)), QPointF(area.right(), py(r.value)));
  }
  p.setClipping(false);

  // The legend, right of the plot: nothing of the data is hidden behind it.
  const int lx = area.right() + kLegendGap, row = fm.height() + 8;
  int ly = area.top() + 4;
  auto entry = [&](const QPen& pen, const std::string& label, bool marker) {
    p.setPen(pen);
    p.drawLine(QPointF(lx, ly + row / 2.0), QPointF(lx + 28, ly + row / 2.0));
    if (marker) {
      p.setBrush(pen.color());
      p.drawEllipse(QPointF(lx + 14, ly + row / 2.0), 4, 4);
      p.setBrush(Qt::NoBrush);
    }
    p.setPen(Qt::black);
    p.drawText(QRect(lx + 36, ly, legend_w - 36, row), Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(QString::fromStdString(label), Qt::ElideRight, legend_w - 36));
    ly += row;
  };
  for (std::size_t k = 0; k < chart.series.size(); ++k)
    entry(QPen(series_color(static_cast<int>(k)), 2.5), chart.series[k].label, chart.series[k].markers);
  for (std::size_t k = 0; k < chart.references.size(); ++k)
    entry(QPen(reference_color(static_cast<int>(k)), 1.6, Qt::DashLine), chart.references[k].label, false);
  p.end();
  return image;
}

bool save_chart_png(const Chart& chart, const std::string& path, std::string* error) {
  if (render_chart(chart).save(QString::fromStdString(path), "PNG")) return true;
  if (error) *error = path + ": cannot write the PNG";
  return false;
}

}  // namespace capek::report
