#include "calibration_wizard.hpp"

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QDir>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QScrollArea>
#include <QWizardPage>
#include <algorithm>
#include <cmath>
#include <limits>

#include "arm_view.hpp"
#include "calibration/calibration_report.hpp"
#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "language.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

// A page whose Next/Finish follows a predicate of the wizard's (the page has no logic of its own).
class Page : public QWizardPage {
 public:
  using QWizardPage::QWizardPage;
  std::function<bool()> complete;
  bool isComplete() const override { return complete ? complete() : true; }
  void changed() { Q_EMIT completeChanged(); }
};

Page* as_page(QWizardPage* p) {
  return static_cast<Page*>(p);
}

// The page's content in a scroll area: on a 1280×800 screen the wizard below the stop banner is
// shorter than its texts, and it scrolls rather than leaving its buttons off the screen.
QVBoxLayout* scrolled_layout(QWizardPage* page) {
  auto* outer = new QVBoxLayout(page);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* scroll = new QScrollArea(page);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* inner = new QWidget(scroll);
  scroll->setWidget(inner);
  outer->addWidget(scroll);
  return new QVBoxLayout(inner);
}

QString num(double v, int decimals) {
  return std::isfinite(v) ? Texts::number(v, decimals) : QStringLiteral("—");
}
QString vec(const Eigen::Vector3d& v, double scale, int decimals) {
  // With a decimal comma (Czech) the components are parted by semicolons, so each reads whole.
  const bool comma = Language::locale().decimalPoint() == QLatin1Char(',');
  return (comma ? QStringLiteral("[%1; %2; %3]") : QStringLiteral("[%1, %2, %3]"))
      .arg(num(scale * v.x(), decimals), num(scale * v.y(), decimals), num(scale * v.z(), decimals));
}

// Per pose: moving to it, settling, recording (the brush's pass spins up first): seconds, rough.
constexpr double kSecondsPerPose = 5.0;
// A calibrated value differs from the current tool file by enough to look at (decisions): a
// centre of mass 5 mm off changes the compensated moment of a 1.2 kg tool by 0.06 N·m; half a
// newton of offset is about what an operator's light touch reads.
constexpr double kComThresholdMm = 5.0;
constexpr double kForceThresholdN = 0.5;
constexpr double kMomentThresholdNm = 0.05;

}  // namespace

CalibrationWizard::CalibrationWizard(ControllerFacade* facade, ArmView* arm, QWidget* parent)
    : QWizard(parent), facade_(facade), arm_(arm), current_(facade->active_tool()) {
  setObjectName(QStringLiteral("calibrationWizard"));
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnLastPage);
  // The Czech texts, wrapped, fit without scrolling at 680 px; shorter (a 1280×800 screen) they scroll.
  setMinimumSize(900, 480);
  resize(900, 680);
  buildIntro();
  buildRun();
  buildResult();
  connect(facade_, &ControllerFacade::calibrationProgress, this, &CalibrationWizard::onProgress);
  connect(facade_, &ControllerFacade::calibrationFinished, this, &CalibrationWizard::onFinished);
  // A stop latched meanwhile (or acknowledged) changes whether Start is possible.
  connect(facade_, &ControllerFacade::updated, this, [this] {
    if (not_completed_shown_ && stop_shown_ != facade_->stopped()) showNotCompleted();
    if (currentPage() != intro_) return;
    const QString problem = problemText();
    if (problem == problem_->text()) return;
    problem_->setText(problem);
    as_page(intro_)->changed();
  });
  connect(this, &QWizard::currentIdChanged, this, [this](int) {
    if (currentPage() == run_ && !started_) startRun();
  });
  retranslate();
  checkChoices();
}

CalibrationWizard::~CalibrationWizard() {
  if (running_) facade_->abort_calibration();
  if (arm_) arm_->setTargetPose(std::nullopt);
}

void CalibrationWizard::buildIntro() {
  intro_ = new Page(this);
  auto* v = scrolled_layout(intro_);
  explain_ = new QLabel(intro_);
  explain_->setWordWrap(true);
  explain_->setTextFormat(Qt::RichText);
  v->addWidget(explain_);
  auto* form = new QFormLayout;
  poses_label_ = new QLabel(intro_);
  poses_ = new QSpinBox(intro_);
  poses_->setObjectName(QStringLiteral("calibrationPoses"));
  poses_->setRange(6, 24);
  poses_->setValue(8);
  form->addRow(poses_label_, poses_);
  brush_label_ = new QLabel(intro_);
  brush_ = new QComboBox(intro_);
  brush_->setObjectName(QStringLiteral("calibrationBrush"));
  brush_->addItems({QString(), QString(), QString()});  // texts in retranslate()
  brush_->setCurrentIndex(2);
  form->addRow(brush_label_, brush_);
  baseline_label_ = new QLabel(intro_);
  auto* row = new QHBoxLayout;
  baseline_path_ = new QLineEdit(intro_);
  baseline_path_->setObjectName(QStringLiteral("calibrationBaseline"));
  baseline_browse_ = new QPushButton(intro_);
  row->addWidget(baseline_path_, 1);
  row->addWidget(baseline_browse_);
  form->addRow(baseline_label_, row);
  baseline_state_ = new QLabel(intro_);
  baseline_state_->setWordWrap(true);
  form->addRow(QString(), baseline_state_);
  keep_flange_ = new QCheckBox(intro_);
  keep_flange_->setChecked(true);
  form->addRow(keep_flange_);  // the whole width: the Czech text is long
  v->addLayout(form);
  problem_ = new QLabel(intro_);
  problem_->setObjectName(QStringLiteral("calibrationProblem"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color:#b00020;font-weight:bold"));
  v->addWidget(problem_);
  v->addStretch(1);
  // Starting is a commitment: the run page cannot go back to change the choices mid-way.
  intro_->setCommitPage(true);
  as_page(intro_)->complete = [this] { return problemText().isEmpty(); };
  addPage(intro_);

  connect(poses_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { checkChoices(); });
  connect(brush_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { checkChoices(); });
  connect(baseline_path_, &QLineEdit::editingFinished, this,
          [this] { setBaselineFile(baseline_path_->text().trimmed(), nullptr); });
  connect(baseline_browse_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Baseline file"), baseline_path_->text(),
                                                   tr("Calibration baselines (*.json)"));
    if (!f.isEmpty()) setBaselineFile(f, nullptr);
  });
}

void CalibrationWizard::buildRun() {
  run_ = new Page(this);
  auto* v = scrolled_layout(run_);
  phase_ = new QLabel(run_);
  phase_->setObjectName(QStringLiteral("calibrationPhase"));
  phase_->setWordWrap(true);
  phase_->setStyleSheet(QStringLiteral("font-weight:bold"));
  v->addWidget(phase_);
  progress_ = new QProgressBar(run_);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  v->addWidget(progress_);
  poses_table_ = new QTableWidget(0, 6, run_);
  poses_table_->setObjectName(QStringLiteral("calibrationPoseTable"));
  poses_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  poses_table_->verticalHeader()->setVisible(false);
  poses_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  poses_table_->horizontalHeader()->setStretchLastSection(true);
  v->addWidget(poses_table_, 1);
  estimate_ = new QLabel(run_);
  estimate_->setObjectName(QStringLiteral("calibrationEstimate"));
  estimate_->setWordWrap(true);
  estimate_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(estimate_);
  abort_ = new QPushButton(run_);
  abort_->setObjectName(QStringLiteral("calibrationAbort"));
  abort_->setStyleSheet(
      QStringLiteral("QPushButton{background:#c81e1e;color:white;font-weight:bold;padding:4px 12px}"));
  auto* row = new QHBoxLayout;
  row->addStretch(1);
  row->addWidget(abort_);
  v->addLayout(row);
  as_page(run_)->complete = [this] { return finished_ && result_.completed; };
  addPage(run_);
  connect(abort_, &QPushButton::clicked, this, &CalibrationWizard::abortCalibration);
}

void CalibrationWizard::buildResult() {
  result_page_ = new Page(this);
  auto* v = scrolled_layout(result_page_);
  result_summary_ = new QLabel(result_page_);
  result_summary_->setWordWrap(true);
  v->addWidget(result_summary_);
  result_table_ = new QTableWidget(0, 3, result_page_);
  result_table_->setObjectName(QStringLiteral("calibrationResultTable"));
  result_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  result_table_->verticalHeader()->setVisible(false);
  result_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  result_table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  v->addWidget(result_table_, 1);
  result_differences_ = new QLabel(result_page_);
  result_differences_->setObjectName(QStringLiteral("calibrationDifferences"));
  result_differences_->setWordWrap(true);
  v->addWidget(result_differences_);
  auto* row = new QHBoxLayout;
  save_ = new QPushButton(result_page_);
  save_->setObjectName(QStringLiteral("calibrationSave"));
  apply_ = new QPushButton(result_page_);
  apply_->setObjectName(QStringLiteral("calibrationApply"));
  row->addWidget(save_);
  row->addWidget(apply_);
  row->addStretch(1);
  v->addLayout(row);
  save_state_ = new QLabel(result_page_);
  save_state_->setObjectName(QStringLiteral("calibrationSaveState"));
  save_state_->setWordWrap(true);
  v->addWidget(save_state_);
  addPage(result_page_);
  connect(save_, &QPushButton::clicked, this, &CalibrationWizard::saveWithDialog);
  connect(apply_, &QPushButton::clicked, this, &CalibrationWizard::applyWithConfirmation);
  connect(this, &QWizard::currentIdChanged, this, [this](int) {
    if (currentPage() == result_page_) fillResult();
  });
}

void CalibrationWizard::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWizard::changeEvent(e);
}

void CalibrationWizard::retranslate() {
  setWindowTitle(tr("Tool calibration"));
  setButtonText(QWizard::CommitButton, tr("Start"));
  // Qt's own button texts come from qtbase's catalogue, which the console does not ship.
  setButtonText(QWizard::BackButton, tr("< Back"));
  setButtonText(QWizard::NextButton, tr("Next >"));
  setButtonText(QWizard::FinishButton, tr("Finish"));
  // Once the run has ended there is nothing left to cancel or abort: the button closes.
  setButtonText(QWizard::CancelButton, finished_ ? tr("Close") : tr("Cancel"));
  intro_->setTitle(tr("Calibrate the tool's weight"));
  intro_->setSubTitle(tr("Mass, centre of mass and wrench offset from the wrench at still poses"));
  poses_label_->setText(tr("Poses:"));
  brush_label_->setText(tr("Brush motor:"));
  brush_->setItemText(0, tr("off (the weight only)"));
  brush_->setItemText(1, tr("on (needs a baseline)"));
  brush_->setItemText(2, tr("off, then on (the weight and the motor's shift)"));
  baseline_label_->setText(tr("Baseline (optional):"));
  baseline_path_->setPlaceholderText(tr("a file from capek calibrate --mount none"));
  baseline_browse_->setText(tr("Browse…"));
  keep_flange_->setText(tr("Keep the current tool's flange part; the rest is the brush motor"));
  run_->setTitle(!finished_ ? tr("Calibrating") : result_.completed ? tr("Calibration completed") : tr("Calibration not completed"));
  run_->setSubTitle(tr("Every move is confirmed first; the estimate appears from the sixth pose"));
  abort_->setText(tr("Abort (the robot holds)"));
  poses_table_->setHorizontalHeaderLabels(
      {tr("Pose"), tr("Brush"), tr("State"), tr("Attempts"), tr("Residual force [N]"), tr("Residual moment [N·m]")});
  result_page_->setTitle(tr("Result"));
  result_page_->setSubTitle(tr("The calibrated tool beside the tool the controller uses now"));
  result_table_->setHorizontalHeaderLabels(
      {QString(), tr("Current: %1").arg(QString::fromStdString(current_.name)), tr("Calibrated")});
  save_->setText(tr("Save tool file…"));
  apply_->setText(tr("Apply to the controller"));
  checkChoices();
  if (finished_) fillResult();
}

void CalibrationWizard::explain() {
  const int n = poses_->value();
  const int passes = brush_->currentIndex() == 2 ? 2 : 1;
  const double minutes = passes * n * kSecondsPerPose / 60.0;
  explain_->setText(
      tr("<p>The arm moves the tool to <b>%1 orientations</b> around one point above the shoe stand, waits until "
         "it is still and records the wrench at each pose for a second. From these the console finds the tool's "
         "mass, centre of mass and the wrench offset, and, with the brush motor running, the motor's switch-on "
         "shift. This takes about <b>%2 min</b>.</p>"
         "<p><b>The arm moves.</b> Before every move the target pose is shown in blue in the 3D view and you are "
         "asked to confirm. Mount the tool and keep it <b>free</b>: nothing may touch the tool, the brush or the "
         "cable during the recordings (a disturbed recording is repeated).</p>"
         "<p>Abort or Cancel at any step: the robot holds where it is under a latched stop (Acknowledge to "
         "continue).</p>")
          .arg(n)
          .arg(Texts::number(minutes, 1)));
}

void CalibrationWizard::setPoses(int n) {
  poses_->setValue(n);
}

void CalibrationWizard::setBrush(Brush b) {
  brush_->setCurrentIndex(b == Brush::Off ? 0 : b == Brush::On ? 1 : 2);
}

bool CalibrationWizard::setBaselineFile(const QString& path, QString* error) {
  baseline_path_->setText(path);
  baseline_.reset();
  baseline_error_.clear();
  if (!path.isEmpty()) {
    CalibrationBaseline b;
    Phrase why;
    if (load_baseline(path.toStdString(), b, &why))
      baseline_ = std::move(b);
    else
      baseline_error_ = Texts::phrase(why);
  }
  checkChoices();
  if (error) *error = baseline_error_;
  return baseline_error_.isEmpty();
}

CalibrationRunSettings CalibrationWizard::runSettings() const {
  CalibrationRunSettings s;
  s.poses.count = poses_->value();
  s.brush_off = brush_->currentIndex() != 1;
  s.brush_on = brush_->currentIndex() != 0;
  if (baseline_) s.baseline = baseline_->estimate;
  return s;
}

// Everything that would refuse the run, checked before Start: the settings (the core's own
// check), the baseline file and its poses, the plan from where the arm is, a latched stop.
QString CalibrationWizard::problemText() const {
  if (!plan_problem_.isEmpty()) return plan_problem_;
  if (facade_->stopped()) return tr("A stop is latched: acknowledge it first");
  if (facade_->experiment_busy()) return tr("An experiment is running");
  return {};
}

QString CalibrationWizard::choicesProblem() const {
  if (!baseline_error_.isEmpty()) return tr("Baseline: %1").arg(baseline_error_);
  const CalibrationRunSettings s = runSettings();
  if (const Phrase why = check_calibration_settings(s); !why.empty()) return Texts::phrase(why);
  QString why;
  const auto planned = facade_->plan_calibration(s.poses, &why);
  if (planned.empty()) return tr("No calibration poses from here: %1").arg(why);
  if (baseline_) {
    if (const Phrase m = poses_mismatch(baseline_->poses, planned); !m.empty())
      return tr("Baseline: %1").arg(Texts::phrase(m));
  }
  return {};
}

void CalibrationWizard::checkChoices() {
  if (baseline_)
    baseline_state_->setText(tr("Baseline: %1 poses, apparent mass %2 kg (the arm's model error), subtracted")
                                 .arg(baseline_->poses.size())
                                 .arg(Texts::number(baseline_->estimate.mass_kg, 4)));
  else
    baseline_state_->setText(tr("No baseline: the arm's model error (about 1 % of the mass) stays in the result"));
  const bool has_flange = std::any_of(current_.parts.begin(), current_.parts.end(),
                                      [](const ToolPartSpec& p) { return p.name == "flange"; });
  keep_flange_->setEnabled(has_flange);
  if (!has_flange) keep_flange_->setChecked(false);
  explain();
  plan_problem_ = choicesProblem();
  problem_->setText(problemText());
  as_page(intro_)->changed();
}

void CalibrationWizard::startRun() {
  started_ = true;
  started_settings_ = runSettings();
  const CalibrationRunSettings& s = started_settings_;
  const int passes = (s.brush_off ? 1 : 0) + (s.brush_on ? 1 : 0);
  poses_table_->setRowCount(passes * s.poses.count);
  for (int r = 0; r < poses_table_->rowCount(); ++r) {
    const bool brush = s.brush_on && (!s.brush_off || r >= s.poses.count);
    poses_table_->setItem(r, 0, new QTableWidgetItem(QString::number(r % s.poses.count + 1)));
    poses_table_->setItem(r, 1, new QTableWidgetItem(brush ? tr("on") : tr("off")));
    for (int c = 2; c < 6; ++c) poses_table_->setItem(r, c, new QTableWidgetItem(QStringLiteral("—")));
  }
  progress_->setRange(0, poses_table_->rowCount());
  progress_->setValue(0);
  estimate_->setText(tr("Estimate: from the sixth recorded pose"));
  QString error;
  abort_pressed_ = false;
  running_ = facade_->start_calibration(
      s,
      // The facade calls this on the GUI thread, possibly after the wizard was closed: a guarded pointer.
      [self = QPointer<CalibrationWizard>(this)](int pose, int poses, bool brush_on, const JointVector& q) {
        return self && self->confirmPose(pose, poses, brush_on, q);
      },
      &error);
  if (!running_) {
    finished_ = true;
    result_.error = error.toStdString();
    phase_->setText(tr("Not started: %1").arg(error));
    abort_->hide();
    setButtonText(QWizard::CancelButton, tr("Close"));
  } else {
    phase_->setText(tr("Waiting for the first confirmation"));
  }
  abort_->setEnabled(running_);
  as_page(run_)->changed();
}

int CalibrationWizard::rowOf(int pose, bool brush_on) const {
  const bool second = brush_on && started_settings_.brush_off;
  return pose + (second ? started_settings_.poses.count : 0);
}

bool CalibrationWizard::confirmPose(int pose, int poses, bool brush_on, const JointVector& q) {
  // After Abort, no further question: one the run asked before it saw the abort (a fast,
  // unpaced cell can reach the next pose first) is answered no, not put to the operator.
  if (!running_ || abort_pressed_) return false;
  if (arm_) arm_->setTargetPose(q);
  const int row = rowOf(pose, brush_on);
  if (QTableWidgetItem* item = poses_table_->item(row, 2)) item->setText(tr("awaiting confirmation"));
  phase_->setText(tr("Pose %1 of %2 (brush %3): confirm the move (the target is shown in blue in the 3D view)")
                      .arg(pose + 1)
                      .arg(poses)
                      .arg(brush_on ? tr("on") : tr("off")));
  const QString question =
      tr("Move the arm to calibration pose %1 of %2 (brush %3)? The target is shown in blue in the 3D view; the "
         "arm moves with compliance off. Keep clear of it.")
          .arg(pose + 1)
          .arg(poses)
          .arg(brush_on ? tr("on") : tr("off"));
  const bool ok = Confirmation::ask(this, tr("Calibration: move the arm?"), question);
  if (!ok) {
    if (arm_) arm_->setTargetPose(std::nullopt);
    if (QTableWidgetItem* item = poses_table_->item(row, 2)) item->setText(tr("not confirmed"));
  }
  return ok;
}

QString CalibrationWizard::phaseName(CalibrationPhase phase) const {
  switch (phase) {
    case CalibrationPhase::Moving: return tr("moving");
    case CalibrationPhase::Settling: return tr("settling");
    case CalibrationPhase::Recording: return tr("recording");
    case CalibrationPhase::Repeating: return tr("disturbed: repeating");
    case CalibrationPhase::SpinningUp: return tr("brush spinning up");
  }
  return QString::fromLatin1(to_string(phase));
}

void CalibrationWizard::onProgress(const CalibrationProgress& p, int recorded, const PayloadEstimate& e) {
  if (!running_) return;
  const CalibrationPhase phase = p.phase;
  const int row = rowOf(p.pose, p.brush_on);
  last_progress_ = p;
  if (phase == CalibrationPhase::Settling && arm_) arm_->setTargetPose(std::nullopt);  // arrived
  if (QTableWidgetItem* item = poses_table_->item(row, 2)) item->setText(phaseName(phase));
  if (phase == CalibrationPhase::Repeating)
    if (QTableWidgetItem* item = poses_table_->item(row, 3))
      item->setText(QString::number(std::max(2, item->text().toInt() + 1)));
  phase_->setText(tr("Pose %1 of %2 (brush %3): %4")
                      .arg(p.pose + 1)
                      .arg(p.poses)
                      .arg(p.brush_on ? tr("on") : tr("off"))
                      .arg(phaseName(phase)));
  // The rows of this pass that are recorded: marked, with their residuals once a fit exists.
  const int first = rowOf(0, p.brush_on);
  for (int k = 0; k < recorded; ++k) {
    if (QTableWidgetItem* item = poses_table_->item(first + k, 2)) item->setText(tr("recorded"));
    if (QTableWidgetItem* item = poses_table_->item(first + k, 3); item && item->text() == QStringLiteral("—"))
      item->setText(QStringLiteral("1"));
    if (e.ok && k < static_cast<int>(e.residual_force_n.size())) {
      poses_table_->item(first + k, 4)->setText(num(e.residual_force_n[k], 3));
      poses_table_->item(first + k, 5)->setText(num(e.residual_moment_nm[k], 4));
    }
  }
  progress_->setValue(first + recorded);
  estimate_e_ = e;
  if (e.ok) {
    const QString text = tr("Estimate (brush %1, %2 poses): mass %3 kg, centre of mass %4 mm, offset f %5 N, "
                            "m %6 N·m; condition number %7")
                             .arg(p.brush_on ? tr("on") : tr("off"))
                             .arg(recorded)
                             .arg(num(e.mass_kg, 4), vec(e.com_m, 1e3, 1), vec(e.offset.head<3>(), 1, 3),
                                  vec(e.offset.tail<3>(), 1, 4), num(e.condition, 2));
    if (!p.brush_on) off_estimate_ = text;
    estimate_->setText(p.brush_on && !off_estimate_.isEmpty() ? off_estimate_ + QLatin1Char('\n') + text : text);
  } else if (recorded > 0) {
    // The running pass starts again from nothing: the motor-off pass's estimate stays in view.
    const QString wait = tr("Estimate: from the sixth recorded pose (%1 recorded)").arg(recorded);
    estimate_->setText(p.brush_on && !off_estimate_.isEmpty() ? off_estimate_ + QLatin1Char('\n') + wait : wait);
  }
}

void CalibrationWizard::onFinished(const CalibrationRunResult& r) {
  if (!running_) return;
  running_ = false;
  finished_ = true;
  result_ = r;
  abort_->setEnabled(false);
  abort_->hide();  // an ended calibration offers no Abort
  setButtonText(QWizard::CancelButton, tr("Close"));
  if (arm_) arm_->setTargetPose(std::nullopt);
  if (r.completed) {
    std::optional<ToolPartSpec> flange;
    if (keep_flange_->isChecked())
      for (const auto& part : current_.parts)
        if (part.name == "flange") flange = part;
    tool_ = calibrated_tool(current_.name, r, current_, flange);
    progress_->setValue(progress_->maximum());
    phase_->setText(tr("Completed: %1 recordings, %2 repeated after a disturbance. Next: the result.")
                        .arg(r.records.size())
                        .arg(r.repeats));
    // The final fit's residuals (the motor-off pass when there is one).
    const int first = rowOf(0, !started_settings_.brush_off);
    for (std::size_t k = 0; k < r.estimate.residual_force_n.size(); ++k) {
      if (QTableWidgetItem* item = poses_table_->item(first + static_cast<int>(k), 4))
        item->setText(num(r.estimate.residual_force_n[k], 3));
      if (QTableWidgetItem* item = poses_table_->item(first + static_cast<int>(k), 5))
        item->setText(num(r.estimate.residual_moment_nm[k], 4));
    }
    for (const auto& rec : r.records)
      if (QTableWidgetItem* item = poses_table_->item(rowOf(rec.pose, rec.brush_on), 3))
        item->setText(QString::number(rec.attempts));
  } else {
    showNotCompleted();
    phase_->setStyleSheet(QStringLiteral("font-weight:bold;color:#b00020"));
  }
  run_->setTitle(r.completed ? tr("Calibration completed") : tr("Calibration not completed"));
  as_page(run_)->changed();
}

void CalibrationWizard::fillResult() {
  if (!tool_) return;
  const ToolDescription& t = *tool_;
  const PayloadEstimate& e = result_.estimate;
  double worst = 0;
  for (double v : e.residual_force_n) worst = std::max(worst, v);
  result_summary_->setText(
      tr("%1 poses, condition number %2 (refused above %3), largest residual %4 N, %5 recordings repeated; "
         "baseline %6.")
          .arg(result_.poses.size())
          .arg(num(e.condition, 2))
          .arg(kMaxPayloadCondition, 0, 'f', 0)
          .arg(num(worst, 3))
          .arg(result_.repeats)
          .arg(started_settings_.baseline ? tr("subtracted") : tr("none (the arm's model error is in the result)")));
  // Each row's difference against the current tool file, where it matters: the mass or centre of
  // mass changes the gravity compensation by m·g·Δ, an offset the force the controller sees at once.
  struct Row {
    QString what, current, calibrated;
    double change = 0, threshold = std::numeric_limits<double>::infinity();
    QString unit;
  };
  const double mass_threshold = std::max(0.02, 0.02 * current_.total_mass());
  std::vector<Row> rows;
  rows.push_back({tr("total mass [kg]"), num(current_.total_mass(), 4), num(t.total_mass(), 4),
                  std::abs(t.total_mass() - current_.total_mass()), mass_threshold, tr("kg")});
  rows.push_back({tr("centre of mass [mm]"), vec(current_.com(), 1e3, 1), vec(t.com(), 1e3, 1),
                  1e3 * (t.com() - current_.com()).norm(), kComThresholdMm, tr("mm")});
  const std::size_t parts = std::max(current_.parts.size(), t.parts.size());
  for (std::size_t i = 0; i < parts; ++i) {
    const ToolPartSpec* a = i < current_.parts.size() ? &current_.parts[i] : nullptr;
    const ToolPartSpec* b = i < t.parts.size() ? &t.parts[i] : nullptr;
    const QString name = QString::fromStdString(b ? b->name : a->name);
    const QString none = QStringLiteral("—");
    const bool both = a && b;
    rows.push_back({tr("%1: mass [kg]").arg(name), a ? num(a->mass_kg, 4) : none, b ? num(b->mass_kg, 4) : none,
                    both ? std::abs(b->mass_kg - a->mass_kg) : 0.0, mass_threshold, tr("kg")});
    rows.push_back({tr("%1: centre of mass [mm]").arg(name), a ? vec(a->com_m, 1e3, 1) : none,
                    b ? vec(b->com_m, 1e3, 1) : none, both ? 1e3 * (b->com_m - a->com_m).norm() : 0.0, kComThresholdMm,
                    tr("mm")});
  }
  rows.push_back({tr("wrench offset, force [N]"), vec(current_.wrench_offset.head<3>(), 1, 3),
                  vec(t.wrench_offset.head<3>(), 1, 3),
                  (t.wrench_offset.head<3>() - current_.wrench_offset.head<3>()).norm(), kForceThresholdN, tr("N")});
  rows.push_back({tr("wrench offset, moment [N·m]"), vec(current_.wrench_offset.tail<3>(), 1, 3),
                  vec(t.wrench_offset.tail<3>(), 1, 3),
                  (t.wrench_offset.tail<3>() - current_.wrench_offset.tail<3>()).norm(), kMomentThresholdNm,
                  tr("N·m")});
  rows.push_back({tr("brush-on offset, force [N]"), vec(current_.brush_on_offset.head<3>(), 1, 3),
                  result_.brush_on_offset ? vec(t.brush_on_offset.head<3>(), 1, 3) : tr("not measured (kept)"),
                  result_.brush_on_offset
                      ? (t.brush_on_offset.head<3>() - current_.brush_on_offset.head<3>()).norm()
                      : 0.0,
                  kForceThresholdN, tr("N")});
  result_table_->setRowCount(static_cast<int>(rows.size()));
  QStringList matter;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    result_table_->setItem(r, 0, new QTableWidgetItem(rows[r].what));
    result_table_->setItem(r, 1, new QTableWidgetItem(rows[r].current));
    auto* calibrated = new QTableWidgetItem(rows[r].calibrated);
    // A value that is not a number matters most: it must never read as "no difference".
    if (!std::isfinite(rows[r].change) || rows[r].change >= rows[r].threshold) {
      const QString by = Language::locale().toString(rows[r].change, 'f', rows[r].threshold >= 1 ? 1 : 3) +
                         QLatin1Char(' ') + rows[r].unit;
      calibrated->setBackground(QColor(255, 214, 102));
      calibrated->setToolTip(tr("Changed by %1 (it matters from %2 %3): check the tool before applying it")
                                 .arg(by, Language::locale().toString(rows[r].threshold, 'g', 3), rows[r].unit));
      matter << tr("%1 by %2").arg(rows[r].what, by);
    }
    result_table_->setItem(r, 2, calibrated);
  }
  differences_ = matter;
  result_differences_->setText(
      matter.isEmpty()
          ? tr("No difference that matters against the current tool file (mass within %1 kg, centre of mass within "
               "%2 mm, offsets within %3 N and %4 N·m).")
                .arg(Language::locale().toString(mass_threshold, 'g', 3), Language::locale().toString(kComThresholdMm, 'g', 3),
                     Language::locale().toString(kForceThresholdN, 'g', 3), Language::locale().toString(kMomentThresholdNm, 'g', 3))
          : tr("Differences that matter (highlighted): %1. Check the tool's mounting before applying it.")
                .arg(matter.join(QStringLiteral("; "))));
  result_differences_->setStyleSheet(matter.isEmpty() ? QString()
                                                      : QStringLiteral("font-weight:bold;color:#8a5a00"));
}

// "Acknowledge" only while there is a stop to acknowledge: a run that gives up after it moved
// latches one, a first pose declined none; kept current as the status changes (it may show the
// stop a poll after the run's end arrives, and the operator may acknowledge meanwhile).
void CalibrationWizard::showNotCompleted() {
  not_completed_shown_ = true;
  stop_shown_ = facade_->stopped();
  const QString why = Texts::activity_note(result_.why);
  phase_->setText(stop_shown_
                      ? tr("Not completed: %1. The robot holds where it is; acknowledge the stop to continue.").arg(why)
                      : tr("Not completed: %1. The robot holds where it is.").arg(why));
}

QString CalibrationWizard::phaseText() const {
  return phase_->text();
}
QString CalibrationWizard::estimateText() const {
  return estimate_->text();
}

void CalibrationWizard::abortCalibration() {
  if (!running_) return;
  abort_pressed_ = true;
  facade_->abort_calibration();
}

void CalibrationWizard::reject() {
  // Cancel mid-run aborts: the worker leaves the robot holding; the finished signal finds no wizard.
  if (running_) facade_->abort_calibration();
  running_ = false;
  if (arm_) arm_->setTargetPose(std::nullopt);
  QWizard::reject();
}

bool CalibrationWizard::saveTool(const QString& path, QString* error) {
  if (!tool_) {
    if (error) *error = tr("no calibrated tool");
    return false;
  }
  const std::string text = calibrated_tool_yaml(*tool_, result_);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size())) {
    if (error) *error = tr("%1: cannot be written").arg(path);
    return false;
  }
  // The same report as `capek calibrate` writes, beside the tool file.
  const QFileInfo info(path);
  const QString report = info.dir().filePath(info.completeBaseName() + QStringLiteral(".report.md"));
  const std::string md = calibration_report_md(tool_->name, result_, started_settings_, &*tool_, &current_,
                                               facade_->link_description().toStdString(), path.toStdString());
  QFile r(report);
  if (!r.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      r.write(md.data(), static_cast<qint64>(md.size())) != static_cast<qint64>(md.size())) {
    if (error) *error = tr("%1 saved, but the report %2 cannot be written").arg(path, report);
    return false;
  }
  saved_report_ = report;
  save_state_->setText(tr("Saved the tool file to %1 and the report to %2").arg(path, report));
  save_state_->setStyleSheet(QStringLiteral("font-weight:bold;color:#1b6e2d"));
  return true;
}

void CalibrationWizard::saveWithDialog() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  const QString name = QString::fromStdString(tool_ ? tool_->name : std::string("tool")) + QStringLiteral(".yaml");
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the tool file"), dir + QLatin1Char('/') + name,
                                                    tr("Tool files (*.yaml)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveTool(path, &error)) save_state_->setText(error);
}

bool CalibrationWizard::applyTool(QString* error) {
  if (!tool_) {
    if (error) *error = tr("no calibrated tool");
    return false;
  }
  if (!facade_->apply_tool(*tool_, error)) return false;
  save_state_->setText(tr("Applied: the controller compensates the calibrated tool (%1 kg) from its next cycle")
                           .arg(Texts::number(tool_->total_mass(), 4)));
  return true;
}

void CalibrationWizard::applyWithConfirmation() {
  // A new compensation changes the force the controller sees at once: with compliance on the arm
  // follows the difference, so this is asked like a motion.
  if (!tool_ || !Confirmation::ask(this, tr("Apply the calibrated tool?"),
                                   tr("Apply the calibrated tool (%1 kg) to the controller? The compensated force "
                                      "changes at once; with compliance on the arm may move by the difference.")
                                       .arg(Texts::number(tool_->total_mass(), 4))))
    return;
  QString error;
  if (!applyTool(&error)) save_state_->setText(tr("Not applied: %1").arg(error));
}

}  // namespace capek::console
