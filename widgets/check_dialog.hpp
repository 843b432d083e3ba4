#pragma once
#include <QDialog>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace capek {
struct CheckFinding;
}

namespace capek::console {

class ControllerFacade;

// "Check connection" (issue 15): the operator's front to the core's connection check, to run
// before the console's first commanding session. The duration and the report's folder, Start,
// the progress, then each finding with its verdict and figure (the detail and the hint as the
// row's tooltip, the hints of warnings and failures below). The check itself runs on the facade's
// worker (ControllerFacade::start_check): this dialog only asks for it and shows the result.
class CheckDialog : public QDialog {
  Q_OBJECT
 public:
  explicit CheckDialog(ControllerFacade* facade, QWidget* parent = nullptr);

  void setSeconds(double s);
  void setFolder(const QString& dir);  // the report goes to a new check-<time> folder inside it
  QString folder() const;
  // Starts the check; false with the reason (also shown) when the facade refuses it.
  bool startCheck(QString* error = nullptr);
  bool running() const { return running_; }
  QTableWidget* findingsTable() const { return table_; }
  QString verdictText() const;
  QString reportDir() const { return report_dir_; }

 public Q_SLOTS:
  void reject() override;  // Close; aborts a running check (the robot is only ever held)

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void refresh();
  void finished();
  QString findingTitle(const QString& key, const QString& english) const;
  static QString figureText(const CheckFinding& f);

  ControllerFacade* facade_;
  QLabel *intro_, *seconds_label_, *folder_label_, *verdict_, *hints_;
  QDoubleSpinBox* seconds_;
  QLineEdit* folder_;
  QPushButton *browse_, *start_, *close_;
  QProgressBar* progress_;
  QTableWidget* table_;
  bool running_ = false;
  QString report_dir_;
};

}  // namespace capek::console
