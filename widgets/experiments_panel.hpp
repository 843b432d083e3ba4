#pragma once
#include <QWidget>

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace capek::console {

class ControllerFacade;
class ExperimentForm;

// Motion (move to a named pose) and the thesis experiments (9.1–9.6, every procedure the core's
// runner knows): the procedure, its parameters (checked as typed), Run and Abort, a progress
// bar with the runner's fraction (0–100 %) and phase, the result summary and a way to open its output folder.
// Everything that moves asks through Confirmation first (the runner's plan, for experiments).
class ExperimentsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentsPanel(ControllerFacade* facade, QWidget* parent = nullptr);
  bool requestMove(const QString& pose, QString* error);  // with confirmation
  bool requestExperiment(QString* error);                 // the chosen one; the runner confirms
  bool setExperiment(const QString& name);                // false: no such procedure
  ExperimentForm* form() const { return form_; }
  QString summary() const;
  int progressPermille() const;  // the bar as shown, 0–1000
  QString progressText() const;  // its label, "42.0 %"
  void setOutputRoot(const QString& dir);
  QString lastOutputDir() const { return last_dir_; }

 Q_SIGNALS:
  void calibrateRequested();  // the tool calibration wizard (the main window opens it)

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();
  void describe();

  ControllerFacade* facade_;
  QGroupBox *motion_box_, *experiment_box_;
  QComboBox* pose_;
  QPushButton *move_, *calibrate_;
  QLabel *pose_label_, *choice_label_, *about_, *out_label_, *phase_, *message_;
  QComboBox* choice_;
  ExperimentForm* form_;
  QLineEdit* out_;
  QPushButton *run_, *abort_, *open_;
  QProgressBar* progress_;
  QPlainTextEdit* summary_;
  QString last_dir_;
  bool waiting_shown_ = false;  // the summary says "Waiting for confirmation…" until the run has a phase
  bool requested_ = false;  // a run was requested here: the bar shows its progress until the next
};

}  // namespace capek::console
