#include "plot_panel.hpp"

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QLineSeries>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "language.hpp"
#include "controller_facade.hpp"
#include "plot_axis.hpp"
#include "plot_frame.hpp"
#include "plot_style.hpp"
#include "sample_history.hpp"
#include "series_layer.hpp"

using namespace QtCharts;

namespace capek::console {
namespace {
// The height at which a chart still shows its tick labels and axis title whole (its title and
// legend are above it, in its frame).
constexpr int kMinimumChartHeight = 160;
}  // namespace

PlotPanel::PlotPanel(ControllerFacade* facade, int redraw_hz, bool opengl_series, QWidget* parent)
    : QWidget(parent), facade_(facade), opengl_(opengl_series) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* controls = new QHBoxLayout;
  window_label_ = new QLabel(this);
  window_ = new QComboBox(this);
  window_->setObjectName(QStringLiteral("plotWindow"));
  for (int s : {10, 30, 60}) window_->addItem(QStringLiteral("%1 s").arg(s), s);
  window_->setCurrentIndex(1);
  pause_ = new QPushButton(this);
  pause_->setCheckable(true);
  scroll_label_ = new QLabel(this);
  scroll_ = new QScrollBar(Qt::Horizontal, this);
  scroll_->setEnabled(false);
  controls->addWidget(window_label_);
  controls->addWidget(window_);
  controls->addWidget(pause_);
  controls->addWidget(scroll_label_);
  controls->addWidget(scroll_, 1);
  layout->addLayout(controls);
  // The channel menus in a row of their own: one row of everything would make the plots, and so
  // the window, wider than a 1280 px screen leaves them beside the docks.
  auto* channel_row = new QHBoxLayout;
  layout->addLayout(channel_row);
  // Paused plots are marked as such, above the plots: a frozen curve is not mistaken for a still arm.
  paused_mark_ = new QLabel(this);
  paused_mark_->setObjectName(QStringLiteral("plotsPaused"));
  paused_mark_->setStyleSheet(QStringLiteral("QLabel{background:#ffd666;color:#3a2a00;font-weight:bold;padding:2px 6px}"));
  paused_mark_->setWordWrap(true);
  paused_mark_->hide();
  layout->addWidget(paused_mark_);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  charts_area_ = splitter;
  // Each plot keeps the height its title, legend and axis labels need; on a short screen (1280×800)
  // the plots scroll instead of being squeezed until Qt Charts draws their labels as "…".
  auto* charts_scroll = new QScrollArea(this);
  charts_scroll->setObjectName(QStringLiteral("plotsScroll"));
  charts_scroll->setWidgetResizable(true);
  charts_scroll->setFrameShape(QFrame::NoFrame);
  charts_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  charts_scroll->setWidget(splitter);
  layout->addWidget(charts_scroll, 1);
  series_.resize(kChannelCount, nullptr);
  visible_.assign(kChannelCount, true);
  shown_points_.assign(kChannelCount, 0);
  for (int c = 0; c < 4; ++c) {
    Chart& ch = charts_[c];
    ch.first = kPlotGroups[c].first;
    ch.count = kPlotGroups[c].count;
    ch.chart = new QChart;
    style_plot_chart(ch.chart);
    ch.x = new QValueAxis;
    ch.y = new QCategoryAxis;
    ch.x->setLabelFormat(QStringLiteral("%.0f"));  // whole seconds, the same in every language
    // The window's range before the first sample (a robot not yet sending): Qt's default 0…1 in
    // whole seconds would read "0 0 1 1 1". redraw() refines the tick count to the width.
    ch.x->setRange(-window_s_, 0);
    ch.x->setTickCount(4);
    apply_ticks(ch.y, nice_ticks(-1, 1));
    ch.chart->addAxis(ch.x, Qt::AlignBottom);
    ch.chart->addAxis(ch.y, Qt::AlignLeft);
    for (int k = 0; k < ch.count; ++k) {
      auto* s = new QLineSeries;
      s->setName(QString::fromUtf8(channel_name(ch.first + k)));
      const QPen pen = curve_pen(c, k);
      s->setPen(pen);
      s->setUseOpenGL(opengl_series);
      if (!opengl_series) {
        if (!ch.layer) ch.layer = new SeriesLayer(ch.chart);
        ch.layer->pens().push_back(pen);
        ch.layer->lines().emplace_back();
        ch.layer->visible().push_back(true);
      }
      ch.chart->addSeries(s);
      s->attachAxis(ch.x);
      s->attachAxis(ch.y);
      series_[ch.first + k] = s;
    }
    ch.view = new QChartView(ch.chart);
    ch.view->setRenderHint(QPainter::Antialiasing, false);
    ch.channels = new QToolButton(this);
    ch.channels->setPopupMode(QToolButton::InstantPopup);
    ch.channels->setMenu(new QMenu(ch.channels));
    channel_row->addWidget(ch.channels);
    ch.view->setMinimumHeight(kMinimumChartHeight);
    ch.frame = new PlotFrame(ch.view, splitter);
    splitter->addWidget(ch.frame);
  }
  connect(window_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) {
    window_s_ = window_->currentData().toInt();
    Q_EMIT windowSecondsChanged(window_s_);
    for (Chart& ch : charts_) ch.x->setRange(-window_s_, 0);  // before the first sample too (redraw waits for one)
    redraw();
  });
  connect(pause_, &QPushButton::toggled, this, &PlotPanel::setPaused);
  connect(scroll_, &QScrollBar::valueChanged, this, [this] { redraw(); });
  timer_.setInterval(1000 / std::clamp(redraw_hz, 1, 60));
  connect(&timer_, &QTimer::timeout, this, &PlotPanel::redraw);
  timer_.start();
  retranslate();
}

void PlotPanel::setWindowSeconds(int seconds) {
  const int i = window_->findData(seconds);
  if (i >= 0) window_->setCurrentIndex(i);
}

void PlotPanel::setPaused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
  const SampleHistory& h = facade_->history();
  paused_end_ = h.last_time();
  // Scroll back over what the history holds, in 0.1 s steps; the right end is "now".
  const int back = static_cast<int>(std::max(0.0, (h.last_time() - h.first_time() - window_s_) * 10));
  scroll_->setRange(0, back);
  scroll_->setValue(back);
  scroll_->setEnabled(paused);
  retranslate();
}

void PlotPanel::setChannelVisible(int channel, bool visible) {
  visible_[channel] = visible;
  series_[channel]->setVisible(visible);
  for (Chart& ch : charts_)
    if (ch.layer && channel >= ch.first && channel < ch.first + ch.count) {
      ch.layer->visible()[channel - ch.first] = visible;
      ch.layer->update();
    }
  if (!visible) {
    series_[channel]->clear();
    shown_points_[channel] = 0;
  }
  rebuild_channel_menus();
}

bool PlotPanel::channelVisible(int channel) const {
  return visible_[channel];
}

void PlotPanel::setChartVisible(int chart, bool visible) {
  charts_[chart].frame->setVisible(visible);
  charts_[chart].channels->setVisible(visible);
}

int PlotPanel::visibleChannels() const {
  int n = 0;
  for (const Chart& ch : charts_)
    if (!ch.frame->isHidden())
      for (int k = 0; k < ch.count; ++k) n += visible_[ch.first + k] ? 1 : 0;
  return n;
}
int PlotPanel::pointsShown(int channel) const {
  return shown_points_[channel];
}

QPolygonF PlotPanel::drawnPoints(int channel) const {
  for (const Chart& ch : charts_) {
    if (!ch.layer || channel < ch.first || channel >= ch.first + ch.count) continue;
    if (!visible_[channel]) return {};
    // The layer's polylines are in scene coordinates; the view shows the scene through its transform.
    return ch.view->viewportTransform().map(ch.layer->mapToScene(ch.layer->lines()[channel - ch.first]));
  }
  return {};
}

QStringList PlotPanel::valueAxisLabels(int chart) const {
  return charts_[chart].y->categoriesLabels();
}

QStringList PlotPanel::timeAxisLabels(int chart) const {
  const QtCharts::QValueAxis* x = charts_[chart].x;
  QStringList labels;
  const int n = x->tickCount();
  for (int i = 0; i < n; ++i)
    labels << QString::asprintf("%.0f", x->min() + i * (x->max() - x->min()) / std::max(1, n - 1));
  return labels;
}

void PlotPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void PlotPanel::retranslate() {
  window_label_->setText(tr("Window"));
  pause_->setText(paused_ ? tr("Resume") : tr("Pause"));
  paused_mark_->setText(tr("PAUSED — the plots stand still at t = %1 s while the robot runs on; Resume follows it live")
                            .arg(Language::locale().toString(paused_end_, 'f', 1)));
  paused_mark_->setVisible(paused_);
  scroll_label_->setText(tr("Scroll back"));
  window_->setToolTip(tr("How many seconds the plots show"));
  pause_->setToolTip(tr("Freezes the plots (control and recording go on); then scroll back"));
  scroll_->setToolTip(tr("Back in time while paused, in 0.1 s steps"));
  const QString titles[4] = {tr("Wrench at the flange (tool-compensated) [N, Nm]"),
                             tr("External joint torques τ_ext [Nm]"),
                             tr("Deflection x_d (light) and p − r (dark) [mm]"), tr("Joint positions [°]")};
  const QString menus[4] = {tr("Wrench"), tr("τ_ext"), tr("Deflection"), tr("Joints")};
  for (int c = 0; c < 4; ++c) {
    charts_[c].frame->setTitle(titles[c]);
    charts_[c].x->setTitleText(tr("time [s]"));
    // The labels again in the new language's numbers (decimal comma); the ticks at the next redraw.
    apply_ticks(charts_[c].y, nice_ticks(charts_[c].y->min(), charts_[c].y->max(), std::max(3, charts_[c].ticks)));
    charts_[c].channels->setText(menus[c] + QStringLiteral(" ▾"));
    charts_[c].channels->setToolTip(tr("The curves this plot shows"));
  }
  rebuild_channel_menus();
}

void PlotPanel::rebuild_channel_menus() {
  for (int c = 0; c < 4; ++c) {
    Chart& ch = charts_[c];
    QVector<PlotFrame::LegendEntry> legend;
    for (int k = 0; k < ch.count; ++k)
      if (visible_[ch.first + k]) legend.push_back({series_[ch.first + k]->name(), curve_pen(c, k).color()});
    ch.frame->setLegend(legend);
    QMenu* m = ch.channels->menu();
    m->clear();
    for (int k = 0; k < ch.count; ++k) {
      const int channel = ch.first + k;
      QAction* a = m->addAction(series_[channel]->name());
      a->setCheckable(true);
      a->setChecked(visible_[channel]);
      connect(a, &QAction::toggled, this, [this, channel](bool on) { setChannelVisible(channel, on); });
    }
  }
}

void PlotPanel::redraw() {
  const SampleHistory& h = facade_->history();
  if (h.size() == 0 || !isVisible()) return;
  double t_end = h.last_time();
  if (paused_) t_end = paused_end_ - (scroll_->maximum() - scroll_->value()) * 0.1;
  const double t0 = t_end - window_s_;
  shown_end_ = t_end;
  for (Chart& ch : charts_) {
    if (ch.frame->isHidden()) continue;
    // The decimation's columns are the screen's pixel columns under the plot area (its edges
    // fall inside pixels): column c is x in [x_first + c, x_first + c + 1), so each column's
    // minimum and maximum land in one pixel column, not astride two. The first and the last
    // column reach past the window by less than a pixel; the layer clips what is outside.
    const QRectF plot = ch.chart->plotArea();
    const double x_first = std::floor(plot.left());
    const int columns = std::max(1, static_cast<int>(std::floor(plot.right()) - x_first) + 1);
    const double s_per_px = window_s_ / std::max(1.0, plot.width());
    const double ta = t0 - (plot.left() - x_first) * s_per_px, tb = ta + columns * s_per_px;
    // One pixel of y at the current axis range: values closer than that are one point on screen.
    const double y_pixel = (ch.y->max() - ch.y->min()) / std::max(16.0, ch.chart->plotArea().height());
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < ch.count; ++k) {
      const int channel = ch.first + k;
      if (!visible_[channel]) continue;
      decimate_min_max(h.times(), h.channel(channel), ta, tb, columns, scratch_, y_pixel);
      for (const PlotPoint& q : scratch_) {
        lo = std::min(lo, q.y);
        hi = std::max(hi, q.y);
      }
      shown_points_[channel] = static_cast<int>(scratch_.size());
      if (ch.layer) continue;  // mapped to pixels below, once the y range is known
      points_.resize(static_cast<int>(scratch_.size()));
      for (std::size_t i = 0; i < scratch_.size(); ++i)
        points_[static_cast<int>(i)] = QPointF(scratch_[i].t - t_end, scratch_[i].y);
      series_[channel]->replace(points_);
    }
    if (!std::isfinite(lo)) lo = -1, hi = 1;
    // Rescale only when the data leaves the range or fills less than a third of it: every new
    // range lays the axis labels out again, which costs more than drawing the curves.
    const double span = ch.y->max() - ch.y->min();
    const int ticks = std::clamp(static_cast<int>(ch.chart->plotArea().height() / 30), 3, 6);
    if (lo < ch.y->min() || hi > ch.y->max() || (hi - lo) < span / 3 || ticks != ch.ticks) {
      const double pad = std::max(1e-3, 0.08 * (hi - lo));
      ch.ticks = ticks;
      apply_ticks(ch.y, nice_ticks(lo - pad, hi + pad, ticks));
    }
    // As many round time ticks as the width has room for (a narrow plot on a 1280 px screen
    // would otherwise draw its labels as "…"): the smallest step of 1, 2, 5, 10, 15, 20 or 30 s
    // that divides the window, gives at most 10 intervals, and leaves 48 px between labels.
    int x_ticks = 3;
    for (const int step : {1, 2, 5, 10, 15, 20, 30}) {
      const int intervals = window_s_ / step;
      if (window_s_ % step == 0 && intervals <= 10 && ch.chart->plotArea().width() / intervals >= 48) {
        x_ticks = intervals + 1;
        break;
      }
    }
    if (ch.x->min() != -window_s_ || ch.x->tickCount() != x_ticks) {
      ch.x->setRange(-window_s_, 0);
      ch.x->setTickCount(x_ticks);
    }
    if (ch.layer) {
      // Scene coordinates of the plot area at the axes' (nice) ranges.
      const QRectF area = ch.chart->plotArea();
      ch.layer->setArea(area);
      const double sx = area.width() / window_s_, y0 = ch.y->min();
      const double sy = area.height() / std::max(1e-12, ch.y->max() - y0);
      for (int k = 0; k < ch.count; ++k) {
        const int channel = ch.first + k;
        QPolygonF& line = ch.layer->lines()[k];
        if (!visible_[channel]) {
          line.clear();
          continue;
        }
        decimate_min_max(h.times(), h.channel(channel), ta, tb, columns, scratch_, y_pixel);
        line.resize(static_cast<int>(scratch_.size()));
        for (std::size_t i = 0; i < scratch_.size(); ++i)
          line[static_cast<int>(i)] =
              QPointF(area.left() + (scratch_[i].t - t0) * sx, area.bottom() - (scratch_[i].y - y0) * sy);
      }
      ch.layer->update();
    }
  }
  ++redraws_;
}

}  // namespace capek::console
