#pragma once
#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <memory>

#include "replay_data.hpp"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTabWidget;
class QTextBrowser;

namespace capek::console {

class ArmView;
class ControllerFacade;
class ReplayLoader;
class ReplayPlots;

// A recording replayed in a window of its own (File → Open recording…): the live console's
// plots with a time cursor and a slider, play/pause at ×0.1–×10, its own 3D view following the
// recorded joints, meta.json's settings, tool and fault codes, an experiment's report.md and
// PNGs; a second recording over the first; the visible range exported as PNG or as a CSV cut.
// Its own 3D view, not the main window's: the live arm stays on screen, and a replay can never
// be mistaken for the robot. It reads files only: it holds no command path to the loop (the
// facade is there for the 3D view's cell, read only).
class ReplayWindow : public QMainWindow {
  Q_OBJECT
 public:
  // Marks a second recording can be aligned on: both at their t = 0, or at the first time each has it.
  enum class Align { kZero, kBrushOn, kFault, kEstop };

  explicit ReplayWindow(ControllerFacade* facade, QWidget* parent = nullptr);
  ~ReplayWindow() override;

  void open(const QString& path);  // off the GUI thread; opened() when done
  void openOverlay(const QString& path);
  bool loading() const;
  std::shared_ptr<const LoadedRecording> recording() const { return rec_; }
  std::shared_ptr<const LoadedRecording> overlay() const { return overlay_; }

  void setCursorTime(double t);
  double cursorTime() const { return cursor_; }
  void setPlaying(bool playing);
  bool playing() const { return playing_; }
  void setSpeed(double factor);  // one of 0.1, 0.25, 0.5, 1, 2, 5, 10
  double speed() const { return speed_; }
  // What the play timer does each tick: the cursor moves by wall_seconds × speed.
  void advance(double wall_seconds);
  void setWindowSeconds(double seconds);  // 0: the whole recording
  void setAlignment(Align a);
  Align alignment() const { return align_; }

  double rangeStart() const;
  double rangeEnd() const;
  bool exportPng(const QString& file, QString* error);
  bool exportCsv(const QString& file, QString* error, std::size_t* rows = nullptr);

  QString message() const;   // what went wrong with the file, or its warning; empty if none
  QString infoText() const;  // the information panel, as plain text
  QString stateText() const;  // the line under the slider: time, brush, e-stop, fault
  QString timeText() const;   // "t = 1,234 s / 2,0 s"
  QString speedText() const;  // the speed chosen, as the list shows it
  ReplayPlots* plots() const { return plots_; }
  ArmView* armView() const { return arm_; }
  QTabWidget* reportTabs() const { return report_tabs_; }

 Q_SIGNALS:
  void opened(bool ok);         // the first recording read (ok: it has rows to show)
  void overlayOpened(bool ok);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void shown(std::shared_ptr<LoadedRecording> r);
  void overlayShown(std::shared_ptr<LoadedRecording> r);
  void applyOverlayOffset();
  void updateView(bool arm_now);
  void showMessage();
  void showReport();
  void chooseOverlay();
  void chooseExportPng();
  void chooseExportCsv();

  ControllerFacade* facade_;
  ReplayLoader *loader_, *overlay_loader_;
  std::shared_ptr<const LoadedRecording> rec_, overlay_;
  ReplayPlots* plots_;
  ArmView* arm_;
  QPushButton *play_, *overlay_button_;
  QComboBox *speed_combo_, *window_combo_, *align_combo_;
  QSlider* slider_;
  QLabel *time_label_, *state_label_, *message_label_, *overlay_label_;
  QLabel *speed_label_, *window_label_, *align_label_;
  QTextBrowser* info_;
  QTabWidget* report_tabs_;
  QTextBrowser* report_ = nullptr;
  QProgressBar* progress_;
  QDockWidget *arm_dock_, *info_dock_, *report_dock_;
  QAction *open_overlay_, *export_png_, *export_csv_, *close_;
  QMenu* file_menu_;
  QTimer play_timer_;
  QElapsedTimer play_clock_;
  QString message_, overlay_message_;
  double cursor_ = 0, speed_ = 1, window_s_ = 30;
  double last_arm_t_ = -1;
  bool playing_ = false;
  Align align_ = Align::kZero;
};

}  // namespace capek::console
