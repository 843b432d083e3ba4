#pragma once
#include <optional>
#include <QFrame>

class QLabel;
class QPushButton;

namespace capek::console {

class ControllerFacade;

// The stop state, always visible in one fixed place at the top of the window: green while motion
// is allowed, red with the latched reason and its detail while stopped, with the Acknowledge
// button beside it; hardware e-stops that are active are named separately from the reason.
class StopBanner : public QFrame {
  Q_OBJECT
 public:
  explicit StopBanner(ControllerFacade* facade, QWidget* parent = nullptr);
  QString stateText() const;      // for tests
  QString recordingText() const;  // for tests: "" while nothing records

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();

  ControllerFacade* facade_;
  QLabel* state_;
  QLabel* detail_;
  QLabel* hardware_;
  QLabel* recording_;  // a recording in progress: its folder, duration, samples and drops
  QPushButton* acknowledge_;
  // The loop's refusal count when the last refusal's causes were last seen to differ from the
  // present ones: the same causes back later (a button pressed again) are no new refusal.
  std::optional<unsigned> refusal_outdated_at_;
};

}  // namespace capek::console
