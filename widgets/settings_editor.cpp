#include "settings_editor.hpp"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "controller_facade.hpp"
#include "record/meta_json.hpp"

namespace capek::console {
namespace {

const char* const kRows[] = {"stiffness", "kp", "virtual_mass", "damping_ratio", "force_reference"};
constexpr int kCounts[] = {6, 7, 6, 6, 6};

double* value_of(ControllerSettings& s, const QString& key, int i) {
  if (key == QLatin1String("stiffness")) return &s.stiffness[i];
  if (key == QLatin1String("kp")) return &s.kp[i];
  if (key == QLatin1String("virtual_mass")) return &s.virtual_mass[i];
  if (key == QLatin1String("damping_ratio")) return &s.damping_ratio[i];
  return &s.force_reference[i];
}

// validate() names the field as "stiffness (rotation)[1]: …"; map it back to (key, index).
bool field_of(const std::string& problem, QString& key, int& index) {
  const auto bracket = problem.find('[');
  if (bracket == std::string::npos) return false;
  std::string name = problem.substr(0, bracket);
  index = std::atoi(problem.c_str() + bracket + 1);
  if (name == "stiffness (translation)") name = "stiffness";
  if (name == "stiffness (rotation)") name = "stiffness", index += 3;
  key = QString::fromStdString(name);
  return true;
}

}  // namespace

SettingsEditor::SettingsEditor(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  box_ = new QGroupBox(this);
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
  layout->addWidget(box_);
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("problem"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color:#b00000"));
  layout->addWidget(problem_);
  fingerprint_ = new QLabel(this);
  fingerprint_->setObjectName(QStringLiteral("fingerprint"));
  layout->addWidget(fingerprint_);
  auto* buttons = new QGridLayout;
  apply_ = new QPushButton(this);
  apply_->setObjectName(QStringLiteral("apply"));
  revert_ = new QPushButton(this);
  load_ = new QPushButton(this);
  save_ = new QPushButton(this);
  buttons->addWidget(apply_, 0, 0);
  buttons->addWidget(revert_, 0, 1);
  buttons->addWidget(load_, 1, 0);
  buttons->addWidget(save_, 1, 1);
  layout->addLayout(buttons);
  layout->addStretch(1);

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

QString SettingsEditor::problemText() const {
  return problem_->text();
}

void SettingsEditor::showSettings(const ControllerSettings& s) {
  edited_ = s;
  mode_->blockSignals(true);
  mode_->setCurrentIndex(s.mode == ComplianceMode::Thesis ? 0 : 1);
  mode_->blockSignals(false);
  ControllerSettings copy = s;
  for (Field& f : fields_) f.edit->setText(QString::number(*value_of(copy, f.key, f.index), 'g', 6));
  revalidate();
}

void SettingsEditor::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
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
  apply_->setText(tr("Apply"));
  revert_->setText(tr("Revert"));
  load_->setText(tr("Load…"));
  save_->setText(tr("Save…"));
  revalidate();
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
  QStringList problems;
  std::vector<QString> field_problem(fields_.size());
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    bool ok = false;
    const double v = QLocale::c().toDouble(fields_[i].edit->text().trimmed(), &ok);
    if (!ok || !std::isfinite(v)) {
      field_problem[i] = tr("%1[%2]: not a number").arg(fields_[i].key).arg(fields_[i].index);
      problems << field_problem[i];
      continue;
    }
    *value_of(s, fields_[i].key, fields_[i].index) = v;
  }
  if (problems.isEmpty()) {
    for (const std::string& p : s.validate()) {
      QString key;
      int index = 0;
      problems << QString::fromStdString(p);
      if (!field_of(p, key, index)) continue;
      for (std::size_t i = 0; i < fields_.size(); ++i)
        if (fields_[i].key == key && fields_[i].index == index) field_problem[i] = QString::fromStdString(p);
    }
  }
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    QLineEdit* e = fields_[i].edit;
    e->setStyleSheet(
        field_problem[i].isEmpty() ? QString() : QStringLiteral("QLineEdit{background:#ffc8c8;border:1px solid #c00}"));
    e->setToolTip(field_problem[i]);
  }
  edited_valid_ = problems.isEmpty();
  if (edited_valid_) edited_ = s;
  problem_->setText(problems.isEmpty() ? QString() : problems.first());
  apply_->setEnabled(edited_valid_);
  refreshFingerprint();
}

void SettingsEditor::apply() {
  if (!edited_valid_) return;
  QString error;
  if (!facade_->apply_settings(edited_, &error)) problem_->setText(error);
}

void SettingsEditor::refreshFingerprint() {
  const QString active = facade_->active_fingerprint();
  const QString edited = QString::fromStdString(edited_.fingerprint());
  fingerprint_->setText(edited_valid_ && edited != active
                            ? tr("Active settings: %1 — edited: %2 (not applied)").arg(active, edited)
                            : tr("Active settings: %1").arg(active));
}

bool SettingsEditor::loadFile(const QString& path, QString* error) {
  const auto loaded = load_controller_yaml_file(path.toStdString());
  if (!loaded.ok()) {
    if (error) *error = QString::fromStdString(loaded.errors.front().to_string());
    return false;
  }
  ControllerSettings s = *loaded.value;
  s.period_s = facade_->period_s();  // the link's period, whatever the file says
  showSettings(s);
  Q_EMIT fileUsed(path);
  return true;
}

bool SettingsEditor::saveFile(const QString& path, QString* error) {
  if (!edited_valid_) {
    if (error) *error = tr("the edited settings are not valid: %1").arg(problem_->text());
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
