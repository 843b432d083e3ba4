// The console over FRI against capek-sim as a separate process on 127.0.0.1: the loop reaches
// COMMANDING_ACTIVE, the connection panel shows the reply latency, and killing capek-sim latches
// LinkLost; a new session is taken up and needs Acknowledge.
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QAction>
#include <QDeadlineTimer>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>

#include "check_dialog.hpp"
#include "child_process.hpp"
#include "console_fixture.hpp"
#include "fri/fri_session.hpp"
#include "stop_banner.hpp"
#include "texts.hpp"

using namespace capek;
using namespace capek::console;
using capek::fri::testing::ChildProcess;

namespace {

// A UDP port nobody holds now: bound to 0, read back, released (the console binds it next).
std::uint16_t free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  const bool ok = fd >= 0 && bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  if (fd >= 0) close(fd);
  return ok ? ntohs(a.sin_port) : 0;
}

std::vector<std::string> sim_args(std::uint16_t client_port, int period_ms = 10) {
  // A loaded machine can stall either process: capek-sim ends the session only on the signal.
  return {"--port",
          "0",
          "--client",
          "127.0.0.1:" + std::to_string(client_port),
          "--period-ms",
          std::to_string(period_ms),
          "--fri",
          "1.15",
          "--idle-after-missed",
          "250",
          // Two late replies in a row would make the link FAIR and the supervisor stop the session:
          // a loaded machine's, not the link's (as tests/fri/test_fri_process.cpp allows too).
          "--fair-after-missed",
          "20",
          "--rt-priority",
          "0",
          "--tool",  // what the console's settings mount (its tool compensation), so nothing deflects it
          "brush"};
}

// The console's FRI options for a controller on 127.0.0.1 sending to `port`; 1 s of silence
// (100 periods) before the link ends, so only the test's SIGTERM ends a session.
// `version`: the console's --fri (nullopt: auto).
bool robot_options(std::uint16_t port, ControllerFacade::Options& o, std::string* why,
                   std::optional<fri::Version> version = fri::Version::V1_15) {
  fri::FriLinkSettings fs;
  Phrase reason;
  if (!fri::robot_link_settings("127.0.0.1:" + std::to_string(port), version, fs, &reason)) {
    if (why) *why = to_string(reason);
    return false;
  }
  fs.receive_timeout_periods = 100;
  o.robot = fs;
  return true;
}

// Acknowledge, again every 100 ms (a session's first cycles may still hold the cause), until
// nothing is latched or the time is up.
bool acknowledged_until_running(ControllerFacade& facade, int timeout_ms) {
  QDeadlineTimer deadline(timeout_ms);
  do {
    facade.acknowledge();
    QTest::qWait(100);
    if (facade.status().reason == StopReason::None) return true;
  } while (!deadline.hasExpired());
  return false;
}

}  // namespace

class ConsoleFriTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }

  void commandsOverFriShowsLatencyAndLatchesLinkLost() {
    const std::uint16_t port = free_udp_port();
    QVERIFY(port != 0);
    ControllerFacade::Options o;
    std::string why;
    QVERIFY2(robot_options(port, o, &why), why.c_str());
    ControllerFacade facade(o);
    QString error;
    QVERIFY2(facade.start(&error), qPrintable(error));
    QVERIFY(!facade.simulated());
    MainWindowOptions wo;
    wo.connection = QStringLiteral("robot 127.0.0.1:%1 over FRI 1.15").arg(port);
    MainWindow window(&facade, wo);
    window.show();
    auto* state = window.findChild<QLabel*>(QStringLiteral("stopState"));
    auto* latency = window.findChild<QLabel*>(QStringLiteral("linkLatency"));
    auto* session = window.findChild<QLabel*>(QStringLiteral("linkSession"));
    auto* smartpad = window.findChild<QWidget*>(QStringLiteral("simSmartPad"));
    QVERIFY(state && latency && session && smartpad);
    QVERIFY(!smartpad->isEnabled());  // the simulated cell's buttons mean nothing over FRI
    QVERIFY(state->text().contains(QStringLiteral("WAITING")));

    {
      ChildProcess sim(CAPEK_SIM_EXE, sim_args(port));
      // capek-sim, as a cabinet, lets a session command only at GOOD quality or better, so the
      // loop's first commanding cycle finds nothing to latch.
      QTRY_VERIFY_WITH_TIMEOUT(facade.status().session == SessionState::CommandingActive, 60000);
      QVERIFY(facade.status().quality >= ConnectionQuality::Good);
      QTRY_VERIFY_WITH_TIMEOUT(facade.history().size() > 0 && facade.history().latest().has_controller, 5000);
      const double t_commanding = facade.history().last_time();
      QTRY_VERIFY_WITH_TIMEOUT(facade.history().last_time() > t_commanding + 1.0, 10000);
      QVERIFY2(facade.status().reason == StopReason::None,
               qPrintable(Texts::reason(facade.status().reason) + QStringLiteral(": ") +
                          QString::fromUtf8(facade.status().detail.data())));
      // The samples before the loop commanded (monitoring, the hold) carry the held pose as their
      // reference: the flange's displacement from it and x_d stay at the hold's millimetres, with
      // no 600 mm spike where commanding began.
      for (int c : {kDispX, kDispY, kDispZ, kXdX, kXdY, kXdZ}) {
        const auto v = facade.history().channel(c);
        const float worst =
            *std::max_element(v.begin(), v.end(), [](float a, float b) { return std::abs(a) < std::abs(b); });
        QVERIFY2(std::abs(worst) < 5.0f, qPrintable(QStringLiteral("channel %1: %2 mm").arg(c).arg(worst)));
      }
      QTRY_VERIFY_WITH_TIMEOUT(latency->text().contains(QStringLiteral("p99.9")), 5000);
      const auto stats = facade.fri_stats();
      QVERIFY(stats && stats->latency.count > 0);
      QVERIFY(stats->latency.percentile_us(0.5) > 0);
      QTRY_VERIFY_WITH_TIMEOUT(session->text().contains(Texts::session(SessionState::CommandingActive)), 5000);
      qInfo("reply latency p50 %.0f µs, p99.9 %.0f µs over %llu replies", stats->latency.percentile_us(0.5),
            stats->latency.percentile_us(0.999), static_cast<unsigned long long>(stats->latency.count));
      sim.signal(SIGTERM);
      sim.wait();
    }
    QTRY_COMPARE_WITH_TIMEOUT(facade.status().reason, StopReason::LinkLost, 20000);
    QVERIFY(!facade.link_up());
    QTRY_VERIFY_WITH_TIMEOUT(state->text().contains(Texts::reason(StopReason::LinkLost)), 2000);
    QCOMPARE(facade.link_losses(), 1);
    facade.acknowledge();  // without a session: nothing to acknowledge against
    QVERIFY(!facade.last_acknowledge_refusal().isEmpty());

    // A new session is taken up, but the stop stays latched until Acknowledge.
    ChildProcess sim(CAPEK_SIM_EXE, sim_args(port));
    QTRY_VERIFY_WITH_TIMEOUT(facade.link_up() && facade.status().session == SessionState::CommandingActive, 60000);
    QCOMPARE(facade.status().reason, StopReason::LinkLost);
    QVERIFY(acknowledged_until_running(facade, 10000));
    window.close();
    facade.shutdown();
  }

  // "Check connection" before the first commanding session (issue 15): the dialog runs the core's
  // monitor-only check on the console's link — the loop never cycles meanwhile, though capek-sim
  // enters COMMANDING_ACTIVE — shows the 13 findings and writes report.md and summary.json.
  void checkConnectionRunsMonitorOnlyAndWritesTheReport() {
    const std::uint16_t port = free_udp_port();
    QVERIFY(port != 0);
    ControllerFacade::Options o;
    std::string why;
    QVERIFY2(robot_options(port, o, &why), why.c_str());
    ControllerFacade facade(o);
    QString error;
    QVERIFY2(facade.start(&error), qPrintable(error));
    MainWindowOptions wo;
    wo.connection = QStringLiteral("robot 127.0.0.1:%1 over FRI 1.15").arg(port);
    MainWindow window(&facade, wo);
    window.show();
    QVERIFY(window.checkAction()->isEnabled());
    window.checkAction()->trigger();
    CheckDialog* dialog = window.checkDialog();
    QVERIFY(dialog && dialog->isVisible());
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    dialog->setFolder(dir.path());
    dialog->setSeconds(2);
    QVERIFY2(dialog->startCheck(&error), qPrintable(error));  // before the robot's session: it waits
    QVERIFY(facade.check_busy());
    QVERIFY(!facade.move_to(JointVector::Zero(), &error));  // no motion while it runs
    ChildProcess sim(CAPEK_SIM_EXE, sim_args(port));
    QTRY_VERIFY_WITH_TIMEOUT(!dialog->running(), 60000);
    QVERIFY(!facade.check_busy());
    const auto r = facade.check_result();
    QVERIFY2(r.write_error.isEmpty(), qPrintable(r.write_error));
    QCOMPARE(dialog->findingsTable()->rowCount(), 13);
    QVERIFY(r.report.commanding_seen);  // answered with the held position, the loop kept out
    QVERIFY2(r.report.max_joint_motion_rad < 1e-3, qPrintable(QString::number(r.report.max_joint_motion_rad)));
    QVERIFY(r.report.find("payload") && r.report.find("payload")->verdict == Verdict::Pass);
    QVERIFY(r.report.find("period") && r.report.find("period")->verdict == Verdict::Pass);
    QVERIFY2(dialog->verdictText().contains(dialog->reportDir()), qPrintable(dialog->verdictText()));
    QVERIFY(QFile::exists(dialog->reportDir() + QStringLiteral("/report.md")));
    QVERIFY(QFile::exists(dialog->reportDir() + QStringLiteral("/summary.json")));
    qInfo("check: %s", to_string(r.report.verdict));
    // After the check the console's own session takes the commanding state, as without it.
    QTRY_VERIFY_WITH_TIMEOUT(facade.history().size() > 0 && facade.history().latest().has_controller, 10000);
    dialog->reject();
    sim.signal(SIGTERM);
    sim.wait();
    window.close();
    facade.shutdown();
  }

  // A session at another period than the console's (2 against 10 ms) is followed: the loop
  // commands at the robot's period, which the timing panel shows. Settings that are not valid at
  // a later session's period (a 200 Hz low-pass, taken at 2 ms, at 10 ms: Nyquist 50 Hz) refuse
  // that session, with the reason in the banner: nothing commanded, nothing to acknowledge.
  void aSessionAtAnotherPeriodIsFollowedOrRefusedWithTheReason() {
    const std::uint16_t port = free_udp_port();
    QVERIFY(port != 0);
    ControllerFacade::Options o;
    std::string why;
    QVERIFY2(robot_options(port, o, &why), why.c_str());
    ControllerFacade facade(o);
    QString error;
    QVERIFY2(facade.start(&error), qPrintable(error));
    MainWindowOptions wo;
    wo.connection = QStringLiteral("robot 127.0.0.1:%1 over FRI 1.15").arg(port);
    MainWindow window(&facade, wo);
    window.show();
    auto* state = window.findChild<QLabel*>(QStringLiteral("stopState"));
    auto* detail = window.findChild<QLabel*>(QStringLiteral("stopDetail"));
    auto* period = window.findChild<QLabel*>(QStringLiteral("linkPeriod"));
    auto* ack = window.findChild<QPushButton*>(QStringLiteral("acknowledge"));
    QVERIFY(state && detail && period && ack);
    {
      ChildProcess sim(CAPEK_SIM_EXE, sim_args(port, 2));
      QTRY_VERIFY_WITH_TIMEOUT(facade.link_up() && facade.status().session == SessionState::CommandingActive, 60000);
      QTRY_VERIFY_WITH_TIMEOUT(facade.history().size() > 0 && facade.history().latest().has_controller, 10000);
      QVERIFY(!facade.period_refused());
      QCOMPARE(facade.period_s(), 0.002);
      QTRY_COMPARE_WITH_TIMEOUT(facade.active_settings().period_s, 0.002, 5000);
      QTRY_VERIFY2_WITH_TIMEOUT(period->text().contains(QStringLiteral("2.0 ms (the robot's FRI period")),
                                qPrintable(period->text()), 3000);
      ControllerSettings sharp = facade.active_settings();
      sharp.lowpass_hz = 200;
      QVERIFY2(facade.apply_settings(sharp, &error), qPrintable(error));
      QTRY_COMPARE_WITH_TIMEOUT(facade.active_settings().lowpass_hz, 200.0, 5000);
      sim.signal(SIGTERM);
      sim.wait();
    }
    QTRY_COMPARE_WITH_TIMEOUT(facade.status().reason, StopReason::LinkLost, 20000);
    ChildProcess sim(CAPEK_SIM_EXE, sim_args(port, 10));
    QTRY_VERIFY_WITH_TIMEOUT(facade.link_up() && facade.period_refused(), 60000);
    QTRY_VERIFY2_WITH_TIMEOUT(state->text().startsWith(QStringLiteral("REFUSED")), qPrintable(state->text()), 2000);
    QVERIFY2(state->text().contains(QStringLiteral("10 ms")), qPrintable(state->text()));
    QVERIFY2(detail->text().contains(QStringLiteral("lowpass_hz")), qPrintable(detail->text()));
    QVERIFY(facade.last_acknowledge_refusal().contains(QStringLiteral("lowpass_hz")));
    QCOMPARE(facade.period_s(), 0.002);  // the loop stays at the period it followed
    QTRY_VERIFY_WITH_TIMEOUT(facade.status().session == SessionState::CommandingActive, 30000);
    QTest::qWait(300);
    QVERIFY(facade.period_refused());
    QVERIFY(!ack->isEnabled());
    QVERIFY(!facade.history().latest().has_controller);
    sim.signal(SIGTERM);
    sim.wait();
    window.close();
    facade.shutdown();
  }

  // --fri 2.7 against a 1.15 robot: the console waits (its await is unbounded), and the banner
  // says what arrives and why it is refused. Then --fri auto: the version detected, and shown.
  void aVersionMismatchIsShownWhileWaitingAndAutoDetects() {
    const std::uint16_t port = free_udp_port();
    QVERIFY(port != 0);
    {
      ControllerFacade::Options o;
      std::string why;
      QVERIFY2(robot_options(port, o, &why, fri::Version::V2_7), why.c_str());
      ControllerFacade facade(o);
      QString error;
      QVERIFY2(facade.start(&error), qPrintable(error));
      MainWindowOptions wo;
      MainWindow window(&facade, wo);
      window.show();
      auto* detail = window.findChild<QLabel*>(QStringLiteral("stopDetail"));
      QVERIFY(detail);
      ChildProcess sim(CAPEK_SIM_EXE, sim_args(port));
      QTRY_VERIFY2_WITH_TIMEOUT(detail->text().contains(QStringLiteral("they decode as FRI 1.15")),
                                qPrintable(detail->text()), 60000);
      QVERIFY2(detail->text().contains(QStringLiteral("none an FRI 2.7 monitoring message")), qPrintable(detail->text()));
      QVERIFY2(detail->text().contains(QStringLiteral("try --fri 1.15 or --fri auto")), qPrintable(detail->text()));
      QVERIFY(!facade.link_up());
      qInfo("%s", qPrintable(detail->text()));
      sim.signal(SIGTERM);
      sim.wait();
      window.close();
      facade.shutdown();
    }
    ControllerFacade::Options o;
    std::string why;
    QVERIFY2(robot_options(port, o, &why, std::nullopt), why.c_str());
    ControllerFacade facade(o);
    QString error;
    QVERIFY2(facade.start(&error), qPrintable(error));
    QVERIFY2(facade.link_description().contains(QStringLiteral("version to be detected")),
             qPrintable(facade.link_description()));
    MainWindowOptions wo;
    MainWindow window(&facade, wo);
    window.show();
    auto* connection = window.findChild<QLabel*>(QStringLiteral("linkConnection"));
    QVERIFY(connection);
    ChildProcess sim(CAPEK_SIM_EXE, sim_args(port));
    QTRY_VERIFY_WITH_TIMEOUT(facade.link_up() && facade.status().session == SessionState::CommandingActive, 60000);
    QVERIFY2(facade.link_description().contains(QStringLiteral("KUKA FRI 1.15 client (detected from 127.0.0.1:")),
             qPrintable(facade.link_description()));
    QTRY_VERIFY2_WITH_TIMEOUT(connection->text().contains(QStringLiteral("detected from")), qPrintable(connection->text()),
                              5000);
    qInfo("%s", qPrintable(connection->text()));
    sim.signal(SIGTERM);
    sim.wait();
    window.close();
    facade.shutdown();
  }
};

QTEST_MAIN(ConsoleFriTest)
#include "test_console_fri.moc"
