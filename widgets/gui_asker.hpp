#pragma once
#include <QObject>
#include <QPointer>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "session/session.hpp"

namespace capek::console {

// The console's one way for an activity on the worker to ask the operator: the question goes to
// the GUI thread (a dialog, or a test's answerer) and the worker keeps cycling — the robot holds,
// the plots stay live, an abort or a stop is seen — until the answer is there (Session::ask).
class GuiAsker : public Asker {
 public:
  using Ask = std::function<bool(const Question&)>;  // called on the GUI thread
  GuiAsker(QObject* gui, Ask ask) : gui_(gui), ask_(std::move(ask)) {}
  void ask(const Question& q) override;
  std::optional<bool> answer() override;
  // The worker stopped waiting: the dialog's later answer goes nowhere.
  void withdraw() override { answer_.reset(); }

 private:
  QPointer<QObject> gui_;
  Ask ask_;
  std::shared_ptr<std::atomic<int>> answer_;  // -1 open, 0 no, 1 yes
};

}  // namespace capek::console
