#pragma once
#include <QMenu>
#include <QPointer>

class QAction;
class QDialog;
class QTextBrowser;

namespace capek::console {

// The main window's Help menu: About (version, build, Qt, the connection), the keyboard
// shortcuts, a short operator guide and the 3D view's mouse controls. Each opens a non-modal
// page (the stop button stays usable), one at a time; the texts follow the language.
class HelpMenu : public QMenu {
  Q_OBJECT
 public:
  enum class Page { About, Shortcuts, Guide, Mouse };
  HelpMenu(QString connection, QWidget* parent);

  QAction* action(Page p) const;
  QString text(Page p) const;  // the page's HTML, as shown
  QDialog* open(Page p);       // shows it (also what the actions do)
  QDialog* openDialog() const { return dialog_; }

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  QString pageTitle(Page p) const;

  QString connection_;
  QAction *about_, *shortcuts_, *guide_, *mouse_;
  QPointer<QDialog> dialog_;
  QTextBrowser* browser_ = nullptr;
  Page shown_ = Page::About;
};

}  // namespace capek::console
