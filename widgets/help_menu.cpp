#include "help_menu.hpp"

#include <QAction>
#include <QDate>
#include <QDialog>
#include <QDialogButtonBox>
#include <QEvent>
#include <QLocale>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtGlobal>

#include "capek_version.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QString row(const QString& key, const QString& what) {
  return QStringLiteral("<tr><td style='padding-right:14px'><b>%1</b></td><td>%2</td></tr>").arg(key, what);
}

}  // namespace

HelpMenu::HelpMenu(QString connection, QWidget* parent) : QMenu(parent), connection_(std::move(connection)) {
  setObjectName(QStringLiteral("helpMenu"));
  guide_ = addAction(QString(), this, [this] { open(Page::Guide); });
  shortcuts_ = addAction(QString(), this, [this] { open(Page::Shortcuts); });
  mouse_ = addAction(QString(), this, [this] { open(Page::Mouse); });
  addSeparator();
  about_ = addAction(QString(), this, [this] { open(Page::About); });
  about_->setObjectName(QStringLiteral("helpAbout"));
  guide_->setShortcut(QKeySequence::HelpContents);  // F1
  retranslate();
}

QAction* HelpMenu::action(Page p) const {
  switch (p) {
    case Page::About: return about_;
    case Page::Shortcuts: return shortcuts_;
    case Page::Guide: return guide_;
    case Page::Mouse: return mouse_;
  }
  return about_;
}

QString HelpMenu::pageTitle(Page p) const {
  switch (p) {
    case Page::About: return tr("About Capek Console");
    case Page::Shortcuts: return tr("Keyboard shortcuts");
    case Page::Guide: return tr("Operator guide");
    case Page::Mouse: return tr("3D view: mouse controls");
  }
  return {};
}

namespace {
// The compiler's "Dec 18 2026" as 2026-12-18: the same in every language.
QString build_date() {
  const QDate d = QLocale::c().toDate(QStringLiteral(__DATE__).simplified(), QStringLiteral("MMM d yyyy"));
  return d.isValid() ? d.toString(Qt::ISODate) : QStringLiteral(__DATE__);
}
}  // namespace

QString HelpMenu::text(Page p) const {
  switch (p) {
    case Page::About:
      return QStringLiteral("<h3>Capek Console %1</h3>").arg(QStringLiteral(CAPEK_VERSION)) +
             tr("<p>The operator console of the KUKA LBR iiwa 7 shoe-cleaning cell.</p>") +
             QStringLiteral("<table>") + row(tr("Version"), QStringLiteral(CAPEK_VERSION)) +
             row(tr("Build"), tr("%1, built %2 %3").arg(QStringLiteral(CAPEK_BUILD_TYPE), build_date(),
                                                        QStringLiteral(__TIME__))) +
             row(tr("Qt"), tr("%1 (built with %2)").arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR))) +
             row(tr("Connection"), Texts::connection(connection_).toHtmlEscaped()) + QStringLiteral("</table>");
    case Page::Shortcuts:
      return QStringLiteral("<table>") +
             row(tr("Esc"), tr("Software stop, from any window of the console (not the hardware emergency stop)")) +
             row(tr("F1"), tr("This operator guide")) +
             row(tr("Ctrl+O"), tr("Open a recording to replay it")) +
             row(tr("Ctrl+Q"), tr("Quit (asks first while a recording, an experiment, a calibration or a cleaning runs)")) +
             row(tr("Alt+F, Alt+V, Alt+L, Alt+S, Alt+H"), tr("The menus: File, View, Language, Settings, Help")) +
             row(tr("Tab, Shift+Tab"), tr("The next or previous field or button")) +
             row(tr("Space"), tr("Presses the focused button")) +
             row(tr("Y, N (in a confirmation)"), tr("Yes, No; Esc or Enter answers No (the default)")) +
             QStringLiteral("</table>");
    case Page::Guide:
      return tr("<h3>Start</h3><p>The console starts on the embedded simulated cell, or on the robot with "
                "<tt>--robot HOST[:PORT]</tt>. The banner at the top says whether the robot runs or is stopped. "
                "On the robot, run <b>Settings → Check connection…</b> before the first move: nothing moves "
                "during the check. The stiffness editor offers the settings file used last; nothing is "
                "applied until you press Apply.</p>") +
             tr("<h3>Stop and acknowledge</h3><p><b>SOFTWARE STOP (Esc)</b> latches a stop: the arm holds. "
                "It is not the emergency stop: in danger use the smartPAD's or the cell's emergency stop. "
                "After any stop, release and reset the emergency stop, then press <b>Acknowledge</b>. "
                "Nothing asked before the stop continues by itself.</p>") +
             tr("<h3>Experiments</h3><p>In <b>Experiments</b> choose a pose or an experiment. "
                "Parameters are checked as you type (a red field is out of range). <b>Move…</b> and "
                "<b>Run…</b> ask first, naming the target pose, its joints and the duration, and show the "
                "target in blue in the 3D view. <b>Abort</b> holds the arm; the results go to the output "
                "folder (report.md, summary.json, samples.csv).</p>") +
             tr("<h3>Calibration</h3><p><b>Calibrate tool…</b> measures the tool's mass, centre of mass "
                "and offsets. The wizard moves the arm pose by pose, each move confirmed with its target "
                "shown in blue. Keep the tool free: nothing may touch it. Save or Apply the result at "
                "the end.</p>") +
             tr("<h3>Cleaning</h3><p>In <b>Cleaning</b>, <b>Preview</b> plans the strokes over the shoe "
                "(nothing moves). Starting asks with the strokes, the time and the force; the brush runs "
                "while the arm presses the shoe. The coverage is drawn green (brushed) and red. After a "
                "stop, acknowledge it and the console asks whether to resume.</p>") +
             tr("<h3>Recording</h3><p>In <b>Recording</b> choose a folder and start: every control "
                "cycle goes to samples.csv, with meta.json beside it. Experiments and cleanings record "
                "their own runs as well.</p>");
    case Page::Mouse:
      return QStringLiteral("<table>") + row(tr("Left drag"), tr("Orbits the view around its centre")) +
             row(tr("Right or middle drag"), tr("Pans the view")) + row(tr("Wheel"), tr("Zooms in and out")) +
             QStringLiteral("</table>") +
             tr("<p>The arm is drawn from the measured joints, the commanded arm as a translucent ghost, a "
                "target the console asks about in blue, and the external force as an arrow at the flange.</p>");
  }
  return {};
}

QDialog* HelpMenu::open(Page p) {
  if (!dialog_) {
    dialog_ = new QDialog(parentWidget());
    dialog_->setObjectName(QStringLiteral("helpDialog"));
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    auto* v = new QVBoxLayout(dialog_);
    browser_ = new QTextBrowser(dialog_);
    browser_->setObjectName(QStringLiteral("helpText"));
    v->addWidget(browser_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog_);
    connect(buttons, &QDialogButtonBox::rejected, dialog_, &QDialog::close);
    v->addWidget(buttons);
    dialog_->resize(560, 480);
    shown_ = Page::Guide;
  }
  if (p == Page::About && shown_ != Page::About) dialog_->resize(480, 300);  // a few lines
  if (p != Page::About && shown_ == Page::About) dialog_->resize(560, 480);
  shown_ = p;
  dialog_->setWindowTitle(pageTitle(p));
  browser_->setHtml(text(p));
  if (auto* box = dialog_->findChild<QDialogButtonBox*>())
    if (QPushButton* close = box->button(QDialogButtonBox::Close)) close->setText(tr("Close"));
  dialog_->show();
  dialog_->raise();
  return dialog_;
}

void HelpMenu::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QMenu::changeEvent(e);
}

void HelpMenu::retranslate() {
  setTitle(tr("&Help"));
  guide_->setText(tr("Operator &guide"));
  shortcuts_->setText(tr("&Keyboard shortcuts"));
  mouse_->setText(tr("3D view: &mouse controls"));
  about_->setText(tr("&About Capek Console"));
  if (dialog_) open(shown_);
}

}  // namespace capek::console
