#include "check_dialog.hpp"

#include <QBrush>
#include <QColor>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

#include "controller_facade.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QColor verdict_colour(Verdict v) {
  switch (v) {
    case Verdict::Pass: return QColor(QStringLiteral("#d7f0d7"));
    case Verdict::Warn: return QColor(QStringLiteral("#fbeec2"));
    case Verdict::Fail: return QColor(QStringLiteral("#f6caca"));
  }
  return {};
}

}  // namespace

CheckDialog::CheckDialog(ControllerFacade* facade, QWidget* parent) : QDialog(parent), facade_(facade) {
  setObjectName(QStringLiteral("checkDialog"));
  auto* v = new QVBoxLayout(this);
  intro_ = new QLabel(this);
  intro_->setWordWrap(true);
  v->addWidget(intro_);
  auto* form = new QFormLayout;
  seconds_label_ = new QLabel(this);
  seconds_ = new QDoubleSpinBox(this);
  seconds_->setObjectName(QStringLiteral("checkSeconds"));
  seconds_->setRange(1, 600);
  seconds_->setDecimals(1);
  seconds_->setValue(5);
  seconds_->setSuffix(QStringLiteral(" s"));
  form->addRow(seconds_label_, seconds_);
  folder_label_ = new QLabel(this);
  auto* row = new QHBoxLayout;
  folder_ = new QLineEdit(this);
  folder_->setObjectName(QStringLiteral("checkFolder"));
  folder_->setText(QSettings()
                       .value(QStringLiteral("check/folder"), QDir::home().filePath(QStringLiteral("capek-checks")))
                       .toString());
  browse_ = new QPushButton(this);
  row->addWidget(folder_, 1);
  row->addWidget(browse_);
  form->addRow(folder_label_, row);
  v->addLayout(form);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setValue(0);
  v->addWidget(progress_);
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("checkVerdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(verdict_);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName(QStringLiteral("checkFindings"));
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(true);
  v->addWidget(table_, 1);
  hints_ = new QLabel(this);
  hints_->setObjectName(QStringLiteral("checkHints"));
  hints_->setWordWrap(true);
  hints_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(hints_);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  start_ = new QPushButton(this);
  start_->setObjectName(QStringLiteral("checkStart"));
  close_ = new QPushButton(this);
  buttons->addWidget(start_);
  buttons->addWidget(close_);
  v->addLayout(buttons);
  connect(start_, &QPushButton::clicked, this, [this] { startCheck(); });
  connect(close_, &QPushButton::clicked, this, &CheckDialog::reject);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the check reports"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  connect(facade_, &ControllerFacade::updated, this, &CheckDialog::refresh);
  connect(facade_, &ControllerFacade::checkFinished, this, &CheckDialog::finished);
  resize(820, 620);
  retranslate();
  refresh();
}

void CheckDialog::setSeconds(double s) {
  seconds_->setValue(s);
}

void CheckDialog::setFolder(const QString& dir) {
  folder_->setText(dir);
}

QString CheckDialog::folder() const {
  return folder_->text();
}

bool CheckDialog::startCheck(QString* error) {
  const QString base = folder_->text().trimmed();
  const QString dir =
      QDir(base).filePath(QStringLiteral("check-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  QString why;
  const bool ok = base.isEmpty() ? (why = tr("Choose a folder for the report."), false)
                                 : facade_->start_check(seconds_->value(), dir, &why);
  if (!ok) {
    verdict_->setText(tr("Not started: %1").arg(why));
    if (error) *error = why;
    return false;
  }
  QSettings().setValue(QStringLiteral("check/folder"), base);
  running_ = true;
  report_dir_ = dir;
  table_->setRowCount(0);
  hints_->clear();
  verdict_->setText(tr("Checking… the robot is answered with its own position; nothing moves."));
  refresh();
  return true;
}

QString CheckDialog::verdictText() const {
  return verdict_->text();
}

void CheckDialog::reject() {
  if (running_) facade_->abort_check();
  QDialog::reject();
}

void CheckDialog::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(e);
}

void CheckDialog::retranslate() {
  setWindowTitle(tr("Check connection"));
  intro_->setText(tr("A monitor-only session before anything moves: the console answers the robot with its own "
                     "position and never commands motion, then judges the period, the connection's quality and "
                     "latency, the robot's state and modes, the joints' margins, the payload against the tool file, "
                     "the e-stops and I/O, and the controller's clock."));
  seconds_label_->setText(tr("Duration"));
  folder_label_->setText(tr("Report folder"));
  browse_->setText(tr("Choose…"));
  start_->setText(tr("Start check"));
  close_->setText(tr("Close"));
  table_->setHorizontalHeaderLabels({tr("Finding"), tr("Verdict"), tr("Figure")});
  refresh();  // the verdict line too, now
}

void CheckDialog::refresh() {
  const bool busy = facade_->check_busy();
  start_->setEnabled(!busy && !facade_->simulated());
  seconds_->setEnabled(!busy);
  folder_->setEnabled(!busy);
  browse_->setEnabled(!busy);
  progress_->setValue(static_cast<int>(100 * (busy || running_ ? facade_->check_progress() : 0)));
  if (facade_->simulated() && !running_ && table_->rowCount() == 0)
    verdict_->setText(tr("The check runs over FRI only: start the console with --robot HOST[:PORT]."));
  else if (busy && !facade_->link_up())
    verdict_->setText(tr("Waiting for the robot's FRI session…"));
}

QString CheckDialog::findingTitle(const QString& key, const QString& english) const {
  if (key == QLatin1String("connection")) return tr("Connection");
  if (key == QLatin1String("period")) return tr("Period and receive multiplier");
  if (key == QLatin1String("quality")) return tr("Connection quality");
  if (key == QLatin1String("latency")) return tr("Reply latency and missed periods");
  if (key == QLatin1String("session")) return tr("Session and motion");
  if (key == QLatin1String("safety")) return tr("Safety state");
  if (key == QLatin1String("operation_mode")) return tr("Operation mode");
  if (key == QLatin1String("drives")) return tr("Drives");
  if (key == QLatin1String("control_mode")) return tr("Control mode");
  if (key == QLatin1String("joints")) return tr("Joints and limit margins");
  if (key == QLatin1String("payload")) return tr("Payload (τ_ext at rest against the tool file)");
  if (key == QLatin1String("estop")) return tr("E-stop circuits");
  if (key == QLatin1String("io")) return tr("I/O box signals");
  if (key == QLatin1String("clock")) return tr("Clock and timestamp regularity");
  return english;
}

// The core's figure (a phrase) in the operator's language, its numbers in the language's format; the
// protocol's own names in it (sendPeriod, EXCELLENT, ACTIVE drives…) stay as the robot writes them.
QString CheckDialog::figureText(const CheckFinding& f) {
  return Texts::phrase(f.figure);
}

void CheckDialog::finished() {
  if (!running_) return;
  running_ = false;
  const ControllerFacade::CheckResult r = facade_->check_result();
  table_->setRowCount(static_cast<int>(r.report.findings.size()));
  QStringList hints;
  int row = 0;
  for (const CheckFinding& f : r.report.findings) {
    const QString verdict = f.verdict == Verdict::Pass   ? tr("pass")
                            : f.verdict == Verdict::Warn ? tr("warn")
                                                         : tr("fail");
    const QString title = findingTitle(QString::fromStdString(f.key), QString::fromStdString(f.title));
    const QString hint = Texts::check_hint(f.hint_code, f.hint_tool);
    const QString tip = Texts::phrase(f.detail) + (hint.isEmpty() ? QString() : QStringLiteral("\n") + hint);
    const QStringList cells = {title, verdict, figureText(f)};
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setToolTip(tip);
      item->setBackground(verdict_colour(f.verdict));
      item->setData(Qt::UserRole, QString::fromStdString(f.key));
      table_->setItem(row, c, item);
    }
    if (f.verdict != Verdict::Pass && !hint.isEmpty()) hints << QStringLiteral("%1 — %2").arg(title, hint);
    ++row;
  }
  table_->resizeColumnsToContents();
  table_->resizeRowsToContents();
  hints_->setText(hints.join(QStringLiteral("\n")));
  const QString verdict = r.report.verdict == Verdict::Pass   ? tr("PASS")
                          : r.report.verdict == Verdict::Warn ? tr("WARN")
                                                              : tr("FAIL");
  QString text = tr("Result: %1. Report: %2").arg(verdict, r.out_dir);
  if (!r.write_error.isEmpty()) text = tr("Result: %1. The report could not be written: %2").arg(verdict, r.write_error);
  verdict_->setText(text);
  progress_->setValue(100);
  refresh();
}

}  // namespace capek::console
