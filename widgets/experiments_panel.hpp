#pragma once
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace capek::console {

class ControllerFacade;

// Motion (move to a named pose) and the experiments (simulated forces, thesis 9.4, for now):
// one button per experiment with its parameters, a progress bar, the result summary and a way to
// open its output folder. Everything that moves asks through Confirmation first.
class ExperimentsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentsPanel(ControllerFacade* facade, QWidget* parent = nullptr);
  bool requestMove(const QString& pose, QString* error);  // with confirmation
  bool requestSimulatedForce(QString* error);             // with confirmation
  QString summary() const;
  void setOutputRoot(const QString& dir);
  void setSimulatedForceParameters(int axis, double force_n, double hold_s);
  QString lastOutputDir() const { return last_dir_; }

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();

  ControllerFacade* facade_;
  QGroupBox *motion_box_, *force_box_;
  QComboBox* pose_;
  QPushButton* move_;
  QLabel *pose_label_, *axis_label_, *force_label_, *hold_label_, *out_label_, *message_;
  QComboBox* axis_;
  QDoubleSpinBox *force_, *hold_;
  QLineEdit* out_;
  QPushButton *run_, *abort_, *open_;
  QProgressBar* progress_;
  QPlainTextEdit* summary_;
  QString last_dir_;
  bool finished_ = false;
};

}  // namespace capek::console
