#include "main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "arm_view.hpp"
#include "brush_panel.hpp"
#include "calibration_wizard.hpp"
#include "check_dialog.hpp"
#include "clean_panel.hpp"
#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "experiments_panel.hpp"
#include "help_menu.hpp"
#include "language.hpp"
#include "plot_panel.hpp"
#include "recording_panel.hpp"
#include "safety_panel.hpp"
#include "settings_editor.hpp"
#include "stop_banner.hpp"
#include "timing_panel.hpp"

namespace capek::console {

MainWindow::MainWindow(ControllerFacade* facade, MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), facade_(facade), options_(std::move(options)) {
  setObjectName(QStringLiteral("capekConsole"));
  setDockNestingEnabled(true);
  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(4, 4, 4, 4);
  banner_ = new StopBanner(facade_, central);
  v->addWidget(banner_);
  plots_ = new PlotPanel(facade_, options_.redraw_hz, options_.opengl_series, central);
  v->addWidget(plots_, 1);
  setCentralWidget(central);

  toolbar_ = addToolBar(QString());
  toolbar_->setObjectName(QStringLiteral("mainToolBar"));
  toolbar_->setMovable(false);
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  stop_ = toolbar_->addAction(QString());
  stop_->setObjectName(QStringLiteral("softwareStop"));
  stop_->setShortcut(Qt::Key_Escape);
  stop_->setShortcutContext(Qt::ApplicationShortcut);
  connect(stop_, &QAction::triggered, facade_, &ControllerFacade::software_stop);
  if (QWidget* w = toolbar_->widgetForAction(stop_)) {
    w->setStyleSheet(
        QStringLiteral("QToolButton{background:#c81e1e;color:white;font-weight:bold;padding:6px 14px;"
                       "border-radius:3px}"));
  }
  acknowledge_ = toolbar_->addAction(QString());
  connect(acknowledge_, &QAction::triggered, facade_, &ControllerFacade::acknowledge);
  calibrate_ = toolbar_->addAction(QString());
  calibrate_->setObjectName(QStringLiteral("calibrateTool"));
  connect(calibrate_, &QAction::triggered, this, &MainWindow::openCalibrationWizard);
  // Before the first commanding session: the monitor-only check of the robot and its link.
  check_ = toolbar_->addAction(QString());
  check_->setObjectName(QStringLiteral("checkConnection"));
  check_->setEnabled(!facade_->simulated());
  connect(check_, &QAction::triggered, this, &MainWindow::openCheckDialog);

  safety_ = new SafetyPanel(facade_);
  editor_ = new SettingsEditor(facade_);
  recording_ = new RecordingPanel(facade_);
  brush_ = new BrushPanel(facade_);
  experiments_ = new ExperimentsPanel(facade_);
  timing_ = new TimingPanel(facade_, options_.connection);
  arm_ = new ArmView(facade_, facade_->shown_cell());
  clean_ = new CleanPanel(facade_, arm_);
  Confirmation::set_view(arm_);  // every confirmation's target as a ghost there
  safety_dock_ = addPanel(safety_, "safetyDock", Qt::LeftDockWidgetArea);
  arm_dock_ = addPanel(arm_, "armDock", Qt::RightDockWidgetArea);
  editor_dock_ = addPanel(editor_, "editorDock", Qt::RightDockWidgetArea);
  experiments_dock_ = addPanel(experiments_, "experimentsDock", Qt::RightDockWidgetArea);
  clean_dock_ = addPanel(clean_, "cleanDock", Qt::RightDockWidgetArea);
  brush_dock_ = addPanel(brush_, "brushDock", Qt::RightDockWidgetArea);
  recording_dock_ = addPanel(recording_, "recordingDock", Qt::RightDockWidgetArea);
  timing_dock_ = addPanel(timing_, "timingDock", Qt::LeftDockWidgetArea);
  tabifyDockWidget(editor_dock_, experiments_dock_);
  tabifyDockWidget(experiments_dock_, clean_dock_);
  tabifyDockWidget(clean_dock_, brush_dock_);
  tabifyDockWidget(brush_dock_, recording_dock_);
  tabifyDockWidget(safety_dock_, timing_dock_);
  safety_dock_->raise();
  editor_dock_->raise();
  resizeDocks({safety_dock_, arm_dock_}, {430, 440}, Qt::Horizontal);
  resizeDocks({arm_dock_, editor_dock_}, {380, 420}, Qt::Vertical);

  file_menu_ = menuBar()->addMenu(QString());
  quit_ = file_menu_->addAction(QString(), this, &QWidget::close);
  view_menu_ = menuBar()->addMenu(QString());
  for (QDockWidget* d :
       {safety_dock_, arm_dock_, editor_dock_, experiments_dock_, clean_dock_, brush_dock_, recording_dock_,
        timing_dock_})
    view_menu_->addAction(d->toggleViewAction());
  language_menu_ = menuBar()->addMenu(QString());
  auto* group = new QActionGroup(this);
  english_ = language_menu_->addAction(QStringLiteral("English"));
  czech_ = language_menu_->addAction(QStringLiteral("Čeština"));
  for (QAction* a : {english_, czech_}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  connect(english_, &QAction::triggered, this, [this] { setLanguage(QStringLiteral("en")); });
  connect(czech_, &QAction::triggered, this, [this] { setLanguage(QStringLiteral("cs")); });
  settings_menu_ = menuBar()->addMenu(QString());
  opengl_pref_ = settings_menu_->addAction(QString());
  settings_menu_->addAction(calibrate_);
  settings_menu_->addAction(check_);
  help_menu_ = new HelpMenu(options_.connection, this);
  menuBar()->addMenu(help_menu_);
  opengl_pref_->setCheckable(true);
  opengl_pref_->setChecked(options_.opengl_series);
  connect(opengl_pref_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("plots/opengl"), on); });

  fingerprint_ = new QLabel(this);
  fingerprint_->setObjectName(QStringLiteral("statusFingerprint"));
  clock_ = new QLabel(this);
  statusBar()->addPermanentWidget(clock_);
  statusBar()->addPermanentWidget(fingerprint_);
  connect(facade_, &ControllerFacade::updated, this, &MainWindow::refreshStatusBar);

  connect(experiments_, &ExperimentsPanel::calibrateRequested, this, &MainWindow::openCalibrationWizard);
  connect(plots_, &PlotPanel::windowSecondsChanged, this,
          [](int s) { QSettings().setValue(QStringLiteral("plots/window_s"), s); });
  connect(recording_, &RecordingPanel::folderChanged, this,
          [](const QString& f) { QSettings().setValue(QStringLiteral("recording/folder"), f); });
  connect(editor_, &SettingsEditor::fileUsed, this, [this](const QString& f) {
    last_settings_file_ = f;
    QSettings().setValue(QStringLiteral("settings/last_file"), f);
  });
  retranslate();
  restoreSettings();
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const char* object_name, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(this);
  dock->setObjectName(QString::fromLatin1(object_name));
  if (qobject_cast<ArmView*>(panel)) {
    dock->setWidget(panel);
  } else {
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
  }
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::setLanguage(const QString& code) {
  if (!Language::set(code)) return;
  QSettings().setValue(QStringLiteral("ui/language"), code);
  english_->setChecked(code == QLatin1String("en"));
  czech_->setChecked(code == QLatin1String("cs"));
}

void MainWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(e);
}

void MainWindow::retranslate() {
  setWindowTitle(tr("Capek Console — %1").arg(options_.connection));
  toolbar_->setWindowTitle(tr("Main toolbar"));
  stop_->setText(tr("SOFTWARE STOP (Esc)"));
  stop_->setToolTip(tr("Software stop: the console latches a stop; this is not the hardware emergency stop"));
  acknowledge_->setText(tr("Acknowledge"));
  safety_dock_->setWindowTitle(tr("Safety and I/O box"));
  arm_dock_->setWindowTitle(tr("3D view"));
  editor_dock_->setWindowTitle(tr("Stiffness and gains"));
  experiments_dock_->setWindowTitle(tr("Motion and experiments"));
  clean_dock_->setWindowTitle(tr("Clean shoe"));
  brush_dock_->setWindowTitle(tr("Brush motor"));
  recording_dock_->setWindowTitle(tr("Recording"));
  timing_dock_->setWindowTitle(tr("Connection and timing"));
  file_menu_->setTitle(tr("&File"));
  quit_->setText(tr("&Quit"));
  view_menu_->setTitle(tr("&View"));
  language_menu_->setTitle(tr("&Language"));
  settings_menu_->setTitle(tr("&Settings"));
  opengl_pref_->setText(tr("OpenGL plot series (from the next start)"));
  check_->setText(tr("Check connection…"));
  check_->setToolTip(facade_->simulated()
                         ? tr("Over FRI only (--robot): a monitor-only check of the robot and its link")
                         : tr("A monitor-only check of the robot and its link before anything moves (nothing moves)"));
  calibrate_->setText(tr("Calibrate tool…"));
  calibrate_->setToolTip(tr("Measure the tool's mass, centre of mass and offsets (the arm moves, after confirmation)"));
  refreshStatusBar();
}

void MainWindow::refreshStatusBar() {
  fingerprint_->setText(tr("Settings %1").arg(facade_->active_fingerprint()));
  clock_->setText(tr("t = %1 s").arg(facade_->status().time_s, 0, 'f', 1));
}

void MainWindow::restoreSettings() {
  QSettings s;
  setLanguage(s.value(QStringLiteral("ui/language"), QStringLiteral("en")).toString());
  plots_->setWindowSeconds(s.value(QStringLiteral("plots/window_s"), 30).toInt());
  const QString folder = s.value(QStringLiteral("recording/folder")).toString();
  if (!folder.isEmpty()) recording_->setFolder(folder);
  last_settings_file_ = s.value(QStringLiteral("settings/last_file")).toString();
  // Offered, not loaded: the operator decides (and the loop keeps its settings until Apply).
  editor_->offerLastFile(last_settings_file_);
  if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) resize(1600, 1000);
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  s.setValue(QStringLiteral("plots/window_s"), plots_->windowSeconds());
  s.setValue(QStringLiteral("recording/folder"), recording_->folder());
  s.setValue(QStringLiteral("ui/language"), Language::current());
}

CalibrationWizard* MainWindow::calibrationWizard() const {
  return wizard_;
}

CalibrationWizard* MainWindow::openCalibrationWizard() {
  if (!wizard_) {
    wizard_ = new CalibrationWizard(facade_, arm_, this);
    wizard_->setAttribute(Qt::WA_DeleteOnClose);
  }
  wizard_->show();
  wizard_->raise();
  wizard_->activateWindow();
  return wizard_;
}

CheckDialog* MainWindow::checkDialog() const {
  return check_dialog_;
}

CheckDialog* MainWindow::openCheckDialog() {
  if (!check_dialog_) {
    check_dialog_ = new CheckDialog(facade_, this);
    check_dialog_->setAttribute(Qt::WA_DeleteOnClose);
  }
  check_dialog_->show();
  check_dialog_->raise();
  check_dialog_->activateWindow();
  return check_dialog_;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  saveSettings();
  QMainWindow::closeEvent(e);
}

}  // namespace capek::console
