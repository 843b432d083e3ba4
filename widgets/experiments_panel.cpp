#include "experiments_panel.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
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
#include <algorithm>
#include <cmath>

#include "config/named_poses.hpp"
#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "experiment_form.hpp"
#include "experiments/runner.hpp"
#include "texts.hpp"
#include "target_text.hpp"

namespace capek::console {
namespace {
constexpr int kProgressSteps = 1000;  // the bar's resolution: 0.1 %
}  // namespace

ExperimentsPanel::ExperimentsPanel(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  motion_box_ = new QGroupBox(this);
  // Two rows, so the dock need not be as wide as all four side by side (1280 px screens).
  auto* motion_rows = new QVBoxLayout(motion_box_);
  auto* m = new QHBoxLayout;
  motion_rows->addLayout(m);
  pose_label_ = new QLabel(motion_box_);
  pose_ = new QComboBox(motion_box_);
  for (const auto& [name, q] : named_poses()) pose_->addItem(QString::fromStdString(name));
  pose_->setCurrentText(QStringLiteral("P3"));  // the working pose the console starts at
  move_ = new QPushButton(motion_box_);
  m->addWidget(pose_label_);
  m->addWidget(pose_, 1);
  m->addWidget(move_);
  calibrate_ = new QPushButton(motion_box_);
  calibrate_->setObjectName(QStringLiteral("openCalibration"));
  motion_rows->addWidget(calibrate_, 0, Qt::AlignLeft);
  layout->addWidget(motion_box_);

  experiment_box_ = new QGroupBox(this);
  auto* form = new QFormLayout(experiment_box_);
  choice_label_ = new QLabel(experiment_box_);
  choice_ = new QComboBox(experiment_box_);
  choice_->setObjectName(QStringLiteral("experimentChoice"));
  // The titles are long sentences: the list shows them whole when open, the closed box need not
  // widen the dock to the longest one.
  choice_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  choice_->setMinimumContentsLength(16);
  for (const std::string& name : experiment_names()) choice_->addItem(QString(), QString::fromStdString(name));
  about_ = new QLabel(experiment_box_);
  about_->setWordWrap(true);
  form_ = new ExperimentForm(experiment_box_);
  form_->setObjectName(QStringLiteral("experimentForm"));
  out_label_ = new QLabel(experiment_box_);
  out_ = new QLineEdit(experiment_box_);
  out_->setText(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                QStringLiteral("/capek-experiments"));
  form->addRow(choice_label_, choice_);
  form->addRow(about_);
  form->addRow(form_);
  form->addRow(out_label_, out_);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(experiment_box_);
  run_->setObjectName(QStringLiteral("runExperiment"));
  abort_ = new QPushButton(experiment_box_);
  abort_->setObjectName(QStringLiteral("abortExperiment"));
  open_ = new QPushButton(experiment_box_);
  open_->setEnabled(false);
  buttons->addWidget(run_);
  buttons->addWidget(abort_);
  buttons->addWidget(open_);
  form->addRow(buttons);
  progress_ = new QProgressBar(experiment_box_);
  progress_->setObjectName(QStringLiteral("experimentProgress"));
  progress_->setRange(0, kProgressSteps);
  progress_->setValue(0);
  phase_ = new QLabel(experiment_box_);
  phase_->setObjectName(QStringLiteral("experimentPhase"));
  form->addRow(progress_);
  form->addRow(phase_);
  summary_ = new QPlainTextEdit(experiment_box_);
  summary_->setReadOnly(true);
  summary_->setMinimumHeight(90);
  form->addRow(summary_);
  layout->addWidget(experiment_box_);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color:#b00000"));
  layout->addWidget(message_);
  layout->addStretch(1);

  connect(move_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!requestMove(pose_->currentText(), &error)) message_->setText(error);
  });
  connect(calibrate_, &QPushButton::clicked, this, &ExperimentsPanel::calibrateRequested);
  connect(choice_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    form_->setProcedure(choice_->currentData().toString().toStdString());
    describe();
    refresh();
  });
  connect(form_, &ExperimentForm::validityChanged, this, &ExperimentsPanel::refresh);
  connect(run_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!requestExperiment(&error)) message_->setText(error);
  });
  connect(abort_, &QPushButton::clicked, facade_, &ControllerFacade::abort_experiment);
  connect(open_, &QPushButton::clicked, this, [this] { QDesktopServices::openUrl(QUrl::fromLocalFile(last_dir_)); });
  connect(facade_, &ControllerFacade::experimentFinished, this,
          [this](bool, const QString& summary, const QString& dir) {
            summary_->setPlainText(summary);
            // A run declined or refused before it wrote anything leaves no folder: the button keeps
            // the last one that exists.
            if (!dir.isEmpty() && QDir(dir).exists()) last_dir_ = dir;
            open_->setEnabled(!last_dir_.isEmpty());
            refresh();
          });
  connect(facade_, &ControllerFacade::updated, this, &ExperimentsPanel::refresh);
  form_->setProcedure(choice_->currentData().toString().toStdString());
  retranslate();
}

void ExperimentsPanel::setOutputRoot(const QString& dir) {
  out_->setText(dir);
}

bool ExperimentsPanel::setExperiment(const QString& name) {
  const int i = choice_->findData(name);
  if (i < 0) return false;
  choice_->setCurrentIndex(i);
  return true;
}

int ExperimentsPanel::progressPermille() const {
  return progress_->value();
}

QString ExperimentsPanel::progressText() const {
  return progress_->text();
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
  // Where, how long, and the target as a ghost in the 3D view while the question is open.
  const QString question = tr("Move the arm to %1 now?").arg(pose) + QStringLiteral("\n\n") +
                           TargetText::describe(*q, facade_->move_duration_s(*q), pose);
  if (!Confirmation::ask(this, tr("Move the robot"), question, *q)) return false;
  message_->clear();
  return facade_->move_to(*q, pose, error);
}

bool ExperimentsPanel::requestExperiment(QString* error) {
  if (!form_->valid()) {
    if (error) *error = form_->firstError();
    return false;
  }
  const QString name = choice_->currentData().toString();
  const QString dir = QDir(out_->text())
                          .filePath(QStringLiteral("%1-%2").arg(
                              name, QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
  // The runner says what it will do (its plan as data: the procedure, whether it moves to its start
  // pose first, the planned duration), worded here; the start pose is the ghost even when the arm
  // is there already.
  std::optional<JointVector> start;
  if (const auto procedure = make_procedure(name.toStdString())) {
    std::string why;
    if (const auto params = experiment_params(*procedure, form_->overrides(), &why))
      start = procedure->start_pose(*params);
  }
  auto confirm = [this, start](const Question& q) {
    const std::optional<JointVector> target = q.target ? q.target : start;
    QString question = Texts::experiment_question(q);
    if (target) question += QStringLiteral("\n\n") + TargetText::describe(*target, q.duration_s);
    if (q.brush_on) question += QLatin1Char('\n') + tr("The brush motor runs during the experiment.");
    return Confirmation::ask(this, tr("Run an experiment"), question + QStringLiteral("\n\n") + tr("Start?"), target);
  };
  if (!facade_->start_experiment(name, form_->overrides(), dir, confirm, error)) return false;
  requested_ = true;
  waiting_shown_ = true;
  message_->clear();
  summary_->setPlainText(tr("Waiting for confirmation…"));
  return true;
}

void ExperimentsPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void ExperimentsPanel::describe() {
  // The procedure's own one-line description (the core's, as `capek experiment --list` prints it;
  // it names its thesis section itself).
  const auto p = make_procedure(choice_->currentData().toString().toStdString());
  const QString name = choice_->currentData().toString();
  about_->setText(p ? Texts::experiment_summary(name, QString::fromStdString(p->summary())) : QString());
}

void ExperimentsPanel::retranslate() {
  motion_box_->setTitle(tr("Motion"));
  pose_label_->setText(tr("Pose"));
  move_->setText(tr("Move…"));
  calibrate_->setText(tr("Calibrate tool…"));
  experiment_box_->setTitle(tr("Experiments (thesis chapter 9)"));
  choice_label_->setText(tr("Experiment"));
  // The title in the operator's language, the id and thesis section as `capek experiment` knows it.
  for (int i = 0; i < choice_->count(); ++i) {
    const QString name = choice_->itemData(i).toString();
    const auto p = make_procedure(name.toStdString());
    choice_->setItemText(i, QStringLiteral("%1 — %2 (%3)").arg(Texts::experiment_title(name), name,
                                                            p ? QString::fromStdString(p->thesis_section()) : QString()));
  }
  out_label_->setText(tr("Output folder"));
  run_->setText(tr("Run…"));
  abort_->setText(tr("Abort"));
  open_->setText(tr("Open output folder"));
  pose_->setToolTip(tr("The named poses (resources/poses.yaml)"));
  calibrate_->setToolTip(tr("Measure the tool's mass and centre of mass (the arm moves, after confirmation)"));
  choice_->setToolTip(tr("The procedures of the thesis's chapter 9"));
  out_->setToolTip(tr("Each run writes a new subfolder here"));
  run_->setToolTip(tr("Shows the experiment's plan and asks before anything moves"));
  abort_->setToolTip(tr("Ends the experiment; the arm holds where it is"));
  open_->setToolTip(tr("The last run's folder"));
  describe();
  refresh();
}

void ExperimentsPanel::refresh() {
  const bool busy = facade_->experiment_busy();
  const bool stopped = facade_->stopped();
  const bool other = facade_->calibration_busy() || facade_->cleaning_busy();  // the session's one activity
  move_->setEnabled(!busy && !stopped && !other);
  run_->setEnabled(!busy && !stopped && !other && form_->valid());
  abort_->setEnabled(busy);
  // The calibration moves the arm: not offered while stopped or while another activity runs (an
  // open wizard has its own Abort).
  calibrate_->setEnabled(!stopped && !busy && !facade_->cleaning_busy());
  choice_->setEnabled(!busy);
  form_->setEnabled(!busy);
  // The runner's fraction (the record's time against the procedure's plan), with its phase
  // beside it; an aborted run keeps the bar where it stopped, a completed one is full. It follows
  // the run from the request on, not from "busy": the worker ends "busy" a moment before the
  // GUI hears that the run finished, and a refresh in between must not drop the bar to 0.
  const double fraction = requested_ ? facade_->experiment_progress() : 0.0;
  progress_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kProgressSteps)));
  progress_->setFormat(tr("%1 %").arg(Texts::number(100 * fraction, 1)));
  if (busy) {
    const QString phase = facade_->experiment_phase_text();
    phase_->setText(phase.isEmpty() ? tr("waiting for confirmation") : tr("Phase: %1").arg(phase));
    if (!phase.isEmpty() && waiting_shown_) {  // confirmed: the run has a phase
      waiting_shown_ = false;
      summary_->setPlainText(tr("Running…"));
    }
  } else {
    phase_->setText(!form_->valid() ? tr("Fix the marked parameter first")
                    : stopped       ? tr("Acknowledge the stop first")
                                    : QString());
  }
  move_->setToolTip(stopped && !busy ? tr("Acknowledge the stop first") : tr("Moves the arm to the pose (asks first)"));
}

}  // namespace capek::console
