#pragma once
#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace capek::console {

// The one place the console asks "really?" before anything moves the robot (motion, the brush,
// an experiment). Tests install an answerer instead of the dialog and see every question asked
// (as QGroundControl's UnitTest intercepts message boxes).
class Confirmation {
 public:
  using Answerer = std::function<bool(const QString& question)>;
  static bool ask(QWidget* parent, const QString& title, const QString& question);
  static void set_answerer(Answerer a);  // empty: the real dialog again
  static const QStringList& asked();     // every question so far, for tests
  // A question is being asked now (its dialog is open, or a test's answerer runs): the banner
  // says the console waits for the operator, with the question's title.
  static bool open();
  static QString open_title();
};

}  // namespace capek::console
