#include "clean_panel.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "arm_view.hpp"
#include "confirmation.hpp"
#include "target_text.hpp"
#include "texts.hpp"

namespace capek::console {

// The normal force of the running (or last) cleaning over its last seconds, with the reference
// (dashed) and the limit (red). Reads the facade's history; no state of its own.
class ForceStrip : public QWidget {
 public:
  ForceStrip(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
    setMinimumHeight(90);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  }
  QSize sizeHint() const override { return {300, 90}; }
  void setLines(double reference_n, double limit_n) {
    reference_n_ = reference_n;
    limit_n_ = limit_n;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = QRectF(rect()).adjusted(30, 4, -4, -14);
    p.fillRect(rect(), palette().base());
    p.setPen(palette().mid().color());
    p.drawRect(r);
    const auto& h = facade_->normal_force_history();
    double top = std::max(limit_n_, reference_n_) * 1.15;
    for (const auto& [t, f] : h) top = std::max(top, f * 1.05);
    const double t1 = h.empty() ? kWindowS : h.back().first, t0 = t1 - kWindowS;
    auto x = [&](double t) { return r.left() + (t - t0) / kWindowS * r.width(); };
    auto y = [&](double f) { return r.bottom() - std::clamp(f / top, 0.0, 1.0) * r.height(); };
    p.setPen(palette().text().color());
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    p.setFont(small);
    p.drawText(QRectF(0, r.top() - 2, 28, 14), Qt::AlignRight, QString::number(top, 'f', 0));
    p.drawText(QRectF(0, r.bottom() - 12, 28, 14), Qt::AlignRight, QStringLiteral("0"));
    p.drawText(QRectF(r.left(), r.bottom() + 1, r.width(), 13), Qt::AlignLeft,
               QCoreApplication::translate("capek::console::CleanPanel", "N, last %1 s").arg(static_cast<int>(kWindowS)));
    p.setPen(QPen(QColor(0, 130, 60), 1, Qt::DashLine));
    p.drawLine(QPointF(r.left(), y(reference_n_)), QPointF(r.right(), y(reference_n_)));
    p.setPen(QPen(QColor(200, 30, 30), 1));
    p.drawLine(QPointF(r.left(), y(limit_n_)), QPointF(r.right(), y(limit_n_)));
    QPainterPath path;
    bool first = true;
    for (const auto& [t, f] : h) {
      if (t < t0) continue;
      const QPointF q(x(t), y(f));
      if (first)
        path.moveTo(q);
      else
        path.lineTo(q);
      first = false;
    }
    p.setPen(QPen(QColor(20, 60, 200), 1.3));
    p.drawPath(path);
  }

 private:
  static constexpr double kWindowS = 20;
  ControllerFacade* facade_;
  double reference_n_ = 10, limit_n_ = 30;
};

namespace {
constexpr int kSteps = 1000;

// The panel sits in its dock's scroll area: scroll so that `w` is at the top of what is shown (the
// plan after Preview, the progress once running), once the layout has taken the new texts in.
void bring_into_view(QWidget* panel, QWidget* w) {
  QTimer::singleShot(0, panel, [panel, w] {
    for (QWidget* p = panel->parentWidget(); p; p = p->parentWidget())
      if (auto* scroll = qobject_cast<QScrollArea*>(p)) {
        scroll->verticalScrollBar()->setValue(w->mapTo(panel, QPoint(0, 0)).y() - 6);
        return;
      }
  });
}

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double step, int decimals) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(QString::fromLatin1(name));
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setMaximumWidth(90);
  return s;
}
}  // namespace

CleanPanel::CleanPanel(ControllerFacade* facade, ArmView* arm, QWidget* parent)
    : QWidget(parent), facade_(facade), arm_(arm) {
  setObjectName(QStringLiteral("cleanPanel"));
  auto* layout = new QVBoxLayout(this);

  shoe_box_ = new QGroupBox(this);
  auto* sl = new QGridLayout(shoe_box_);
  shoe_label_ = new QLabel(shoe_box_);
  shoe_name_ = new QLabel(shoe_box_);
  shoe_name_->setObjectName(QStringLiteral("cleanShoeName"));
  shoe_name_->setWordWrap(true);
  builtin_ = new QPushButton(shoe_box_);
  builtin_->setObjectName(QStringLiteral("cleanBuiltinShoe"));
  open_ = new QPushButton(shoe_box_);
  open_->setObjectName(QStringLiteral("cleanOpenShoe"));
  shoe_error_ = new QLabel(shoe_box_);
  shoe_error_->setObjectName(QStringLiteral("cleanShoeError"));
  shoe_error_->setWordWrap(true);
  shoe_error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  shoe_error_->setStyleSheet(QStringLiteral("color:#b00000"));
  auto* shoe_buttons = new QHBoxLayout;
  shoe_buttons->addStretch(1);
  shoe_buttons->addWidget(builtin_);
  shoe_buttons->addWidget(open_);
  sl->addWidget(shoe_label_, 0, 0);
  sl->addWidget(shoe_name_, 0, 1);
  sl->addLayout(shoe_buttons, 0, 2);
  sl->addWidget(shoe_error_, 1, 0, 1, 3);
  sl->setColumnStretch(1, 1);
  layout->addWidget(shoe_box_);

  settings_box_ = new QGroupBox(this);
  auto* form = new QGridLayout(settings_box_);
  force_ = spin(settings_box_, "cleanForce", 1, 30, 1, 1);
  limit_ = spin(settings_box_, "cleanForceLimit", 5, 150, 5, 0);
  speed_ = spin(settings_box_, "cleanSpeed", 5, 200, 5, 0);
  spacing_ = spin(settings_box_, "cleanSpacing", 10, 200, 5, 0);
  force_label_ = new QLabel(settings_box_);
  limit_label_ = new QLabel(settings_box_);
  speed_label_ = new QLabel(settings_box_);
  spacing_label_ = new QLabel(settings_box_);
  form->addWidget(force_label_, 0, 0);
  form->addWidget(force_, 0, 1);
  form->addWidget(limit_label_, 0, 2);
  form->addWidget(limit_, 0, 3);
  form->addWidget(speed_label_, 1, 0);
  form->addWidget(speed_, 1, 1);
  form->addWidget(spacing_label_, 1, 2);
  form->addWidget(spacing_, 1, 3);
  form->setColumnStretch(1, 1);
  form->setColumnStretch(3, 1);
  layout->addWidget(settings_box_);

  shift_box_ = new QGroupBox(this);
  auto* shl = new QGridLayout(shift_box_);
  dx_ = spin(shift_box_, "cleanShiftX", -1000 * kMaxShoeShiftM, 1000 * kMaxShoeShiftM, 5, 0);
  dy_ = spin(shift_box_, "cleanShiftY", -1000 * kMaxShoeShiftM, 1000 * kMaxShoeShiftM, 5, 0);
  dz_ = spin(shift_box_, "cleanShiftZ", -1000 * kMaxShoeShiftM, 1000 * kMaxShoeShiftM, 5, 0);
  yaw_ = spin(shift_box_, "cleanShiftYaw", -kMaxShoeShiftYawDeg, kMaxShoeShiftYawDeg, 1, 0);
  dx_label_ = new QLabel(shift_box_);
  dy_label_ = new QLabel(shift_box_);
  dz_label_ = new QLabel(shift_box_);
  yaw_label_ = new QLabel(shift_box_);
  int cell = 0;
  for (auto [label, box] : {std::pair{dx_label_, dx_}, std::pair{dy_label_, dy_}, std::pair{dz_label_, dz_},
                            std::pair{yaw_label_, yaw_}}) {
    shl->addWidget(label, cell / 2, 2 * (cell % 2));
    shl->addWidget(box, cell / 2, 2 * (cell % 2) + 1);
    ++cell;
  }
  shl->setColumnStretch(1, 1);
  shl->setColumnStretch(3, 1);
  shift_note_ = new QLabel(shift_box_);
  shift_note_->setWordWrap(true);
  shift_note_->setStyleSheet(QStringLiteral("color:#555"));
  shl->addWidget(shift_note_, 2, 0, 1, 4);
  layout->addWidget(shift_box_);

  run_box_ = new QGroupBox(this);
  auto* rl = new QVBoxLayout(run_box_);
  auto* out_row = new QHBoxLayout;
  out_label_ = new QLabel(run_box_);
  out_ = new QLineEdit(run_box_);
  out_->setObjectName(QStringLiteral("cleanOutput"));
  out_->setText(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                QStringLiteral("/capek-experiments"));
  out_row->addWidget(out_label_);
  out_row->addWidget(out_, 1);
  auto* buttons = new QHBoxLayout;
  preview_button_ = new QPushButton(run_box_);
  preview_button_->setObjectName(QStringLiteral("cleanPreview"));
  run_ = new QPushButton(run_box_);
  run_->setObjectName(QStringLiteral("cleanRun"));
  abort_ = new QPushButton(run_box_);
  abort_->setObjectName(QStringLiteral("cleanAbort"));
  buttons->addWidget(preview_button_);
  buttons->addWidget(run_);
  buttons->addWidget(abort_);
  rl->addLayout(buttons);
  rl->addLayout(out_row);
  message_ = new QLabel(run_box_);
  message_->setObjectName(QStringLiteral("cleanMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color:#b00000"));
  rl->addWidget(message_);
  plan_ = new QLabel(run_box_);
  plan_->setObjectName(QStringLiteral("cleanPlan"));
  plan_->setWordWrap(true);
  rl->addWidget(plan_);
  strokes_list_ = new QPlainTextEdit(run_box_);
  strokes_list_->setObjectName(QStringLiteral("cleanStrokes"));
  strokes_list_->setReadOnly(true);
  strokes_list_->setMaximumHeight(110);
  strokes_list_->setLineWrapMode(QPlainTextEdit::NoWrap);
  stroke_ = new QLabel(run_box_);
  stroke_->setObjectName(QStringLiteral("cleanStroke"));
  stroke_->setWordWrap(true);
  rl->addWidget(stroke_);
  stroke_bar_ = new QProgressBar(run_box_);
  stroke_bar_->setObjectName(QStringLiteral("cleanStrokeProgress"));
  stroke_bar_->setRange(0, kSteps);
  rl->addWidget(stroke_bar_);
  overall_label_ = new QLabel(run_box_);
  rl->addWidget(overall_label_);
  overall_bar_ = new QProgressBar(run_box_);
  overall_bar_->setObjectName(QStringLiteral("cleanOverallProgress"));
  overall_bar_->setRange(0, kSteps);
  rl->addWidget(overall_bar_);
  force_now_ = new QLabel(run_box_);
  force_now_->setObjectName(QStringLiteral("cleanForceNow"));
  force_now_->setWordWrap(true);
  rl->addWidget(force_now_);
  strip_ = new ForceStrip(facade_, run_box_);
  rl->addWidget(strip_);
  coverage_ = new QLabel(run_box_);
  coverage_->setObjectName(QStringLiteral("cleanCoverage"));
  coverage_->setWordWrap(true);
  rl->addWidget(coverage_);
  summary_ = new QPlainTextEdit(run_box_);
  summary_->setObjectName(QStringLiteral("cleanSummary"));
  summary_->setReadOnly(true);
  summary_->setMinimumHeight(120);
  rl->addWidget(summary_);
  rl->addWidget(strokes_list_);  // the plan's strokes, for reference, below what changes
  layout->addWidget(run_box_);
  layout->addStretch(1);

  setSettings(CleaningSettings{});
  useBuiltinShoe();

  connect(builtin_, &QPushButton::clicked, this, &CleanPanel::useBuiltinShoe);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a shoe file"), QString(),
                                                      tr("Shoe files (*.yaml *.yml);;All files (*)"));
    if (file.isEmpty()) return;
    QString error;
    openShoeFile(file, &error);  // shown in the panel
  });
  connect(preview_button_, &QPushButton::clicked, this, [this] {
    QString error;
    requestPreview(&error);  // the reason is shown in the panel
  });
  connect(run_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!requestRun(&error)) message_->setText(error);
  });
  connect(abort_, &QPushButton::clicked, this, &CleanPanel::requestAbort);
  connect(facade_, &ControllerFacade::updated, this, &CleanPanel::refresh);
  connect(facade_, &ControllerFacade::cleaningFinished, this, &CleanPanel::finished);
  // The run's plan is made: its strokes in the list and the 3D view, the coverage from here.
  connect(facade_, &ControllerFacade::cleaningStarted, this, [this] {
    if (const auto plan = facade_->cleaning_plan()) {
      showPlan(*plan);
      if (arm_) arm_->setCleaningPlan(plan);
    }
    if (arm_) arm_->setCoverageShown(true);
    refresh();
  });
  // The touches found the shoe: its strokes where it is, in the list and the 3D view.
  connect(facade_, &ControllerFacade::cleaningReplanned, this, [this] {
    if (const auto plan = facade_->cleaning_plan()) {
      showPlan(*plan);
      if (arm_) arm_->setCleaningPlan(plan);
    }
  });
  for (QDoubleSpinBox* s : {force_, limit_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this] { strip_->setLines(force_->value(), limit_->value()); });
  retranslate();
}

void CleanPanel::useBuiltinShoe() {
  shoe_ = std::shared_ptr<const ShoeDescription>(&builtin_shoe(), [](const ShoeDescription*) {});
  shoe_errors_.clear();
  showShoeErrors();
  preview_.reset();
  plan_reason_ = {};
  if (arm_) arm_->setCleaningPlan(nullptr);
  if (arm_) arm_->setIncomingShoe(std::nullopt);
  retranslate();
}

bool CleanPanel::openShoeFile(const QString& path, QString* error) {
  auto loaded = load_shoe_yaml_file(path.toStdString());
  if (!loaded.ok()) {
    shoe_error_file_ = QFileInfo(path).fileName();
    shoe_errors_ = loaded.errors;
    showShoeErrors();
    if (error) *error = Texts::config_errors(loaded.errors).trimmed();
    return false;
  }
  shoe_ = std::make_shared<const ShoeDescription>(std::move(*loaded.value));
  shoe_errors_.clear();
  showShoeErrors();
  preview_.reset();
  plan_reason_ = {};
  if (arm_) arm_->setCleaningPlan(nullptr);
  if (arm_) arm_->setIncomingShoe(std::nullopt);
  retranslate();
  return true;
}

void CleanPanel::showShoeErrors() {
  shoe_error_->setText(shoe_errors_.empty() ? QString()
                                            : tr("Cannot use %1:\n%2")
                                                  .arg(shoe_error_file_, Texts::config_errors(shoe_errors_).trimmed()));
  shoe_error_->setVisible(!shoe_errors_.empty());
}

CleaningSettings CleanPanel::settings() const {
  CleaningSettings s;
  s.force_n = force_->value();
  s.force_limit_n = limit_->value();
  s.stroke_speed_m_s = speed_->value() / 1000;
  s.stroke_spacing_m = spacing_->value() / 1000;
  return s;
}

void CleanPanel::setSettings(const CleaningSettings& s) {
  force_->setValue(s.force_n);
  limit_->setValue(s.force_limit_n);
  speed_->setValue(1000 * s.stroke_speed_m_s);
  spacing_->setValue(1000 * s.stroke_spacing_m);
}

ControllerFacade::ShoeShift CleanPanel::shift() const {
  ControllerFacade::ShoeShift s;
  s.m = Eigen::Vector3d(dx_->value(), dy_->value(), dz_->value()) / 1000;
  s.yaw_rad = deg_to_rad(yaw_->value());
  return s;
}

void CleanPanel::setShift(const ControllerFacade::ShoeShift& s) {
  dx_->setValue(1000 * s.m.x());
  dy_->setValue(1000 * s.m.y());
  dz_->setValue(1000 * s.m.z());
  yaw_->setValue(rad_to_deg(s.yaw_rad));
}

void CleanPanel::setOutputRoot(const QString& dir) {
  out_->setText(dir);
}

// The plan is made off the GUI thread; showPreview() shows it when it is there.
bool CleanPanel::requestPreview(QString* error) {
  QPointer<CleanPanel> self(this);
  const bool planning = facade_->plan_cleaning_async(
      *shoe_, settings(),
      [self](std::optional<CleaningPlan> plan, const Phrase& why) {
        if (self) self->showPreview(std::move(plan), why);
      },
      error);
  if (!planning) {
    if (error) message_->setText(*error);
    refresh();
    return false;
  }
  message_->clear();
  plan_->setText(tr("Planning the strokes…"));
  refresh();
  return true;
}

void CleanPanel::showPreview(std::optional<CleaningPlan> plan, const Phrase& why) {
  if (arm_) {
    // Where the shoe will stand once the run starts (the cell gets it then), when not there already.
    CellSettings incoming = facade_->shown_cell();
    incoming.shoe_present = true;
    incoming.shoe_pose = shoe_->pose;
    incoming.shoe_parts = shoe_->primitives;
    const auto s = facade_->simulated() ? shift() : ControllerFacade::ShoeShift{};
    incoming.shoe_shift_m = s.m;
    incoming.shoe_shift_yaw_rad = s.yaw_rad;
    arm_->setIncomingShoe(incoming);
  }
  if (!plan) {
    preview_.reset();
    plan_reason_ = why;
    if (arm_) arm_->setCleaningPlan(nullptr);
    retranslate();
    bring_into_view(this, preview_button_);
    Q_EMIT previewShown(false);
    return;
  }
  plan_reason_ = {};
  preview_ = std::make_shared<const CleaningPlan>(std::move(*plan));
  if (arm_) {
    arm_->setCleaningPlan(preview_);
    arm_->setCoverageShown(false);
  }
  showPlan(*preview_);
  refresh();
  bring_into_view(this, preview_button_);
  Q_EMIT previewShown(true);
}

void CleanPanel::showPlan(const CleaningPlan& plan) {
  QString text = tr("%1 strokes, %2 (estimated), on %3")
                     .arg(plan.strokes.size())
                     .arg(Texts::about_duration(plan.estimated_s),
                          shoe_->source == "built-in" ? tr("the built-in shoe") : QString::fromStdString(shoe_->name));
  if (plan.located)
    text += QStringLiteral("\n") + tr("Planned where the touches found the shoe.");
  else if (!plan.probes.empty())
    text += QStringLiteral("\n") + tr("First %1 touches find where the shoe really is; the strokes are then planned there.")
                                       .arg(plan.probes.size());
  if (arm_ && arm_->incomingShoeShown() && !facade_->cleaning_busy())
    text += QStringLiteral("\n") + tr("The shoe is set down where it is shown in blue when the run starts.");
  plan_->setText(text);
  QStringList lines;
  for (std::size_t k = 0; k < plan.strokes.size(); ++k) {
    const Stroke& st = plan.strokes[k];
    lines << tr("%1. %2 (%3, %4 s)")
                 .arg(k + 1)
                 .arg(Texts::stroke(st.name), Texts::region(st.region))
                 .arg(st.duration_s(), 0, 'f', 0);
  }
  strokes_list_->setPlainText(lines.join(QLatin1Char('\n')));
}

bool CleanPanel::requestRun(QString* error) {
  const QString dir = QDir(out_->text())
                          .filePath(QStringLiteral("clean-shoe-%1").arg(
                              QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
  std::optional<ControllerFacade::ShoeShift> shift;
  if (facade_->simulated()) shift = this->shift();
  const CleaningSettings s = settings();
  QPointer<CleanPanel> self(this);
  auto ask = [self, force = s.force_n](const Question& q) { return self && self->ask(q, force); };
  if (!facade_->start_cleaning(*shoe_, s, shift, dir, ask, error)) {
    if (error) message_->setText(*error);
    return false;
  }
  run_force_n_ = s.force_n;
  last_dir_ = dir;
  has_result_ = false;
  message_->clear();
  plan_->setText(tr("Planning the strokes…"));
  summary_->setPlainText(tr("Running…"));
  strip_->setLines(s.force_n, s.force_limit_n);
  refresh();
  bring_into_view(this, stroke_);
  return true;
}

void CleanPanel::requestAbort() {
  facade_->abort_cleaning();
}

// The run's question, worded here (the core's Question is typed), with the arm's first target as
// a ghost in the 3D view while it is open.
bool CleanPanel::ask(const Question& q, double force_n) {
  QString stroke_name;
  if (const auto plan = facade_->cleaning_plan(); plan && q.pose >= 0 && q.pose < static_cast<int>(plan->strokes.size()))
    stroke_name = Texts::stroke(plan->strokes[static_cast<std::size_t>(q.pose)].name);
  if (arm_) arm_->setTargetPose(q.target);
  const QString title =
      q.kind == Question::Kind::ResumeCleaning ? tr("Resume the cleaning?") : tr("Clean the shoe?");
  QString question = Texts::cleaning_question(q, force_n, stroke_name);
  // The first target's joints too (the cleaning's wording names the time already).
  if (q.target) question += QLatin1Char('\n') + tr("First target: %1").arg(TargetText::joints_deg(*q.target));
  const bool yes = Confirmation::ask(this, title, question);
  if (arm_) arm_->setTargetPose(std::nullopt);
  return yes;
}

void CleanPanel::finished() {
  has_result_ = true;
  const auto& r = facade_->cleaning_result();
  if (!r.out_dir.isEmpty()) last_dir_ = r.out_dir;
  summary_->setPlainText(resultText());
  refresh();
}

QString CleanPanel::resultText() const {
  const auto& r = facade_->cleaning_result();
  if (r.refused) return tr("Refused: %1").arg(Texts::activity_note(r.why));
  if (r.aborted && r.strokes == 0) return tr("Aborted before it started: %1").arg(Texts::activity_note(r.why));
  auto number = [](double v, int decimals) {
    return std::isfinite(v) ? Texts::number(v, decimals) : QStringLiteral("—");
  };
  QStringList lines;
  if (r.completed)
    lines << tr("Completed: %1 of %2 strokes brushed.").arg(r.strokes_completed).arg(r.strokes);
  else if (r.aborted)
    lines << tr("Aborted in stroke %1 of %2: %3").arg(r.stopped_in + 1).arg(r.strokes).arg(Texts::activity_note(r.why));
  else
    lines << tr("Not completed (stroke %1 of %2): %3").arg(r.stopped_in + 1).arg(r.strokes).arg(Texts::activity_note(r.why));
  if (r.resumes > 0) lines << tr("Resumed after a stop: %1×").arg(r.resumes);
  if (r.located)
    lines << tr("Shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS); the strokes planned there.")
                 .arg(number(1000 * r.found_shift_m.x(), 1), number(1000 * r.found_shift_m.y(), 1),
                      number(1000 * r.found_shift_m.z(), 1), number(r.found_yaw_deg, 1), number(r.fit_rms_mm, 2));
  lines << tr("Normal-force RMS error: %1 N (target ≤ 1 N)").arg(number(r.rms_error_n, 2));
  lines << tr("Largest contact force: %1 N").arg(number(r.max_force_n, 1));
  lines << tr("Upper brushed: %1 % (target ≥ 95 %)").arg(number(100 * r.coverage, 1));
  lines << tr("Duration: %1 s (estimated %2 s)").arg(number(r.duration_s, 1), number(r.estimated_s, 0));
  lines << (r.truth ? tr("Forces from the physics (the simulated contact force).")
                    : tr("Forces from the controller's estimate (its wrench along the planned normal)."));
  if (!r.out_dir.isEmpty()) lines << tr("Files in %1: %2").arg(r.out_dir, r.files.join(QStringLiteral(", ")));
  if (!r.figure_error.isEmpty()) lines << tr("Figures: %1").arg(r.figure_error);
  return lines.join(QLatin1Char('\n'));
}

QString CleanPanel::planText() const {
  return plan_->text();
}
QString CleanPanel::message() const {
  return message_->text();
}
QString CleanPanel::summary() const {
  return summary_->toPlainText();
}
QString CleanPanel::strokeText() const {
  return stroke_->text();
}
int CleanPanel::strokePermille() const {
  return stroke_bar_->value();
}
int CleanPanel::overallPermille() const {
  return overall_bar_->value();
}
QString CleanPanel::forceText() const {
  return force_now_->text();
}
QString CleanPanel::coverageText() const {
  return coverage_->text();
}

void CleanPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void CleanPanel::retranslate() {
  shoe_box_->setTitle(tr("Shoe"));
  shoe_label_->setText(tr("Shoe"));
  const bool builtin = shoe_ && shoe_->source == "built-in";
  if (shoe_)
    shoe_name_->setText(builtin ? tr("built-in")  // its file's name, "builtin", says nothing more
                                : tr("%1 (%2)").arg(QString::fromStdString(shoe_->name),
                                                    QFileInfo(QString::fromStdString(shoe_->source)).fileName()));
  builtin_->setText(tr("Built-in"));
  open_->setText(tr("Open…"));
  settings_box_->setTitle(tr("Brushing"));
  force_label_->setText(tr("Force [N]"));
  limit_label_->setText(tr("Limit [N]"));
  speed_label_->setText(tr("Speed [mm/s]"));
  spacing_label_->setText(tr("Spacing [mm]"));
  force_label_->setToolTip(tr("The normal force the brush presses with, 1–30 N"));
  limit_label_->setToolTip(tr("Above this force the arm stops (latched)"));
  speed_label_->setToolTip(tr("The roller's speed along a stroke"));
  spacing_label_->setToolTip(tr("The distance between neighbouring strokes"));
  shift_box_->setTitle(tr("Shoe shift (simulated cell)"));
  dx_label_->setText(tr("dx [mm]"));
  dy_label_->setText(tr("dy [mm]"));
  dz_label_->setText(tr("dz [mm]"));
  yaw_label_->setText(tr("yaw [°]"));
  shift_note_->setText(facade_->simulated()
                           ? tr("Where the shoe really stands against where the plan expects it: the plan does not "
                                "know the shift; the touches find the shoe and the force its surface.")
                           : tr("Only with the embedded simulated cell: on the robot the shoe is where it stands."));
  run_box_->setTitle(tr("Clean the shoe"));
  out_label_->setText(tr("Output folder"));
  preview_button_->setText(tr("Preview"));
  preview_button_->setToolTip(tr("Plan the strokes and show them in the 3D view; nothing moves"));
  builtin_->setToolTip(tr("The built-in test shoe"));
  open_->setToolTip(tr("A shoe description (YAML) or a scanned mesh"));
  out_->setToolTip(tr("Each cleaning writes a new subfolder here"));
  abort_->setToolTip(tr("Ends the cleaning; the arm holds where it is"));
  for (QLabel* l : {dx_label_, dy_label_, dz_label_, yaw_label_})
    l->setToolTip(tr("Moves the simulated shoe away from where the plan expects it"));
  run_->setText(tr("Run…"));
  abort_->setText(tr("Abort"));
  overall_label_->setText(tr("Overall"));
  showShoeErrors();
  if (!plan_reason_.empty())
    plan_->setText(tr("The plan cannot be made: %1").arg(Texts::phrase(plan_reason_)));
  else if (preview_ && !facade_->cleaning_busy())
    showPlan(*preview_);
  else if (!preview_ && !facade_->cleaning_plan())
    plan_->setText(tr("Preview plans the strokes (nothing moves)."));
  if (has_result_) summary_->setPlainText(resultText());
  refresh();
}

void CleanPanel::refresh() {
  const bool busy = facade_->cleaning_busy();
  const bool stopped = facade_->stopped();
  const bool other = facade_->experiment_busy() || facade_->calibration_busy();
  for (QWidget* w : std::initializer_list<QWidget*>{shoe_box_, settings_box_, out_})
    w->setEnabled(!busy);
  shift_box_->setEnabled(!busy && facade_->simulated());
  for (QWidget* w : std::initializer_list<QWidget*>{dx_, dy_, dz_, yaw_}) w->setEnabled(facade_->simulated());
  const bool planning = facade_->cleaning_planning();
  preview_button_->setEnabled(!busy && !planning);
  run_->setEnabled(!busy && !stopped && !other && !planning);
  run_->setToolTip(stopped && !busy ? tr("Acknowledge the stop first") : tr("Brushes the shoe (asks first)"));
  abort_->setEnabled(busy);
  message_->setVisible(!message_->text().isEmpty());
  const auto& p = facade_->cleaning_progress();
  const bool shown = busy || has_result_;
  // The run's part shows once there is a run (Preview alone shows the plan).
  for (QWidget* w : std::initializer_list<QWidget*>{stroke_, stroke_bar_, overall_label_, overall_bar_, force_now_,
                                                    strip_, coverage_, summary_})
    w->setVisible(shown);
  if (!shown) return;
  const auto plan = facade_->cleaning_plan();
  // Confirmed once the run reports a phase; until its first stroke's fraction it is on the way to it.
  const int k = p.stroke >= 0 ? p.stroke : (p.phase.isEmpty() ? -1 : 0);
  if (busy && planning) {
    stroke_->setText(tr("Planning the strokes…"));
  } else if (busy && p.touch >= 0 && p.stroke < 0) {
    QString text = tr("Finding the shoe: touch %1 of %2 (the brush still)").arg(p.touch + 1).arg(p.touches);
    if (stopped) text += QStringLiteral("\n") + tr("Stopped: acknowledge to be asked whether to resume from it");
    stroke_->setText(text);
  } else if (busy && k < 0) {
    stroke_->setText(tr("Waiting for confirmation"));
  } else if (k >= 0) {
    const QString name = plan && k < static_cast<int>(plan->strokes.size())
                             ? Texts::stroke(plan->strokes[static_cast<std::size_t>(k)].name)
                             : QString();
    QString text = tr("Stroke %1 of %2: %3").arg(k + 1).arg(p.strokes).arg(name);
    if (busy && stopped) text += QStringLiteral("\n") + tr("Stopped: acknowledge to be asked whether to resume from it");
    stroke_->setText(text);
  } else {
    stroke_->clear();  // a run that ended before its first stroke: its reason is in the summary
  }
  stroke_bar_->setValue(static_cast<int>(std::lround(std::clamp(p.stroke_fraction, 0.0, 1.0) * kSteps)));
  stroke_bar_->setFormat(tr("%1 %").arg(100 * p.stroke_fraction, 0, 'f', 0));
  overall_bar_->setValue(static_cast<int>(std::lround(std::clamp(p.overall, 0.0, 1.0) * kSteps)));
  overall_bar_->setFormat(tr("%1 %").arg(Texts::number(100 * p.overall, 1)));
  if (std::isfinite(p.normal_force_n))
    force_now_->setText(tr("Normal force: %1 N (reference %2 N; %3)")
                            .arg(Texts::number(p.normal_force_n, 1))
                            .arg(run_force_n_, 0, 'f', 0)
                            .arg(p.force_truth ? tr("the simulated contact force") : tr("the controller's estimate")));
  const int cells = static_cast<int>(facade_->coverage_cells().size());
  double area = 0, brushed = 0;
  const auto& c = facade_->coverage_cells();
  const auto& b = facade_->coverage_brushed();
  for (std::size_t i = 0; i < c.size(); ++i) {
    area += c[i].area_m2;
    if (i < b.size() && b[i]) brushed += c[i].area_m2;
  }
  coverage_->setText(tr("Coverage: %1 % of the upper (%2 of %3 cells brushed; green in the 3D view)")
                         .arg(Texts::number(area > 0 ? 100 * brushed / area : 0.0, 1))
                         .arg(facade_->coverage_brushed_count())
                         .arg(cells));
  strip_->update();
}

}  // namespace capek::console
