#pragma once
#include <QWidget>
#include <vector>

#include "control/controller_settings.hpp"

class QComboBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace capek::console {

class ControllerFacade;

// Stiffness and gain editor. Every field is checked as it is typed (a number, finite, and the
// core's own ControllerSettings::validate() for ranges); an offending field turns red with the
// reason as its tooltip and Apply stays disabled. Apply hands the whole set to the loop, which
// takes it at a cycle boundary. Load/Save use the same YAML as `capek --settings`.
class SettingsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit SettingsEditor(ControllerFacade* facade, QWidget* parent = nullptr);

  QLineEdit* field(const QString& key, int index) const;  // "stiffness", "kp", … (for tests)
  QPushButton* applyButton() const { return apply_; }
  QString problemText() const;
  bool loadFile(const QString& path, QString* error);  // nothing changes on error
  bool saveFile(const QString& path, QString* error);
  void showSettings(const ControllerSettings& s);

 Q_SIGNALS:
  void fileUsed(const QString& path);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Field {
    QString key;
    int index;
    QLineEdit* edit;
  };
  void retranslate();
  void revalidate();
  void apply();
  void refreshFingerprint();
  void addRow(QGridLayout* grid, int row, const QString& key, int count);

  ControllerFacade* facade_;
  std::vector<Field> fields_;
  ControllerSettings edited_;
  bool edited_valid_ = true;
  QGroupBox* box_;
  QComboBox* mode_;
  QLabel* mode_label_;
  std::vector<QLabel*> row_labels_;
  QLabel* problem_;
  QLabel* fingerprint_;
  QPushButton *apply_, *revert_, *load_, *save_;
};

}  // namespace capek::console
