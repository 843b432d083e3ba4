#pragma once
#include <QWidget>
#include <vector>

#include "control/controller_settings.hpp"

class QComboBox;
class QFrame;
class QGridLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace capek::console {

class ControllerFacade;

// Stiffness and gain editor. Every field is checked as it is typed (a number, finite, and the
// core's own ControllerSettings::problems() for ranges); every offending field turns red with the
// reason as its tooltip, the list under the fields names them all at once as the operator reads
// them ("stiffness y: 2 000 000 N/m is above the maximum 1 000 000 N/m"), and Apply stays
// disabled. Apply hands the whole set to the loop, which takes it at a cycle boundary; the
// editor then says at which controller time. Load/Save use the same YAML as `capek --settings`.
// The buttons sit under the fields' own scroll area, so they stay visible in a short dock.
class SettingsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit SettingsEditor(ControllerFacade* facade, QWidget* parent = nullptr);

  QLineEdit* field(const QString& key, int index) const;  // "stiffness", "kp", … (for tests)
  QPushButton* applyButton() const { return apply_; }
  QPushButton* loadButton() const { return load_; }
  QPushButton* saveButton() const { return save_; }
  QString problemText() const;   // every problem, one a line (empty: none)
  QStringList problems() const;  // the list as shown
  QString appliedText() const;   // "Applied at t = 12.3 s", once the loop has taken an Apply
  bool loadFile(const QString& path, QString* error);  // nothing changes on error
  bool saveFile(const QString& path, QString* error);
  void showSettings(const ControllerSettings& s);
  // The last settings file of the previous session, offered in a bar above the fields ("Last
  // used: FILE — Load / Dismiss"); nothing is loaded or applied until the operator says so.
  void offerLastFile(const QString& path);
  QString offeredFile() const;  // empty once loaded, dismissed or not offered
  QPushButton* offerLoadButton() const { return offer_load_; }
  QPushButton* offerDismissButton() const { return offer_dismiss_; }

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
  QString fieldName(const QString& key, int index) const;  // "stiffness y", "joint gain K_p A3"
  QString fieldHelp(const QString& key, int index) const;  // the field's tooltip without a problem
  QString valueText(const QString& key, int index, double v) const;  // "1 000 000 N/m"
  QString rangeProblem(const SettingsProblem& p) const;

  ControllerFacade* facade_;
  std::vector<Field> fields_;
  ControllerSettings edited_;
  bool edited_valid_ = true;
  QString offered_;
  QString applying_;      // the fingerprint of an Apply the loop has not taken yet
  double applied_t_ = -1;  // the controller's time when it had
  QFrame* offer_;
  QLabel* offer_label_;
  QPushButton *offer_load_, *offer_dismiss_;
  QGroupBox* box_;
  QComboBox* mode_;
  QLabel* mode_label_;
  std::vector<QLabel*> row_labels_;
  QLabel* problems_title_;
  bool fields_comma_ = false;  // the fields' language writes a decimal comma (it read them last)
  QListWidget* problems_;
  QLabel* applied_;
  QLabel* fingerprint_;
  QPushButton *apply_, *revert_, *load_, *save_;
};

}  // namespace capek::console
