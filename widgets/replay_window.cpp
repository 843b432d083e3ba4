#include "replay_window.hpp"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "arm_view.hpp"
#include "controller_facade.hpp"
#include "language.hpp"
#include "record/csv_cut.hpp"
#include "replay_info.hpp"
#include "replay_loader.hpp"
#include "replay_plots.hpp"

namespace capek::console {
namespace {

constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1, 2, 5, 10};
constexpr double kWindows[] = {10, 30, 60, 0};  // 0: the whole recording

}  // namespace

ReplayWindow::ReplayWindow(ControllerFacade* facade, QWidget* parent) : QMainWindow(parent), facade_(facade) {
  setObjectName(QStringLiteral("replayWindow"));
  setWindowFlag(Qt::Window);
  loader_ = new ReplayLoader(this);
  overlay_loader_ = new ReplayLoader(this);

  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(4, 4, 4, 4);
  message_label_ = new QLabel(central);
  message_label_->setObjectName(QStringLiteral("replayMessage"));
  message_label_->setWordWrap(true);
  message_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_label_->setStyleSheet(QStringLiteral("QLabel{color:#a00000;font-weight:bold}"));
  message_label_->hide();
  v->addWidget(message_label_);

  auto* controls = new QHBoxLayout;
  play_ = new QPushButton(central);
  play_->setObjectName(QStringLiteral("replayPlay"));
  play_->setCheckable(true);
  speed_label_ = new QLabel(central);
  speed_combo_ = new QComboBox(central);
  for (double s : kSpeeds) speed_combo_->addItem(QString(), s);  // "×0,5": worded by retranslate()
  speed_combo_->setCurrentIndex(3);
  slider_ = new QSlider(Qt::Horizontal, central);
  slider_->setObjectName(QStringLiteral("replaySlider"));
  time_label_ = new QLabel(central);
  time_label_->setMinimumWidth(130);
  window_label_ = new QLabel(central);
  window_combo_ = new QComboBox(central);
  controls->addWidget(play_);
  controls->addWidget(speed_label_);
  controls->addWidget(speed_combo_);
  controls->addWidget(slider_, 1);
  controls->addWidget(time_label_);
  controls->addWidget(window_label_);
  controls->addWidget(window_combo_);
  v->addLayout(controls);

  auto* overlay_row = new QHBoxLayout;
  state_label_ = new QLabel(central);
  state_label_->setObjectName(QStringLiteral("replayState"));
  overlay_button_ = new QPushButton(central);
  align_label_ = new QLabel(central);
  align_combo_ = new QComboBox(central);
  for (int i = 0; i < 4; ++i) align_combo_->addItem(QString());
  overlay_label_ = new QLabel(central);
  overlay_row->addWidget(state_label_, 1);
  overlay_row->addWidget(overlay_button_);
  overlay_row->addWidget(align_label_);
  overlay_row->addWidget(align_combo_);
  overlay_row->addWidget(overlay_label_);
  v->addLayout(overlay_row);

  // The plots scroll when the window is shorter than their minimum (a 1280×800 screen), so the
  // window fits the screen with its controls and the 3D view in view.
  auto* plots_scroll = new QScrollArea(central);
  plots_scroll->setObjectName(QStringLiteral("replayPlotsScroll"));
  plots_scroll->setFrameShape(QFrame::NoFrame);
  plots_scroll->setWidgetResizable(true);
  plots_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  plots_ = new ReplayPlots(plots_scroll);
  plots_scroll->setWidget(plots_);
  v->addWidget(plots_scroll, 1);
  setCentralWidget(central);

  arm_ = new ArmView(facade_, facade_->shown_cell());
  arm_->setFollowsLoop(false);
  info_ = new QTextBrowser;
  info_->setObjectName(QStringLiteral("replayInfo"));
  report_tabs_ = new QTabWidget;
  report_tabs_->setObjectName(QStringLiteral("replayReport"));
  auto dock = [this](QWidget* w, const char* name) {
    auto* d = new QDockWidget(this);
    d->setObjectName(QString::fromLatin1(name));
    d->setWidget(w);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::RightDockWidgetArea, d);
    return d;
  };
  arm_dock_ = dock(arm_, "replayArmDock");
  info_dock_ = dock(info_, "replayInfoDock");
  report_dock_ = dock(report_tabs_, "replayReportDock");
  tabifyDockWidget(info_dock_, report_dock_);
  info_dock_->raise();

  file_menu_ = menuBar()->addMenu(QString());
  open_overlay_ = file_menu_->addAction(QString(), this, &ReplayWindow::chooseOverlay);
  export_png_ = file_menu_->addAction(QString(), this, &ReplayWindow::chooseExportPng);
  export_csv_ = file_menu_->addAction(QString(), this, &ReplayWindow::chooseExportCsv);
  file_menu_->addSeparator();
  close_ = file_menu_->addAction(QString(), this, &QWidget::close);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(240);
  progress_->hide();
  statusBar()->addPermanentWidget(progress_);

  connect(play_, &QPushButton::toggled, this, &ReplayWindow::setPlaying);
  connect(speed_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { speed_ = kSpeeds[std::clamp(i, 0, 6)]; });
  connect(window_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    window_s_ = kWindows[std::clamp(i, 0, 3)];
    updateView(false);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int ms) {
    if (rec_) setCursorTime(rec_->rec.first_time() + ms * 1e-3);
  });
  connect(align_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setAlignment(static_cast<Align>(std::clamp(i, 0, 3))); });
  connect(overlay_button_, &QPushButton::clicked, this, &ReplayWindow::chooseOverlay);
  for (ReplayLoader* l : {loader_, overlay_loader_})
    connect(l, &ReplayLoader::progress, this, [this](double f) {
      progress_->setVisible(f < 1);
      progress_->setValue(static_cast<int>(1000 * f));
    });
  connect(loader_, &ReplayLoader::loaded, this, &ReplayWindow::shown);
  connect(overlay_loader_, &ReplayLoader::loaded, this, &ReplayWindow::overlayShown);
  play_timer_.setInterval(40);  // the live plots' 25 Hz
  connect(&play_timer_, &QTimer::timeout, this, [this] {
    const double wall = play_clock_.restart() * 1e-3;
    advance(wall);
  });
  retranslate();
  resize(1500, 950);
}

ReplayWindow::~ReplayWindow() = default;

bool ReplayWindow::loading() const {
  return loader_->busy() || overlay_loader_->busy();
}

void ReplayWindow::open(const QString& path) {
  setWindowTitle(tr("Replay — %1").arg(QFileInfo(path).fileName()));
  progress_->show();
  progress_->setValue(0);
  statusBar()->showMessage(tr("Opening %1…").arg(path));
  loader_->start(path);
}

void ReplayWindow::openOverlay(const QString& path) {
  progress_->show();
  statusBar()->showMessage(tr("Opening %1…").arg(path));
  overlay_loader_->start(path);
}

void ReplayWindow::shown(std::shared_ptr<LoadedRecording> r) {
  rec_ = r;
  progress_->hide();
  statusBar()->clearMessage();
  const Recording& rec = r->rec;
  showMessage();
  info_->setHtml(ReplayInfo::html(*r));
  showReport();
  plots_->setRecording(rec.has_rows() ? rec_ : nullptr);
  {
    const QSignalBlocker b(slider_);
    slider_->setRange(0, static_cast<int>(std::min(2.0e9, std::round((rec.last_time() - rec.first_time()) * 1e3))));
    slider_->setValue(0);
  }
  cursor_ = rec.first_time();
  last_arm_t_ = -1;
  updateView(true);
  Q_EMIT opened(rec.has_rows());
}

// What went wrong with the file, in the current language (again after a switch): the file's own
// location and reason ("cut.csv:501:…") verbatim, the sentence around them translated.
void ReplayWindow::showMessage() {
  message_.clear();
  if (rec_) {
    const Recording& rec = rec_->rec;
    const QString error = QString::fromStdString(rec.error);
    if (!rec.has_rows())
      message_ = error.isEmpty() ? tr("Not opened: %1 has no rows").arg(rec_->files.csv) : tr("Not opened: %1").arg(error);
    else if (!error.isEmpty())
      message_ = tr("Opened up to the last good line (%1 rows kept): %2").arg(Language::locale().toString(qulonglong(rec.rows()))).arg(error);
    else if (!rec.warning.empty())
      message_ = tr("The last line was cut off and is left out: %1").arg(QString::fromStdString(rec.warning));
    if (!rec_->meta_error.isEmpty())
      message_ += (message_.isEmpty() ? QString() : QStringLiteral("\n")) + rec_->meta_error;
  }
  message_label_->setText(message_);
  message_label_->setVisible(!message_.isEmpty());
}

void ReplayWindow::overlayShown(std::shared_ptr<LoadedRecording> r) {
  progress_->hide();
  statusBar()->clearMessage();
  if (!r->rec.has_rows()) {
    overlay_ = nullptr;
    overlay_message_ = tr("Second recording not opened: %1").arg(QString::fromStdString(r->rec.error));
    statusBar()->showMessage(overlay_message_);
    plots_->setOverlay(nullptr, 0);
    Q_EMIT overlayOpened(false);
    return;
  }
  overlay_ = r;
  overlay_message_ = r->rec.error.empty() ? QString()
                                          : tr("Second recording opened up to the last good line: %1")
                                                .arg(QString::fromStdString(r->rec.error));
  if (!overlay_message_.isEmpty()) statusBar()->showMessage(overlay_message_);
  applyOverlayOffset();
  Q_EMIT overlayOpened(true);
}

void ReplayWindow::setAlignment(Align a) {
  align_ = a;
  if (align_combo_->currentIndex() != static_cast<int>(a)) align_combo_->setCurrentIndex(static_cast<int>(a));
  applyOverlayOffset();
}

void ReplayWindow::applyOverlayOffset() {
  if (!overlay_ || !rec_) {
    overlay_label_->clear();
    return;
  }
  const char* column = align_ == Align::kBrushOn ? "brush_on" : align_ == Align::kFault ? "fault"
                       : align_ == Align::kEstop ? "estop" : nullptr;
  double offset = 0;
  QString note;
  if (column) {
    const auto a = rec_->first_time_nonzero(column), b = overlay_->first_time_nonzero(column);
    if (a && b)
      offset = *a - *b;
    else
      note = tr("(a recording lacks this mark: at t = 0)");
  }
  overlay_label_->setText(tr("second: %1, shifted %2 s %3")
                              .arg(QFileInfo(overlay_->files.csv).dir().dirName())
                              .arg(Language::locale().toString(offset, 'f', 3))
                              .arg(note));
  plots_->setOverlay(overlay_, offset);
}

double ReplayWindow::rangeStart() const {
  return plots_->rangeStart();
}
double ReplayWindow::rangeEnd() const {
  return plots_->rangeEnd();
}

void ReplayWindow::setCursorTime(double t) {
  if (!rec_ || !rec_->rec.has_rows()) return;
  cursor_ = std::clamp(t, rec_->rec.first_time(), rec_->rec.last_time());
  updateView(!playing_);
}

void ReplayWindow::setPlaying(bool playing) {
  if (playing && rec_ && cursor_ >= rec_->rec.last_time()) cursor_ = rec_->rec.first_time();  // from the start again
  playing_ = playing && rec_ && rec_->rec.has_rows();
  if (play_->isChecked() != playing_) {
    const QSignalBlocker b(play_);
    play_->setChecked(playing_);
  }
  if (playing_) {
    play_clock_.start();
    play_timer_.start();
  } else {
    play_timer_.stop();
    updateView(true);
  }
  retranslate();
}

void ReplayWindow::setSpeed(double factor) {
  for (int i = 0; i < 7; ++i)
    if (std::abs(kSpeeds[i] - factor) < 1e-9) speed_combo_->setCurrentIndex(i);
}

void ReplayWindow::advance(double wall_seconds) {
  if (!rec_ || !rec_->rec.has_rows()) return;
  cursor_ = std::min(rec_->rec.last_time(), cursor_ + wall_seconds * speed_);
  // The 3D view at 10 Hz of recorded time at most, as the live one: software OpenGL costs.
  updateView(std::abs(cursor_ - last_arm_t_) >= 0.1 * std::max(1.0, speed_));
  if (cursor_ >= rec_->rec.last_time()) setPlaying(false);
}

void ReplayWindow::setWindowSeconds(double seconds) {
  for (int i = 0; i < 4; ++i)
    if (kWindows[i] == seconds) window_combo_->setCurrentIndex(i);
}

void ReplayWindow::updateView(bool arm_now) {
  if (!rec_ || !rec_->rec.has_rows()) return;
  const Recording& rec = rec_->rec;
  const double first = rec.first_time(), last = rec.last_time();
  double t0 = first, t1 = last;
  if (window_s_ > 0 && last - first > window_s_) {
    t0 = std::clamp(cursor_ - window_s_ / 2, first, last - window_s_);
    t1 = t0 + window_s_;
  }
  if (t1 <= t0) t1 = t0 + 1e-3;  // a single row
  if (t0 != plots_->rangeStart() || t1 != plots_->rangeEnd())
    plots_->setRange(t0, t1);
  plots_->setCursor(cursor_);
  {
    const QSignalBlocker b(slider_);
    slider_->setValue(static_cast<int>(std::round((cursor_ - first) * 1e3)));
  }
  time_label_->setText(tr("t = %1 s / %2 s")
                           .arg(Language::locale().toString(cursor_, 'f', 3), Language::locale().toString(last, 'f', 1)));
  const std::size_t row = rec.row_at(cursor_);
  const Sample s = rec_->sample_at(row);
  QStringList state;
  state << tr("row %1").arg(row + 2);  // the file's line: the header is line 1
  state << (s.brush_on ? tr("brush on") : tr("brush off"));
  if (s.estop) state << tr("E-STOP");
  state << (s.fault ? tr("fault %1").arg(ReplayInfo::fault(*rec_, s.fault)) : tr("no fault"));
  state_label_->setText(state.join(QStringLiteral(" · ")));
  if (arm_now) {
    last_arm_t_ = cursor_;
    arm_->showSample(s);
  }
}

void ReplayWindow::showReport() {
  while (report_tabs_->count() > 0) {
    QWidget* w = report_tabs_->widget(0);
    report_tabs_->removeTab(0);
    delete w;
  }
  report_ = nullptr;
  if (!rec_) return;
  if (!rec_->files.report.isEmpty()) {
    QFile f(rec_->files.report);
    if (f.open(QIODevice::ReadOnly)) {
      report_ = new QTextBrowser;
      report_->setObjectName(QStringLiteral("replayReportText"));
      report_->setSearchPaths({rec_->files.folder});  // the report's ![](plot.png)
      report_->setMarkdown(QString::fromUtf8(f.readAll()));
      report_tabs_->addTab(report_, QStringLiteral("report.md"));
    }
  }
  for (const QString& png : rec_->files.pngs) {
    auto* label = new QLabel;
    label->setPixmap(QPixmap(png));
    auto* scroll = new QScrollArea;
    scroll->setWidget(label);
    report_tabs_->addTab(scroll, QFileInfo(png).fileName());
  }
  report_dock_->setVisible(report_tabs_->count() > 0);
}

bool ReplayWindow::exportPng(const QString& file, QString* error) {
  if (!rec_ || !rec_->rec.has_rows()) {
    if (error) *error = tr("nothing to export");
    return false;
  }
  if (!plots_->chartArea()->grab().save(file, "PNG")) {
    if (error) *error = tr("cannot write %1").arg(file);
    return false;
  }
  return true;
}

bool ReplayWindow::exportCsv(const QString& file, QString* error, std::size_t* rows) {
  if (!rec_ || !rec_->rec.has_rows()) {
    if (error) *error = tr("nothing to export");
    return false;
  }
  std::string why;
  if (!copy_csv_time_range(rec_->files.csv.toStdString(), file.toStdString(), rangeStart(), rangeEnd(), rows, &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  return true;
}

void ReplayWindow::chooseOverlay() {
  const QString f = QFileDialog::getOpenFileName(this, tr("Second recording"), QString(),
                                                 tr("Sample records (*.csv);;All files (*)"));
  if (!f.isEmpty()) openOverlay(f);
}

void ReplayWindow::chooseExportPng() {
  const QString f = QFileDialog::getSaveFileName(this, tr("Export the visible range as PNG"), QString(),
                                                 tr("PNG images (*.png)"));
  if (f.isEmpty()) return;
  QString error;
  statusBar()->showMessage(exportPng(f, &error) ? tr("Saved %1").arg(f) : tr("Not saved: %1").arg(error));
}

void ReplayWindow::chooseExportCsv() {
  const QString f = QFileDialog::getSaveFileName(this, tr("Export the visible range as CSV"), QString(),
                                                 tr("Sample records (*.csv)"));
  if (f.isEmpty()) return;
  QString error;
  std::size_t rows = 0;
  statusBar()->showMessage(exportCsv(f, &error, &rows) ? tr("Saved %1 rows to %2").arg(rows).arg(f)
                                                       : tr("Not saved: %1").arg(error));
}

QString ReplayWindow::message() const {
  return message_;
}

QString ReplayWindow::infoText() const {
  return info_->toPlainText();
}

QString ReplayWindow::stateText() const {
  return state_label_->text();
}

QString ReplayWindow::timeText() const {
  return time_label_->text();
}

QString ReplayWindow::speedText() const {
  return speed_combo_->currentText();
}

void ReplayWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(e);
}

void ReplayWindow::retranslate() {
  play_->setText(playing_ ? tr("Pause") : tr("Play"));
  speed_label_->setText(tr("Speed"));
  window_label_->setText(tr("Window"));
  {
    const QSignalBlocker b(window_combo_);
    const int i = window_combo_->currentIndex();
    window_combo_->clear();
    for (double w : kWindows) window_combo_->addItem(w > 0 ? QStringLiteral("%1 s").arg(w) : tr("whole"));
    window_combo_->setCurrentIndex(i < 0 ? 1 : i);
  }
  for (int i = 0; i < speed_combo_->count(); ++i)
    speed_combo_->setItemText(i, QStringLiteral("×") + Language::locale().toString(kSpeeds[i]));
  overlay_button_->setText(tr("Second recording…"));
  align_label_->setText(tr("aligned"));
  const QString aligns[4] = {tr("at t = 0"), tr("at brush on"), tr("at the first fault"), tr("at the first e-stop")};
  for (int i = 0; i < 4; ++i) align_combo_->setItemText(i, aligns[i]);
  arm_dock_->setWindowTitle(tr("3D view (replay)"));
  info_dock_->setWindowTitle(tr("Recording"));
  report_dock_->setWindowTitle(tr("Report"));
  file_menu_->setTitle(tr("&File"));
  open_overlay_->setText(tr("Open a second recording…"));
  export_png_->setText(tr("Export the visible range as PNG…"));
  export_csv_->setText(tr("Export the visible range as CSV…"));
  close_->setText(tr("&Close"));
  if (rec_) {
    info_->setHtml(ReplayInfo::html(*rec_));
    updateView(false);
  }
  showMessage();
  applyOverlayOffset();
}

}  // namespace capek::console
