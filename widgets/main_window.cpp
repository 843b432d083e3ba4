#include "main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFormLayout>
#include <QFileDialog>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>

#include "arm_view.hpp"
#include "brush_panel.hpp"
#include "calibration_wizard.hpp"
#include "check_dialog.hpp"
#include "confirmation.hpp"
#include "clean_panel.hpp"
#include "controller_facade.hpp"
#include "experiments_panel.hpp"
#include "help_menu.hpp"
#include "language.hpp"
#include "texts.hpp"
#include "plot_panel.hpp"
#include "recording_panel.hpp"
#include "replay_window.hpp"
#include "safety_panel.hpp"
#include "screen_fit.hpp"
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
  brush_dock_ = addPanel(brush_, "brushDock", Qt::LeftDockWidgetArea);
  recording_dock_ = addPanel(recording_, "recordingDock", Qt::RightDockWidgetArea);
  timing_dock_ = addPanel(timing_, "timingDock", Qt::LeftDockWidgetArea);
  tabifyDockWidget(editor_dock_, experiments_dock_);
  tabifyDockWidget(experiments_dock_, clean_dock_);
  tabifyDockWidget(clean_dock_, recording_dock_);
  tabifyDockWidget(safety_dock_, timing_dock_);
  tabifyDockWidget(timing_dock_, brush_dock_);
  safety_dock_->raise();
  editor_dock_->raise();
  resizeDocks({safety_dock_, arm_dock_}, {430, 440}, Qt::Horizontal);
  resizeDocks({arm_dock_, editor_dock_}, {380, 420}, Qt::Vertical);

  file_menu_ = menuBar()->addMenu(QString());
  open_recording_ = file_menu_->addAction(QString(), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open recording"), recording_->folder(),
                                                   tr("Sample records (*.csv);;All files (*)"));
    if (!f.isEmpty()) openRecording(f);
  });
  open_recording_->setObjectName(QStringLiteral("openRecording"));
  open_recording_->setShortcut(QKeySequence::Open);
  file_menu_->addSeparator();
  quit_ = file_menu_->addAction(QString(), this, [this] {
    quit_asked_ = true;
    close();
    quit_asked_ = false;
  });
  quit_->setObjectName(QStringLiteral("quit"));
  quit_->setShortcut(QKeySequence::Quit);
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
  clock_->setObjectName(QStringLiteral("statusClock"));
  recording_status_ = new QLabel(this);
  recording_status_->setObjectName(QStringLiteral("statusRecording"));
  recording_status_->setStyleSheet(QStringLiteral("color:#c81e1e;font-weight:bold"));
  statusBar()->addPermanentWidget(recording_status_);
  statusBar()->addPermanentWidget(clock_);
  statusBar()->addPermanentWidget(fingerprint_);
  connect(facade_, &ControllerFacade::updated, this, &MainWindow::refreshStatusBar);
  connect(facade_, &ControllerFacade::updated, this, &MainWindow::refreshActions);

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
  // The 3D view fills its dock; the editor scrolls its fields itself and keeps its buttons in view.
  if (qobject_cast<ArmView*>(panel) || qobject_cast<SettingsEditor*>(panel)) {
    dock->setWidget(panel);
  } else {
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // A panel scrolls down, never sideways: its labels wrap, and the dock is kept as wide as the
    // panel needs (fitPanelWidths: the widths change with the language).
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    for (QLabel* label : panel->findChildren<QLabel*>()) label->setWordWrap(true);
    for (QFormLayout* form : panel->findChildren<QFormLayout*>()) form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
    panel_scrolls_.push_back(scroll);
  }
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::fitPanelWidths() {
  for (QScrollArea* scroll : panel_scrolls_) {
    if (!scroll->widget()) continue;
    scroll->widget()->adjustSize();
    scroll->setMinimumWidth(scroll->widget()->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width() + 2);
  }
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
  setWindowTitle(tr("Capek Console — %1").arg(Texts::connection(options_.connection)));
  toolbar_->setWindowTitle(tr("Main toolbar"));
  stop_->setText(tr("SOFTWARE STOP (Esc)"));
  stop_->setToolTip(tr("Software stop: the console latches a stop; this is not the hardware emergency stop"));
  acknowledge_->setText(tr("Acknowledge"));
  safety_dock_->setWindowTitle(tr("Safety"));
  arm_dock_->setWindowTitle(tr("3D view"));
  editor_dock_->setWindowTitle(tr("Stiffness"));
  experiments_dock_->setWindowTitle(tr("Experiments"));
  clean_dock_->setWindowTitle(tr("Cleaning"));
  brush_dock_->setWindowTitle(tr("Brush"));
  recording_dock_->setWindowTitle(tr("Recording"));
  timing_dock_->setWindowTitle(tr("Connection"));
  file_menu_->setTitle(tr("&File"));
  open_recording_->setText(tr("&Open recording…"));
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
  // After every panel has its new texts (the LanguageChange events reach them after this one).
  QTimer::singleShot(0, this, &MainWindow::fitPanelWidths);
}

void MainWindow::refreshStatusBar() {
  fingerprint_->setText(tr("Settings %1").arg(facade_->active_fingerprint()));
  // The session's clock: the console's recordings' t_s is the same clock (an experiment's or a
  // cleaning's record counts from its own start, and says so in its meta.json).
  clock_->setText(tr("Session t = %1 s").arg(Texts::number(facade_->status().time_s, 1)));
  clock_->setToolTip(tr("The console session's clock; a console recording's t_s column is the same clock"));
  if (facade_->recording()) {
    recording_status_->setText(tr("● REC %1").arg(Texts::minutes_seconds(facade_->recording_seconds())));
    recording_status_->setToolTip(facade_->recording_dir());
    recording_status_->show();
  } else {
    recording_status_->hide();
  }
}

void MainWindow::refreshActions() {
  const CellStatus& s = facade_->status();
  const bool latched = s.reason != StopReason::None;
  acknowledge_->setEnabled(latched && !s.period_refused);
  const bool busy = facade_->experiment_busy() || facade_->calibration_busy() || facade_->cleaning_busy();
  // An open wizard keeps its own Abort; only a new one is not offered while stopped or busy.
  calibrate_->setEnabled(!facade_->stopped() && (!busy || wizard_));
}

QStringList MainWindow::runningWork() const {
  QStringList work;
  if (facade_->recording()) work << tr("the recording to %1 is stopped").arg(facade_->recording_dir());
  if (facade_->experiment_busy()) work << tr("the experiment is aborted");
  if (facade_->calibration_busy()) work << tr("the tool calibration is aborted");
  if (facade_->cleaning_busy()) work << tr("the shoe cleaning is aborted");
  return work;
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
  // Never larger than the screen it opens on (a layout kept from a bigger screen, or the default
  // on a 1280×800 one): the banner and the docks' edges must be in view.
  fit_to_screen(this);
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

ReplayWindow* MainWindow::openRecording(const QString& path) {
  auto* replay = new ReplayWindow(facade_, this);
  replay->setAttribute(Qt::WA_DeleteOnClose);
  replay->show();
  fit_to_screen(replay);  // its 1500×950 on a 1280×800 screen
  replay->open(path);
  return replay;
}

CalibrationWizard* MainWindow::calibrationWizard() const {
  return wizard_;
}

CalibrationWizard* MainWindow::openCalibrationWizard() {
  if (!wizard_) {
    wizard_ = new CalibrationWizard(facade_, arm_, this);
    wizard_->setAttribute(Qt::WA_DeleteOnClose);
    wizard_->show();
    placeBelowBanner(wizard_);
    // Again once the window has laid out anew (a banner that wraps grows after a resize).
    QTimer::singleShot(0, wizard_, [this] {
      if (wizard_) placeBelowBanner(wizard_);
    });
  }
  wizard_->show();
  wizard_->raise();
  wizard_->activateWindow();
  return wizard_;
}

void MainWindow::placeBelowBanner(QWidget* dialog) const {
  // The stop banner stays in view while a wizard is open: the dialog goes below it, at the
  // window's right (over the docks, not the plots), no taller than the room left.
  const QRect banner(banner_->mapToGlobal(QPoint(0, 0)), banner_->size());
  const QRect window = frameGeometry();
  const QRect frame = dialog->frameGeometry();
  const int chrome_w = frame.width() - dialog->width(), chrome_h = frame.height() - dialog->height();
  const int top = banner.bottom() + 12;
  const int room = std::max(300, window.bottom() - top - chrome_h);
  if (dialog->height() > room) dialog->resize(dialog->width(), room);
  const int left = std::max(window.left(), window.right() - dialog->width() - chrome_w - 8);
  dialog->move(left, top);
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
  // The operator's Quit (the menu, Ctrl+Q, the window's close button) asks when it would cut work
  // short; a programmatic close (a test's teardown, --screenshot) does not.
  const QStringList work = quit_asked_ || e->spontaneous() ? runningWork() : QStringList();
  if (!work.isEmpty() &&
      !Confirmation::ask(this, tr("Quit Capek Console?"),
                         tr("Quitting now: %1. The arm holds where it is when the console ends.\n\nQuit anyway?")
                             .arg(work.join(QStringLiteral("; "))))) {
    e->ignore();
    return;
  }
  saveSettings();
  QMainWindow::closeEvent(e);
}

}  // namespace capek::console
