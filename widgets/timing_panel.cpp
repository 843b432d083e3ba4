#include "timing_panel.hpp"

#include <QEvent>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <vector>

#include "controller_facade.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

double percentile(const std::deque<double>& d, double p) {
  if (d.empty()) return 0;
  std::vector<double> v(d.begin(), d.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

TimingPanel::TimingPanel(ControllerFacade* facade, QString connection, QWidget* parent)
    : QWidget(parent), facade_(facade), connection_(std::move(connection)) {
  auto* layout = new QVBoxLayout(this);
  box_ = new QGroupBox(this);
  auto* v = new QVBoxLayout(box_);
  link_ = new QLabel(box_);
  link_->setObjectName(QStringLiteral("linkConnection"));
  link_->setWordWrap(true);
  period_ = new QLabel(box_);
  period_->setObjectName(QStringLiteral("linkPeriod"));
  cost_ = new QLabel(box_);
  jitter_ = new QLabel(box_);
  latency_ = new QLabel(box_);
  latency_->setObjectName(QStringLiteral("linkLatency"));
  latency_->setWordWrap(true);
  session_ = new QLabel(box_);
  session_->setObjectName(QStringLiteral("linkSession"));
  gui_ = new QLabel(box_);
  for (QLabel* l : {link_, session_, period_, latency_, cost_, jitter_, gui_}) v->addWidget(l);
  layout->addWidget(box_);
  layout->addStretch(1);
  connect(facade_, &ControllerFacade::updated, this, &TimingPanel::refresh);
  retranslate();
}

void TimingPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void TimingPanel::retranslate() {
  box_->setTitle(tr("Connection and timing"));
  cost_->setToolTip(tr("The time the console takes for one cycle: control and publishing"));
  jitter_->setToolTip(tr("How far the interval between two states is from the period"));
  latency_->setToolTip(tr("From a datagram's arrival to the reply sent"));
  gui_->setToolTip(tr("The display's own copy: its drops affect neither control nor recording"));
  ticks_ = 0;  // now, not at the next of every eighth update
  refresh();
}

void TimingPanel::refresh() {
  if (ticks_++ % 8 != 0) return;  // a few times a second is enough to read
  // The embedded cell's link in words here; over FRI the link's description (its version, port and
  // controller) worded from its figures.
  const auto fri = facade_->fri_link_description();
  const QString link = fri                     ? Texts::fri_link(*fri)
                       : facade_->paced()      ? tr("simulated cell, paced to the wall clock")
                                               : tr("simulated cell, as fast as it runs");
  link_->setText(tr("Connected to: %1 (%2)").arg(Texts::connection(connection_), link));
  // Over FRI the loop runs at the robot's session's period, which it follows.
  period_->setText(facade_->simulated() ? tr("Period: %1 ms").arg(Texts::number(1e3 * facade_->period_s(), 1))
                                        : tr("Period: %1 ms (the robot's FRI period, followed)")
                                              .arg(Texts::number(1e3 * facade_->period_s(), 1)));
  cost_->setText(tr("Cycle cost: median %1 µs, p99 %2 µs")
                     .arg(percentile(facade_->recent_cycle_cost_us(), 0.5), 0, 'f', 0)
                     .arg(percentile(facade_->recent_cycle_cost_us(), 0.99), 0, 'f', 0));
  jitter_->setText(tr("Cycle jitter: median %1 µs, p99 %2 µs")
                       .arg(percentile(facade_->recent_jitter_us(), 0.5), 0, 'f', 0)
                       .arg(percentile(facade_->recent_jitter_us(), 0.99), 0, 'f', 0));
  if (const auto fri = facade_->fri_stats()) {
    // The link's own view: the live session (IDLE once it ended) and the reply latency, from
    // the datagram's arrival (kernel timestamp) to the reply sent.
    const CellStatus& s = facade_->status();
    session_->setText(facade_->link_up()
                          ? tr("Session: %1, quality %2").arg(Texts::session(fri->session), Texts::quality(s.quality))
                          : tr("Session: none — waiting for the robot (%1 lost so far)").arg(facade_->link_losses()));
    if (fri->latency.count > 0)
      latency_->setText(tr("Reply latency: p50 %1 µs, p99.9 %2 µs (%3 replies, %4 late, %5 dropped)")
                            .arg(fri->latency.percentile_us(0.5), 0, 'f', 0)
                            .arg(fri->latency.percentile_us(0.999), 0, 'f', 0)
                            .arg(fri->latency.count)
                            .arg(fri->late_commands)
                            .arg(fri->dropped_foreign + fri->dropped_malformed));
    else
      latency_->setText(tr("Reply latency: — (no reply yet)"));
  } else {
    session_->setText(tr("Session: embedded, always commanding"));
    latency_->setText(tr("Link latency: — (embedded simulation, no network)"));
  }
  gui_->setText(tr("GUI: drains every %1 ms, %2 samples dropped by the GUI ring")
                    .arg(facade_->poll_interval_ms())
                    .arg(facade_->gui_drops()));
}

}  // namespace capek::console
