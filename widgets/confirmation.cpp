#include "confirmation.hpp"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QMessageBox>
#include <QPointer>

#include "arm_view.hpp"

namespace capek::console {
namespace {
Confirmation::Answerer& answerer() {
  static Confirmation::Answerer a;
  return a;
}
QStringList& questions() {
  static QStringList q;
  return q;
}
// The titles of the questions open now, innermost last (a dialog's event loop may open another).
QStringList& open_titles() {
  static QStringList t;
  return t;
}
struct OpenQuestion {
  explicit OpenQuestion(const QString& title) { open_titles().append(title); }
  ~OpenQuestion() { open_titles().removeLast(); }
  OpenQuestion(const OpenQuestion&) = delete;
  OpenQuestion& operator=(const OpenQuestion&) = delete;
};

QPointer<ArmView>& view() {
  static QPointer<ArmView> v;
  return v;
}
}  // namespace

bool Confirmation::open() {
  return !open_titles().isEmpty();
}
QString Confirmation::open_title() {
  return open_titles().isEmpty() ? QString() : open_titles().last();
}

bool Confirmation::ask(QWidget* parent, const QString& title, const QString& question) {
  questions().append(question);
  const OpenQuestion asking(title);
  if (answerer()) return answerer()(question);
  // The buttons in the console's language (Qt's own translations of Yes and No are not loaded).
  QMessageBox box(QMessageBox::Question, title, question, QMessageBox::Yes | QMessageBox::No, parent);
  box.setDefaultButton(QMessageBox::No);
  box.button(QMessageBox::Yes)->setText(QCoreApplication::translate("capek::console::Confirmation", "&Yes"));
  box.button(QMessageBox::No)->setText(QCoreApplication::translate("capek::console::Confirmation", "&No"));
  return box.exec() == QMessageBox::Yes;
}

bool Confirmation::ask(QWidget* parent, const QString& title, const QString& question,
                       const std::optional<JointVector>& target) {
  // The calibration wizard's mechanism: ArmView's target pose, drawn until cleared.
  const QPointer<ArmView> v = view();
  if (v && target) v->setTargetPose(target);
  const bool yes = ask(parent, title, question);
  if (v && target) v->setTargetPose(std::nullopt);
  return yes;
}

void Confirmation::set_answerer(Answerer a) {
  answerer() = std::move(a);
}
const QStringList& Confirmation::asked() {
  return questions();
}
void Confirmation::set_view(ArmView* v) {
  view() = v;
}

}  // namespace capek::console
