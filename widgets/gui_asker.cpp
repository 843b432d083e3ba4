#include "gui_asker.hpp"

#include <QMetaObject>

namespace capek::console {

void GuiAsker::ask(const Question& q) {
  auto answer = std::make_shared<std::atomic<int>>(-1);
  answer_ = answer;
  if (!gui_) {
    answer->store(0);
    return;
  }
  const Ask ask = ask_;
  QMetaObject::invokeMethod(
      gui_, [ask, q, answer] { answer->store(ask && ask(q) ? 1 : 0); }, Qt::QueuedConnection);
}

std::optional<bool> GuiAsker::answer() {
  if (!answer_) return false;
  const int a = answer_->load();
  if (a < 0) return std::nullopt;
  return a == 1;
}

}  // namespace capek::console
