#pragma once
#include <QString>
#include <QWidget>
#include <memory>

#include "clean/cleaning_plan.hpp"
#include "controller_facade.hpp"
#include "shoe/shoe_description.hpp"

class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace capek::console {

class ArmView;
class ForceStrip;

// The Clean shoe panel (issue 14): the shoe (built-in, or a shoe YAML opened), the force, its
// limit, the stroke speed and spacing, the shoe's shift on the embedded cell; Preview (the plan
// alone, drawn in the 3D view: nothing moves), Run (the facade's cleaning, confirmed through the
// one Confirmation service with the first target as a ghost), Abort; while running the stroke and
// overall progress, the normal force (a number and a strip of the last seconds) and the coverage
// filling in on the 3D view; at the end the summary and the files. No control logic: everything
// goes through ControllerFacade, which refuses what cannot be done and says why.
class CleanPanel : public QWidget {
  Q_OBJECT
 public:
  CleanPanel(ControllerFacade* facade, ArmView* arm, QWidget* parent = nullptr);

  // The shoe: the built-in one, or a shoe file (false with the loader's file:line:column message,
  // the shoe unchanged).
  void useBuiltinShoe();
  bool openShoeFile(const QString& path, QString* error);
  const ShoeDescription& shoe() const { return *shoe_; }
  // The fields as settings (the rest CleaningSettings' defaults), and back.
  CleaningSettings settings() const;
  void setSettings(const CleaningSettings& s);
  ControllerFacade::ShoeShift shift() const;
  void setShift(const ControllerFacade::ShoeShift& s);
  void setOutputRoot(const QString& dir);
  QString lastOutputDir() const { return last_dir_; }

  // The plan in the panel and the 3D view, nothing moves: made off the GUI thread, shown with
  // previewShown(). False (with the reason) when it cannot be started: while a plan is being made,
  // or for settings that do not validate.
  bool requestPreview(QString* error);
  // Refused with the reason, or started (the plan is made, then the run confirms).
  bool requestRun(QString* error);
  void requestAbort();

  // As shown, for tests and people.
  QString planText() const;
  QString message() const;
  QString summary() const;
  QString strokeText() const;
  int strokePermille() const;
  int overallPermille() const;
  QString forceText() const;
  QString coverageText() const;

 Q_SIGNALS:
  void previewShown(bool planned);  // requestPreview's plan (or its reason) is in the panel

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();
  void finished();
  void showPlan(const CleaningPlan& plan);
  void showPreview(std::optional<CleaningPlan> plan, const Phrase& why);
  bool ask(const Question& q, double force_n);
  QString resultText() const;

  ControllerFacade* facade_;
  ArmView* arm_;
  std::shared_ptr<const ShoeDescription> shoe_;
  std::shared_ptr<const CleaningPlan> preview_;
  Phrase plan_reason_;  // why the last preview could not be made (worded when shown)
  QGroupBox *shoe_box_, *settings_box_, *shift_box_, *run_box_;
  QLabel *shoe_label_, *shoe_name_, *shoe_error_;
  // The shoe file that could not be used and why, worded when shown (so in the current language).
  QString shoe_error_file_;
  std::vector<ConfigError> shoe_errors_;
  void showShoeErrors();
  QPushButton *builtin_, *open_;
  QLabel *force_label_, *limit_label_, *speed_label_, *spacing_label_, *out_label_;
  QDoubleSpinBox *force_, *limit_, *speed_, *spacing_;
  QLabel *dx_label_, *dy_label_, *dz_label_, *yaw_label_, *shift_note_;
  QDoubleSpinBox *dx_, *dy_, *dz_, *yaw_;
  QLineEdit* out_;
  QPushButton *preview_button_, *run_, *abort_;
  QLabel *plan_, *stroke_, *overall_label_, *force_now_, *coverage_, *message_;
  QPlainTextEdit* strokes_list_;
  QProgressBar *stroke_bar_, *overall_bar_;
  ForceStrip* strip_;
  QPlainTextEdit* summary_;
  QString last_dir_;
  bool has_result_ = false;
  double run_force_n_ = 10;
};

}  // namespace capek::console
