#pragma once
#include <QWidget>
#include <limits>
#include <vector>

class QLabel;
class QPushButton;
class QGroupBox;

namespace capek::console {

class ControllerFacade;

// The brush motor: commanded output and the state the robot reports, the speed estimated from
// the spectrum of the measured force (rpm, Hz), the force noise level, the notch's state; a
// switch that asks for confirmation before the motor starts.
class BrushPanel : public QWidget {
  Q_OBJECT
 public:
  explicit BrushPanel(ControllerFacade* facade, QWidget* parent = nullptr);
  QPushButton* switchButton() const { return switch_; }
  double estimatedSpeedHz() const { return estimated_hz_; }  // NaN without a brush line
  QString notchText() const;                                 // the notch filter's line as shown

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();
  void estimate();

  ControllerFacade* facade_;
  QGroupBox* box_;
  QLabel *refusal_, *commanded_, *measured_, *speed_, *noise_, *notch_, *truth_;
  QPushButton* switch_;
  int ticks_ = 0;
  double estimated_hz_ = std::numeric_limits<double>::quiet_NaN();
  QString speed_text_, noise_text_;
  std::vector<double> window_;
};

}  // namespace capek::console
