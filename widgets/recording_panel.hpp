#pragma once
#include <QWidget>

#include "util/phrase.hpp"

class QLabel;
class QLineEdit;
class QPushButton;
class QGroupBox;

namespace capek::console {

class ControllerFacade;

// Start/stop lossless CSV recording (shared/docs/sample-format.md) into a new time-stamped
// folder inside the chosen one; shows the sample count, the drops (must stay 0) and the size.
class RecordingPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RecordingPanel(ControllerFacade* facade, QWidget* parent = nullptr);
  void setFolder(const QString& folder);
  QString folder() const;
  bool startRecording(QString* error);
  void stopRecording();
  QString lastRecordingDir() const { return last_dir_; }
  QString errorText() const;  // the red line under the controls: the last start's or stop's error

 Q_SIGNALS:
  void folderChanged(const QString& folder);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();

  ControllerFacade* facade_;
  QGroupBox* box_;
  QLabel *folder_label_, *state_, *samples_, *drops_, *size_, *error_;
  Phrase error_phrase_;  // the last start's or stop's error, worded in the current language
  QLineEdit* folder_;
  QPushButton *browse_, *toggle_;
  QString last_dir_;
};

}  // namespace capek::console
