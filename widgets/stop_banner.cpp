#include "stop_banner.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include <QLocale>

#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "language.hpp"
#include "texts.hpp"

namespace capek::console {

StopBanner::StopBanner(ControllerFacade* facade, QWidget* parent) : QFrame(parent), facade_(facade) {
  setObjectName(QStringLiteral("stopBanner"));
  setFrameShape(QFrame::StyledPanel);
  setAutoFillBackground(true);
  auto* row = new QHBoxLayout(this);
  auto* text = new QVBoxLayout;
  state_ = new QLabel(this);
  state_->setObjectName(QStringLiteral("stopState"));
  QFont big = state_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  state_->setFont(big);
  detail_ = new QLabel(this);
  detail_->setObjectName(QStringLiteral("stopDetail"));
  detail_->setWordWrap(true);
  hardware_ = new QLabel(this);
  hardware_->setObjectName(QStringLiteral("hardwareEStops"));
  text->addWidget(state_);
  text->addWidget(detail_);
  text->addWidget(hardware_);
  recording_ = new QLabel(this);
  recording_->setObjectName(QStringLiteral("bannerRecording"));
  recording_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Long texts (a recording's path, a state with T1) wrap: they must not widen the central area
  // and squeeze the docks beside it.
  recording_->setWordWrap(true);
  hardware_->setWordWrap(true);
  state_->setWordWrap(true);
  text->addWidget(recording_);
  row->addLayout(text, 1);
  acknowledge_ = new QPushButton(this);
  acknowledge_->setObjectName(QStringLiteral("acknowledge"));
  acknowledge_->setMinimumHeight(40);
  row->addWidget(acknowledge_);
  connect(acknowledge_, &QPushButton::clicked, facade_, [this] { facade_->acknowledge(); });
  connect(facade_, &ControllerFacade::updated, this, &StopBanner::refresh);
  retranslate();
}

QString StopBanner::stateText() const {
  return state_->text();
}

QString StopBanner::recordingText() const {
  return recording_->isVisible() ? recording_->text() : QString();
}

void StopBanner::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QFrame::changeEvent(e);
}

void StopBanner::retranslate() {
  acknowledge_->setText(tr("Acknowledge"));
  acknowledge_->setToolTip(tr("Clears a latched stop once its cause is gone (resets the cabinet first)"));
  refresh();
}

void StopBanner::refresh() {
  const CellStatus& s = facade_->status();
  const bool stopped = s.reason != StopReason::None;
  QPalette pal = palette();
  pal.setColor(QPalette::Window, stopped || s.period_refused ? QColor(200, 30, 30) : QColor(40, 140, 60));
  pal.setColor(QPalette::WindowText, Qt::white);
  const bool waiting = !stopped && !facade_->simulated() && !facade_->link_up();
  // A question open (a move, an experiment, the brush…): the console waits for the operator.
  // A move in progress keeps its own state (it goes on while, say, the brush is asked about).
  const auto move = facade_->move_in_progress();
  const bool asking = !stopped && !s.period_refused && !waiting && !move && Confirmation::open();
  if (waiting || asking) pal.setColor(QPalette::Window, QColor(200, 130, 0));
  setPalette(pal);
  // The robot in T1 (manual reduced speed): the loop keeps the flange within 250 mm/s.
  const QString t1 = s.operation_mode == OperationMode::Test1
                         ? QStringLiteral(" — ") + tr("T1: the flange at most %1 mm/s")
                                                       .arg(1e3 * ControlLoop::kTest1FlangeSpeedMps, 0, 'f', 0)
                         : QString();
  if (s.period_refused) {
    // Not a latched stop: nothing was commanded, so there is nothing to acknowledge; the robot's
    // side must change (or the console's settings), and a new session starts over.
    // The console follows the robot's period; it refuses one at which its settings are not valid.
    state_->setText(tr("REFUSED: the robot's FRI period is %1 ms, at which the console's settings are not valid")
                        .arg(Language::locale().toString(1e3 * s.robot_period_s, 'g', 4)));
    detail_->setText(tr("Nothing is commanded: the robot is answered with its own position. %1. Change the "
                        "settings, or the FRI application's send period, and start it again.")
                         .arg(facade_->period_refusal()));
  } else if (waiting) {
    state_->setText(tr("WAITING for the robot's FRI session"));
    QString d = tr("Start the FRI application on the smartPAD; nothing moves until it is commanding");
    // What arrives meanwhile and is refused (another FRI version, another sender): not silence.
    const QString refused = facade_->fri_refusals();
    if (!refused.isEmpty()) d += QStringLiteral("\n") + tr("Datagrams refused: %1").arg(refused);
    detail_->setText(d);
  } else if (asking) {
    state_->setText(tr("WAITING FOR CONFIRMATION: %1").arg(Confirmation::open_title()));
    // Not "the arm holds": the operator's own question (Quit, the brush) may be asked while an
    // activity moves the arm; an activity's question holds it, but the banner cannot tell which.
    detail_->setText(tr("Nothing new starts until you answer the question; what runs goes on meanwhile"));
  } else if (stopped) {
    // The latched reason in the title; below, what holds now (a released button is gone at once)
    // — as the refusal, while a refused Acknowledge's causes still hold — then what latched it.
    state_->setText(tr("STOPPED: %1").arg(Texts::reason(s.reason)));
    const StopCauses refused = facade_->last_acknowledge_refusal_causes();
    bool same = !refused.empty() && refused.count == s.present.count;
    for (int i = 0; same && i < refused.count; ++i) same = refused.items[i].reason == s.present.items[i].reason;
    const unsigned refusals = facade_->acknowledge_refusal_count();
    if (refusal_outdated_at_ && refusals < *refusal_outdated_at_) refusal_outdated_at_.reset();  // a new session's loop
    if (!refused.empty() && !same) refusal_outdated_at_ = refusals;
    const bool refusal = same && (!refusal_outdated_at_ || refusals > *refusal_outdated_at_);
    QString d = s.present.empty() ? tr("No cause remains: Acknowledge lets motion resume")
                : refusal         ? tr("Acknowledge refused: %1").arg(Texts::causes(s.present))
                                  : tr("Present now: %1").arg(Texts::causes(s.present));
    // The simulated cabinet keeps its safety stop (drives off) after the buttons are released, as
    // a controller does, until the console's Acknowledge resets it first.
    const bool estop = s.present.has(StopReason::EStopSmartPad) || s.present.has(StopReason::EStopExternal) ||
                       s.present.has(StopReason::EStopPartner);
    if (!s.present.empty() && !estop && s.cabinet_reason[0] != '\0')
      d += QStringLiteral(" — ") + tr("the simulated cabinet's stop, which Acknowledge resets first");
    d += QStringLiteral("\n") + (std::isfinite(s.stopped_at_s)
                                      ? tr("Latched at %1 s: %2").arg(Texts::number(s.stopped_at_s, 2),
                                                                      Texts::cause(s.latched))
                                      : tr("Latched: %1").arg(Texts::cause(s.latched)));
    detail_->setText(d);
  } else if (s.cleaning_running && facade_->cleaning_planning()) {
    state_->setText(tr("RUNNING — planning the shoe's strokes (nothing moves yet)") + t1);
    detail_->setText(tr("The cleaning asks before anything moves; Software stop (Esc) stops it"));
  } else if (s.cleaning_running) {
    state_->setText(tr("RUNNING — shoe cleaning in progress") + t1);
    detail_->setText(tr("Software stop (Esc) stops it; after the Acknowledge you are asked whether to resume"));
  } else if (s.experiment_running) {
    state_->setText(tr("RUNNING — experiment in progress") + t1);
    detail_->setText(tr("Software stop (Esc) aborts it"));
  } else if (s.calibration_running) {
    state_->setText(tr("RUNNING — tool calibration in progress") + t1);
    detail_->setText(tr("Software stop (Esc) aborts it"));
  } else if (move) {
    state_->setText(tr("RUNNING — moving to %1, %2 s left").arg(move->name).arg(Language::locale().toString(move->seconds_left, 'f', 1)) + t1);
    QString d = tr("Software stop (Esc) stops the arm where it is");
    if (Confirmation::open()) d += QStringLiteral("\n") + tr("A question is open: %1").arg(Confirmation::open_title());
    detail_->setText(d);
  } else {
    state_->setText(tr("RUNNING — motion allowed") + t1);
    detail_->setText(tr("No stop latched"));
  }
  QStringList hw;
  if (s.estop.smartpad) hw << tr("smartPAD e-stop pressed");
  if (s.estop.external_channel_a || s.estop.external_channel_b) hw << tr("external e-stop open");
  if (s.estop.partner) hw << tr("partner circuit open");
  // The cabinet's e-stop is the e-stop named above; its other stops (a command it refused) are
  // the simulation's English, shown as they are.
  const QString cabinet = QString::fromUtf8(s.cabinet_reason.data());
  if (!cabinet.isEmpty() && !cabinet.startsWith(QLatin1String("emergency stop"))) hw << tr("cabinet: %1").arg(cabinet);
  hardware_->setText(hw.isEmpty() ? tr("Hardware e-stops: all released")
                                  : tr("Hardware: %1").arg(hw.join(QStringLiteral("; "))));
  // While stopped, the causes above name the hardware already: the line only when it adds something.
  const bool cabinet_other = !cabinet.isEmpty() && !cabinet.startsWith(QLatin1String("emergency stop"));
  hardware_->setVisible(!stopped || s.present.empty() || cabinet_other);
  acknowledge_->setEnabled(stopped && !s.period_refused);
  // A recording in progress, wherever the operator looks: not only in its own tab.
  const bool recording = facade_->recording();
  recording_->setVisible(recording);
  if (recording) {
    const Recorder& r = facade_->recorder();
    recording_->setText(tr("● Recording to %1 — %2, %3 samples, %4 dropped")
                            .arg(facade_->recording_dir())
                            .arg(Texts::minutes_seconds(facade_->recording_seconds()))
                            .arg(Language::locale().toString(static_cast<qulonglong>(r.samples_written())))
                            .arg(Language::locale().toString(static_cast<qulonglong>(r.drops()))));
  }
}

}  // namespace capek::console
