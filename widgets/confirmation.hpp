#pragma once
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>

#include "model/types.hpp"

class QWidget;

namespace capek::console {

class ArmView;

// The one place the console asks "really?" before anything moves the robot (motion, the brush,
// an experiment). Tests install an answerer instead of the dialog and see every question asked
// (as QGroundControl's UnitTest intercepts message boxes).
class Confirmation {
 public:
  using Answerer = std::function<bool(const QString& question)>;
  static bool ask(QWidget* parent, const QString& title, const QString& question);
  // The same, with `target` drawn as the blue ghost in the 3D view (set_view) while the question
  // is open, and removed with the answer, whatever it is.
  static bool ask(QWidget* parent, const QString& title, const QString& question,
                  const std::optional<JointVector>& target);
  static void set_answerer(Answerer a);  // empty: the real dialog again
  static const QStringList& asked();     // every question so far, for tests
  // A question is being asked now (its dialog is open, or a test's answerer runs): the banner
  // says the console waits for the operator, with the question's title.
  static bool open();
  static QString open_title();
  // The 3D view that shows the targets (the main window's; null: none).
  static void set_view(ArmView* view);
};

}  // namespace capek::console
