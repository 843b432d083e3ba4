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
}  // namespace

bool Confirmation::ask(QWidget* parent, const QString& title, const QString& question) {
  questions().append(question);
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
