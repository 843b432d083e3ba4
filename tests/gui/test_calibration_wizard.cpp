// The tool calibration wizard driven offscreen end to end on the embedded simulated cell (the
// real facade, worker and core calibration; confirmations scripted through the console's one
// Confirmation service). The cell runs unpaced, so a calibration takes seconds, not minutes.
#include <QAbstractButton>
#include <QAction>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <fstream>

#include "arm_view.hpp"
#include "calibration/calibration_baseline.hpp"
#include "calibration_wizard.hpp"
#include "config/named_poses.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "control/builtin_tools.hpp"
#include "experiments_panel.hpp"
#include "language.hpp"
#include "sim/sim_link.hpp"
#include "test_session.hpp"

using namespace capek;
using namespace capek::console;

namespace {

constexpr int kPoses = 6;

ControllerFacade::Options unpaced() {
  ControllerFacade::Options o;
  o.realtime = false;
  return o;
}

double true_mass() {
  return CellSettings::builtin().flange.mass_kg + CellSettings::builtin().brush_motor.mass_kg;  // 2.991 kg
}

// The newest measured joints the GUI has seen.
JointVector latest_q(const ControllerFacade& f) {
  return f.history().latest().q_rad;
}

void save_grab(QWidget* w, const char* name) {
  QTest::qWait(50);  // the page's layout after its last change
  w->grab().save(QDir::temp().filePath(QString::fromLatin1(name)));
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    use_test_settings();
    QVERIFY(dir_.isValid());
    // The baseline as the lab makes it (capek calibrate --mount none): the arm without a tool, from
    // the console's start pose P3, at the wizard's poses — the core's run, not the console's.
    CellSettings bare = CellSettings::builtin();
    bare.tool = ToolMount::None;
    std::string error;
    auto cell = SimulatedCell::create(RobotDescription::builtin(), bare, named_pose("P3").value(), &error);
    QVERIFY2(cell, error.c_str());
    SimLink link(*cell, false);
    CalibrationRunSettings s;
    s.poses.count = kPoses;
    s.no_tool = true;
    TestSession test(link, cell.get());
    const CalibrationRunResult r = run_calibration(test.session, s);
    QVERIFY2(r.completed, r.error.c_str());
    baseline_ = dir_.filePath(QStringLiteral("baseline.json"));
    std::ofstream(baseline_.toStdString()) << baseline_json(r, s.poses);
  }
  void init() { fresh_test_state(); }
  void cleanup() { Confirmation::set_answerer({}); }

  // Brush off then on, a baseline: every move confirmed with the target in the 3D view first; the
  // result within 1 % of the cell's true 2.991 kg; Save writes a tool file that loads back; Apply
  // reaches the loop (its compensated mass changes).
  void endToEndWithScriptedConfirmationsSavesAndApplies() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    const double mass_before = c.facade->status().tool_mass_kg;
    int asked = 0, ghost_shown = 0;
    Confirmation::set_answerer([&](const QString& q) {
      if (++asked == 1) save_grab(c.window.get(), "capek-calibration-ghost.png");  // the target in the 3D view
      if (c.window->armView()->hasTargetPose()) ++ghost_shown;
      return q.contains(QStringLiteral("calibration pose")) || q.contains(QStringLiteral("calibrated tool"));
    });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    QVERIFY(w);
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Both);
    QString error;
    QVERIFY2(w->setBaselineFile(baseline_, &error), qPrintable(error));
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    save_grab(w, "capek-calibration-wizard-intro.png");
    w->next();  // Start: the commit page
    QVERIFY(w->running());
    QTRY_VERIFY_WITH_TIMEOUT(
        w->estimateText().contains(QStringLiteral("mass")) && w->estimateText().contains(QStringLiteral("condition")),
        120000);  // the running estimate, from the sixth pose
    save_grab(w, "capek-calibration-wizard-run.png");
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 240000);
    QVERIFY2(w->result().completed, w->result().error.c_str());
    QCOMPARE(asked, 2 * kPoses);        // one confirmation per move, both passes
    QCOMPARE(ghost_shown, 2 * kPoses);  // each target shown before it was asked
    QVERIFY(!c.window->armView()->hasTargetPose());
    QVERIFY(w->button(QWizard::NextButton)->isEnabled());
    // Ended: no Abort offered, and the wizard's last button closes.
    QVERIFY(!w->findChild<QPushButton*>(QStringLiteral("calibrationAbort"))->isVisible());
    QCOMPARE(w->button(QWizard::CancelButton)->text(), QStringLiteral("Close"));
    for (int r = 0; r < w->poseTable()->rowCount(); ++r)
      QCOMPARE(w->poseTable()->item(r, 2)->text(), QStringLiteral("recorded"));
    QVERIFY(w->result().brush_on_offset.has_value());
    const auto& tool = w->calibratedTool();
    QVERIFY(tool.has_value());
    qInfo("wizard: total mass %.4f kg (true %.3f), condition %.2f, %zu recordings", tool->total_mass(), true_mass(),
          w->result().estimate.condition, w->result().records.size());
    QVERIFY(std::abs(tool->total_mass() - true_mass()) <= 0.01 * true_mass());
    QCOMPARE(tool->parts.size(), std::size_t{2});  // the current tool's flange part kept, the rest the motor

    w->next();  // the result page: current beside calibrated
    QVERIFY(w->resultTable()->rowCount() >= 8);
    QVERIFY(w->resultTable()->item(0, 2)->text().startsWith(QString::number(tool->total_mass(), 'f', 4)));
    // The shipped brush file's masses are right to a fraction of a gram, but its centres of mass are
    // first guesses on the flange axis: the cell's motor sits 36 mm off it, and that is highlighted.
    const QStringList matter = w->differencesThatMatter();
    QVERIFY2(matter.size() >= 1 && matter.first().startsWith(QStringLiteral("centre of mass [mm] by ")),
             qPrintable(matter.join(QStringLiteral("; "))));
    for (const QString& m : matter) QVERIFY2(!m.contains(QStringLiteral("mass [kg]")), qPrintable(m));
    save_grab(w, "capek-calibration-wizard-result.png");
    const QString file = dir_.filePath(QStringLiteral("brush_calibrated.yaml"));
    QVERIFY2(w->saveTool(file, &error), qPrintable(error));
    const auto loaded = load_tool_yaml_file(file.toStdString());
    QVERIFY2(loaded.ok(), loaded.error_text().c_str());
    QVERIFY(std::abs(loaded.value->total_mass() - tool->total_mass()) < 1e-9);

    // The robot held after the run (a completed one latches nothing): acknowledge is not needed.
    QVERIFY(!c.facade->stopped());
    // The nominal tool file says 2.991 kg; the calibrated one differs by its error (a fraction of a
    // gram here), which is what the loop must be seen to take over.
    QVERIFY(std::abs(mass_before - tool->total_mass()) > 1e-6);
    w->findChild<QPushButton*>(QStringLiteral("calibrationApply"))->click();
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(c.facade->status().tool_mass_kg - tool->total_mass()) < 1e-9, 5000);
    QVERIFY(std::abs(c.facade->active_tool().total_mass() - tool->total_mass()) < 1e-9);
    QCOMPARE(asked, 2 * kPoses + 1);  // Apply was asked too
  }

  // Abort during the run: the robot holds where it is under a latched stop, nothing is applied.
  void abortMidwayHoldsAndAppliesNothing() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    const double mass_before = c.facade->status().tool_mass_kg;
    int asked = 0;
    CalibrationWizard* w = c.window->openCalibrationWizard();
    QPushButton* abort = w->findChild<QPushButton*>(QStringLiteral("calibrationAbort"));
    // The third move confirmed with Abort pressed at once, so the run sees it at the move's first
    // cycle. (Pressed "as soon as the GUI runs again", a starved GUI thread let the unpaced cell
    // finish that pose first: asked 4, three recorded.)
    Confirmation::set_answerer([&](const QString&) {
      if (++asked == 3) abort->click();
      return true;
    });
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 120000);
    QCOMPARE(asked, 3);
    QVERIFY2(w->result().records.size() == 2, w->result().error.c_str());  // two poses recorded, then aborted
    QVERIFY(!w->result().completed);
    QVERIFY(w->result().aborted);
    QVERIFY(!w->calibratedTool().has_value());
    QVERIFY(!w->button(QWizard::NextButton)->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 5000);  // the latched software stop
    wait_controller_time(*c.facade, 0.5);                 // the stop taken, the arm at rest
    const JointVector held = latest_q(*c.facade);
    wait_controller_time(*c.facade, 2.0);
    QVERIFY((latest_q(*c.facade) - held).cwiseAbs().maxCoeff() < 1e-3);  // holding
    QCOMPARE(c.facade->status().tool_mass_kg, mass_before);              // nothing applied
    QVERIFY(!c.facade->calibration_busy());
    w->reject();
  }

  // The console's SOFTWARE STOP during a calibration ends it like Abort: held, latched, and the
  // stop needs Acknowledge as every stop does; then the arm moves again.
  void softwareStopDuringTheRunLatchesUntilAcknowledged() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    int asked = 0;
    Confirmation::set_answerer([&](const QString& q) {
      // Pressed inside the answer, not after it: a deferred press could come after a loaded
      // machine's worker had already moved on to the third pose's question.
      if (q.contains(QStringLiteral("calibration pose")) && ++asked == 2) c.window->stopAction()->trigger();
      return true;
    });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 120000);
    QCOMPARE(asked, 2);
    QVERIFY(!w->result().completed);
    QVERIFY(w->phaseText().contains(QStringLiteral("robot holds")));
    QTRY_VERIFY2(w->phaseText().contains(QStringLiteral("acknowledge the stop")), qPrintable(w->phaseText()));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 5000);
    wait_controller_time(*c.facade, 1.0);
    QVERIFY(c.facade->stopped());  // latched
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    const JointVector p3 = named_pose("P3").value();
    QVERIFY((latest_q(*c.facade) - p3).cwiseAbs().maxCoeff() > 0.05);  // held at a calibration pose
    QString error;
    QVERIFY2(c.facade->move_to(p3, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT((latest_q(*c.facade) - p3).cwiseAbs().maxCoeff() < 0.01, 20000);  // it moves again
    w->reject();
  }

  // The first move refused: nothing moves, nothing latches, the wizard says why.
  void refusedConfirmationMovesNothing() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    int asked = 0;
    Confirmation::set_answerer([&](const QString&) {
      ++asked;
      return false;
    });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    const JointVector before = latest_q(*c.facade);
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 30000);
    QCOMPARE(asked, 1);
    QVERIFY(!w->result().completed);
    QVERIFY2(w->result().error.find("not confirmed") != std::string::npos, w->result().error.c_str());
    QVERIFY(w->phaseText().contains(QStringLiteral("not confirmed")));
    // Nothing latched, so nothing to acknowledge is asked for.
    QVERIFY2(!w->phaseText().contains(QStringLiteral("acknowledge")), qPrintable(w->phaseText()));
    QCOMPARE(w->currentPage()->title(), QStringLiteral("Calibration not completed"));
    QVERIFY(!c.window->armView()->hasTargetPose());
    wait_controller_time(*c.facade, 1.0);
    QVERIFY((latest_q(*c.facade) - before).cwiseAbs().maxCoeff() < 1e-3);
    QVERIFY(!c.facade->stopped());
    w->reject();
  }

  // A later pose declined, after the arm has moved: the run holds under a latched stop, and the
  // wizard asks for the Acknowledge until it is given, then no longer.
  void aLaterPoseDeclinedAsksForAcknowledgeUntilGiven() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    int asked = 0;
    Confirmation::set_answerer([&](const QString& q) { return !(q.contains(QStringLiteral("calibration pose")) && ++asked == 2); });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 120000);
    Confirmation::set_answerer({});
    QCOMPARE(asked, 2);
    QVERIFY(!w->result().completed);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->stopped(), 5000);
    QTRY_VERIFY2(w->phaseText().contains(QStringLiteral("acknowledge the stop")), qPrintable(w->phaseText()));
    c.facade->acknowledge();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
    QTRY_VERIFY2(!w->phaseText().contains(QStringLiteral("acknowledge")), qPrintable(w->phaseText()));
    QVERIFY2(w->phaseText().contains(QStringLiteral("robot holds")), qPrintable(w->phaseText()));
    w->reject();
  }

  // In Czech every text of the wizard is translated (the language switch reaches an open wizard).
  void czechTexts() {
    Console c(unpaced());
    QVERIFY(c.started);
    // Opened from the experiments panel's button as from the toolbar: one wizard.
    c.window->experimentsPanel()->findChild<QPushButton*>(QStringLiteral("openCalibration"))->click();
    CalibrationWizard* w = c.window->calibrationWizard();
    QVERIFY(w && w->isVisible());
    c.window->calibrateAction()->trigger();
    QCOMPARE(c.window->calibrationWizard(), w);
    QCOMPARE(w->windowTitle(), QStringLiteral("Tool calibration"));
    Language::set(QStringLiteral("cs"));
    QTRY_COMPARE(w->windowTitle(), QStringLiteral("Kalibrace nástroje"));
    QCOMPARE(w->button(QWizard::CommitButton)->text(), QStringLiteral("Spustit"));
    QCOMPARE(c.window->calibrateAction()->text(), QStringLiteral("Kalibrovat nástroj…"));
    save_grab(w, "capek-calibration-wizard-cs.png");
    w->reject();
    Language::set(QStringLiteral("en"));
  }

  // Choices that cannot run are refused before Start, naming why.
  // The wizard's Save writes the bytes `capek calibrate --tool brush` writes for the same run: one
  // core policy (what a run did not measure is kept from the tool in use — the brush-on offset of a
  // motor-off run) and one file text, for the brush off, on (with a baseline) and both.
  void saveWritesTheCommandLinesToolFileForTheSameRun() {
    const ToolDescription& brush = *builtin_tool("brush");
    for (const auto mode :
         {CalibrationWizard::Brush::Off, CalibrationWizard::Brush::On, CalibrationWizard::Brush::Both}) {
      Console c(unpaced());
      QVERIFY(c.started);
      QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
      Confirmation::set_answerer([](const QString&) { return true; });
      CalibrationWizard* w = c.window->openCalibrationWizard();
      w->setPoses(kPoses);
      w->setBrush(mode);
      QString error;
      if (mode == CalibrationWizard::Brush::On) QVERIFY2(w->setBaselineFile(baseline_, &error), qPrintable(error));
      QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
      w->next();
      QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 240000);
      QVERIFY2(w->result().completed, w->result().error.c_str());
      const QString file = dir_.filePath(QStringLiteral("same_as_cli.yaml"));
      QVERIFY2(w->saveTool(file, &error), qPrintable(error));
      QFile f(file);
      QVERIFY(f.open(QIODevice::ReadOnly));
      const std::string saved = f.readAll().toStdString();
      // What app/capek/cmd_calibrate.cpp writes for this result with --tool brush (the shipped
      // brush file as the tool in use; the wizard keeps its flange part as --flange-part does).
      std::optional<ToolPartSpec> flange;
      for (const auto& part : brush.parts)
        if (part.name == "flange") flange = part;
      const CalibrationRunResult& r = w->result();
      QCOMPARE(saved, calibrated_tool_yaml(calibrated_tool("brush", r, brush, flange), r));
      // The same report as capek calibrate, beside the tool file, and the wizard says where both went.
      const QString report = dir_.filePath(QStringLiteral("same_as_cli.report.md"));
      QCOMPARE(w->savedReport(), report);
      QFile md(report);
      QVERIFY(md.open(QIODevice::ReadOnly));
      const QString text = QString::fromUtf8(md.readAll());
      QVERIFY(text.startsWith(QStringLiteral("# Tool calibration: brush\n")));
      QVERIFY(text.contains(QStringLiteral("**Completed.** Written: `%1`").arg(file)));
      QVERIFY(text.contains(QStringLiteral("## Residuals per pose")));
      const QString state = w->findChild<QLabel*>(QStringLiteral("calibrationSaveState"))->text();
      QVERIFY2(state.contains(file) && state.contains(report), qPrintable(state));
      if (mode == CalibrationWizard::Brush::Off) {  // not measured: the shipped file's, in both
        QVERIFY(!r.brush_on_offset.has_value());
        QVERIFY(w->calibratedTool()->brush_on_offset == brush.brush_on_offset);
        QVERIFY(saved.find("brush_on_offset: not measured") != std::string::npos);
      }
      Confirmation::set_answerer({});
      w->reject();
    }
  }

  // The tool in use says the flange alone (0.4 kg) while the brush (2.99 kg) is mounted: the result
  // page highlights the mass and the centre of mass, and names them; a matching tool (the test
  // above) highlights nothing.
  void differencesThatMatterAreHighlighted() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    QString error;
    QVERIFY2(c.facade->apply_tool(*builtin_tool("flange"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->active_tool().name == "flange", 5000);
    Confirmation::set_answerer([](const QString&) { return true; });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setPoses(kPoses);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 240000);
    QVERIFY2(w->result().completed, w->result().error.c_str());
    w->next();  // the result page
    const QStringList matter = w->differencesThatMatter();
    QVERIFY2(matter.size() >= 2, qPrintable(matter.join(QStringLiteral("; "))));
    QVERIFY(matter.first().startsWith(QStringLiteral("total mass [kg] by ")));
    QVERIFY(matter.at(1).startsWith(QStringLiteral("centre of mass [mm] by ")));
    QTableWidget* t = w->resultTable();
    QVERIFY(t->item(0, 2)->background().color() != QColor() && !t->item(0, 2)->toolTip().isEmpty());
    QVERIFY(t->item(0, 1)->toolTip().isEmpty());  // the current value is not the one marked
    const QString said = w->findChild<QLabel*>(QStringLiteral("calibrationDifferences"))->text();
    QVERIFY2(said.startsWith(QStringLiteral("Differences that matter (highlighted): total mass")), qPrintable(said));
    Confirmation::set_answerer({});
    w->reject();
  }

  void impossibleChoicesDisableStart() {
    Console c(unpaced());
    QVERIFY(c.started);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setBrush(CalibrationWizard::Brush::On);
    QVERIFY(w->problemText().contains(QStringLiteral("needs a baseline")));
    QVERIFY(!w->button(QWizard::CommitButton)->isEnabled());
    QString error;
    QVERIFY(!w->setBaselineFile(dir_.filePath(QStringLiteral("nowhere.json")), &error));
    QVERIFY(error.contains(QStringLiteral("nowhere.json")));
    QVERIFY(w->problemText().startsWith(QStringLiteral("Baseline:")));
    QVERIFY(w->setBaselineFile(baseline_, &error));
    w->setPoses(kPoses + 2);  // the baseline was recorded at 6 poses
    QVERIFY2(w->problemText().contains(QStringLiteral("recorded at 6 poses")), qPrintable(w->problemText()));
    w->setPoses(kPoses);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    QVERIFY(w->button(QWizard::CommitButton)->isEnabled());
    w->reject();
  }

 private:
  QTemporaryDir dir_;
  QString baseline_;
};

QTEST_MAIN(CalibrationWizardTest)
#include "test_calibration_wizard.moc"
