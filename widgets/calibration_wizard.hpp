#pragma once
#include <QPointer>
#include <QWizard>
#include <optional>

#include "calibration/calibration_baseline.hpp"
#include "calibration/calibration_run.hpp"
#include "control/tool.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QWizardPage;

namespace capek::console {

class ArmView;
class ControllerFacade;

// The guided payload calibration (issue 8): what will happen and the choices (poses, brush
// off/on/both, an optional baseline file); then the run — each target pose shown in the 3D view
// and moved to only after the console's Confirmation, the phases, the running estimate and the
// per-pose residuals; then the result beside the tool the controller uses now, with Save (a tool
// file) and Apply (the loop takes it at a cycle boundary). The calibration itself is the core's
// run_calibration on the facade's worker: this class only shows it and asks. Cancel or Abort at
// any step leaves the robot holding (a latched software stop once it has moved).
class CalibrationWizard : public QWizard {
  Q_OBJECT
 public:
  enum class Brush { Off, On, Both };
  CalibrationWizard(ControllerFacade* facade, ArmView* arm, QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  // The first page's choices, as the operator sets them (tests use these too).
  void setPoses(int n);
  void setBrush(Brush b);
  bool setBaselineFile(const QString& path, QString* error);  // empty path: no baseline
  QString problemText() const;                                // why Start is not possible, else empty

  bool running() const { return running_; }
  bool finished() const { return finished_; }
  const CalibrationRunResult& result() const { return result_; }
  const std::optional<ToolDescription>& calibratedTool() const { return tool_; }
  QString phaseText() const;
  QString estimateText() const;
  QTableWidget* poseTable() const { return poses_table_; }
  QTableWidget* resultTable() const { return result_table_; }
  // The result rows whose difference from the current tool file matters ("centre of mass [mm] by
  // 22.0 mm"), highlighted in the table; and the report the last save wrote beside the tool file.
  const QStringList& differencesThatMatter() const { return differences_; }
  QString savedReport() const { return saved_report_; }

  void abortCalibration();
  bool saveTool(const QString& path, QString* error);  // the result as a tool file (no dialog)
  bool applyTool(QString* error);                      // after the operator's confirmation

 public Q_SLOTS:
  void reject() override;

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void buildIntro();
  void buildRun();
  void buildResult();
  void retranslate();
  void explain();  // the first page's text, with the chosen poses and the time they take
  void checkChoices();
  QString choicesProblem() const;
  void startRun();
  CalibrationRunSettings runSettings() const;
  bool confirmPose(int pose, int poses, bool brush_on, const JointVector& q);
  void onProgress(const CalibrationProgress& p, int recorded, const PayloadEstimate& e);
  void onFinished(const CalibrationRunResult& r);
  void fillResult();
  int rowOf(int pose, bool brush_on) const;
  QString phaseName(CalibrationPhase phase) const;
  void saveWithDialog();
  void applyWithConfirmation();

  ControllerFacade* facade_;
  QPointer<ArmView> arm_;  // the main window's; it may go first when the window closes
  QWizardPage *intro_, *run_, *result_page_;
  // Intro.
  QLabel *explain_, *poses_label_, *brush_label_, *baseline_label_, *baseline_state_, *problem_;
  QSpinBox* poses_;
  QComboBox* brush_;
  QLineEdit* baseline_path_;
  QPushButton* baseline_browse_;
  QCheckBox* keep_flange_;
  std::optional<CalibrationBaseline> baseline_;
  QString baseline_error_;
  QString plan_problem_;  // the choices' own problem, kept from checkChoices() (planning runs the IK)
  // Run.
  QLabel *phase_, *estimate_;
  QProgressBar* progress_;
  QTableWidget* poses_table_;
  QPushButton* abort_;
  // Result.
  QLabel *result_summary_, *save_state_, *result_differences_;
  QStringList differences_;  // the rows whose change matters, in words
  QString saved_report_;
  QTableWidget* result_table_;
  QPushButton *save_, *apply_;

  bool running_ = false, finished_ = false, started_ = false;
  // The run ended not completed: its line follows whether a stop is latched (showNotCompleted).
  bool not_completed_shown_ = false, stop_shown_ = false;
  void showNotCompleted();
  bool abort_pressed_ = false;  // Abort pressed during this run: no question is asked any more
  CalibrationRunSettings started_settings_;
  CalibrationProgress last_progress_;
  QString off_estimate_;  // the motor-off pass's last estimate, shown on during the running pass
  PayloadEstimate estimate_e_;
  CalibrationRunResult result_;
  ToolDescription current_;
  std::optional<ToolDescription> tool_;
};

}  // namespace capek::console
