// Issue 16 in the console: the stiffness editor's errors (every one at once, as the operator names
// the field), "Applied at t = …", Load/Save in view, the last file offered (never applied by
// itself); confirmations that name the target, its joints and the duration with a ghost in the 3D
// view; the Help menu. Offscreen, on the real facade and the embedded cell.
#include <QDialog>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <cmath>

#include "arm_view.hpp"
#include "capek_version.hpp"
#include "config/named_poses.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "experiment_form.hpp"
#include "experiments_panel.hpp"
#include "help_menu.hpp"
#include "language.hpp"
#include "settings_editor.hpp"

using namespace capek;
using namespace capek::console;

namespace {

void type_into(QLineEdit* e, const QString& text) {
  e->selectAll();
  QTest::keyClick(e, Qt::Key_Backspace);
  QTest::keyClicks(e, text);
}

// The editor's texts with their no-break spaces as plain ones, for comparing.
QString plain(QString s) {
  return s.replace(QChar(0x00A0), QLatin1Char(' '));
}

// P2's joints as the question must give them, in degrees to one decimal.
QString joints_in_degrees(const JointVector& q) {
  QStringList parts;
  for (int i = 0; i < kJoints; ++i) parts << QStringLiteral("A%1 %2°").arg(i + 1).arg(q[i] * 180 / M_PI, 0, 'f', 1);
  // (compared with plain(): the question has no-break spaces inside each joint)
  return parts.join(QStringLiteral(", "));
}

// Whether the whole of `w` is shown: inside its window and every scroll area above it.
bool fully_visible(QWidget* w) {
  return w->isVisible() && !w->visibleRegion().isEmpty() && w->visibleRegion().boundingRect() == w->rect();
}

}  // namespace

class EditorHelpTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }
  void cleanup() { Confirmation::set_answerer({}); }

  void everyErrorAtOnceNamedAsTheOperatorSeesIt() {
    Console c;
    QVERIFY(c.started);
    SettingsEditor* ed = c.window->settingsEditor();
    QLineEdit* ky = ed->field(QStringLiteral("stiffness"), 1);
    QLineEdit* kp3 = ed->field(QStringLiteral("kp"), 2);
    QLineEdit* mass = ed->field(QStringLiteral("virtual_mass"), 0);
    QVERIFY(ky && kp3 && mass);
    const QString before = c.facade->active_fingerprint();
    type_into(ky, QStringLiteral("2000000"));
    type_into(kp3, QStringLiteral("abc"));
    // Both at once, by their operator names, with the values and the limit in units.
    const QStringList problems = ed->problems();
    QCOMPARE(problems.size(), 2);
    QVERIFY2(plain(problems.join(QLatin1Char('\n')))
                 .contains(QStringLiteral("stiffness y: 2 000 000 N/m is above the maximum 1 000 000 N/m")),
             qPrintable(problems.join(QLatin1Char('\n'))));
    QVERIFY2(problems.join(QLatin1Char('\n')).contains(QStringLiteral("joint gain K_p A3: 'abc' is not a number")),
             qPrintable(problems.join(QLatin1Char('\n'))));
    QVERIFY(!problems.join(QString()).contains(QStringLiteral("stiffness[")));
    QVERIFY(ed->findChild<QListWidget*>(QStringLiteral("problemList"))->isVisibleTo(ed));
    // Each offending field marked, and only those.
    QVERIFY(ky->styleSheet().contains(QStringLiteral("ffc8c8")));
    QVERIFY(kp3->styleSheet().contains(QStringLiteral("ffc8c8")));
    QVERIFY(mass->styleSheet().isEmpty());
    QVERIFY(ky->toolTip().contains(QStringLiteral("above the maximum")));
    // Apply refused: disabled, and a click changes nothing.
    QVERIFY(!ed->applyButton()->isEnabled());
    ed->applyButton()->click();
    QTest::qWait(200);
    QCOMPARE(c.facade->active_fingerprint(), before);
    QVERIFY(ed->appliedText().isEmpty());
    // A third, below its minimum, joins the other two.
    type_into(mass, QStringLiteral("0"));
    QCOMPARE(ed->problems().size(), 3);
    QVERIFY2(plain(ed->problemText()).contains(QStringLiteral("virtual mass x: 0 kg is below the minimum 0.001 kg")),
             qPrintable(ed->problemText()));

    // Fixed: no problems, Apply reaches the loop and the editor says when.
    type_into(ky, QStringLiteral("1200"));
    type_into(kp3, QStringLiteral("0.04"));
    type_into(mass, QStringLiteral("0.3"));
    QVERIFY2(ed->problems().isEmpty(), qPrintable(ed->problemText()));
    QVERIFY(ed->applyButton()->isEnabled());
    ed->applyButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(ed->appliedText().startsWith(QStringLiteral("Applied at t = ")), 5000);
    QCOMPARE(c.facade->active_settings().stiffness[1], 1200.0);
    const double t = ed->appliedText().mid(QStringLiteral("Applied at t = ").size()).section(QLatin1Char(' '), 0, 0).toDouble();
    QVERIFY2(t > 0 && t <= c.facade->status().time_s + 0.05, qPrintable(ed->appliedText()));
  }

  // In Czech the fields show a decimal comma and take "0,04" as well as "0.04"; never a thousands
  // separator ("1,000" in English is not a number). A switch back shows points again.
  void czechFieldsTakeADecimalComma() {
    Console c;
    QVERIFY(c.started);
    SettingsEditor* ed = c.window->settingsEditor();
    QLineEdit* kp3 = ed->field(QStringLiteral("kp"), 2);
    QLineEdit* ky = ed->field(QStringLiteral("stiffness"), 1);
    QVERIFY(kp3 && ky);
    type_into(ky, QStringLiteral("1,000"));
    QVERIFY2(ed->problemText().contains(QStringLiteral("'1,000' is not a number")), qPrintable(ed->problemText()));
    c.window->setLanguage(QStringLiteral("cs"));  // not read as Czech's 1,000 = 1 on the way
    QCOMPARE(ky->text(), QStringLiteral("1,000"));
    c.window->setLanguage(QStringLiteral("en"));
    type_into(ky, QStringLiteral("1000"));
    const QString shown = kp3->text();  // "0.05"
    QVERIFY2(shown.contains(QLatin1Char('.')), qPrintable(shown));
    c.window->setLanguage(QStringLiteral("cs"));
    QCOMPARE(kp3->text(), QString(shown).replace(QLatin1Char('.'), QLatin1Char(',')));
    type_into(kp3, QStringLiteral("0,04"));
    QVERIFY2(ed->problems().isEmpty(), qPrintable(ed->problemText()));
    ed->applyButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(c.facade->active_settings().kp[2], 0.04, 5000);
    type_into(kp3, QStringLiteral("0.045"));  // a point is still a decimal point
    QVERIFY2(ed->problems().isEmpty(), qPrintable(ed->problemText()));
    type_into(ky, QStringLiteral("1234,5678"));  // not rounded by the switch below
    c.window->setLanguage(QStringLiteral("en"));
    QCOMPARE(kp3->text(), QStringLiteral("0.045"));
    QCOMPARE(ky->text(), QStringLiteral("1234.5678"));
    type_into(kp3, QStringLiteral("0,045"));  // English has no decimal comma
    QVERIFY2(ed->problemText().contains(QStringLiteral("is not a number")), qPrintable(ed->problemText()));
  }

  void loadAndSaveAreInViewAtBothWindowSizes() {
    for (const QSize size : {QSize(1280, 800), QSize(1600, 1000)}) {
      QSettings().clear();
      // With the last file's offer shown too, which takes room above the fields.
      QSettings().setValue(QStringLiteral("settings/last_file"), QStringLiteral("/some/where/a-long-settings-file-name.yaml"));
      Console c;
      c.window->resize(size);
      c.window->findChild<QDockWidget*>(QStringLiteral("editorDock"))->raise();
      QTest::qWait(300);
      SettingsEditor* ed = c.window->settingsEditor();
      auto* dock = c.window->findChild<QDockWidget*>(QStringLiteral("editorDock"));
      qInfo("window %dx%d, dock %dx%d, editor %dx%d (min %dx%d), load at %d,%d visible %d,%d %dx%d", c.window->width(),
            c.window->height(), dock->width(), dock->height(), ed->width(), ed->height(), ed->minimumSizeHint().width(),
            ed->minimumSizeHint().height(), ed->loadButton()->x(), ed->loadButton()->y(),
            ed->loadButton()->visibleRegion().boundingRect().x(), ed->loadButton()->visibleRegion().boundingRect().y(),
            ed->loadButton()->visibleRegion().boundingRect().width(), ed->loadButton()->visibleRegion().boundingRect().height());
      QVERIFY2(fully_visible(ed->loadButton()), qPrintable(QStringLiteral("Load… at %1×%2").arg(size.width()).arg(size.height())));
      QVERIFY2(fully_visible(ed->saveButton()), qPrintable(QStringLiteral("Save… at %1×%2").arg(size.width()).arg(size.height())));
      QVERIFY(fully_visible(ed->applyButton()));
      QVERIFY(fully_visible(ed->findChild<QPushButton*>(QStringLiteral("revert"))));
      QVERIFY(fully_visible(ed->offerLoadButton()));
      QVERIFY(fully_visible(ed->offerDismissButton()));
    }
  }

  void lastFileIsOfferedAndAppliesNothingByItself() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("last.yaml"));
    {
      Console c;
      SettingsEditor* ed = c.window->settingsEditor();
      type_into(ed->field(QStringLiteral("stiffness"), 0), QStringLiteral("777"));
      QString error;
      QVERIFY2(ed->saveFile(path, &error), qPrintable(error));  // remembered as the last file
      c.window->close();
    }
    QCOMPARE(QSettings().value(QStringLiteral("settings/last_file")).toString(), path);
    {
      Console again;  // the next start
      SettingsEditor* ed = again.window->settingsEditor();
      QCOMPARE(ed->offeredFile(), path);
      QVERIFY(ed->findChild<QWidget*>(QStringLiteral("lastFileOffer"))->isVisibleTo(again.window.get()));
      // Offered only: neither the editor nor the loop has it.
      QTest::qWait(300);
      QVERIFY(ed->field(QStringLiteral("stiffness"), 0)->text() != QStringLiteral("777"));
      QVERIFY(again.facade->active_settings().stiffness[0] != 777.0);
      ed->offerLoadButton()->click();  // the operator's Load: into the editor, still not applied
      QCOMPARE(ed->field(QStringLiteral("stiffness"), 0)->text(), QStringLiteral("777"));
      QVERIFY(ed->offeredFile().isEmpty());
      QVERIFY(!ed->findChild<QWidget*>(QStringLiteral("lastFileOffer"))->isVisibleTo(again.window.get()));
      QTest::qWait(300);
      QVERIFY(again.facade->active_settings().stiffness[0] != 777.0);
      QVERIFY(ed->appliedText().isEmpty());
    }
    {
      Console third;  // Dismiss: the bar goes, nothing loaded
      SettingsEditor* ed = third.window->settingsEditor();
      QCOMPARE(ed->offeredFile(), path);
      ed->offerDismissButton()->click();
      QVERIFY(ed->offeredFile().isEmpty());
      QVERIFY(ed->field(QStringLiteral("stiffness"), 0)->text() != QStringLiteral("777"));
    }
  }

  void aMoveQuestionNamesTheTargetAndShowsItsGhost() {
    Console c;
    QVERIFY(c.started);
    QTRY_VERIFY(c.facade->cycles_seen() > 10);
    ArmView* arm = c.window->armView();
    QVERIFY(!arm->hasTargetPose());
    QString question;
    bool ghost_while_asking = false;
    Confirmation::set_answerer([&](const QString& q) {
      question = plain(q);
      ghost_while_asking = arm->hasTargetPose();
      return false;
    });
    QString error;
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error));
    QVERIFY2(question.contains(QStringLiteral("P2")), qPrintable(question));
    QVERIFY2(question.contains(joints_in_degrees(*named_pose("P2"))), qPrintable(question));
    QVERIFY2(question.contains(QStringLiteral("Duration: about ")), qPrintable(question));
    QVERIFY(ghost_while_asking);
    QVERIFY(!arm->hasTargetPose());  // removed with the answer
    // In Czech the joints have a decimal comma.
    c.window->setLanguage(QStringLiteral("cs"));
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error));
    QVERIFY2(question.contains(QStringLiteral("A2 90,0°")) && !question.contains(QStringLiteral("90.0")), qPrintable(question));
    c.window->setLanguage(QStringLiteral("en"));
  }

  void anExperimentQuestionNamesItsStartPoseAndShowsItsGhost() {
    Console c;
    QVERIFY(c.started);
    QTemporaryDir dir;
    ArmView* arm = c.window->armView();
    ExperimentsPanel* ex = c.window->experimentsPanel();
    ex->setOutputRoot(dir.path());
    QVERIFY(ex->setExperiment(QStringLiteral("joint-step")));
    QVERIFY(ex->form()->setValue(QStringLiteral("poses"), QStringLiteral("P1")));  // starts at P1, the arm is at P3
    QString question;
    bool ghost_while_asking = false;
    Confirmation::set_answerer([&](const QString& q) {
      question = plain(q);
      ghost_while_asking = arm->hasTargetPose();
      return false;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    QVERIFY(finished.wait(20000));  // refused: answered no
    QVERIFY2(question.contains(QStringLiteral("joint-step")), qPrintable(question));
    QVERIFY2(question.contains(QStringLiteral("Target: P1 — ") + joints_in_degrees(*named_pose("P1"))),
             qPrintable(question));
    QVERIFY2(question.contains(QStringLiteral("Duration: about ")), qPrintable(question));
    QVERIFY(ghost_while_asking);
    QVERIFY(!arm->hasTargetPose());
  }

  void helpMenuAboutShowsTheVersion() {
    Console c;
    HelpMenu* help = c.window->helpMenu();
    QVERIFY(help);
    QVERIFY(c.window->menuBar()->actions().contains(help->menuAction()));
    help->action(HelpMenu::Page::About)->trigger();
    QDialog* d = help->openDialog();
    QVERIFY(d && d->isVisible());
    const QString about = d->findChild<QTextBrowser*>(QStringLiteral("helpText"))->toPlainText();
    QVERIFY2(about.contains(QStringLiteral(CAPEK_VERSION)), qPrintable(about));
    QVERIFY2(about.contains(QString::fromLatin1(qVersion())), qPrintable(about));
    QVERIFY2(about.contains(QStringLiteral("embedded simulated cell")), qPrintable(about));
    // The other pages: the guide's sections, the real mouse bindings, the stop's shortcut.
    const QString guide = help->text(HelpMenu::Page::Guide);
    for (const char* section : {"Start", "Stop and acknowledge", "Experiments", "Calibration", "Cleaning", "Recording"})
      QVERIFY2(guide.contains(QStringLiteral("<h3>%1</h3>").arg(QLatin1String(section))), section);
    const QString mouse = help->text(HelpMenu::Page::Mouse);
    QVERIFY(mouse.contains(QStringLiteral("Left drag")) && mouse.contains(QStringLiteral("Wheel")));
    QVERIFY(help->text(HelpMenu::Page::Shortcuts).contains(QStringLiteral("Esc")));
    // In Czech too.
    c.window->setLanguage(QStringLiteral("cs"));
    QCOMPARE(help->title(), QStringLiteral("Nápo&věda"));
    c.window->setLanguage(QStringLiteral("en"));
    d->close();
  }
};

QTEST_MAIN(EditorHelpTest)
#include "test_editor_help.moc"
