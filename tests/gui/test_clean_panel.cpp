// The Clean shoe panel end to end, offscreen, on the real facade and the embedded simulated cell
// (no mocks); the run's questions answered through the console's one Confirmation service.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "arm_view.hpp"
#include "clean_panel.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "fri/fri_session.hpp"
#include "language.hpp"
#include "plot_panel.hpp"
#include "texts.hpp"

using namespace capek;
using namespace capek::console;

namespace {

// A quicker plan than the (fewer, faster strokes) for the runs.
CleaningSettings quick() {
  CleaningSettings s;
  s.stroke_spacing_m = 0.09;
  s.stroke_speed_m_s = 0.05;
  return s;
}

ControllerFacade::Options unpaced() {
  // The embedded cell as fast as it goes (a cleaning is minutes of robot time); the session,
  // its questions and the GUI are the same as when paced.
  ControllerFacade::Options o;
  o.realtime = false;
  return o;
}

double moved_since(const ControllerFacade& f, const JointVector& q0) {
  return (f.history().latest().q_rad - q0).cwiseAbs().maxCoeff();
}

// A UDP port nobody holds now (bound to 0, read back, released).
std::uint16_t free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  const bool ok = fd >= 0 && bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  if (fd >= 0) close(fd);
  return ok ? ntohs(a.sin_port) : 0;
}

// Preview, and the wait for its plan (made off the GUI thread): whether a plan was made.
bool preview(CleanPanel* panel, QString* error) {
  QSignalSpy shown(panel, &CleanPanel::previewShown);
  if (!panel->requestPreview(error)) return false;
  if (!shown.wait(60000)) {
    if (error) *error = QStringLiteral("no plan within 60 s");
    return false;
  }
  const bool planned = shown.front().front().toBool();
  if (!planned && error) *error = panel->planText();
  return planned;
}

bool write_file(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

}  // namespace

class CleanPanelTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }

  // Preview: the plan in the panel (its strokes listed, the estimate) and in the 3D view (the
  // strokes numbered over the shoe); nothing asked, nothing moves.
  void previewShowsTheStrokesAndAnEstimate() {
    Console c;
    QVERIFY(c.started);
    CleanPanel* panel = c.window->cleanPanel();
    QVERIFY(panel);
    panel->setSettings(quick());
    wait_controller_time(*c.facade, 0.5);
    const JointVector q0 = c.facade->history().latest().q_rad;
    const int asked = static_cast<int>(Confirmation::asked().size());
    QString error;
    QVERIFY2(preview(panel, &error), qPrintable(error));
    QString why;
    const auto plan = c.facade->plan_cleaning(builtin_shoe(), quick(), &why);
    QVERIFY2(plan, qPrintable(why));
    const int n = static_cast<int>(plan->strokes.size());
    QVERIFY(n >= 4);
    QVERIFY2(panel->planText().startsWith(QStringLiteral("%1 strokes, about ").arg(n)), qPrintable(panel->planText()));
    QVERIFY2(panel->planText().contains(QRegularExpression(QStringLiteral("about \\d+ min( \\d+ s)?"))),
             qPrintable(panel->planText()));
    auto* list = panel->findChild<QPlainTextEdit*>(QStringLiteral("cleanStrokes"));
    QCOMPARE(list->toPlainText().split(QLatin1Char('\n')).size(), n);
    // The core's stroke name in the operator's words ("across x=-105 mm" → "across x = -105 mm").
    QVERIFY2(list->toPlainText().startsWith(QStringLiteral("1. ") + Texts::stroke(plan->strokes[0].name)),
             qPrintable(list->toPlainText().left(80)));
    qInfo("%s", qPrintable(panel->planText()));
    ArmView* view = c.window->armView();
    QCOMPARE(view->cleaningStrokesShown(), n);
    qInfo("3D view %s OpenGL", view->hasOpenGL() ? "with" : "without");
    if (view->hasOpenGL()) {
      view->grab();  // drawn at least once at its size
      QCOMPARE(static_cast<int>(view->labels().size()), n);
      QCOMPARE(view->labels().front().second, QStringLiteral("1"));
    }
    wait_controller_time(*c.facade, 0.5);
    QCOMPARE(static_cast<int>(Confirmation::asked().size()), asked);
    QVERIFY(!c.facade->cleaning_busy());
    QVERIFY2(moved_since(*c.facade, q0) < 5e-3, qPrintable(QString::number(moved_since(*c.facade, q0))));
    QVERIFY(!c.facade->status().brush_requested);
  }

  // A plan that cannot be made says which stroke and why; a bad shoe file says file:line:column;
  // the 3D view draws the shoe from the cell's parts.
  void aPlanThatCannotBeMadeShowsItsReason() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    // The built-in shoe lifted out of the arm's reach (1.1 m up; the loader takes it, the plan cannot).
    QFile builtin(QStringLiteral(CAPEK_SOURCE_DIR "/resources/shoes/builtin.yaml"));
    QVERIFY(builtin.open(QIODevice::ReadOnly));
    QByteArray far = builtin.readAll();
    QVERIFY(far.contains("xyz_m: [0.58, 0.0, 0.20]"));
    far.replace("xyz_m: [0.58, 0.0, 0.20]", "xyz_m: [0.58, 0.0, 1.10]");
    const QString far_file = dir.filePath(QStringLiteral("far.yaml"));
    QVERIFY(write_file(far_file, far));
    QString error;
    QVERIFY2(panel->openShoeFile(far_file, &error), qPrintable(error));
    QVERIFY(!preview(panel, &error));
    QVERIFY2(panel->planText().startsWith(QStringLiteral("The plan cannot be made: ")), qPrintable(panel->planText()));
    QVERIFY2(panel->planText().length() > 30, qPrintable(panel->planText()));
    qInfo("%s", qPrintable(panel->planText()));
    // The reason follows a language switch (it is kept as the core's phrase, not as a text).
    const QString english_reason = panel->planText();
    c.window->setLanguage(QStringLiteral("cs"));
    const QString czech_reason = panel->planText();
    c.window->setLanguage(QStringLiteral("en"));
    QVERIFY2(czech_reason.startsWith(QStringLiteral("Plán nelze sestavit: ")), qPrintable(czech_reason));
    QVERIFY2(!czech_reason.contains(QStringLiteral("stroke")) && !czech_reason.contains(QStringLiteral("touch")) &&
                 !czech_reason.contains(QStringLiteral("reach")),
             qPrintable(czech_reason));
    QCOMPARE(panel->planText(), english_reason);
    QCOMPARE(c.window->armView()->cleaningStrokesShown(), 0);
    QVERIFY(!c.facade->cleaning_busy());
    // A broken file: the loader's message with its place; the shoe stays the one before.
    const QString bad = dir.filePath(QStringLiteral("bad.yaml"));
    QVERIFY(write_file(bad, "shoe:\n  name: broken\n  pose: {xyz_m: [0.6, 0, 0.2], rpy_deg: [0, 0, 0]}\n"
                            "  primitives:\n    - {name: sole, type: cube, half_size_m: [0.1, 0.05, 0.01], "
                            "centre_m: [0, 0, 0.01], region: sole}\n"));
    QVERIFY(!panel->openShoeFile(bad, &error));
    auto* shown = panel->findChild<QLabel*>(QStringLiteral("cleanShoeError"));
    QVERIFY2(shown->text().contains(QRegularExpression(QStringLiteral("bad\\.yaml:\\d+:\\d+"))),
             qPrintable(shown->text()));
    QVERIFY2(shown->text().contains(QStringLiteral("expected box or ellipsoid, got 'cube'")), qPrintable(shown->text()));
    // In the language the operator switches to, the place as it is.
    c.window->setLanguage(QStringLiteral("cs"));
    const QString czech_shoe_error = shown->text();
    c.window->setLanguage(QStringLiteral("en"));
    QVERIFY2(czech_shoe_error.startsWith(QStringLiteral("bad.yaml nelze použít:")) &&
                 czech_shoe_error.contains(QRegularExpression(QStringLiteral("bad\\.yaml:\\d+:\\d+"))) &&
                 czech_shoe_error.contains(QStringLiteral("očekáváno box nebo ellipsoid, zadáno „cube“")),
             qPrintable(czech_shoe_error));
    QCOMPARE(QString::fromStdString(panel->shoe().source), far_file);
    // The view draws the cell's own shoe parts where the shoe stands.
    QCOMPARE(c.window->armView()->cell().shoe_parts.size(), CellSettings::builtin().shoe_parts.size());
  }

  // The plan is made off the GUI thread: while it is being made the window keeps its events (a
  // 10 ms timer fires), Preview and Run wait for it, a second plan is refused with its reason, and
  // the cleaning counts as busy from Run on, so that no other activity starts meanwhile.
  void planningKeepsTheWindowLive() {
    Console c(unpaced());
    CleanPanel* panel = c.window->cleanPanel();
    auto* preview_button = panel->findChild<QPushButton*>(QStringLiteral("cleanPreview"));
    auto* run = panel->findChild<QPushButton*>(QStringLiteral("cleanRun"));
    QSignalSpy shown(panel, &CleanPanel::previewShown);
    int ticks = 0;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&ticks] { ++ticks; });
    tick.start(10);
    QElapsedTimer clock;
    clock.start();
    QString error;
    QVERIFY2(panel->requestPreview(&error), qPrintable(error));
    QVERIFY(c.facade->cleaning_planning());
    QCOMPARE(panel->planText(), QStringLiteral("Planning the strokes…"));
    QVERIFY(!preview_button->isEnabled());
    QVERIFY(!run->isEnabled());
    QString again;
    QVERIFY(!panel->requestPreview(&again));
    QCOMPARE(again, QStringLiteral("a plan is being made: wait for it"));
    QVERIFY(shown.wait(60000));
    const qint64 took_ms = clock.elapsed();
    qInfo("plan made in %lld ms off the GUI thread; the 10 ms timer fired %d times meanwhile", took_ms, ticks);
    // A GUI thread busy planning would fire it once, after the plan.
    QVERIFY2(ticks >= 3, qPrintable(QStringLiteral("%1 ticks in %2 ms").arg(ticks).arg(took_ms)));
    QVERIFY(shown.front().front().toBool());
    QVERIFY(!c.facade->cleaning_planning());
    QTRY_VERIFY(preview_button->isEnabled());

    // Run: busy while its plan is made (an experiment is refused meanwhile); Abort then ends it
    // before anything is asked or moves.
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    int asked = 0;
    Confirmation::set_answerer([&asked](const QString&) {
      ++asked;
      return true;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QVERIFY(c.facade->cleaning_busy());
    QVERIFY(c.facade->cleaning_planning());
    QVERIFY2(panel->strokeText() == QStringLiteral("Planning the strokes…"), qPrintable(panel->strokeText()));
    QString refused;
    QVERIFY(!c.facade->start_experiment(QStringLiteral("joint-step"), {}, dir.path(), {}, &refused));
    QVERIFY2(!refused.isEmpty(), "an experiment while the cleaning's plan is made");
    panel->requestAbort();
    QVERIFY(finished.wait(60000));
    Confirmation::set_answerer({});
    QCOMPARE(asked, 0);
    QVERIFY(!c.facade->cleaning_busy());
    QVERIFY(c.facade->cleaning_result().aborted);
    QCOMPARE(panel->summary(), QStringLiteral("Aborted before it started: aborted by the operator"));
    QVERIFY2(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty(), "nothing written");
  }

  // A run whose plan cannot be made ends refused, with the plan's reason, through cleaningFinished.
  void aRunWhosePlanCannotBeMadeIsRefused() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    CleaningSettings s = quick();
    panel->setSettings(s);
    // The built-in shoe lifted out of reach, as above.
    QFile builtin(QStringLiteral(CAPEK_SOURCE_DIR "/resources/shoes/builtin.yaml"));
    QVERIFY(builtin.open(QIODevice::ReadOnly));
    QByteArray far = builtin.readAll();
    far.replace("xyz_m: [0.58, 0.0, 0.20]", "xyz_m: [0.58, 0.0, 1.10]");
    const QString far_file = dir.filePath(QStringLiteral("far.yaml"));
    QVERIFY(write_file(far_file, far));
    QString error;
    QVERIFY2(panel->openShoeFile(far_file, &error), qPrintable(error));
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QVERIFY(finished.wait(60000));
    QVERIFY(c.facade->cleaning_result().refused);
    QVERIFY2(panel->summary().startsWith(QStringLiteral("Refused: the plan cannot be made: ")), qPrintable(panel->summary()));
    QVERIFY(!c.facade->cleaning_busy());
  }

  // A run asked while a stop is latched is refused with its reason; nothing is asked or written.
  void runRefusedWhileStopped() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    c.facade->software_stop();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 2000);
    QTRY_VERIFY(!panel->findChild<QPushButton*>(QStringLiteral("cleanRun"))->isEnabled());
    int asked = 0;
    Confirmation::set_answerer([&asked](const QString&) {
      ++asked;
      return true;
    });
    QString error;
    QVERIFY(!panel->requestRun(&error));
    QVERIFY2(error.contains(QStringLiteral("acknowledge")), qPrintable(error));
    QVERIFY2(panel->message().contains(QStringLiteral("acknowledge")), qPrintable(panel->message()));
    QVERIFY(!c.facade->cleaning_busy());
    wait_controller_time(*c.facade, 0.3);
    QCOMPARE(asked, 0);
    QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
  }

  // Answered no: the run is refused with the reason, nothing moves, the brush stays off, nothing
  // is recorded. Paced, as the operator has it: while the question is open (2 s here) the session
  // keeps cycling in real time, holding the arm.
  void answeredNoNothingMoves() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    panel->setSettings(quick());
    wait_controller_time(*c.facade, 0.5);
    const JointVector q0 = c.facade->history().latest().q_rad;
    QStringList questions;
    bool ghost = false;
    double controller_time_while_open = 0, wall_time_while_open = 0;
    Confirmation::set_answerer([&](const QString& q) {
      questions << q;
      ghost = c.window->armView()->hasTargetPose();
      // The status as the GUI has it now: the plan (made on the GUI thread, 1–2 s on a loaded
      // machine) may have kept it from refreshing until the question came.
      QTest::qWait(200);
      const double t0 = c.facade->status().time_s;
      QElapsedTimer wall;
      wall.start();
      QTest::qWait(2000);  // the operator reads the question; the GUI's event loop runs meanwhile
      controller_time_while_open = c.facade->status().time_s - t0;
      wall_time_while_open = 1e-3 * static_cast<double>(wall.elapsed());
      return false;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QString error;
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QVERIFY(finished.wait(30000));
    Confirmation::set_answerer({});
    QCOMPARE(questions.size(), 1);
    QVERIFY2(questions.first().startsWith(QStringLiteral("Find the shoe by touching it at 6 points, then brush it")),
             qPrintable(questions.first()));
    // In step with the wall clock while asked: not held (a stall would lose it all), not run
    // flat out (ahead of it). The status is a poll old at either end, and a loaded machine's
    // stalls of the worker are lost time, so the margins are those.
    QVERIFY2(controller_time_while_open > 0.75 * wall_time_while_open &&
                 controller_time_while_open < wall_time_while_open + 0.15,
             qPrintable(QStringLiteral("%1 s of controller time in %2 s").arg(controller_time_while_open).arg(wall_time_while_open)));
    QVERIFY(ghost);  // the first target shown while asked …
    QVERIFY(!c.window->armView()->hasTargetPose());  // … and gone with the answer
    QVERIFY(c.facade->cleaning_result().refused);
    QVERIFY2(panel->summary().startsWith(QStringLiteral("Refused: ")), qPrintable(panel->summary()));
    wait_controller_time(*c.facade, 0.5);
    QVERIFY2(moved_since(*c.facade, q0) < 5e-3, qPrintable(QString::number(moved_since(*c.facade, q0))));
    QVERIFY(!c.facade->status().brush_requested);
    QVERIFY(!c.facade->status().brush_output);
    QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
    QVERIFY(!c.facade->stopped());
  }

  // Yes: the whole plan brushed on the embedded cell, which got the built-in shoe first; the bars
  // go up to 100 %, the normal force and the coverage come in while it runs, the summary and the
  // files at the end.
  void runCompletesOnTheEmbeddedCell() {
    Console c(unpaced());
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    panel->setSettings(quick());
    QString why;
    const auto plan = c.facade->plan_cleaning(builtin_shoe(), quick(), &why);
    QVERIFY2(plan, qPrintable(why));
    const int n = static_cast<int>(plan->strokes.size());
    QStringList questions;
    Confirmation::set_answerer([&](const QString& q) {
      questions << q;
      return true;
    });
    std::vector<int> overall;
    std::vector<int> brushed;
    int strokes_seen = 0;
    connect(c.facade.get(), &ControllerFacade::updated, panel, [&] {
      if (!c.facade->cleaning_busy()) return;
      overall.push_back(panel->overallPermille());
      brushed.push_back(c.facade->coverage_brushed_count());
      strokes_seen = std::max(strokes_seen, c.facade->cleaning_progress().stroke + 1);
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QString error;
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QVERIFY(finished.wait(240000));
    Confirmation::set_answerer({});
    const auto& r = c.facade->cleaning_result();
    QVERIFY2(r.completed, qPrintable(panel->summary()));
    qInfo("%s", qPrintable(panel->summary()));
    QCOMPARE(questions.size(), 1);
    const QString expected =
        QStringLiteral("Find the shoe by touching it at 6 points, then brush it where it is: %1 strokes, %2, pressing 10 N, "
                       "the brush running.")
            .arg(n)
            .arg(Texts::about_duration(plan->estimated_s));
    QVERIFY2(questions.first().startsWith(expected), qPrintable(questions.first() + " / " + expected));
    // The touches found it where the cell has it; the panel and the 3D view show the strokes planned there.
    QVERIFY2(panel->summary().contains(QStringLiteral("Shoe found ")), qPrintable(panel->summary()));
    QVERIFY(r.located);
    QVERIFY2(r.found_shift_m.norm() < 0.002, qPrintable(QString::number(1000 * r.found_shift_m.norm())));
    QVERIFY(c.facade->cleaning_plan()->located);
    QVERIFY2(panel->planText().contains(QStringLiteral("Planned where the touches found the shoe")),
             qPrintable(panel->planText()));
    QVERIFY2(panel->summary().startsWith(QStringLiteral("Completed: %1 of %1 strokes brushed.").arg(n)),
             qPrintable(panel->summary()));
    for (const char* line : {"Normal-force RMS error: ", "Largest contact force: ", "Upper brushed: ", "Duration: ",
                             "Files in "})
      QVERIFY2(panel->summary().contains(QString::fromLatin1(line)), line);
    QCOMPARE(panel->overallPermille(), 1000);
    QVERIFY(std::is_sorted(overall.begin(), overall.end()));
    QVERIFY(std::any_of(overall.begin(), overall.end(), [](int v) { return v > 200 && v < 800; }));
    QVERIFY(std::is_sorted(brushed.begin(), brushed.end()));
    QVERIFY(strokes_seen >= n / 2);  // the stroke shown moved on through the run
    QVERIFY2(r.coverage > 0.5, qPrintable(QString::number(r.coverage)));
    // The GUI's coverage is the run's: every brushed cell came through.
    const auto& cells = c.facade->coverage_cells();
    double area = 0, done = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      area += cells[i].area_m2;
      if (c.facade->coverage_brushed()[i]) done += cells[i].area_m2;
    }
    QVERIFY2(std::abs(done / area - r.coverage) < 1e-9, qPrintable(QStringLiteral("%1 %2").arg(done / area).arg(r.coverage)));
    QVERIFY2(panel->coverageText().startsWith(QStringLiteral("Coverage: %1 %").arg(100 * r.coverage, 0, 'f', 1)),
             qPrintable(panel->coverageText()));
    // The normal force, every cycle, from the physics.
    const auto& force = c.facade->normal_force_history();
    QVERIFY(force.size() > 500);
    const double most = std::max_element(force.begin(), force.end(), [](auto& a, auto& b) { return a.second < b.second; })->second;
    QVERIFY2(most > 5, qPrintable(QString::number(most)));
    QVERIFY2(panel->forceText().startsWith(QStringLiteral("Normal force: ")), qPrintable(panel->forceText()));
    QVERIFY(c.facade->cleaning_progress().force_truth);
    // The cell has the built-in shoe where it says; the view draws it there, with the coverage.
    QVERIFY(c.window->armView()->cell().shoe_pose.isApprox(builtin_shoe().pose, 1e-9));
    QCOMPARE(c.window->armView()->cell().shoe_parts.size(), builtin_shoe().primitives.size());
    if (c.window->armView()->hasOpenGL()) {
      c.window->armView()->grab();
      QCOMPARE(c.window->armView()->coverageCellsDrawn(), static_cast<int>(cells.size()));
      QCOMPARE(c.window->armView()->brushedCellsDrawn(), c.facade->coverage_brushed_count());
    }
    const QDir out(panel->lastOutputDir());
    QVERIFY2(out.dirName().startsWith(QStringLiteral("clean-shoe-")), qPrintable(out.path()));
    for (const QString& f : r.files) QVERIFY2(out.exists(f), qPrintable(f));
    for (const char* f : {"summary.json", "samples.csv", "meta.json", "report.md", "coverage_map.png"})
      QVERIFY2(r.files.contains(QString::fromLatin1(f)), f);
    QVERIFY(!c.facade->cleaning_busy());
    QVERIFY(!c.facade->stopped());
    QTRY_VERIFY(!c.facade->status().brush_requested);
  }

  // A software stop mid-run: the brush goes off, the run waits (holding) for the Acknowledge, then
  // asks to resume from the stroke it stopped in; yes: it resumes there and completes.
  void aStopMidRunResumesFromThatStroke() {
    Console c(unpaced());
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    panel->setSettings(quick());
    QStringList questions;
    Confirmation::set_answerer([&](const QString& q) {
      questions << q;
      return true;
    });
    bool stop_sent = false;
    connect(c.facade.get(), &ControllerFacade::updated, panel, [&] {
      const auto& p = c.facade->cleaning_progress();
      if (!stop_sent && c.facade->cleaning_busy() && p.stroke >= 1 && p.stroke_fraction > 0.2 &&
          c.facade->status().brush_output) {
        stop_sent = true;
        c.facade->software_stop();
      }
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QString error;
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(stop_sent, 120000);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 5000);
    // Held under the stop: the brush off, the run still there, not asking yet.
    wait_controller_time(*c.facade, 0.5);
    QVERIFY(c.facade->stopped());
    QVERIFY(!c.facade->status().brush_output);
    QVERIFY(!c.facade->status().brush_requested);
    QVERIFY(c.facade->cleaning_busy());
    QCOMPARE(questions.size(), 1);
    const int stopped_in = c.facade->cleaning_progress().stroke;
    QVERIFY(stopped_in >= 1);
    qInfo("stopped in stroke %d at %.0f %% of its brushing, the normal force %.1f N", stopped_in + 1,
          100 * c.facade->cleaning_progress().stroke_fraction, c.facade->cleaning_progress().normal_force_n);
    QVERIFY2(panel->strokeText().contains(QStringLiteral("acknowledge")), qPrintable(panel->strokeText()));
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(questions.size() == 2, 10000);
    const int n = c.facade->cleaning_progress().strokes;
    QVERIFY2(questions[1].startsWith(QStringLiteral("Resume from stroke %1 of %2 (").arg(stopped_in + 1).arg(n)),
             qPrintable(questions[1]));
    // It resumes there and completes without a second stop: the core's resume leaves the surface along
    // its normal and goes over the stroke's start first (before it did not, and a stop in contact
    // latched a force/torque limit within a second of Yes).
    bool stopped_again = false;
    QElapsedTimer waited;
    waited.start();
    while (finished.isEmpty() && waited.elapsed() < 240000) {
      QTest::qWait(20);
      // (Not the test's own software stop: the status that shows the Acknowledge may come after the answer.)
      if (c.facade->stopped() && c.facade->status().reason != StopReason::SoftwareStop && c.facade->cleaning_busy()) {
        stopped_again = true;
        break;
      }
    }
    if (stopped_again) {
      qWarning("stopped again: %s: %s", qPrintable(Texts::reason(c.facade->status().reason)), c.facade->status().detail.data());
      c.facade->abort_cleaning();
      QVERIFY(!finished.isEmpty() || finished.wait(30000));
      Confirmation::set_answerer({});
    }
    QVERIFY(!finished.isEmpty() || finished.wait(240000));
    Confirmation::set_answerer({});
    const auto& r = c.facade->cleaning_result();
    QVERIFY2(!stopped_again, "stopped again after the resume");
    QVERIFY2(r.completed, qPrintable(panel->summary()));
    QCOMPARE(r.resumes, 1);
    QVERIFY2(panel->summary().contains(QStringLiteral("Resumed after a stop: 1×")), qPrintable(panel->summary()));
    QCOMPARE(panel->overallPermille(), 1000);
  }

  // Abort mid-run: the run ends under a latched stop, the summary says where; the coverage grew.
  void abortEndsTheRun() {
    Console c(unpaced());
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    panel->setSettings(quick());
    Confirmation::set_answerer([](const QString&) { return true; });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QString error;
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->cleaning_progress().stroke >= 1, 120000);
    auto* abort = panel->findChild<QPushButton*>(QStringLiteral("cleanAbort"));
    QVERIFY(abort->isEnabled());
    QTest::mouseClick(abort, Qt::LeftButton);
    QVERIFY(finished.wait(60000));
    Confirmation::set_answerer({});
    const auto& r = c.facade->cleaning_result();
    QVERIFY(!r.completed);
    QVERIFY(r.aborted);
    QVERIFY2(panel->summary().startsWith(QStringLiteral("Aborted in stroke ")), qPrintable(panel->summary()));
    QVERIFY(c.facade->coverage_brushed_count() > 0);
    QVERIFY(r.coverage > 0 && r.coverage < 1);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 2000);
    QVERIFY(!c.facade->status().brush_output);
  }

  // Over FRI (here no robot ever answers: nothing is commanded) the shoe's shift is refused with its
  // reason, and the panel's shift fields are off.
  void shiftRefusedOverFri() {
    ControllerFacade::Options o;
    fri::FriLinkSettings fs;
    Phrase why;
    const std::uint16_t port = free_udp_port();
    QVERIFY(port != 0);
    QVERIFY2(fri::robot_link_settings("127.0.0.1:" + std::to_string(port), fri::Version::V1_15, fs, &why),
             to_string(why).c_str());
    o.robot = fs;
    Console c(o);
    QVERIFY(c.started);
    // No sample yet: the plots' time axes already show the window, not Qt's 0…1 as "0 0 1 1 1".
    QStringList times = c.window->plotPanel()->timeAxisLabels(0);
    QVERIFY2(times.size() >= 3 && times.first() == QStringLiteral("-30") && times.last() == QStringLiteral("0"),
             qPrintable(times.join(QLatin1Char(' '))));
    QCOMPARE(times.removeDuplicates(), 0);
    QVERIFY(!c.facade->simulated());
    CleanPanel* panel = c.window->cleanPanel();
    QTRY_VERIFY(!panel->findChild<QDoubleSpinBox*>(QStringLiteral("cleanShiftX"))->isEnabled());
    ControllerFacade::ShoeShift shift;
    shift.m = Eigen::Vector3d(0.02, 0, 0);
    QString error;
    QVERIFY(!c.facade->start_cleaning(builtin_shoe(), quick(), shift, QDir::tempPath(), {}, &error));
    QVERIFY2(error.contains(QStringLiteral("shift")), qPrintable(error));
    QVERIFY(!c.facade->cleaning_busy());
    // The plan itself needs no robot: Preview works over FRI too.
    panel->setSettings(quick());
    QVERIFY2(preview(panel, &error), qPrintable(error));
  }

  // The panel and the questions in Czech.
  void czechTexts() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QVERIFY(Language::set(QStringLiteral("cs")));
    auto* run = panel->findChild<QPushButton*>(QStringLiteral("cleanRun"));
    auto* preview_button = panel->findChild<QPushButton*>(QStringLiteral("cleanPreview"));
    QCOMPARE(preview_button->text(), QStringLiteral("Náhled"));
    // The fields' numbers with a decimal comma, as the language writes them; English again after.
    auto* force = panel->findChild<QDoubleSpinBox*>(QStringLiteral("cleanForce"));
    QVERIFY(force);
    force->setValue(12.5);
    QCOMPARE(force->text(), QStringLiteral("12,5"));
    QCOMPARE(run->text(), QStringLiteral("Spustit…"));
    Question q;
    q.kind = Question::Kind::StartCleaning;
    q.poses = 10;
    q.duration_s = 160;
    const QString start = Texts::cleaning_question(q, 10, QString());
    QVERIFY2(start.startsWith(QStringLiteral("Kartáčovat botu: počet tahů 10, asi 2 min 40 s, přítlak 10 N, kartáč běží.")),
             qPrintable(start));
    q.kind = Question::Kind::ResumeCleaning;
    q.pose = 3;
    const QString resume = Texts::cleaning_question(q, 10, QStringLiteral("toe front"));
    QVERIFY2(resume.startsWith(QStringLiteral("Pokračovat od tahu 4 z 10 (toe front)?")), qPrintable(resume));
    QString error;
    QVERIFY(preview(panel, &error) || !error.isEmpty());
    QVERIFY2(panel->planText().contains(QStringLiteral("tahů")) || panel->planText().contains(QStringLiteral("plán")),
             qPrintable(panel->planText()));
    Language::set(QStringLiteral("en"));
    QCOMPARE(run->text(), QStringLiteral("Run…"));
    QCOMPARE(force->text(), QStringLiteral("12.5"));
    QVERIFY2(Texts::cleaning_question(q, 10, QStringLiteral("toe front")).startsWith(QStringLiteral("Resume from stroke 4 of 10 (toe front)?")),
             "English again");
  }
};

QTEST_MAIN(CleanPanelTest)
#include "test_clean_panel.moc"
