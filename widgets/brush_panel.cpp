#include "brush_panel.hpp"

#include <QEvent>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "analysis/spectrum.hpp"
#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "texts.hpp"

namespace capek::console {

BrushPanel::BrushPanel(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  box_ = new QGroupBox(this);
  auto* v = new QVBoxLayout(box_);
  switch_ = new QPushButton(box_);
  switch_->setObjectName(QStringLiteral("brushSwitch"));
  switch_->setCheckable(true);
  commanded_ = new QLabel(box_);
  measured_ = new QLabel(box_);
  speed_ = new QLabel(box_);
  noise_ = new QLabel(box_);
  notch_ = new QLabel(box_);
  notch_->setObjectName(QStringLiteral("brushNotch"));
  notch_->setWordWrap(true);
  refusal_ = new QLabel(box_);
  refusal_->setObjectName(QStringLiteral("brushRefusal"));
  refusal_->setWordWrap(true);
  refusal_->setStyleSheet(QStringLiteral("color:#b00"));
  truth_ = new QLabel(box_);
  truth_->setStyleSheet(QStringLiteral("color:#555"));
  for (QWidget* w : std::initializer_list<QWidget*>{switch_, refusal_, commanded_, measured_, speed_, noise_, notch_, truth_})
    v->addWidget(w);
  layout->addWidget(box_);
  layout->addStretch(1);
  connect(switch_, &QPushButton::clicked, this, [this](bool on) {
    if (on && !Confirmation::ask(this, tr("Brush motor"),
                                   tr("Start the brush motor? It runs until you switch it off (or a stop "
                                      "switches it off); the arm does not move. Keep clear of the brush."))) {
      switch_->setChecked(false);
      return;
    }
    // A stop latched while the question was open refuses it (never kept for after Acknowledge).
    QString why;
    if (!facade_->set_brush(on, &why)) {
      switch_->setChecked(false);
      refusal_->setText(tr("Refused: %1").arg(why));
      return;
    }
    refusal_->clear();
  });
  connect(facade_, &ControllerFacade::updated, this, &BrushPanel::refresh);
  retranslate();
}

QString BrushPanel::notchText() const {
  return notch_->text();
}

void BrushPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void BrushPanel::retranslate() {
  box_->setTitle(tr("Brush motor"));
  switch_->setToolTip(tr("The brush motor's output on the robot; switching on asks first and is refused while stopped"));
  commanded_->setToolTip(tr("What the console asks of the output"));
  measured_->setToolTip(tr("What the robot reports on the output"));
  speed_->setToolTip(tr("From the strongest line of the force spectrum: the brush's unbalance shakes fx"));
  noise_->setToolTip(tr("The spread of the measured fx over the last 2 s"));
  notch_->setToolTip(tr("The loop's notch filter on the wrench, at the brush's frequency"));
  truth_->setToolTip(tr("The simulation's own rotor speed, to compare the estimate with"));
  speed_text_.clear();  // estimated (and worded) again by this refresh
  refresh();
}

// The speed from the force: the brush's unbalance shakes the measured fx at the rotor frequency,
// so the dominant peak of the last 2 s (below Nyquist) is the speed. Done a few times a second.
void BrushPanel::estimate() {
  const SampleHistory& h = facade_->history();
  const double rate = 1.0 / facade_->period_s();
  const std::size_t n = std::min<std::size_t>(h.size(), static_cast<std::size_t>(2 * rate));
  if (n < 64) {
    estimated_hz_ = std::numeric_limits<double>::quiet_NaN();
    speed_text_ = tr("Speed from the force spectrum: —");
    noise_text_ = tr("Force noise: —");
    return;
  }
  const auto fx = h.channel(kRawFx);
  window_.assign(fx.end() - static_cast<std::ptrdiff_t>(n), fx.end());
  const Spectrum sp = amplitude_spectrum(window_, rate);
  const SpectralPeak p = dominant_peak(sp, 5.0, 0.49 * rate);
  const double sd = stddev(window_);
  const bool line = p.valid && p.amplitude > 3 * sd / std::sqrt(static_cast<double>(n)) && p.amplitude > 0.2;
  estimated_hz_ = line ? p.frequency_hz : std::numeric_limits<double>::quiet_NaN();
  if (line)
    speed_text_ = tr("Speed from the force spectrum: %1 rpm (%2 Hz, %3 N)")
                      .arg(60 * p.frequency_hz, 0, 'f', 0)
                      .arg(Texts::number(p.frequency_hz, 2))
                      .arg(Texts::number(p.amplitude, 2));
  else
    speed_text_ = tr("Speed from the force spectrum: no brush line");
  noise_text_ = tr("Force noise (fx, σ over 2 s): %1 N").arg(Texts::number(sd, 3));
}

void BrushPanel::refresh() {
  const CellStatus& s = facade_->status();
  if (ticks_++ % 10 == 0 || speed_text_.isEmpty()) estimate();
  switch_->setText(s.brush_requested ? tr("Switch brush OFF") : tr("Switch brush ON…"));
  if (switch_->isChecked() != s.brush_requested) switch_->setChecked(s.brush_requested);
  // Switching on cannot act while a stop is latched; switching off always can.
  switch_->setEnabled(s.brush_requested || !facade_->stopped());
  commanded_->setText(tr("Commanded output: %1").arg(s.brush_requested ? tr("on") : tr("off")));
  measured_->setText(tr("Reported by the robot: %1").arg(s.brush_output ? tr("on") : tr("off")));
  speed_->setText(speed_text_);
  noise_->setText(noise_text_);
  // The loop's own notch, as its last cycle ran it (not inferred here from the settings).
  const NotchStatus& n = s.notch;
  const QString delay = tr("stated delay %1 ms").arg(Texts::number(1e3 * n.delay_s, 2));
  if (!n.running)
    notch_->setText(tr("Notch filter: — (the console's loop is not running)"));
  else if (!n.active)
    notch_->setText(tr("Notch filter: inactive (brush off or notch disabled); centre %1 Hz, %2")
                        .arg(Texts::number(n.centre_hz, 2))
                        .arg(delay));
  else if (n.tracking)
    notch_->setText(tr("Notch filter: active at %1 Hz, tracking the brush at %2 Hz (%3 N); %4")
                        .arg(Texts::number(n.centre_hz, 2))
                        .arg(Texts::number(n.tracked_hz, 2))
                        .arg(Texts::number(n.tracked_amplitude, 2))
                        .arg(delay));
  else
    notch_->setText(tr("Notch filter: active at %1 Hz, brush frequency not tracked yet; %2")
                        .arg(Texts::number(n.centre_hz, 2))
                        .arg(delay));
  truth_->setText(tr("Simulated rotor speed (for comparison): %1 rpm").arg(60 * s.brush_speed_hz, 0, 'f', 0));
}

}  // namespace capek::console
