#pragma once
#include <QMainWindow>
#include <QPointer>
#include <vector>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QScrollArea;
class QToolBar;

namespace capek::console {

class ArmView;
class BrushPanel;
class CalibrationWizard;
class CheckDialog;
class CleanPanel;
class ControllerFacade;
class ExperimentsPanel;
class HelpMenu;
class PlotPanel;
class RecordingPanel;
class ReplayWindow;
class SafetyPanel;
class SettingsEditor;
class StopBanner;
class TimingPanel;

struct MainWindowOptions {
  int redraw_hz = 25;
  bool opengl_series = false;  // Qt Charts' OpenGL series (a preference; --opengl-plots)
  QString connection;          // "embedded simulated cell" or the robot's address
};

// The console's window: the stop banner at the top (fixed, always visible), the live plots in
// the middle, every other panel in a dock. Dock layout, window state, language, plot window,
// and the last folders and files are kept in QSettings.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(ControllerFacade* facade, MainWindowOptions options, QWidget* parent = nullptr);

  StopBanner* stopBanner() const { return banner_; }
  SafetyPanel* safetyPanel() const { return safety_; }
  SettingsEditor* settingsEditor() const { return editor_; }
  RecordingPanel* recordingPanel() const { return recording_; }
  BrushPanel* brushPanel() const { return brush_; }
  ExperimentsPanel* experimentsPanel() const { return experiments_; }
  CleanPanel* cleanPanel() const { return clean_; }
  PlotPanel* plotPanel() const { return plots_; }
  ArmView* armView() const { return arm_; }
  QAction* stopAction() const { return stop_; }
  HelpMenu* helpMenu() const { return help_menu_; }
  QAction* calibrateAction() const { return calibrate_; }
  QAction* checkAction() const { return check_; }
  QAction* acknowledgeAction() const { return acknowledge_; }
  QAction* quitAction() const { return quit_; }
  QLabel* statusClock() const { return clock_; }
  // "Check connection" (over FRI): the connection check's dialog, non-modal; one at a time.
  CheckDialog* openCheckDialog();
  CheckDialog* checkDialog() const;  // the open one, or null
  // The tool calibration wizard, non-modal (the stop button and the plots stay usable); one at a time.
  CalibrationWizard* openCalibrationWizard();
  CalibrationWizard* calibrationWizard() const;  // the open one, or null
  // A recording (a samples.csv, or a folder holding one) replayed in a window of its own (issue 16).
  ReplayWindow* openRecording(const QString& path);
  void setLanguage(const QString& code);
  void saveSettings() const;

 protected:
  void closeEvent(QCloseEvent* e) override;
  void changeEvent(QEvent* e) override;

 private:
  QDockWidget* addPanel(QWidget* panel, const char* object_name, Qt::DockWidgetArea area);
  void retranslate();
  void restoreSettings();
  void refreshStatusBar();
  // Enabled only when they can act: Acknowledge with a stop to acknowledge, Calibrate when no
  // stop is latched and no other activity runs.
  void refreshActions();
  void placeBelowBanner(QWidget* dialog) const;
  void fitPanelWidths();  // each dock at least as wide as its panel needs, in this language
  // What quitting now would cut short (a recording, an experiment, a calibration, a cleaning),
  // in words; empty when nothing.
  QStringList runningWork() const;

  ControllerFacade* facade_;
  MainWindowOptions options_;
  StopBanner* banner_;
  PlotPanel* plots_;
  SafetyPanel* safety_;
  SettingsEditor* editor_;
  RecordingPanel* recording_;
  BrushPanel* brush_;
  ExperimentsPanel* experiments_;
  CleanPanel* clean_;
  TimingPanel* timing_;
  ArmView* arm_;
  QDockWidget *safety_dock_, *editor_dock_, *recording_dock_, *brush_dock_, *experiments_dock_, *clean_dock_, *timing_dock_,
      *arm_dock_;
  QToolBar* toolbar_;
  QAction* open_recording_;
  QAction *stop_, *acknowledge_, *quit_, *english_, *czech_, *opengl_pref_;
  QMenu *file_menu_, *view_menu_, *language_menu_, *settings_menu_;
  QLabel* fingerprint_;
  QLabel* clock_;
  QLabel* recording_status_;
  std::vector<QScrollArea*> panel_scrolls_;
  bool quit_asked_ = false;  // closing through the Quit action
  QString last_settings_file_;
  QAction* calibrate_;
  QAction* check_;
  QPointer<CalibrationWizard> wizard_;
  QPointer<CheckDialog> check_dialog_;
  HelpMenu* help_menu_;
};

}  // namespace capek::console
