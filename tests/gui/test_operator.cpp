// What the operator sees of the console's own state (issue 16): every state in the banner, the
// controls enabled only when they can act, one clock, a recording shown everywhere, Quit asking.
// Offscreen, on the real facade and simulated cell.
#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QDir>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QWindow>
#include <QtTest>

#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "experiments_panel.hpp"
#include "plot_panel.hpp"
#include "record/csv_reader.hpp"
#include "recording_panel.hpp"
#include "stop_banner.hpp"

using namespace capek;
using namespace capek::console;

class OperatorTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }
  void cleanup() { Confirmation::set_answerer({}); }
  // While a question is open the banner says so, with the question's title; after the answer it
  // is back to what runs.
  void theBannerSaysAQuestionIsOpen() {
    Console c;
    QVERIFY(c.started);
    StopBanner* banner = c.window->stopBanner();
    QTRY_VERIFY(banner->stateText().startsWith(QStringLiteral("RUNNING")));
    QString during;
    Confirmation::set_answerer([&](const QString&) {
      QTest::qWait(150);  // a few updates while the dialog would be open
      during = banner->stateText();
      return false;
    });
    QString error;
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P1"), &error));
    QCOMPARE(during, QStringLiteral("WAITING FOR CONFIRMATION: Move the robot"));
    QTRY_VERIFY(banner->stateText().startsWith(QStringLiteral("RUNNING — motion allowed")));
  }

  // A move says where it goes and how long it has left, counting down, then the banner returns.
  void theBannerSaysWhereAMoveGoesAndTheTimeLeft() {
    Console c;
    QVERIFY(c.started);
    Confirmation::set_answerer([](const QString&) { return true; });
    StopBanner* banner = c.window->stopBanner();
    QTRY_VERIFY(c.facade->history().size() > 5);
    QString error;
    QVERIFY2(c.window->experimentsPanel()->requestMove(QStringLiteral("P1"), &error), qPrintable(error));
    const QRegularExpression moving(QStringLiteral("^RUNNING — moving to P1, (\\d+\\.\\d) s left$"));
    QTRY_VERIFY_WITH_TIMEOUT(moving.match(banner->stateText()).hasMatch(), 5000);
    const double first = moving.match(banner->stateText()).captured(1).toDouble();
    const double first_t = c.facade->status().time_s;
    QVERIFY(first > 0.5);
    QTest::qWait(500);
    const auto later = moving.match(banner->stateText());
    QVERIFY2(later.hasMatch(), qPrintable(banner->stateText()));
    // It counts down with the controller's clock (a loaded machine's cell may run behind the
    // wall clock): the banner's 0.1 s rounding and a poll's age at either end are the margin.
    const double elapsed = c.facade->status().time_s - first_t;
    QVERIFY2(elapsed > 0.05 && std::abs(first - later.captured(1).toDouble() - elapsed) < 0.25,
             qPrintable(QStringLiteral("%1 after %2 s").arg(banner->stateText()).arg(elapsed)));
    // A question asked while the arm moves (the brush) does not hide the move or say it holds.
    QString state_during, detail_during;
    Confirmation::set_answerer([&](const QString&) {
      QTest::qWait(100);
      state_during = banner->stateText();
      detail_during = c.window->findChild<QLabel*>(QStringLiteral("stopDetail"))->text();
      return false;
    });
    c.window->findChild<QAbstractButton*>(QStringLiteral("brushSwitch"))->click();
    QVERIFY2(moving.match(state_during).hasMatch(), qPrintable(state_during));
    QVERIFY2(detail_during.contains(QStringLiteral("A question is open: Brush motor")), qPrintable(detail_during));
    QTRY_VERIFY_WITH_TIMEOUT(banner->stateText().startsWith(QStringLiteral("RUNNING — motion allowed")), 30000);
  }

  // Paused plots say so, above the plots; resumed, the mark goes.
  void pausedPlotsAreMarked() {
    Console c;
    QVERIFY(c.started);
    auto* mark = c.window->findChild<QLabel*>(QStringLiteral("plotsPaused"));
    QVERIFY(mark && !mark->isVisible());
    c.window->plotPanel()->setPaused(true);
    QVERIFY(mark->isVisible());
    QVERIFY2(mark->text().startsWith(QStringLiteral("PAUSED — the plots stand still at t = ")), qPrintable(mark->text()));
    c.window->plotPanel()->setPaused(false);
    QVERIFY(!mark->isVisible());
  }

  // Acknowledge only with a stop to acknowledge; Calibrate and the brush not while stopped.
  void controlsAreEnabledOnlyWhenTheyCanAct() {
    Console c;
    QVERIFY(c.started);
    QAction* acknowledge = c.window->acknowledgeAction();
    QAction* calibrate = c.window->calibrateAction();
    auto* calibrate_button = c.window->findChild<QPushButton*>(QStringLiteral("openCalibration"));
    auto* brush = c.window->findChild<QAbstractButton*>(QStringLiteral("brushSwitch"));
    QVERIFY(calibrate_button && brush);
    QTRY_VERIFY(!c.facade->stopped() && c.facade->history().size() > 5);
    QTRY_VERIFY(!acknowledge->isEnabled());
    QVERIFY(calibrate->isEnabled() && calibrate_button->isEnabled() && brush->isEnabled());
    c.facade->software_stop();
    QTRY_VERIFY(c.facade->stopped());
    QTRY_VERIFY(acknowledge->isEnabled());
    QVERIFY(!calibrate->isEnabled());
    QVERIFY(!calibrate_button->isEnabled());
    QVERIFY(!brush->isEnabled());
    acknowledge->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    QTRY_VERIFY(!acknowledge->isEnabled());
    QTRY_VERIFY(calibrate->isEnabled() && calibrate_button->isEnabled() && brush->isEnabled());
  }

  // The status bar's clock is the session's, and a console recording's t_s is the same clock; a
  // recording in progress shows in the banner and the status bar, not only in its tab.
  void oneClockAndTheRecordingShownEverywhere() {
    QTemporaryDir dir;
    Console c;
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().time_s > 1.0, 10000);
    c.window->recordingPanel()->setFolder(dir.path());
    QString error;
    QVERIFY2(c.window->recordingPanel()->startRecording(&error), qPrintable(error));
    QTRY_VERIFY(c.window->stopBanner()->recordingText().startsWith(QStringLiteral("● Recording to ") +
                                                                    c.facade->recording_dir()));
    auto* rec = c.window->findChild<QLabel*>(QStringLiteral("statusRecording"));
    QVERIFY(rec && rec->isVisible() && rec->text().startsWith(QStringLiteral("● REC 0:0")));
    QTest::qWait(1200);
    const double started = c.facade->status().time_s - c.facade->recording_seconds();
    c.window->recordingPanel()->stopRecording();
    const double stopped_at = c.facade->status().time_s;
    QTRY_VERIFY(c.window->stopBanner()->recordingText().isEmpty());
    QTRY_VERIFY(!rec->isVisible());
    const QString clock = c.window->statusClock()->text();
    QVERIFY2(clock.startsWith(QStringLiteral("Session t = ")), qPrintable(clock));
    const CsvTable t = read_csv_file(QDir(c.facade->recording_dir()).filePath(QStringLiteral("samples.csv")).toStdString(),
                                     CsvReadOptions{{"t_s"}});
    QVERIFY2(t.ok() && t.rows() > 50, t.error.c_str());
    const auto& ts = *t.column("t_s");
    // The first and last rows on the session's clock, where the status bar was at start and stop.
    QVERIFY2(std::abs(ts.front() - started) < 0.2, qPrintable(QString::number(ts.front()) + " vs " + QString::number(started)));
    QVERIFY2(std::abs(ts.back() - stopped_at) < 0.2, qPrintable(QString::number(ts.back()) + " vs " + QString::number(stopped_at)));
  }

  // Quit asks while work would be cut short, and names it; no keeps the window; nothing running
  // quits without asking.
  void quitAsksWhileARecordingRuns() {
    QTemporaryDir dir;
    Console c;
    QVERIFY(c.started);
    QStringList asked;
    bool answer = false;
    Confirmation::set_answerer([&](const QString& q) {
      asked << q;
      return answer;
    });
    c.window->recordingPanel()->setFolder(dir.path());
    QString error;
    QVERIFY2(c.window->recordingPanel()->startRecording(&error), qPrintable(error));
    c.window->quitAction()->trigger();
    QCOMPARE(asked.size(), 1);
    QVERIFY2(asked.first().contains(QStringLiteral("the recording to %1 is stopped").arg(c.facade->recording_dir())),
             qPrintable(asked.first()));
    QVERIFY(c.window->isVisible());
    QVERIFY(c.facade->recording());
    // The window's own close button: the window system's close (QWindow::close, a spontaneous
    // event, as a click on the title bar's ×) asks too.
    QVERIFY(c.window->windowHandle());
    QVERIFY(!c.window->windowHandle()->close());
    QCOMPARE(asked.size(), 2);
    QVERIFY(asked.last().contains(QStringLiteral("the recording")));
    QVERIFY(c.window->isVisible());
    QVERIFY(c.facade->recording());
    // A programmatic close (a test's teardown, --screenshot) never waits on a question.
    QVERIFY(c.window->close());
    QCOMPARE(asked.size(), 2);
    c.window->show();
    QVERIFY(c.facade->recording());
    asked.removeLast();
    answer = true;
    c.window->quitAction()->trigger();
    QCOMPARE(asked.size(), 2);
    QVERIFY(!c.window->isVisible());
    c.window->show();
    c.window->recordingPanel()->stopRecording();
    c.window->quitAction()->trigger();  // nothing running: no question
    QCOMPARE(asked.size(), 2);
    QVERIFY(!c.window->isVisible());
  }
};

QTEST_MAIN(OperatorTest)
#include "test_operator.moc"
