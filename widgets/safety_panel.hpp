#pragma once
#include <QWidget>
#include <array>

#include "link/robot_state.hpp"

class QLabel;
class QCheckBox;
class QGroupBox;
class QTableWidget;

namespace capek::console {

class ControllerFacade;

// Safety and I/O box: the e-stop circuits, the robot's safety state, mode, drives, the link
// session, the supervisor's latched reason; the 40 I/O-box signals with their names and live
// values; and the simulated cell's buttons and plugs (the lab's hardware, simulated).
class SafetyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SafetyPanel(ControllerFacade* facade, QWidget* parent = nullptr);
  QString smartPadText() const;  // for tests
  QString reasonText() const;   // the latched reason and its cause
  QString presentText() const;  // the stop conditions holding now
  QString ioValue(int signal) const;  // "1"/"0" of signal 1…40

 protected:
  void changeEvent(QEvent* e) override;

 private:
  enum Row { kSmartPad, kExtA, kExtB, kPartner, kSafety, kMode, kDrives, kSession, kQuality, kReason, kPresent, kRows };
  void retranslate();
  void refresh();

  ControllerFacade* facade_;
  QGroupBox* state_box_;
  QGroupBox* sim_box_;
  QGroupBox* io_box_;
  std::array<QLabel*, kRows> names_{}, values_{};
  QCheckBox *press_smartpad_, *open_ext_a_, *open_ext_b_, *press_partner_, *jumper_;
  QTableWidget* io_;
  std::array<int, kIoSignals> shown_{};
};

}  // namespace capek::console
