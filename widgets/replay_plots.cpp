#include "replay_plots.hpp"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLineItem>
#include <QLegendMarker>
#include <QLineSeries>
#include <QSplitter>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "language.hpp"
#include "plot_axis.hpp"
#include "plot_frame.hpp"
#include "plot_style.hpp"
#include "series_layer.hpp"

using namespace QtCharts;

namespace capek::console {

ReplayPlots::ReplayPlots(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  charts_area_ = splitter;
  layout->addWidget(splitter);
  for (int c = 0; c < 4; ++c) {
    Chart& ch = charts_[c];
    ch.first = kPlotGroups[c].first;
    ch.count = kPlotGroups[c].count;
    ch.chart = new QChart;
    style_plot_chart(ch.chart);
    ch.x = new QValueAxis;
    ch.y = new QValueAxis;
    ch.x->setLabelFormat(QStringLiteral("%.1f"));
    ch.y->setLabelFormat(QStringLiteral("%.3g"));
    ch.chart->addAxis(ch.x, Qt::AlignBottom);
    ch.chart->addAxis(ch.y, Qt::AlignLeft);
    ch.layer = new SeriesLayer(ch.chart);
    // Empty series on the axes; the layer draws the curves (series_layer.hpp says why).
    for (int k = 0; k < ch.count; ++k) {
      auto* s = new QLineSeries;
      s->setName(QString::fromUtf8(channel_name(ch.first + k)));
      s->setPen(curve_pen(c, k));
      ch.chart->addSeries(s);
      s->attachAxis(ch.x);
      s->attachAxis(ch.y);
    }
    for (const bool overlay : {false, true})
      for (int k = 0; k < ch.count; ++k) {
        QPen pen = curve_pen(c, k);
        if (overlay) pen.setColor(pen.color().lighter(170));
        ch.layer->pens().push_back(pen);
        ch.layer->lines().emplace_back();
        ch.layer->visible().push_back(true);
      }
    ch.cursor = new QGraphicsLineItem(ch.chart);
    QPen cursor_pen(QColor(20, 20, 20), 1, Qt::DashLine);
    cursor_pen.setCosmetic(true);
    ch.cursor->setPen(cursor_pen);
    ch.cursor->setZValue(101);
    ch.view = new QChartView(ch.chart);
    ch.view->setRenderHint(QPainter::Antialiasing, false);
    ch.view->setMinimumHeight(130);  // below it Qt Charts elides the time labels and axis title to "…"
    ch.frame = new PlotFrame(ch.view, splitter);
    QVector<PlotFrame::LegendEntry> legend;
    for (int k = 0; k < ch.count; ++k) legend.push_back({QString::fromUtf8(channel_name(ch.first + k)), curve_pen(c, k).color()});
    ch.frame->setLegend(legend);
    splitter->addWidget(ch.frame);
  }
  retranslate();
}

void ReplayPlots::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void ReplayPlots::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  redraw();
}

void ReplayPlots::retranslate() {
  const bool raw = rec_ && !rec_->controller_wrench;
  const QString titles[4] = {raw ? tr("Wrench at the flange (raw, no controller columns) [N, Nm]")
                                 : tr("Wrench at the flange (tool-compensated) [N, Nm]"),
                             tr("External joint torques τ_ext [Nm]"),
                             tr("Deflection x_d (light) and p − r (dark) [mm]"), tr("Joint positions [°]")};
  for (int c = 0; c < 4; ++c) {
    // Tick labels in the language's numbers ("0,5" in Czech), as the live plots' are.
    charts_[c].chart->setLocalizeNumbers(true);
    charts_[c].chart->setLocale(Language::locale());
    charts_[c].frame->setTitle(titles[c]);
    charts_[c].x->setTitleText(tr("time [s]"));
  }
}

void ReplayPlots::setRecording(std::shared_ptr<const LoadedRecording> r) {
  rec_ = std::move(r);
  retranslate();
  redraw();
}

void ReplayPlots::setOverlay(std::shared_ptr<const LoadedRecording> r, double offset_s) {
  overlay_ = std::move(r);
  overlay_offset_s_ = offset_s;
  redraw();
}

void ReplayPlots::setRange(double t0, double t1) {
  t0_ = t0;
  t1_ = std::max(t1, t0 + 1e-3);
  redraw();
}

void ReplayPlots::setCursor(double t) {
  cursor_ = t;
  for (Chart& ch : charts_) {
    const QRectF area = ch.chart->plotArea();
    const double x = area.left() + (t - t0_) / (t1_ - t0_) * area.width();
    ch.cursor->setLine(x, area.top(), x, area.bottom());
    ch.cursor->setVisible(t >= t0_ && t <= t1_);
  }
}

double ReplayPlots::valueAtCursor(int channel) const {
  if (!rec_ || !rec_->rec.has_rows()) return NAN;
  return rec_->value(channel, rec_->rec.row_at(cursor_));
}

const ReplayPlots::Chart* ReplayPlots::chart_of(int channel) const {
  for (const Chart& ch : charts_)
    if (channel >= ch.first && channel < ch.first + ch.count) return &ch;
  return nullptr;
}

QPolygonF ReplayPlots::drawnPoints(int channel, bool overlay) const {
  const Chart* ch = chart_of(channel);
  if (!ch) return {};
  const QPolygonF& line = ch->layer->lines()[static_cast<std::size_t>(channel - ch->first + (overlay ? ch->count : 0))];
  return ch->view->viewportTransform().map(ch->layer->mapToScene(line));
}

double ReplayPlots::cursorX(int channel) const {
  const Chart* ch = chart_of(channel);
  if (!ch) return NAN;
  return ch->view->viewportTransform().map(ch->cursor->mapToScene(ch->cursor->line().p1())).x();
}

void ReplayPlots::redraw() {
  for (Chart& ch : charts_) {
    // Columns as the live plots choose them: one per pixel column under the plot area.
    const QRectF plot = ch.chart->plotArea();
    const int columns = std::max(1, static_cast<int>(std::floor(plot.width())) + 1);
    double lo = INFINITY, hi = -INFINITY;
    struct Source {
      const LoadedRecording* r;
      double offset;
    };
    const Source sources[2] = {{rec_.get(), 0}, {overlay_.get(), overlay_offset_s_}};
    // Pass 1: the y range over both recordings; pass 2: the polylines at the nice range.
    for (int pass = 0; pass < 2; ++pass) {
      const QRectF area = ch.chart->plotArea();
      const double sx = area.width() / (t1_ - t0_), y0 = ch.y->min();
      const double sy = area.height() / std::max(1e-12, ch.y->max() - y0);
      for (int s = 0; s < 2; ++s) {
        for (int k = 0; k < ch.count; ++k) {
          QPolygonF& line = ch.layer->lines()[static_cast<std::size_t>(k + s * ch.count)];
          const LoadedRecording* r = sources[s].r;
          const ReplayChannel* c = r ? &r->channels[static_cast<std::size_t>(ch.first + k)] : nullptr;
          if (!c || c->y.empty()) {
            line.clear();
            continue;
          }
          const double off = sources[s].offset;
          // The store's floats in the file's units; the scale (°, mm) is applied after the reduction,
          // which a positive scale leaves the same.
          decimate_min_max(r->rec.t_s, c->y, t0_ - off, t1_ - off, columns, scratch_,
                           pass == 0 ? 0 : (ch.y->max() - ch.y->min()) / std::max(16.0, area.height()) / c->scale);
          if (pass == 0) {
            for (const PlotPoint& q : scratch_) {
              lo = std::min(lo, q.y * c->scale);
              hi = std::max(hi, q.y * c->scale);
            }
            continue;
          }
          line.resize(static_cast<int>(scratch_.size()));
          for (std::size_t i = 0; i < scratch_.size(); ++i)
            line[static_cast<int>(i)] = QPointF(area.left() + (scratch_[i].t + off - t0_) * sx,
                                                area.bottom() - (scratch_[i].y * c->scale - y0) * sy);
        }
      }
      if (pass == 0) {
        if (!std::isfinite(lo)) lo = -1, hi = 1;
        const double pad = std::max(1e-3, 0.08 * (hi - lo));
        ch.y->setRange(lo - pad, hi + pad);
        // As many value ticks as the plot's height has room for (one label per 30 px): Qt's five on
        // a short plot elide every label to "…".
        ch.y->setTickCount(std::clamp(static_cast<int>(area.height() / 30), 2, 5));
        ch.y->applyNiceNumbers();
        ch.x->setRange(t0_, t1_);
        // Round time ticks (0, 2, 4 … s), whatever the record's length.
        const AxisTicks t = nice_ticks(t0_, t1_, 7);
        ch.x->setTickType(QValueAxis::TicksDynamic);
        ch.x->setTickAnchor(0);
        ch.x->setTickInterval(t.step);
        ch.x->setLabelFormat(QStringLiteral("%.") + QString::number(t.decimals) + QStringLiteral("f"));
      }
    }
    ch.layer->setArea(ch.chart->plotArea());
    ch.layer->update();
  }
  setCursor(cursor_);
}

}  // namespace capek::console
