#include "settings_editor.hpp"

#include "texts.hpp"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <optional>

#include "controller_facade.hpp"
#include "language.hpp"
#include "record/meta_json.hpp"

namespace capek::console {
namespace {

// A field's number as the operator types it: a decimal point always, and in Czech the decimal
// comma too ("0,5"); never a thousands separator ("1,000" is not a number, rather than 1 or 1000).
std::optional<double> parse_field(const QString& text, bool comma_too) {
  QLocale c = QLocale::c();
  c.setNumberOptions(QLocale::RejectGroupSeparator);
  bool ok = false;
  double v = c.toDouble(text, &ok);
  if (!ok && comma_too && !text.contains(QLatin1Char('.'))) v = c.toDouble(QString(text).replace(QLatin1Char(','), QLatin1Char('.')), &ok);
  if (!ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool language_writes_comma() {
  return Language::locale().decimalPoint() == QLatin1Char(',');
}

// The shortest text that reads back as the same double: what Apply sends is what the loop runs
// with, and a language switch never rounds what the operator typed (1234.5678 stays so).
QString field_text(double v) {
  return Language::locale().toString(v, 'g', QLocale::FloatingPointShortest);
}

const char* const kRows[] = {"stiffness", "kp", "virtual_mass", "damping_ratio", "force_reference"};
constexpr int kCounts[] = {6, 7, 6, 6, 6};
const char* const kAxes[] = {"x", "y", "z", "rx", "ry", "rz"};

double* value_of(ControllerSettings& s, const QString& key, int i) {
  if (key == QLatin1String("stiffness")) return &s.stiffness[i];
  if (key == QLatin1String("kp")) return &s.kp[i];
  if (key == QLatin1String("virtual_mass")) return &s.virtual_mass[i];
  if (key == QLatin1String("damping_ratio")) return &s.damping_ratio[i];
  return &s.force_reference[i];
}

// A number as the operator reads it: no exponent below 10^9, thousands apart ("1 000 000") with
// a no-break space (a list line never breaks inside a number).
QString operator_number(double v) {
  QString t = std::abs(v) < 1e9 && v == std::round(v) ? QString::number(v, 'f', 0) : QString::number(v, 'g', 6);
  if (t.contains(QLatin1Char('e'))) return t;
  const int sign = t.startsWith(QLatin1Char('-')) ? 1 : 0;
  int end = t.indexOf(QLatin1Char('.'));
  if (end < 0) end = t.size();
  if (end - sign >= 5)
    for (int at = end - 3; at > sign; at -= 3) t.insert(at, QChar(0x00A0));
  return t;
}

}  // namespace

SettingsEditor::SettingsEditor(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);

  // The previous session's file, offered, never loaded by itself.
  offer_ = new QFrame(this);
  offer_->setObjectName(QStringLiteral("lastFileOffer"));
  offer_->setFrameShape(QFrame::StyledPanel);
  offer_->setStyleSheet(QStringLiteral("QFrame#lastFileOffer{background:#fff6d6;border:1px solid #d8c070}"));
  // The name above its buttons, and never wider than the dock: a long name is cut (the tooltip
  // has the whole path) rather than widen the editor past a narrow dock.
  auto* offer_column = new QVBoxLayout(offer_);
  offer_column->setContentsMargins(6, 3, 6, 3);
  offer_column->setSpacing(2);
  auto* offer_row = new QHBoxLayout;
  offer_label_ = new QLabel(offer_);
  offer_label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  // No word wrap outside the fields' scroll area: a height-for-width layout makes the dock's
  // scroll area size the editor to its whole preferred height, and the buttons scroll away.
  offer_load_ = new QPushButton(offer_);
  offer_load_->setObjectName(QStringLiteral("offerLoad"));
  offer_dismiss_ = new QPushButton(offer_);
  offer_dismiss_->setObjectName(QStringLiteral("offerDismiss"));
  offer_column->addWidget(offer_label_);
  offer_row->addStretch(1);
  offer_row->addWidget(offer_load_);
  offer_row->addWidget(offer_dismiss_);
  offer_column->addLayout(offer_row);
  offer_->hide();
  layout->addWidget(offer_);

  // The fields scroll on their own: whatever the dock's height, the buttons below stay in view.
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName(QStringLiteral("editorFields"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumHeight(120);
  box_ = new QGroupBox;
  auto* grid = new QGridLayout(box_);
  grid->setHorizontalSpacing(3);
  mode_label_ = new QLabel(box_);
  mode_ = new QComboBox(box_);
  mode_->setObjectName(QStringLiteral("mode"));
  mode_->addItem(QString(), static_cast<int>(ComplianceMode::Thesis));
  mode_->addItem(QString(), static_cast<int>(ComplianceMode::Robust));
  grid->addWidget(mode_label_, 0, 0);
  grid->addWidget(mode_, 0, 1, 1, 6);
  for (int r = 0; r < 5; ++r) addRow(grid, r + 1, QString::fromLatin1(kRows[r]), kCounts[r]);
  auto* inner = new QWidget;
  auto* inner_layout = new QVBoxLayout(inner);
  inner_layout->setContentsMargins(0, 0, 0, 0);
  inner_layout->addWidget(box_);
  fingerprint_ = new QLabel(inner);  // wraps: in the scroll area, where that costs nothing
  fingerprint_->setObjectName(QStringLiteral("fingerprint"));
  fingerprint_->setWordWrap(true);
  inner_layout->addWidget(fingerprint_);
  inner_layout->addStretch(1);
  scroll->setWidget(inner);
  layout->addWidget(scroll, 1);

  problems_title_ = new QLabel(this);
  problems_title_->setStyleSheet(QStringLiteral("color:#b00000;font-weight:bold"));
  problems_ = new QListWidget(this);
  problems_->setObjectName(QStringLiteral("problemList"));
  problems_->setStyleSheet(QStringLiteral("QListWidget{color:#b00000}"));
  problems_->setWordWrap(true);
  problems_->setSelectionMode(QAbstractItemView::NoSelection);
  layout->addWidget(problems_title_);
  layout->addWidget(problems_);
  applied_ = new QLabel(this);
  applied_->setObjectName(QStringLiteral("appliedAt"));
  layout->addWidget(applied_);
  auto* buttons = new QGridLayout;  // two by two: the dock may be narrow (1280 px windows)
  apply_ = new QPushButton(this);
  apply_->setObjectName(QStringLiteral("apply"));
  revert_ = new QPushButton(this);
  revert_->setObjectName(QStringLiteral("revert"));
  load_ = new QPushButton(this);
  load_->setObjectName(QStringLiteral("load"));
  save_ = new QPushButton(this);
  save_->setObjectName(QStringLiteral("save"));
  buttons->addWidget(apply_, 0, 0);
  buttons->addWidget(revert_, 0, 1);
  buttons->addWidget(load_, 1, 0);
  buttons->addWidget(save_, 1, 1);
  layout->addLayout(buttons);

  connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this, &SettingsEditor::revalidate);
  connect(apply_, &QPushButton::clicked, this, &SettingsEditor::apply);
  connect(revert_, &QPushButton::clicked, this, [this] { showSettings(facade_->active_settings()); });
  connect(load_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load controller settings"), QString(),
                                                      tr("YAML (*.yaml *.yml);;All files (*)"));
    QString error;
    if (!path.isEmpty() && !loadFile(path, &error)) QMessageBox::warning(this, tr("Load controller settings"), error);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save controller settings"),
                                                      QStringLiteral("controller.yaml"), tr("YAML (*.yaml *.yml)"));
    QString error;
    if (!path.isEmpty() && !saveFile(path, &error)) QMessageBox::warning(this, tr("Save controller settings"), error);
  });
  connect(offer_load_, &QPushButton::clicked, this, [this] {
    QString error;
    const QString path = offered_;
    if (!loadFile(path, &error)) QMessageBox::warning(this, tr("Load controller settings"), error);
  });
  connect(offer_dismiss_, &QPushButton::clicked, this, [this] {
    offered_.clear();
    offer_->hide();
  });
  connect(facade_, &ControllerFacade::updated, this, &SettingsEditor::refreshFingerprint);
  showSettings(facade_->active_settings());
  retranslate();
}

void SettingsEditor::addRow(QGridLayout* grid, int row, const QString& key, int count) {
  auto* label = new QLabel(box_);
  row_labels_.push_back(label);
  grid->addWidget(label, row * 2 - 1, 0, 1, 7);
  for (int i = 0; i < count; ++i) {
    auto* e = new QLineEdit(box_);
    e->setObjectName(QStringLiteral("%1_%2").arg(key).arg(i));
    e->setMinimumWidth(36);
    grid->addWidget(e, row * 2, i);
    fields_.push_back({key, i, e});
    connect(e, &QLineEdit::textEdited, this, &SettingsEditor::revalidate);
  }
}

QLineEdit* SettingsEditor::field(const QString& key, int index) const {
  for (const Field& f : fields_)
    if (f.key == key && f.index == index) return f.edit;
  return nullptr;
}

QStringList SettingsEditor::problems() const {
  QStringList out;
  for (int i = 0; i < problems_->count(); ++i) out << problems_->item(i)->text();
  return out;
}

QString SettingsEditor::problemText() const {
  return problems().join(QLatin1Char('\n'));
}

QString SettingsEditor::appliedText() const {
  return applied_->text();
}

void SettingsEditor::offerLastFile(const QString& path) {
  offered_ = path;
  offer_->setVisible(!path.isEmpty());
  retranslate();
}

QString SettingsEditor::offeredFile() const {
  return offered_;
}

void SettingsEditor::showSettings(const ControllerSettings& s) {
  edited_ = s;
  mode_->blockSignals(true);
  mode_->setCurrentIndex(s.mode == ComplianceMode::Thesis ? 0 : 1);
  mode_->blockSignals(false);
  ControllerSettings copy = s;
  for (Field& f : fields_) f.edit->setText(field_text(*value_of(copy, f.key, f.index)));
  fields_comma_ = language_writes_comma();
  revalidate();
}

void SettingsEditor::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    // The fields' numbers in the new language's form ("0,035" in Czech), read as the language they
    // were typed in reads them; an edit that is no number there stays as typed ("1,000" in English
    // does not become 1 in Czech).
    for (Field& f : fields_)
      if (const std::optional<double> v = parse_field(f.edit->text().trimmed(), fields_comma_)) f.edit->setText(field_text(*v));
    fields_comma_ = language_writes_comma();
    retranslate();
    revalidate();
  }
  QWidget::changeEvent(e);
}

void SettingsEditor::retranslate() {
  box_->setTitle(tr("Compliance controller"));
  mode_label_->setText(tr("Mode"));
  mode_->setItemText(0, tr("thesis (joint P regulator)"));
  mode_->setItemText(1, tr("robust (Cartesian admittance)"));
  const QString rows[5] = {tr("Stiffness K (x y z | rx ry rz)"), tr("Joint gains K_p (A1…A7)"),
                           tr("Virtual mass M (robust mode)"), tr("Damping ratio ζ (robust mode)"),
                           tr("Force reference F_ref")};
  const QString units[5] = {tr("N/m | Nm/rad"), tr("1"), tr("kg | kg·m²"), tr("1"), tr("N | Nm")};
  // The units on the row's title, so the fields get the whole width.
  for (int r = 0; r < 5; ++r) row_labels_[r]->setText(QStringLiteral("%1   [%2]").arg(rows[r], units[r]));
  mode_->setToolTip(tr("thesis: the thesis's joint P regulator; robust: the Cartesian admittance, stable at any stiffness"));
  apply_->setToolTip(tr("Send these settings to the control loop, which takes them at its next cycle"));
  revert_->setToolTip(tr("Back to the settings the loop runs with"));
  load_->setToolTip(tr("Read settings from a YAML file into the editor; nothing is applied until Apply"));
  save_->setToolTip(tr("Write the editor's settings to a YAML file"));
  apply_->setText(tr("Apply"));
  revert_->setText(tr("Revert"));
  load_->setText(tr("Load…"));
  save_->setText(tr("Save…"));
  offer_label_->setText(tr("Last used: %1").arg(QFileInfo(offered_).fileName()));
  offer_label_->setToolTip(offered_);
  offer_load_->setText(tr("Load"));
  offer_load_->setToolTip(tr("Load it into the editor; the loop keeps its settings until Apply"));
  offer_dismiss_->setText(tr("Dismiss"));
  if (applied_t_ >= 0) applied_->setText(tr("Applied at t = %1 s").arg(Texts::number(applied_t_, 1)));
  revalidate();
}

QString SettingsEditor::fieldName(const QString& key, int index) const {
  const QString axis = index >= 0 && index < 6 ? QString::fromLatin1(kAxes[index]) : QString();
  if (key == QLatin1String("stiffness")) return tr("stiffness %1").arg(axis);
  if (key == QLatin1String("kp")) return tr("joint gain K_p A%1").arg(index + 1);
  if (key == QLatin1String("virtual_mass")) return tr("virtual mass %1").arg(axis);
  if (key == QLatin1String("damping_ratio")) return tr("damping ratio %1").arg(axis);
  return tr("force reference %1").arg(axis);
}

// What a field does, for its tooltip while it has no problem.
QString SettingsEditor::fieldHelp(const QString& key, int index) const {
  QString what;
  if (key == QLatin1String("stiffness"))
    what = tr("How hard the tool resists being pushed on this axis (robust mode): lower is softer");
  else if (key == QLatin1String("kp"))
    what = tr("The joint's position gain in the thesis's regulator (thesis mode): higher follows the force faster");
  else if (key == QLatin1String("virtual_mass"))
    what = tr("The admittance's virtual mass on this axis (robust mode): lower reacts faster");
  else if (key == QLatin1String("damping_ratio"))
    what = tr("The damping ratio on this axis (robust mode): 1 settles without overshoot");
  else
    what = tr("The force or torque the tool is held at on this axis");
  return fieldName(key, index) + QStringLiteral(": ") + what;
}

QString SettingsEditor::valueText(const QString& key, int index, double v) const {
  const bool rotation = index >= 3;
  QString unit;
  if (key == QLatin1String("stiffness")) unit = rotation ? tr("Nm/rad") : tr("N/m");
  if (key == QLatin1String("virtual_mass")) unit = rotation ? tr("kg·m²") : tr("kg");
  if (key == QLatin1String("force_reference")) unit = rotation ? tr("Nm") : tr("N");
  const QString n = operator_number(v);
  return unit.isEmpty() ? n : n + QChar(0x00A0) + unit;
}

QString SettingsEditor::rangeProblem(const SettingsProblem& p) const {
  const QString key = QString::fromStdString(p.key);
  const QString name = fieldName(key, p.index);
  if (!std::isfinite(p.value)) return tr("%1: must be a finite number").arg(name);
  if (p.value > p.max)
    return tr("%1: %2 is above the maximum %3").arg(name, valueText(key, p.index, p.value), valueText(key, p.index, p.max));
  return tr("%1: %2 is below the minimum %3").arg(name, valueText(key, p.index, p.value), valueText(key, p.index, p.min));
}

void SettingsEditor::revalidate() {
  ControllerSettings s = facade_->active_settings();
  s.mode = static_cast<ComplianceMode>(mode_->currentData().toInt());
  // Kept from the loaded file or the active settings: what this editor does not show.
  s.dead_band = edited_.dead_band;
  s.max_bandwidth_rad_s = edited_.max_bandwidth_rad_s;
  s.nullspace_gain = edited_.nullspace_gain;
  s.lowpass_hz = edited_.lowpass_hz;
  s.notch = edited_.notch;
  s.dls = edited_.dls;
  s.contact_force_n = edited_.contact_force_n;
  s.environment_stiffness_n_per_m = edited_.environment_stiffness_n_per_m;
  s.approach_speed_m_s = edited_.approach_speed_m_s;
  // Every field's problem at once: one that is not a number keeps the active value for the
  // core's range check of the others, and is reported as what it is.
  std::vector<QString> field_problem(fields_.size());
  bool any = false;
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const QString text = fields_[i].edit->text().trimmed();
    const std::optional<double> v = parse_field(text, language_writes_comma());
    if (!v) {
      field_problem[i] = tr("%1: '%2' is not a number").arg(fieldName(fields_[i].key, fields_[i].index), text);
      any = true;
      continue;
    }
    *value_of(s, fields_[i].key, fields_[i].index) = *v;
  }
  QStringList others;  // what the editor does not show (a loaded file's scalars)
  for (const SettingsProblem& p : s.problems()) {
    any = true;
    bool shown = false;
    for (std::size_t i = 0; i < fields_.size(); ++i)
      if (fields_[i].key.toStdString() == p.key && fields_[i].index == p.index) {
        if (field_problem[i].isEmpty()) field_problem[i] = rangeProblem(p);
        shown = true;
      }
    // The YAML key as the file names it, the core's words for what is wrong with it translated.
    if (!shown) others << QString::fromStdString(p.name) + QStringLiteral(": ") + Texts::phrase(p.message);
  }
  problems_->clear();
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    QLineEdit* e = fields_[i].edit;
    e->setStyleSheet(
        field_problem[i].isEmpty() ? QString() : QStringLiteral("QLineEdit{background:#ffc8c8;border:1px solid #c00}"));
    e->setToolTip(field_problem[i].isEmpty() ? fieldHelp(fields_[i].key, fields_[i].index) : field_problem[i]);
    if (!field_problem[i].isEmpty()) problems_->addItem(field_problem[i]);
  }
  problems_->addItems(others);
  problems_title_->setText(tr("Problems (%1): fix them to apply").arg(problems_->count()));
  // As tall as its lines, four at most (more scroll in the list): the fields keep the room.
  int height = 2 * problems_->frameWidth() + 2;
  for (int i = 0; i < std::min(4, problems_->count()); ++i) height += problems_->sizeHintForRow(i);
  problems_->setFixedHeight(height);
  problems_title_->setVisible(any);
  problems_->setVisible(any);
  edited_valid_ = !any;
  if (edited_valid_) edited_ = s;
  apply_->setEnabled(edited_valid_);
  refreshFingerprint();
}

void SettingsEditor::apply() {
  if (!edited_valid_) return;
  QString error;
  if (!facade_->apply_settings(edited_, &error)) {
    problems_->clear();
    problems_->addItem(error);
    problems_title_->setText(tr("Not applied"));
    problems_title_->show();
    problems_->show();
    return;
  }
  applying_ = QString::fromStdString(edited_.fingerprint());
  applied_->setText(tr("Applying…"));
  refreshFingerprint();
}

void SettingsEditor::refreshFingerprint() {
  const QString active = facade_->active_fingerprint();
  // The loop has taken the Apply: the controller's time of the drain that shows it.
  if (!applying_.isEmpty() && active == applying_) {
    applying_.clear();
    applied_t_ = facade_->status().time_s;
    applied_->setText(tr("Applied at t = %1 s").arg(Texts::number(applied_t_, 1)));
  }
  const QString edited = QString::fromStdString(edited_.fingerprint());
  fingerprint_->setText(edited_valid_ && edited != active
                            ? tr("Active settings: %1 — edited: %2 (not applied)").arg(active, edited)
                            : tr("Active settings: %1").arg(active));
}

bool SettingsEditor::loadFile(const QString& path, QString* error) {
  const auto loaded = load_controller_yaml_file(path.toStdString());
  if (!loaded.ok()) {
    if (error) *error = Texts::config_error(loaded.errors.front());
    return false;
  }
  ControllerSettings s = *loaded.value;
  s.period_s = facade_->period_s();  // the link's period, whatever the file says
  showSettings(s);
  if (!offered_.isEmpty()) offerLastFile(QString());  // a file is in the editor now
  Q_EMIT fileUsed(path);
  return true;
}

bool SettingsEditor::saveFile(const QString& path, QString* error) {
  if (!edited_valid_) {
    if (error) *error = tr("the edited settings are not valid: %1").arg(problems().value(0));
    return false;
  }
  std::string why;
  if (!write_text_file_atomically(path.toStdString(), controller_yaml(edited_), &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  Q_EMIT fileUsed(path);
  return true;
}

}  // namespace capek::console
