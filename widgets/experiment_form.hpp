#pragma once
#include <QString>
#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "experiments/parameters.hpp"

class QFormLayout;
class QLabel;
class QLineEdit;

namespace capek {
class Procedure;
}

namespace capek::console {

// One procedure's parameters as editable fields, filled from its compiled-in defaults
// (resources/experiments/NAME.yaml). Each field is checked as typed through the runner's own
// experiment_params(), so the rules (kind, range, list length) live in one place; an error is
// shown at its field and the form is invalid until it is fixed.
class ExperimentForm : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentForm(QWidget* parent = nullptr);
  ~ExperimentForm() override;
  void setProcedure(const std::string& name);
  const std::string& procedure() const { return name_; }
  bool valid() const;
  QString firstError() const;
  // Every field as "key=value" (lists comma-separated), for experiment_params().
  std::vector<std::string> overrides() const;
  bool setValue(const QString& key, const QString& text);  // false: no such field

 Q_SIGNALS:
  void validityChanged(bool valid);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Field {
    std::string key;
    std::string help;  // the core's English, for a key texts.cpp does not know
    QLabel* label;
    QLineEdit* edit;
    QLabel* error;
    ParamProblem problem;  // the core's reason, worded in the current language when shown
  };
  void check(Field& f);
  void retranslate();  // the labels, tooltips and errors, by the parameter's key (Texts::parameter_name)

  std::string name_;
  std::unique_ptr<Procedure> procedure_;
  QFormLayout* form_;
  std::vector<Field> fields_;
};

}  // namespace capek::console
