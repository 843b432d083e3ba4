#include "safety_panel.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "config/io_box.hpp"
#include "controller_facade.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

void set_state(QLabel* l, const QString& text, bool alarm) {
  if (l->text() != text) l->setText(text);
  const QString style = alarm
                            ? QStringLiteral("QLabel{color:white;background:#c81e1e;font-weight:bold;padding:1px 4px}")
                            : QStringLiteral("QLabel{color:#145a28;font-weight:bold;padding:1px 4px}");
  if (l->styleSheet() != style) l->setStyleSheet(style);
}

}  // namespace

SafetyPanel::SafetyPanel(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  state_box_ = new QGroupBox(this);
  auto* grid = new QGridLayout(state_box_);
  for (int r = 0; r < kRows; ++r) {
    names_[r] = new QLabel(state_box_);
    values_[r] = new QLabel(state_box_);
    values_[r]->setWordWrap(true);
    names_[r]->setWordWrap(true);
    grid->addWidget(names_[r], r, 0);
    grid->addWidget(values_[r], r, 1);
  }
  grid->setColumnStretch(1, 1);

  sim_box_ = new QGroupBox(this);
  auto* sim = new QGridLayout(sim_box_);
  press_smartpad_ = new QCheckBox(sim_box_);
  open_ext_a_ = new QCheckBox(sim_box_);
  open_ext_b_ = new QCheckBox(sim_box_);
  press_partner_ = new QCheckBox(sim_box_);
  jumper_ = new QCheckBox(sim_box_);
  jumper_->setChecked(true);
  press_smartpad_->setObjectName(QStringLiteral("simSmartPad"));
  open_ext_a_->setObjectName(QStringLiteral("simExternalA"));
  open_ext_b_->setObjectName(QStringLiteral("simExternalB"));
  press_partner_->setObjectName(QStringLiteral("simPartner"));
  jumper_->setObjectName(QStringLiteral("simJumper"));
  sim->addWidget(press_smartpad_, 0, 0);
  sim->addWidget(open_ext_a_, 1, 0);
  sim->addWidget(open_ext_b_, 2, 0);
  sim->addWidget(press_partner_, 3, 0);
  sim->addWidget(jumper_, 4, 0);
  // On the simulated cell its buttons come first: the state box grows as the supervisor's text
  // wraps, and the checkbox the operator is about to click must not move away under the mouse.
  // Over FRI they mean nothing and go below.
  if (facade_->simulated()) {
    layout->addWidget(sim_box_);
    layout->addWidget(state_box_);
  } else {
    layout->addWidget(state_box_);
    layout->addWidget(sim_box_);
  }
  // Over FRI the lab's real buttons are the inputs: the simulated ones would do nothing.
  sim_box_->setEnabled(facade_->simulated());
  connect(press_smartpad_, &QCheckBox::toggled, this,
          [this](bool on) { facade_->set_estop(EStopSource::SmartPad, on); });
  connect(open_ext_a_, &QCheckBox::toggled, this, [this](bool on) { facade_->set_estop(EStopSource::ExternalA, on); });
  connect(open_ext_b_, &QCheckBox::toggled, this, [this](bool on) { facade_->set_estop(EStopSource::ExternalB, on); });
  connect(press_partner_, &QCheckBox::toggled, this, [this](bool on) { facade_->set_estop(EStopSource::Partner, on); });
  connect(jumper_, &QCheckBox::toggled, this, [this](bool on) { facade_->set_partner_jumper(on); });

  io_box_ = new QGroupBox(this);
  auto* io_layout = new QVBoxLayout(io_box_);
  io_ = new QTableWidget(kIoSignals, 3, io_box_);
  io_->setObjectName(QStringLiteral("ioTable"));
  io_->verticalHeader()->setVisible(false);
  io_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  io_->setSelectionMode(QAbstractItemView::NoSelection);
  io_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  io_->verticalHeader()->setDefaultSectionSize(io_->fontMetrics().height() + 4);
  const IoBox& box = IoBox::builtin();
  for (int i = 0; i < kIoSignals; ++i) {
    io_->setItem(i, 0, new QTableWidgetItem(QString::number(box.signals[i].number)));
    io_->setItem(i, 1, new QTableWidgetItem(QString::fromStdString(box.signals[i].name)));
    io_->setItem(i, 2, new QTableWidgetItem(QStringLiteral("–")));
    shown_[i] = -1;
  }
  io_->resizeColumnToContents(0);
  io_layout->addWidget(io_);
  layout->addWidget(io_box_, 1);
  connect(facade_, &ControllerFacade::updated, this, &SafetyPanel::refresh);
  retranslate();
}

QString SafetyPanel::smartPadText() const {
  return values_[kSmartPad]->text();
}
QString SafetyPanel::reasonText() const {
  return values_[kReason]->text();
}
QString SafetyPanel::presentText() const {
  return values_[kPresent]->text();
}
QString SafetyPanel::ioValue(int signal) const {
  return io_->item(signal - 1, 2)->text();
}

void SafetyPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void SafetyPanel::retranslate() {
  state_box_->setTitle(tr("Safety state"));
  names_[kSmartPad]->setText(tr("smartPAD e-stop"));
  names_[kExtA]->setText(tr("External e-stop, channel A (signals 1, 2)"));
  names_[kExtB]->setText(tr("External e-stop, channel B (signals 10, 11)"));
  names_[kPartner]->setText(tr("Partner robot circuit"));
  names_[kSafety]->setText(tr("Robot safety state"));
  names_[kMode]->setText(tr("Operation mode"));
  names_[kDrives]->setText(tr("Drives (A1…A7)"));
  names_[kSession]->setText(tr("Link session"));
  names_[kQuality]->setText(tr("Link quality"));
  names_[kReason]->setText(tr("Supervisor (latched)"));
  names_[kPresent]->setText(tr("Stop causes now"));
  sim_box_->setTitle(facade_->simulated() ? tr("Simulated cell: hardware inputs")
                                          : tr("Simulated cell: hardware inputs (not available over FRI)"));
  press_smartpad_->setText(tr("Press smartPAD e-stop"));
  open_ext_a_->setText(tr("Open external channel A"));
  open_ext_b_->setText(tr("Open external channel B"));
  press_partner_->setText(tr("Press partner's e-stop"));
  jumper_->setText(tr("Jumper plug fitted (robots apart)"));
  names_[kReason]->setToolTip(tr("The stop's first cause, kept until Acknowledge"));
  names_[kPresent]->setToolTip(tr("What still stops the arm: Acknowledge succeeds once this is none"));
  press_smartpad_->setToolTip(tr("As if the smartPAD's emergency stop were pressed"));
  open_ext_a_->setToolTip(tr("As if the external e-stop's first circuit were open"));
  open_ext_b_->setToolTip(tr("As if the external e-stop's second circuit were open"));
  press_partner_->setToolTip(tr("As if the partner robot's emergency stop were pressed"));
  jumper_->setToolTip(tr("Without the plug and without the cross-link the partner circuit is open"));
  io_->setToolTip(tr("The I/O box's signals as the robot reports them, live"));
  io_box_->setTitle(tr("I/O box (40 signals)"));
  io_->setHorizontalHeaderLabels({tr("No."), tr("Signal"), tr("Value")});
  refresh();
}

void SafetyPanel::refresh() {
  const CellStatus& s = facade_->status();
  set_state(values_[kSmartPad], s.estop.smartpad ? tr("PRESSED") : tr("released"), s.estop.smartpad);
  auto channel = [&](bool active, int a, int b) {
    return (active ? tr("OPEN (stop)") : tr("closed")) +
           QStringLiteral("  [%1=%2, %3=%4]").arg(a).arg(s.io[a - 1] ? 1 : 0).arg(b).arg(s.io[b - 1] ? 1 : 0);
  };
  set_state(values_[kExtA], channel(s.estop.external_channel_a, 1, 2), s.estop.external_channel_a);
  set_state(values_[kExtB], channel(s.estop.external_channel_b, 10, 11), s.estop.external_channel_b);
  const QString link = s.partner_jumper ? tr("jumper plug") : tr("cross-link");
  set_state(values_[kPartner], (s.estop.partner ? tr("OPEN (stop)") : tr("closed")) + QStringLiteral(" — ") + link,
            s.estop.partner);
  set_state(values_[kSafety], Texts::safety(s.safety), s.safety != SafetyState::Normal);
  set_state(values_[kMode], Texts::mode(s.operation_mode), false);
  // All seven alike (the usual case) in a word; otherwise each axis named.
  bool all_on = true, all_same = true;
  for (auto d : s.drives) {
    all_on = all_on && d == DriveState::Active;
    all_same = all_same && d == s.drives[0];
  }
  QString drives = tr("all %1").arg(Texts::drive(s.drives[0]));
  if (!all_same) {
    QStringList each;
    for (int i = 0; i < kJoints; ++i) each << QStringLiteral("A%1 %2").arg(i + 1).arg(Texts::drive(s.drives[i]));
    drives = each.join(QStringLiteral(", "));
  }
  set_state(values_[kDrives], drives, !all_on);
  set_state(values_[kSession], Texts::session(s.session), false);
  set_state(values_[kQuality], Texts::quality(s.quality), s.quality < ConnectionQuality::Good);
  const bool stopped = s.reason != StopReason::None;
  // The latch keeps its first cause; what holds now is a row of its own (what Acknowledge waits for).
  set_state(values_[kReason], stopped ? Texts::cause(s.latched) : tr("none"), stopped);
  set_state(values_[kPresent], s.present.empty() ? tr("none") : Texts::causes(s.present), !s.present.empty());
  for (int i = 0; i < kIoSignals; ++i) {
    const int v = s.io[i] ? 1 : 0;
    if (v == shown_[i]) continue;
    shown_[i] = v;
    QTableWidgetItem* item = io_->item(i, 2);
    item->setText(QString::number(v));
    item->setBackground(v ? QColor(190, 235, 190) : QColor(235, 235, 235));
  }
}

}  // namespace capek::console
