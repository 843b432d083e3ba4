#include "experiment_form.hpp"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStringList>
#include <QVBoxLayout>

#include "experiments/runner.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QString number_text(double v) {
  return QString::number(v, 'g', 10);
}

// The default of one parameter as the operator types it.
QString value_text(const Params& p, const ParamSpec& s) {
  QStringList parts;
  switch (s.kind) {
    case ParamSpec::Kind::Number: return number_text(p.number(s.key));
    case ParamSpec::Kind::Text: return QString::fromStdString(p.text(s.key));
    case ParamSpec::Kind::Numbers:
      for (double v : p.numbers(s.key)) parts << number_text(v);
      break;
    case ParamSpec::Kind::Texts:
      for (const auto& t : p.texts(s.key)) parts << QString::fromStdString(t);
      break;
  }
  return parts.join(QLatin1Char(','));
}

QString assignment(const std::string& key, const QLineEdit* e) {
  // Spaces after commas are the operator's; the runner's list syntax has none.
  QString v = e->text().trimmed();
  v.replace(QStringLiteral(", "), QStringLiteral(","));
  return QString::fromStdString(key) + QLatin1Char('=') + v;
}

}  // namespace

ExperimentForm::ExperimentForm(QWidget* parent) : QWidget(parent) {
  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
}

ExperimentForm::~ExperimentForm() = default;

void ExperimentForm::setProcedure(const std::string& name) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  fields_.clear();
  name_ = name;
  procedure_ = make_procedure(name);
  if (!procedure_) return;
  std::string why;
  const auto defaults = experiment_params(*procedure_, {}, &why);
  if (!defaults) return;  // the compiled-in file is checked by the core's tests
  for (const ParamSpec& s : procedure_->spec()) {
    Field f{s.key, s.help, new QLabel(this), new QLineEdit(value_text(*defaults, s), this), new QLabel(this), {}};
    f.edit->setObjectName(QStringLiteral("param_") + QString::fromStdString(s.key));
    f.error->setObjectName(QStringLiteral("paramError_") + QString::fromStdString(s.key));
    f.error->setStyleSheet(QStringLiteral("color:#b00000"));
    f.error->setWordWrap(true);
    f.error->hide();
    auto* column = new QWidget(this);
    auto* v = new QVBoxLayout(column);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(1);
    v->addWidget(f.edit);
    v->addWidget(f.error);
    form_->addRow(f.label, column);
    fields_.push_back(f);
  }
  retranslate();
  for (std::size_t i = 0; i < fields_.size(); ++i)
    connect(fields_[i].edit, &QLineEdit::textChanged, this, [this, i] {
      const bool before = valid();
      check(fields_[i]);
      if (valid() != before) Q_EMIT validityChanged(valid());
    });
  Q_EMIT validityChanged(valid());
}

void ExperimentForm::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void ExperimentForm::retranslate() {
  const QString experiment = QString::fromStdString(name_);
  for (Field& f : fields_) {
    const QString key = QString::fromStdString(f.key);
    // The key too: it is what `capek experiment … key=value` and the files call the parameter.
    const QString tip = Texts::parameter_help(experiment, key, QString::fromStdString(f.help)) +
                        QStringLiteral(" (") + key + QLatin1Char(')');
    f.label->setText(Texts::parameter_name(key));
    f.label->setToolTip(tip);
    f.edit->setToolTip(tip);
    f.error->setText(Texts::param_problem(f.problem));
  }
}

void ExperimentForm::check(Field& f) {
  // The field alone over the defaults: its message names it, whatever the others hold.
  ParamProblem why;
  const bool ok =
      experiment_params(*procedure_, {assignment(f.key, f.edit).toStdString()}, nullptr, &why).has_value();
  f.problem = ok ? ParamProblem{} : why;
  f.error->setText(Texts::param_problem(f.problem));
  f.error->setVisible(!ok);
  f.edit->setStyleSheet(ok ? QString() : QStringLiteral("background:#ffd6d6"));
}

bool ExperimentForm::valid() const {
  if (!procedure_) return false;
  for (const Field& f : fields_)
    if (f.problem.code != ParamProblem::Code::None) return false;
  return true;
}

QString ExperimentForm::firstError() const {
  if (!procedure_) return tr("unknown experiment");
  for (const Field& f : fields_)
    if (f.problem.code != ParamProblem::Code::None) return Texts::param_problem(f.problem);
  return {};
}

std::vector<std::string> ExperimentForm::overrides() const {
  std::vector<std::string> out;
  for (const Field& f : fields_) out.push_back(assignment(f.key, f.edit).toStdString());
  return out;
}

bool ExperimentForm::setValue(const QString& key, const QString& text) {
  for (Field& f : fields_)
    if (QString::fromStdString(f.key) == key) {
      f.edit->setText(text);
      return true;
    }
  return false;
}

}  // namespace capek::console
