#include "confirmation.hpp"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QMessageBox>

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

void Confirmation::set_answerer(Answerer a) {
  answerer() = std::move(a);
}
const QStringList& Confirmation::asked() {
  return questions();
}

}  // namespace capek::console
