// The console's widgets offscreen, on the real facade and the simulated cell (no mocks).
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "brush_panel.hpp"
#include "capek_version.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "experiment_form.hpp"
#include "experiments/runner.hpp"
#include "experiments_panel.hpp"
#include "language.hpp"
#include "plot_panel.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "recording_panel.hpp"
#include "safety_panel.hpp"
#include "settings_editor.hpp"
#include "stop_banner.hpp"
#include "util/json.hpp"

using namespace capek;
using namespace capek::console;

namespace {

// Every curve the plots draw: at most 2 vertices of its polyline in any pixel column of the screen.
void expect_at_most_two_points_per_pixel_column(const PlotPanel& plots) {
  int curves = 0;
  for (int channel = 0; channel < kChannelCount; ++channel) {
    const QPolygonF line = plots.drawnPoints(channel);
    if (line.isEmpty()) continue;
    ++curves;
    std::map<int, int> per_column;
    int most = 0, where = 0;
    for (const QPointF& p : line) {
      const int column = static_cast<int>(std::floor(p.x()));
      if (++per_column[column] > most) most = per_column[column], where = column;
    }
    QVERIFY2(most <= 2, qPrintable(QStringLiteral("channel %1: %2 points in pixel column %3 (%4 points in all)")
                                       .arg(channel)
                                       .arg(most)
                                       .arg(where)
                                       .arg(line.size())));
  }
  QVERIFY(curves > 20);  // the four charts' curves, all visible but one at most
}

void type_into(QLineEdit* e, const QString& text) {
  e->selectAll();
  QTest::keyClick(e, Qt::Key_Backspace);
  QTest::keyClicks(e, text);
}

}  // namespace

class ConsoleTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    use_test_settings();
    // Never the operator's own settings: test mode puts them under ~/.qttest.
    QVERIFY2(QSettings().fileName().contains(QStringLiteral("qttest")), qPrintable(QSettings().fileName()));
  }
  void init() { fresh_test_state(); }

  // On the embedded cell there is no robot to check: the action is off and the facade refuses.
  void checkConnectionIsOverFriOnly() {
    Console c;
    QVERIFY(c.started);
    QVERIFY(!c.window->checkAction()->isEnabled());
    QString error;
    QVERIFY(!c.facade->start_check(2, QDir::tempPath() + QStringLiteral("/capek-check-none"), &error));
    QVERIFY2(error.contains(QStringLiteral("--robot")), qPrintable(error));
    QVERIFY(!c.facade->check_busy());
  }

  void editorRejectsBadValuesAndApplyReachesTheLoop() {
    Console c;
    QVERIFY(c.started);
    SettingsEditor* ed = c.window->settingsEditor();
    QLineEdit* k0 = ed->field(QStringLiteral("stiffness"), 0);
    QLineEdit* kp2 = ed->field(QStringLiteral("kp"), 2);
    QVERIFY(k0 && kp2);
    QVERIFY(ed->applyButton()->isEnabled());

    type_into(k0, QStringLiteral("abc"));
    QVERIFY(!ed->applyButton()->isEnabled());
    QVERIFY(k0->styleSheet().contains(QStringLiteral("ffc8c8")));
    QVERIFY2(ed->problemText().contains(QStringLiteral("stiffness x: 'abc' is not a number")), qPrintable(ed->problemText()));

    type_into(k0, QStringLiteral("-5"));  // a number, out of the core's range
    QVERIFY(!ed->applyButton()->isEnabled());
    QVERIFY(k0->styleSheet().contains(QStringLiteral("ffc8c8")));
    QVERIFY2(ed->problemText().replace(QChar(0x00A0), QLatin1Char(' ')).contains(QStringLiteral("stiffness x: -5 N/m is below the minimum 1 N/m")),
             qPrintable(ed->problemText()));

    type_into(k0, QStringLiteral("1500"));
    QVERIFY(ed->applyButton()->isEnabled());
    QVERIFY(k0->styleSheet().isEmpty());

    type_into(kp2, QStringLiteral("2"));  // K_p lies in [0, 1]
    QVERIFY(!ed->applyButton()->isEnabled());
    QVERIFY(kp2->styleSheet().contains(QStringLiteral("ffc8c8")));
    QVERIFY(k0->styleSheet().isEmpty());  // only the offending field is marked
    type_into(kp2, QStringLiteral("0.04"));
    QVERIFY(ed->applyButton()->isEnabled());

    const QString before = c.facade->active_fingerprint();
    QCOMPARE(c.facade->active_settings().stiffness[0], 1000.0);
    QTest::mouseClick(ed->applyButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(c.facade->active_settings().stiffness[0], 1500.0, 5000);
    QCOMPARE(c.facade->active_settings().kp[2], 0.04);
    QVERIFY(c.facade->active_fingerprint() != before);
    auto* fp = c.window->findChild<QLabel*>(QStringLiteral("statusFingerprint"));
    QTRY_VERIFY(fp->text().contains(c.facade->active_fingerprint()));
  }

  void editorLoadsAndSavesTheCliYaml() {
    Console c;
    QTemporaryDir dir;
    SettingsEditor* ed = c.window->settingsEditor();
    type_into(ed->field(QStringLiteral("stiffness"), 1), QStringLiteral("777"));
    QString error;
    const QString path = dir.filePath(QStringLiteral("c.yaml"));
    QVERIFY2(ed->saveFile(path, &error), qPrintable(error));
    const auto loaded = load_controller_yaml_file(path.toStdString());
    QVERIFY(loaded.ok());
    QCOMPARE(loaded.value->stiffness[1], 777.0);
    QFile bad(dir.filePath(QStringLiteral("bad.yaml")));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("controller:\n  stiffness: [1, 2]\n");
    bad.close();
    QVERIFY(!ed->loadFile(bad.fileName(), &error));
    QVERIFY2(error.contains(QStringLiteral("bad.yaml:2:")), qPrintable(error));
    QCOMPARE(ed->field(QStringLiteral("stiffness"), 1)->text(), QStringLiteral("777"));  // nothing changed
  }

  void estopShowsPromptlyAndLatchesUntilAcknowledge() {
    Console c;
    SafetyPanel* panel = c.window->safetyPanel();
    StopBanner* banner = c.window->stopBanner();
    wait_controller_time(*c.facade, 0.3);
    QCOMPARE(panel->smartPadText(), QStringLiteral("released"));
    QVERIFY(banner->stateText().startsWith(QStringLiteral("RUNNING")));

    auto* press = c.window->findChild<QCheckBox*>(QStringLiteral("simSmartPad"));
    QVERIFY(press);
    press->click();  // the simulated cell's smartPAD button
    QTRY_COMPARE_WITH_TIMEOUT(panel->smartPadText(), QStringLiteral("PRESSED"), 5000);
    // From the cycle the e-stop first appears in to the drain that put it on screen: measured, and
    // printed. Promptness is the GUI poll's (one 33 ms period on a quiet machine); the bound here only
    // says it came through the poll at all, since a loaded machine delays the GUI thread.
    const double latency_ms = c.facade->last_stop_change_latency_ms();
    qInfo("the e-stop reached the screen %.1f ms after the cycle it appeared in", latency_ms);
    QVERIFY2(latency_ms >= 0 && latency_ms <= 1000, qPrintable(QString::number(latency_ms)));
    QTRY_VERIFY(banner->stateText().contains(QStringLiteral("smartPAD")));
    QVERIFY(panel->reasonText().contains(QStringLiteral("smartPAD")));

    press->click();  // released: the stop stays latched
    QTRY_COMPARE_WITH_TIMEOUT(panel->smartPadText(), QStringLiteral("released"), 5000);
    wait_controller_time(*c.facade, 0.5);
    QVERIFY(c.facade->stopped());
    QVERIFY(banner->stateText().startsWith(QStringLiteral("STOPPED")));
    c.window->grab().save(QDir::temp().filePath(QStringLiteral("capek-console-stopped.png")));  // for people to look at
    // No motion while stopped, even with the confirmation answered yes.
    Confirmation::set_answerer([](const QString&) { return true; });
    QString error;
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error));
    QVERIFY(error.contains(QStringLiteral("acknowledge")));

    auto* ack = banner->findChild<QPushButton*>(QStringLiteral("acknowledge"));
    QVERIFY(ack->isEnabled());
    ack->click();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    QTRY_VERIFY(banner->stateText().startsWith(QStringLiteral("RUNNING")));
  }

  void everyMotionIsConfirmedAndSoftwareStopNeedsAcknowledge() {
    Console c;
    wait_controller_time(*c.facade, 0.2);
    QStringList questions;
    bool answer = false;
    Confirmation::set_answerer([&](const QString& q) {
      questions << q;
      return answer;
    });
    QString error;
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error));  // answered no
    QCOMPARE(questions.size(), 1);
    QVERIFY(questions.first().contains(QStringLiteral("P2")));
    QVERIFY(c.facade->status().trajectory_done);

    // Esc is the software stop, labelled as such.
    QVERIFY(c.window->stopAction()->text().contains(QStringLiteral("SOFTWARE STOP")));
    QTest::keyClick(c.window.get(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 5000);
    QCOMPARE(c.facade->status().reason, StopReason::SoftwareStop);
    answer = true;
    QVERIFY(!c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error));
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    QVERIFY2(c.window->experimentsPanel()->requestMove(QStringLiteral("P2"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->status().trajectory_done, 5000);  // it moves

    // The brush asks too.
    questions.clear();
    answer = false;
    auto* brush = c.window->findChild<QPushButton*>(QStringLiteral("brushSwitch"));
    brush->click();
    QCOMPARE(questions.size(), 1);
    wait_controller_time(*c.facade, 0.1);
    QVERIFY(!c.facade->status().brush_requested);
  }

  void recordingWritesTheSampleCsvWithoutDrops() {
    Console c;
    QTemporaryDir dir;
    RecordingPanel* rec = c.window->recordingPanel();
    rec->setFolder(dir.path());
    QString error;
    QVERIFY2(rec->startRecording(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->recorder().samples_written() >= 150, 20000);
    rec->stopRecording();
    QCOMPARE(c.facade->recorder().drops(), std::uint64_t{0});
    const QString out = rec->lastRecordingDir();
    QVERIFY(out.startsWith(dir.path()));
    QFile csv(QDir(out).filePath(QStringLiteral("samples.csv")));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QByteArray header = csv.readLine().trimmed();
    QStringList expected;
    // The console runs the simulated cell here, whose records carry the contact truth.
    for (const auto& h : CsvSampleWriter::header(true, true)) expected << QString::fromStdString(h);
    QCOMPARE(QString::fromUtf8(header), expected.join(QLatin1Char(',')));
    QVERIFY(header.startsWith("t_s,q1_rad,"));
    qint64 rows = 0;
    while (!csv.atEnd())
      if (!csv.readLine().trimmed().isEmpty()) ++rows;
    QCOMPARE(static_cast<std::uint64_t>(rows), c.facade->recorder().samples_written());
    QFile meta(QDir(out).filePath(QStringLiteral("meta.json")));
    QVERIFY(meta.open(QIODevice::ReadOnly));
    const QByteArray m = meta.readAll();
    QVERIFY(m.contains("\"drops\": 0") || m.contains("\"drops\":0"));
    // The build's one version, as capek's and the man pages' (issue 17).
    QVERIFY2(m.contains("\"program_version\": \"" CAPEK_VERSION "\"") ||
                 m.contains("\"program_version\":\"" CAPEK_VERSION "\""),
             m.constData());
    auto* drops = c.window->findChild<QLabel*>(QStringLiteral("recordDrops"));
    QTRY_COMPARE(drops->text(), QStringLiteral("Drops: 0"));
  }

  void languageSwitchChangesVisibleLabels() {
    Console c;
    QCOMPARE(c.window->stopAction()->text(), QStringLiteral("SOFTWARE STOP (Esc)"));
    auto* ack = c.window->stopBanner()->findChild<QPushButton*>(QStringLiteral("acknowledge"));
    QCOMPARE(ack->text(), QStringLiteral("Acknowledge"));
    c.window->setLanguage(QStringLiteral("cs"));
    QCOMPARE(c.window->stopAction()->text(), QStringLiteral("SOFTWAROVÉ ZASTAVENÍ (Esc)"));
    QCOMPARE(ack->text(), QStringLiteral("Potvrdit"));
    QTRY_VERIFY(c.window->stopBanner()->stateText().startsWith(QStringLiteral("CHOD")));
    // Qt's own dialogs too (Open recording's file dialog), from Debian's qttranslations5-l10n.
    QCOMPARE(QCoreApplication::translate("QFileDialog", "Look in:"), QStringLiteral("Hledat v:"));
    c.window->setLanguage(QStringLiteral("en"));
    QCOMPARE(ack->text(), QStringLiteral("Acknowledge"));
    QCOMPARE(QCoreApplication::translate("QFileDialog", "Look in:"), QStringLiteral("Look in:"));
  }

  void settingsSurviveARestart() {
    QTemporaryDir dir;
    {
      Console c;
      c.window->resize(1300, 850);
      c.window->plotPanel()->setWindowSeconds(60);
      c.window->recordingPanel()->setFolder(dir.path());
      c.window->setLanguage(QStringLiteral("cs"));
      QString error;
      QVERIFY(c.window->settingsEditor()->saveFile(dir.filePath(QStringLiteral("k.yaml")), &error));
      c.window->close();
    }
    Language::set(QStringLiteral("en"));
    Console again;
    QCOMPARE(again.window->plotPanel()->windowSeconds(), 60);
    QCOMPARE(again.window->recordingPanel()->folder(), dir.path());
    QCOMPARE(Language::current(), QStringLiteral("cs"));
    QCOMPARE(again.window->size(), QSize(1300, 850));
    QCOMPARE(QSettings().value(QStringLiteral("settings/last_file")).toString(),
             dir.filePath(QStringLiteral("k.yaml")));
    again.window->setLanguage(QStringLiteral("en"));
  }

  void experimentsPanelListsEveryProcedureAndChecksParameters() {
    Console c;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    auto* choice = ex->findChild<QComboBox*>(QStringLiteral("experimentChoice"));
    QVERIFY(choice);
    QCOMPARE(choice->count(), static_cast<int>(experiment_names().size()));
    QCOMPARE(choice->count(), 6);
    for (const std::string& name : experiment_names()) QVERIFY(ex->setExperiment(QString::fromStdString(name)));
    QVERIFY(ex->setExperiment(QStringLiteral("joint-step")));
    auto* run = ex->findChild<QPushButton*>(QStringLiteral("runExperiment"));
    auto* step = ex->findChild<QLineEdit*>(QStringLiteral("param_step_rad"));
    auto* step_error = ex->findChild<QLabel*>(QStringLiteral("paramError_step_rad"));
    QVERIFY(run && step && step_error);
    QCOMPARE(step->text(), QStringLiteral("0.017"));  // the thesis's default, from joint-step.yaml
    QTRY_VERIFY(run->isEnabled());
    type_into(step, QStringLiteral("3"));
    QVERIFY(!ex->form()->valid());
    QVERIFY(!run->isEnabled());
    QTRY_VERIFY(step_error->isVisibleTo(ex));  // fields made while shown appear at the next event loop
    QVERIFY2(step_error->text().contains(QStringLiteral("step_rad")), qPrintable(step_error->text()));
    QString error;
    QVERIFY(!ex->requestExperiment(&error));
    QVERIFY(error.contains(QStringLiteral("step_rad")));
    type_into(step, QStringLiteral("0.017"));
    QVERIFY(ex->form()->valid());
    QTRY_VERIFY(run->isEnabled());
    QVERIFY(!step_error->isVisibleTo(ex));
  }

  void jointStepRunsFromThePanelAndReports() {
    Console c;
    QTemporaryDir dir;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    QVERIFY(short_joint_step(ex, dir.path()));  // one pose: a shorter run
    QStringList plans;
    Confirmation::set_answerer([&plans](const QString& q) {
      plans << q;
      return true;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    // The bar as the operator sees it, at every refresh.
    std::vector<int> shown;
    connect(c.facade.get(), &ControllerFacade::updated, ex, [&shown, ex] {
      shown.push_back(ex->progressPermille());
      if (shown.back() > 500 && shown.back() < 520)  // mid-run, for people to look at
        ex->grab().save(QDir::temp().filePath(QStringLiteral("capek-console-experiment.png")));
    });
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().experiment_running, 5000);
    const std::size_t samples_before = c.facade->history().size();
    QVERIFY(finished.wait(120000));
    QTRY_COMPARE(ex->progressPermille(), 1000);
    QCOMPARE(ex->progressText(), QStringLiteral("100.0 %"));
    QVERIFY(std::is_sorted(shown.begin(), shown.end()));
    // A real fraction, not a jump at the end: it went through the middle.
    QVERIFY(std::any_of(shown.begin(), shown.end(), [](int v) { return v > 300 && v < 700; }));
    Confirmation::set_answerer({});
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
    QCOMPARE(plans.size(), 1);  // the runner's plan, asked once through the console's confirmation
    QVERIFY2(plans.first().contains(QStringLiteral("joint-step")), qPrintable(plans.first()));
    QVERIFY(c.facade->history().size() > samples_before + 100);  // the plots kept receiving samples
    QVERIFY2(ex->summary().startsWith(QStringLiteral("Completed.")), qPrintable(ex->summary()));
    // The runner's metrics flattened, in the procedure's order, labelled by pose, 4 significant digits.
    const QStringList lines = ex->summary().split(QLatin1Char('\n'));
    QVERIFY2(lines.size() <= 2 + 14, qPrintable(ex->summary()));
    QCOMPARE(lines.value(2), QStringLiteral("joint: 1"));
    QCOMPARE(lines.value(3), QStringLiteral("step_rad: 0.017"));
    const int rise_at = lines.indexOf(QRegularExpression(QStringLiteral("poses\\.P1\\.rise_time_s: .+")));
    QVERIFY2(rise_at > 3, qPrintable(ex->summary()));
    const double rise = lines.value(rise_at).section(QStringLiteral(": "), 1).toDouble();
    QVERIFY2(rise > 0 && rise < 1, qPrintable(lines.value(rise_at)));
    const QDir out(ex->lastOutputDir());
    for (const char* f : {"summary.json", "samples.csv", "meta.json", "report.md"})
      QVERIFY2(out.exists(QString::fromLatin1(f)), f);
    // The same files as `capek experiment joint-step --param poses=P1` writes, PNG plots included.
    QTemporaryDir cli_dir;
    QProcess cli;
    cli.start(QStringLiteral(CAPEK_EXE),
              {QStringLiteral("experiment"), QStringLiteral("joint-step"), QStringLiteral("--param"),
               QStringLiteral("poses=P1"), QStringLiteral("--out"), cli_dir.filePath(QStringLiteral("run"))});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    const QStringList console_files = out.entryList(QDir::Files, QDir::Name);
    QCOMPARE(console_files, QDir(cli_dir.filePath(QStringLiteral("run"))).entryList(QDir::Files, QDir::Name));
    QVERIFY2(!out.entryList({QStringLiteral("*.png")}, QDir::Files).isEmpty(), qPrintable(console_files.join(' ')));
    QFile report(out.filePath(QStringLiteral("report.md")));
    QVERIFY(report.open(QIODevice::ReadOnly));
    QVERIFY(!report.readAll().contains("No plots were rendered"));
    QFile summary(out.filePath(QStringLiteral("summary.json")));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    std::string why;
    const auto doc = parse_json(summary.readAll().toStdString(), "summary.json", &why);
    QVERIFY2(doc && doc->is_object(), why.c_str());
    QCOMPARE(doc->value("completed", nlohmann::ordered_json()), nlohmann::ordered_json(true));
    wait_controller_time(*c.facade, 0.2);
    QVERIFY(!c.facade->stopped());  // not stopped: motion is still allowed
    QVERIFY(!c.facade->experiment_busy());
  }

  // A question left open (here 5 s) keeps the loop cycling and the paced cell in real time: after
  // Yes the run takes as long on the wall clock as it records (it used to catch up flat out and be
  // on disk 0.12 s after Yes). The recording's end is the runner's "plots" phase.
  void anOpenQuestionKeepsTheCellInRealTime() {
    Console c;
    QTemporaryDir dir;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    QVERIFY(short_joint_step(ex, dir.path()));
    wait_controller_time(*c.facade, 1.0);  // past the start's settling
    QElapsedTimer wall;
    double controller_time_while_open = 0, wall_time_while_open = 0;
    double moved_while_open = 0;
    Confirmation::set_answerer([&](const QString&) {
      // The status as the GUI has it after a fresh poll (it may have been busy when the question came).
      QTest::qWait(200);
      const double t0 = c.facade->status().time_s;
      const JointVector q0 = c.facade->history().latest().q_rad;
      QElapsedTimer open;
      open.start();
      QTest::qWait(5000);  // the operator reads the question; the GUI's event loop runs meanwhile
      controller_time_while_open = c.facade->status().time_s - t0;
      wall_time_while_open = open.elapsed() / 1e3;
      moved_while_open = (c.facade->history().latest().q_rad - q0).cwiseAbs().maxCoeff();
      wall.start();
      return true;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->experiment_phase_text() == QStringLiteral("plots") || !finished.isEmpty(),
                             60000);
    const double wall_s = wall.elapsed() / 1e3;
    QVERIFY(finished.wait(60000) || !finished.isEmpty());
    Confirmation::set_answerer({});
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
    // While the question was open the loop held, cycling in real time. (The status is a poll old at
    // either end, and a loaded machine's stalls of the worker are lost time: hence the margins.)
    QVERIFY2(controller_time_while_open > 0.75 * wall_time_while_open &&
                 controller_time_while_open < wall_time_while_open + 0.15,
             qPrintable(QStringLiteral("%1 s of controller time in %2 s").arg(controller_time_while_open).arg(wall_time_while_open)));
    // … and held still: nothing of the run (its tool, its settings) reached the loop before Yes.
    qInfo("joints moved by up to %.2g rad while the question was open", moved_while_open);
    // (Idle compliance wanders by ~0.5 mrad on the force noise; a tool mounted before Yes and not
    // compensated lifted the arm by 28 mm, ~0.04 rad.)
    QVERIFY2(moved_while_open < 5e-3, qPrintable(QString::number(moved_while_open)));
    const CsvTable t = read_csv_file(QDir(ex->lastOutputDir()).filePath(QStringLiteral("samples.csv")).toStdString());
    QVERIFY2(t.ok(), t.error.c_str());
    const auto tcol = std::find(t.names.begin(), t.names.end(), "t_s") - t.names.begin();
    const double recorded_s = t.columns[static_cast<std::size_t>(tcol)].back();
    qInfo("recorded %.2f s of samples in %.2f s of wall clock after Yes", recorded_s, wall_s);
    // Not ahead of the wall clock (the old catch-up recorded 6.5 s in 0.12 s), and not far behind
    // it: a loaded machine loses the worker's stalls, and the wall time includes the poll above.
    QVERIFY2(recorded_s < 1.05 * wall_s + 0.2 && recorded_s > 0.6 * wall_s,
             qPrintable(QStringLiteral("recorded %1 s, wall %2 s").arg(recorded_s).arg(wall_s)));
  }

  // A brush request whose answer comes while a stop is latched is refused with its reason, and
  // the motor is still off after Acknowledge; while stopped the switch cannot be pressed at all.
  void aBrushRequestWhileStoppedIsRefusedAndNotKept() {
    Console c;
    wait_controller_time(*c.facade, 0.2);
    auto* brush = c.window->findChild<QPushButton*>(QStringLiteral("brushSwitch"));
    auto* refusal = c.window->findChild<QLabel*>(QStringLiteral("brushRefusal"));
    QVERIFY(brush && refusal);
    Confirmation::set_answerer([&](const QString&) {
      c.facade->software_stop();  // the stop comes while the question is open
      for (int k = 0; k < 200 && !c.facade->stopped(); ++k) QTest::qWait(10);
      return true;
    });
    brush->click();
    Confirmation::set_answerer({});
    QVERIFY2(refusal->text().contains(QStringLiteral("acknowledge")), qPrintable(refusal->text()));
    QString why;
    QVERIFY(!c.facade->set_brush(true, &why));
    QVERIFY(!why.isEmpty());
    QTRY_VERIFY(!brush->isEnabled());
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    wait_controller_time(*c.facade, 0.5);
    QVERIFY(!c.facade->status().brush_requested);
    QVERIFY(!c.facade->status().brush_output);
    QVERIFY(brush->isEnabled());
  }

  void experimentRefusedWhileAStopIsLatched() {
    Console c;
    QTemporaryDir dir;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    ex->setOutputRoot(dir.path());
    QVERIFY(ex->setExperiment(QStringLiteral("joint-step")));
    c.facade->software_stop();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 2000);
    auto* run = ex->findChild<QPushButton*>(QStringLiteral("runExperiment"));
    QTRY_VERIFY(!run->isEnabled());
    int asked = 0;
    Confirmation::set_answerer([&asked](const QString&) {
      ++asked;
      return true;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));  // handed to the runner, which refuses
    QVERIFY(finished.wait(20000));
    Confirmation::set_answerer({});
    QVERIFY(!finished.first().at(0).toBool());
    QVERIFY2(ex->summary().startsWith(QStringLiteral("Refused:")), qPrintable(ex->summary()));
    QVERIFY2(ex->summary().contains(QStringLiteral("acknowledge")), qPrintable(ex->summary()));
    QCOMPARE(asked, 0);  // nothing was asked, nothing moved
    QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());  // nothing written
    // The stop is still latched (the status reaches the GUI asynchronously, at 30 Hz).
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 2000);
  }

  void abortedExperimentLeavesAMarkedOutput() {
    Console c;
    QTemporaryDir dir;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    ex->setOutputRoot(dir.path());
    QVERIFY(ex->setExperiment(QStringLiteral("joint-step")));
    Confirmation::set_answerer([](const QString&) { return true; });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    // Once it moves (the runner's first phase), the operator aborts.
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->experiment_phase_text().isEmpty(), 20000);
    wait_controller_time(*c.facade, 0.3);
    auto* abort = ex->findChild<QPushButton*>(QStringLiteral("abortExperiment"));
    QVERIFY(abort->isEnabled());
    QTest::mouseClick(abort, Qt::LeftButton);
    QVERIFY(finished.wait(30000));
    Confirmation::set_answerer({});
    QVERIFY(!finished.first().at(0).toBool());
    QVERIFY2(ex->summary().startsWith(QStringLiteral("Aborted")), qPrintable(ex->summary()));
    const QDir out(ex->lastOutputDir());
    QFile summary(out.filePath(QStringLiteral("summary.json")));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    std::string why;
    const auto doc = parse_json(summary.readAll().toStdString(), "summary.json", &why);
    QVERIFY2(doc && doc->is_object(), why.c_str());
    QCOMPARE(doc->value("aborted", nlohmann::ordered_json()), nlohmann::ordered_json(true));
    QVERIFY(doc->value("abort_reason", nlohmann::ordered_json()).is_string());
    QVERIFY(out.exists(QStringLiteral("samples.csv")));
    QVERIFY(out.exists(QStringLiteral("report.md")));
    // The abort is a stop: latched until Acknowledge.
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 2000);
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
  }

  void pauseFreezesThePlotsAndResumeFollows() {
    Console c;
    wait_controller_time(*c.facade, 0.5);
    PlotPanel* plots = c.window->plotPanel();
    plots->setPaused(true);
    QTest::qWait(100);
    const double frozen = plots->shownEnd();
    wait_controller_time(*c.facade, 0.5);
    QTest::qWait(100);
    QCOMPARE(plots->shownEnd(), frozen);
    QVERIFY(c.facade->history().last_time() > frozen + 0.3);
    plots->setPaused(false);
    QTRY_VERIFY(plots->shownEnd() > frozen + 0.3);
  }

  void brushSpeedComesFromTheForceSpectrum() {
    Console c;
    Confirmation::set_answerer([](const QString&) { return true; });
    auto* brush = c.window->findChild<QPushButton*>(QStringLiteral("brushSwitch"));
    brush->click();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().brush_output, 5000);
    // 2 s of spectrum after the spin-up; the cell's brush turns at 1476 rpm (24.6 Hz).
    wait_controller_time(*c.facade, 3.0);
    const double truth = c.facade->status().brush_speed_hz;
    QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(c.window->brushPanel()->estimatedSpeedHz()), 5000);
    const double hz = c.window->brushPanel()->estimatedSpeedHz();
    QVERIFY2(std::abs(hz - truth) < 0.5, qPrintable(QStringLiteral("%1 Hz against %2 Hz").arg(hz).arg(truth)));
  }

  void brushPanelShowsTheNotchTrackingTheBrush() {
    Console c;
    BrushPanel* panel = c.window->brushPanel();
    wait_controller_time(*c.facade, 0.3);
    QVERIFY(c.facade->status().notch.running);
    QVERIFY(!c.facade->status().notch.active);
    QTRY_VERIFY(panel->notchText().startsWith(QStringLiteral("Notch filter: inactive")));
    Confirmation::set_answerer([](const QString&) { return true; });
    c.window->findChild<QPushButton*>(QStringLiteral("brushSwitch"))->click();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().brush_output, 5000);
    QTRY_VERIFY(c.facade->status().notch.active);
    // The tracker needs its 2 s window of the running brush (24.6 Hz in the cell) first.
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().notch.tracking, 10000);
    wait_controller_time(*c.facade, 0.5);
    const NotchStatus n = c.facade->status().notch;
    const double truth = c.facade->status().brush_speed_hz;
    QVERIFY2(std::abs(truth - 24.6) < 0.5, qPrintable(QString::number(truth)));
    QVERIFY2(std::abs(n.tracked_hz - truth) < 0.3,
             qPrintable(QStringLiteral("%1 Hz against %2 Hz").arg(n.tracked_hz).arg(truth)));
    QVERIFY2(std::abs(n.centre_hz - truth) < 0.3, qPrintable(QString::number(n.centre_hz)));
    QVERIFY(n.delay_s > 0 && n.delay_s < 0.01);
    QTRY_VERIFY(panel->notchText().startsWith(QStringLiteral("Notch filter: active at")));
    QVERIFY2(panel->notchText().contains(QStringLiteral("tracking the brush at 24.")), qPrintable(panel->notchText()));
    QVERIFY2(panel->notchText().contains(QStringLiteral("stated delay")), qPrintable(panel->notchText()));
    panel->grab().save(QDir::temp().filePath(QStringLiteral("capek-console-brush.png")));  // for people to look at
    c.window->findChild<QPushButton*>(QStringLiteral("brushSwitch"))->click();             // off: no question asked
    Confirmation::set_answerer({});
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->status().brush_output, 5000);
    QTRY_VERIFY(!c.facade->status().notch.active && !c.facade->status().notch.tracking);
    QTRY_VERIFY(panel->notchText().startsWith(QStringLiteral("Notch filter: inactive")));
  }

  // The plots draw at most 2 points (a column's minimum and maximum) in each pixel column of the
  // screen, counted on the polylines as drawn: right after the start, when the samples crowd the
  // window's last second, and with a full 60 s window of 100 Hz samples.
  void plotsShowDecimatedData() {
    {
      Console c;
      PlotPanel* plots = c.window->plotPanel();
      wait_controller_time(*c.facade, 1.0);
      QTRY_VERIFY(plots->pointsShown(kFx) > 10);
      QCOMPARE(plots->windowSeconds(), 30);
      QVERIFY(c.facade->history().last_time() - c.facade->history().first_time() < 15);  // the window not yet full
      expect_at_most_two_points_per_pixel_column(*plots);
      if (QTest::currentTestFailed()) return;
      plots->setChannelVisible(kFy, false);
      QTRY_COMPARE(plots->pointsShown(kFy), 0);
      QVERIFY(plots->drawnPoints(kFy).isEmpty());
    }
    ControllerFacade::Options unpaced;
    unpaced.realtime = false;
    Console c(unpaced);
    PlotPanel* plots = c.window->plotPanel();
    plots->setWindowSeconds(60);
    wait_controller_time(*c.facade, 65.0);
    const SampleHistory& h = c.facade->history();
    QTRY_VERIFY(plots->shownEnd() - 60 > h.first_time());  // the last redraw's window is full
    const auto& t = h.times();
    const auto in_window = std::count_if(
        t.begin(), t.end(), [&](double x) { return x >= plots->shownEnd() - 60 && x <= plots->shownEnd(); });
    QVERIFY2(in_window > 5000, qPrintable(QString::number(in_window)));
    // Decimated: far fewer points drawn than samples in the window.
    QVERIFY2(plots->drawnPoints(kFx).size() < in_window / 2,
             qPrintable(QString::number(plots->drawnPoints(kFx).size())));
    expect_at_most_two_points_per_pixel_column(*plots);
  }
};

QTEST_MAIN(ConsoleTest)
#include "test_console.moc"
