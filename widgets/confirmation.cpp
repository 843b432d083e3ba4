#include "confirmation.hpp"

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
  return QMessageBox::question(parent, title, question, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) ==
         QMessageBox::Yes;
}

void Confirmation::set_answerer(Answerer a) {
  answerer() = std::move(a);
}
const QStringList& Confirmation::asked() {
  return questions();
}

}  // namespace capek::console
