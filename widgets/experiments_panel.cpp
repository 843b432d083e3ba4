#include "experiments_panel.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QUrl>
#include <QVBoxLayout>

#include "config/named_poses.hpp"
#include "confirmation.hpp"
#include "controller_facade.hpp"

namespace capek::console {

ExperimentsPanel::ExperimentsPanel(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  motion_box_ = new QGroupBox(this);
  auto* m = new QHBoxLayout(motion_box_);
  pose_label_ = new QLabel(motion_box_);
  pose_ = new QComboBox(motion_box_);
  for (const auto& [name, q] : named_poses()) pose_->addItem(QString::fromStdString(name));
  pose_->setCurrentText(QStringLiteral("P3"));  // the working pose the console starts at
  move_ = new QPushButton(motion_box_);
  m->addWidget(pose_label_);
  m->addWidget(pose_, 1);
  m->addWidget(move_);
  layout->addWidget(motion_box_);

  force_box_ = new QGroupBox(this);
  auto* form = new QFormLayout(force_box_);
  axis_label_ = new QLabel(force_box_);
  axis_ = new QComboBox(force_box_);
  axis_->addItems({QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  force_label_ = new QLabel(force_box_);
  force_ = new QDoubleSpinBox(force_box_);
  force_->setRange(1, 100);
  force_->setValue(25);
  force_->setSuffix(QStringLiteral(" N"));
  hold_label_ = new QLabel(force_box_);
  hold_ = new QDoubleSpinBox(force_box_);
  hold_->setRange(0.5, 60);
  hold_->setValue(5);
  hold_->setSuffix(QStringLiteral(" s"));
  out_label_ = new QLabel(force_box_);
  out_ = new QLineEdit(force_box_);
  out_->setText(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                QStringLiteral("/capek-experiments"));
  form->addRow(axis_label_, axis_);
  form->addRow(force_label_, force_);
  form->addRow(hold_label_, hold_);
  form->addRow(out_label_, out_);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(force_box_);
  run_->setObjectName(QStringLiteral("runSimulatedForce"));
  abort_ = new QPushButton(force_box_);
  open_ = new QPushButton(force_box_);
  open_->setEnabled(false);
  buttons->addWidget(run_);
  buttons->addWidget(abort_);
  buttons->addWidget(open_);
  form->addRow(buttons);
  progress_ = new QProgressBar(force_box_);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  form->addRow(progress_);
  summary_ = new QPlainTextEdit(force_box_);
  summary_->setReadOnly(true);
  summary_->setMaximumHeight(110);
  form->addRow(summary_);
  layout->addWidget(force_box_);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color:#b00000"));
  layout->addWidget(message_);
  layout->addStretch(1);

  connect(move_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!requestMove(pose_->currentText(), &error)) message_->setText(error);
  });
  connect(run_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!requestSimulatedForce(&error)) message_->setText(error);
  });
  connect(abort_, &QPushButton::clicked, facade_, &ControllerFacade::abort_experiment);
  connect(open_, &QPushButton::clicked, this, [this] { QDesktopServices::openUrl(QUrl::fromLocalFile(last_dir_)); });
  connect(
      facade_, &ControllerFacade::experimentFinished, this,
      [this](bool completed, const QString& summary, const QString& dir) {
        summary_->setPlainText((completed ? tr("Completed.") : tr("Not completed.")) + QStringLiteral("\n") + summary);
        if (!dir.isEmpty()) last_dir_ = dir;
        open_->setEnabled(!last_dir_.isEmpty());
      });
  connect(facade_, &ControllerFacade::updated, this, &ExperimentsPanel::refresh);
  retranslate();
}

void ExperimentsPanel::setOutputRoot(const QString& dir) {
  out_->setText(dir);
}
void ExperimentsPanel::setSimulatedForceParameters(int axis, double force_n, double hold_s) {
  axis_->setCurrentIndex(axis);
  force_->setValue(force_n);
  hold_->setValue(hold_s);
}

QString ExperimentsPanel::summary() const {
  return summary_->toPlainText();
}

bool ExperimentsPanel::requestMove(const QString& pose, QString* error) {
  const auto q = named_pose(pose.toStdString());
  if (!q) {
    if (error) *error = tr("unknown pose %1").arg(pose);
    return false;
  }
  if (!Confirmation::ask(this, tr("Move the robot"), tr("Move the arm to %1 now?").arg(pose))) return false;
  message_->clear();
  return facade_->move_to(*q, error);
}

bool ExperimentsPanel::requestSimulatedForce(QString* error) {
  if (!Confirmation::ask(this, tr("Simulated forces"),
                         tr("The arm moves to P3, then forces of ±%1 N are simulated along %2. Start?")
                             .arg(force_->value())
                             .arg(axis_->currentText())))
    return false;
  SimulatedForceParams p;
  p.axis = axis_->currentIndex();
  p.force_n = force_->value();
  p.hold_s = hold_->value();
  const QString dir = QDir(out_->text())
                          .filePath(QStringLiteral("simulated-force-%1")
                                        .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
  if (!facade_->run_simulated_force(p, dir, error)) return false;
  last_dir_ = dir;
  message_->clear();
  summary_->setPlainText(tr("Running…"));
  return true;
}

void ExperimentsPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void ExperimentsPanel::retranslate() {
  motion_box_->setTitle(tr("Motion"));
  pose_label_->setText(tr("Pose"));
  move_->setText(tr("Move…"));
  force_box_->setTitle(tr("Simulated forces (thesis 9.4)"));
  axis_label_->setText(tr("Axis"));
  force_label_->setText(tr("Force"));
  hold_label_->setText(tr("Hold each level"));
  out_label_->setText(tr("Output folder"));
  run_->setText(tr("Run…"));
  abort_->setText(tr("Abort"));
  open_->setText(tr("Open output folder"));
  refresh();
}

void ExperimentsPanel::refresh() {
  const CellStatus& s = facade_->status();
  const bool busy = facade_->experiment_busy();
  const bool stopped = facade_->stopped();
  move_->setEnabled(!busy && !stopped);
  run_->setEnabled(!busy && !stopped);
  abort_->setEnabled(busy);
  // Full once an experiment has finished, empty before the first; live while one runs.
  progress_->setValue(static_cast<int>(1000 * (busy ? s.experiment_progress : (finished_ ? 1.0 : 0.0))));
  if (stopped && !busy)
    move_->setToolTip(tr("Acknowledge the stop first"));
  else
    move_->setToolTip(QString());
}

}  // namespace capek::console
