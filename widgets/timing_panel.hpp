#pragma once
#include <QWidget>

class QLabel;
class QGroupBox;

namespace capek::console {

class ControllerFacade;

// Connection and timing: what the console is connected to, the period, the loop's cycle cost
// and jitter (last 2 s), the link's latency where there is one, and the GUI's own rates.
class TimingPanel : public QWidget {
  Q_OBJECT
 public:
  TimingPanel(ControllerFacade* facade, QString connection, QWidget* parent = nullptr);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();

  ControllerFacade* facade_;
  QString connection_;
  QGroupBox* box_;
  QLabel *link_, *session_, *period_, *cost_, *jitter_, *latency_, *gui_;
  int ticks_ = 0;
};

}  // namespace capek::console
