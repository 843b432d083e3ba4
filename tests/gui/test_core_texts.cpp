// Issue 16, what the core reports as data, worded by the console in the operator's language:
// an experiment's start question (its plan), a parameter's validation error and the run's phase,
// a cleaning's and the calibration's reasons. Offscreen on the real facade and simulated cell; in
// English each reads as the core words it for the command line, in Czech it is Czech.
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <thread>

#include "calibration/calibration_baseline.hpp"
#include "calibration/calibration_run.hpp"
#include "calibration_wizard.hpp"
#include "check/connection_check.hpp"
#include "clean/cleaning_plan.hpp"
#include "clean/shoe_locating.hpp"
#include "clean_panel.hpp"
#include "config/io_box.hpp"
#include "config/named_poses.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "control/builtin_tools.hpp"
#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "experiment_form.hpp"
#include "experiments/runner.hpp"
#include "experiments_panel.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_session.hpp"
#include "fri/udp_socket.hpp"
#include "loop/control_loop.hpp"
#include "record/recorder.hpp"
#include "recording_panel.hpp"
#include "settings_editor.hpp"
#include "shoe/shoe_description.hpp"
#include "texts.hpp"

using namespace capek;
using namespace capek::console;

namespace {

QString phase_of(const QLabel* label, const QString& prefix) {
  return label->text().startsWith(prefix) ? label->text().mid(prefix.size()) : QString();
}

}  // namespace

class CoreTextsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }

  // Every phase and every reason without a stop cause: in English the console's words are the
  // core's own (to_string), in Czech they are other words.
  void englishAsTheCoreWordsItCzechOtherwise() {
    using P = RunPhase::Code;
    const std::vector<RunPhase> phases = {
        {P::StartMove}, {P::Running}, {P::Plots}, {P::MotorOff}, {P::MotorOn}, {P::OntoShoe}, {P::BrushingShoe},
        {P::Axis, "y"}, {P::ToPose, "P2"}, {P::PushFlange, "z", {}, -1}, {P::Case, "thesis-1000", "x"},
        {P::TrajectoryMove, {}, {}, 1, 3}};
    using C = ActivityNote::Code;
    std::vector<ActivityNote> notes;
    for (C c : {C::StopsPending, C::NoAsker, C::NotConfirmed, C::AbortedByOperator, C::AskLinkEnded, C::LinkEnded,
                C::CannotRecord, C::RecordingFailed, C::Settings, C::SettingsRefused, C::MoveRefused, C::NoStrokes,
                C::OtherPeriod, C::CleaningSettings, C::Controller, C::MotionRefused, C::ShoeNotFound, C::Ended,
                C::NotAtRest, C::TimedOut})
      notes.emplace_back(c, "no reply", StopCause{}, C::None, 4);
    notes.push_back(ActivityNote::not_resumed(ActivityNote::with(C::NotConfirmed)));
    notes.push_back(ActivityNote::pose_not_confirmed(2, ActivityNote::with(C::AbortedByOperator)));
    std::vector<QString> english;
    for (const auto& p : phases) {
      QCOMPARE(Texts::run_phase(p), QString::fromStdString(to_string(p)));
      english.push_back(Texts::run_phase(p));
    }
    for (const auto& n : notes) {
      QCOMPARE(Texts::activity_note(n), QString::fromStdString(to_string(n)));
      english.push_back(Texts::activity_note(n));
    }
    Language::set(QStringLiteral("cs"));
    std::vector<QString> czech;
    for (const auto& p : phases) czech.push_back(Texts::run_phase(p));
    for (const auto& n : notes) czech.push_back(Texts::activity_note(n));
    Language::set(QStringLiteral("en"));
    for (std::size_t i = 0; i < english.size(); ++i) QVERIFY2(czech[i] != english[i], qPrintable(english[i]));
    QCOMPARE(czech[9], QStringLiteral("zatlačte na přírubu ve směru −z"));
    QCOMPARE(czech[english.size() - 1], QStringLiteral("přesun do polohy 2: přerušeno obsluhou"));
  }

  // The core's phrases (the details inside its reports): a step the loop refused, a line the IK
  // cannot follow with the IK's own reason inside it. English as the core words it, Czech with the
  // figures in Czech format; the same detail inside an activity's reason.
  void phrasesInBothLanguages() {
    const RobotDescription& robot = RobotDescription::builtin();
    ControllerSettings settings;
    settings.period_s = 0.005;
    ControlLoop loop(robot, settings, SupervisorSettings{}, *builtin_tool("brush"));
    const JointVector p3 = (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();
    RobotState s;
    s.q_rad = s.q_commanded_rad = p3;
    s.session = SessionState::CommandingActive;
    s.quality = ConnectionQuality::Excellent;
    s.safety = SafetyState::Normal;
    s.drives.fill(DriveState::Active);
    loop.cycle(s);
    JointVector far = p3;
    far[2] += 0.05;
    loop.step_to(far);
    s.time_s += settings.period_s;
    loop.cycle(s);
    QVERIFY(loop.last_move_refused());
    const Phrase step = loop.last_move_refusal();
    QCOMPARE(QString::fromStdString(to_string(step)),
             QStringLiteral("step: A3 would travel 0.05 rad in one cycle, above v_max·T = 0.008718 rad (1.745 rad/s × "
                            "0.005 s)"));
    QCOMPARE(Texts::phrase(step), QString::fromStdString(to_string(step)));
    const ActivityNote note = ActivityNote::with(ActivityNote::Code::MoveRefused, step);
    QCOMPARE(Texts::activity_note(note), QString::fromStdString(to_string(note)));

    // Settings the loop refuses (ControlLoop::submit_settings): every problem, the names as the
    // file's keys, what is wrong in the operator's language.
    ControllerSettings bad = settings;
    bad.stiffness[1] = 2e6;
    bad.lowpass_hz = -1;
    Phrase refused_settings;
    QVERIFY(!loop.submit_settings(bad, &refused_settings));
    QCOMPARE(QString::fromStdString(to_string(refused_settings)),
             QStringLiteral("stiffness (translation)[1]: must lie in [1, 1e+06], got 2e+06; lowpass_hz: must lie in [0, "
                            "100], got -1"));
    QCOMPARE(Texts::phrase(refused_settings), QString::fromStdString(to_string(refused_settings)));

    Phrase line;
    Pose away = Pose::Identity();
    away.translation() << 2.0, 0, 0.5;
    QVERIFY(!CartesianTrajectory::plan(robot, p3, away, std::nullopt, 0, {}, &line));
    QCOMPARE(Texts::phrase(line), QString::fromStdString(to_string(line)));

    Language::set(QStringLiteral("cs"));
    const QString czech_step = Texts::phrase(step);
    const QString czech_line = Texts::phrase(line);
    const QString czech_note = Texts::activity_note(note);
    const QString czech_settings = Texts::phrase(refused_settings);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech_settings, QStringLiteral("stiffness (translation)[1]: musí být v rozsahu 1 až 1e+06, zadáno 2e+06; "
                                            "lowpass_hz: musí být v rozsahu 0 až 100, zadáno -1"));
    QCOMPARE(czech_step, QStringLiteral("skok: A3 by za jeden cyklus urazil 0,05 rad, více než v_max·T = 0,008718 rad "
                                        "(1,745 rad/s × 0,005 s)"));
    QVERIFY2(czech_note.endsWith(czech_step), qPrintable(czech_note));
    QVERIFY2(!czech_note.startsWith(QStringLiteral("move refused")), qPrintable(czech_note));
    // The IK's reason is a phrase inside the line's: both in Czech.
    QVERIFY2(czech_line.startsWith(QStringLiteral("přímka opouští dosažitelný prostor")), qPrintable(czech_line));
    QVERIFY2(!czech_line.contains(QStringLiteral("reach")), qPrintable(czech_line));
  }

  // The FRI link's end reasons (issue 16): a real link that heard nothing within its await time, and
  // a second one that cannot bind the first one's port. English as the core words it; Czech with
  // the await time in Czech format, the port and the system's error text as they are; the same
  // reason inside an activity's.
  void friLinkEndInBothLanguages() {
    fri::FriLinkSettings s;
    s.bind_address = htonl(INADDR_LOOPBACK);
    s.port = 0;
    s.await_s = 0.1;
    fri::FriLink link(s);
    QVERIFY(link.start());
    RobotState state;
    QVERIFY(!link.receive(state));
    const Phrase silence = link.last_error();
    const QString port = QString::number(link.local_port());
    QCOMPARE(QString::fromStdString(to_string(silence)),
             QStringLiteral("FRI: no monitoring message within 0.1 s: nothing arrived on port ") + port);
    QCOMPARE(Texts::phrase(silence), QString::fromStdString(to_string(silence)));
    const ActivityNote note = ActivityNote::with(ActivityNote::Code::LinkEnded, silence);
    QCOMPARE(Texts::activity_note(note), QString::fromStdString(to_string(note)));

    fri::FriLinkSettings taken = s;
    taken.port = link.local_port();
    fri::FriLink second(taken);
    std::string english;
    QVERIFY(!second.start(&english));
    const Phrase bind = second.last_error();
    QCOMPARE(english, to_string(bind));
    const std::string prefix = "FRI: cannot bind 127.0.0.1:" + port.toStdString() + ": ";
    QVERIFY2(english.starts_with(prefix) && english.size() > prefix.size(), english.c_str());
    const QString os_text = QString::fromStdString(english.substr(prefix.size()));
    QCOMPARE(Texts::phrase(bind), QString::fromStdString(english));

    Language::set(QStringLiteral("cs"));
    const QString czech_silence = Texts::phrase(silence);
    const QString czech_note = Texts::activity_note(note);
    const QString czech_bind = Texts::phrase(bind);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech_silence, QStringLiteral("FRI: do 0,1 s nepřišla žádná monitorovací zpráva: na port ") + port +
                                QStringLiteral(" nic nepřišlo"));
    QCOMPARE(czech_note, QStringLiteral("spojení s robotem skončilo: ") + czech_silence);
    QCOMPARE(czech_bind, QStringLiteral("FRI: nelze obsadit 127.0.0.1:") + port + QStringLiteral(": ") + os_text);

    // A link that heard only something else: the refused datagrams inside its silence reason, the
    // codec's reasons and the addresses as they are, the rest in Czech.
    fri::FriLinkSettings heard = s;
    heard.controller_address = htonl(INADDR_LOOPBACK);
    fri::FriLink third(heard);
    QVERIFY(third.start());
    fri::UdpSocket peer;
    QVERIFY(peer.open(fri::Endpoint{htonl(INADDR_LOOPBACK), 0}, static_cast<std::string*>(nullptr)));
    const std::uint8_t junk[] = {0xde, 0xad, 0xbe, 0xef, 0x01, 0x02};
    QVERIFY(peer.send(junk, fri::Endpoint{htonl(INADDR_LOOPBACK), third.local_port()}));
    QVERIFY(!third.receive(state));
    const Phrase refused = third.last_error();
    const QString from = QStringLiteral("127.0.0.1:") + QString::number(peer.local_port());
    const QRegularExpression shape(QStringLiteral("^FRI: no monitoring message within 0\\.1 s: 1 datagram from ") +
                                   QRegularExpression::escape(from) +
                                   QStringLiteral(", none an FRI 1\\.15 monitoring message \\((.+)\\)$"));
    const auto english_refused = shape.match(QString::fromStdString(to_string(refused)));
    QVERIFY2(english_refused.hasMatch(), to_string(refused).c_str());
    QCOMPARE(Texts::phrase(refused), QString::fromStdString(to_string(refused)));
    Language::set(QStringLiteral("cs"));
    const QString czech_refused = Texts::phrase(refused);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech_refused, QStringLiteral("FRI: do 0,1 s nepřišla žádná monitorovací zpráva: 1 datagram z ") + from +
                                QStringLiteral(", žádný není monitorovací zprávou FRI 1.15 (") +
                                english_refused.captured(1) + QLatin1Char(')'));
  }

  // The start options' robot and FRI version (capek-console --robot, --fri; the start dialog's
  // detail): what is wrong in the operator's language, the text given as it is.
  void startOptionErrorsInBothLanguages() {
    fri::FriLinkSettings fs;
    Phrase port, host, version;
    QVERIFY(!fri::robot_link_settings("10.0.0.2:70000", std::nullopt, fs, &port));
    // A label longer than DNS allows (63): the resolver refuses it without asking a server.
    const std::string unresolvable = std::string(70, 'a') + ".invalid";
    QVERIFY(!fri::robot_link_settings(unresolvable, std::nullopt, fs, &host));
    std::optional<fri::Version> v;
    QVERIFY(!fri::parse_client_version("3.0", v, &version));
    QCOMPARE(to_string(port), std::string("expected HOST[:PORT] with a port in 1–65535, got '10.0.0.2:70000'"));
    QCOMPARE(to_string(host), "cannot resolve host '" + unresolvable + "' to an IPv4 address");
    QCOMPARE(to_string(version), std::string("expected auto, 1.14, 1.15, 1.16 or 2.7, got '3.0'"));
    QCOMPARE(Texts::phrase(host), QString::fromStdString(to_string(host)));
    Language::set(QStringLiteral("cs"));
    const QString czech_port = Texts::phrase(port), czech_host = Texts::phrase(host), czech_version = Texts::phrase(version);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech_port, QStringLiteral("očekáváno HOST[:PORT] s portem 1–65535, zadáno „10.0.0.2:70000“"));
    QCOMPARE(czech_host, QStringLiteral("název počítače „") + QString::fromStdString(unresolvable) +
                             QStringLiteral("“ nelze přeložit na adresu IPv4"));
    QCOMPARE(czech_version, QStringLiteral("očekáváno auto, 1.14, 1.15, 1.16 nebo 2.7, zadáno „3.0“"));
  }

  // A shoe file's own checks (the Clean panel's Load…): the key paths as the file names them.
  void shoeFileErrorsInBothLanguages() {
    const char* text =
        "shoe:\n"
        "  name: test\n"
        "  pose: {xyz_m: [0.5, 0, 0.2], rpy_deg: [0, 0, 0]}\n"
        "  primitives:\n"
        "    - {name: sole, type: box, half_size_m: [0.1, 0.04, 0.01], centre_m: [0, 0, 0], region: sole}\n"
        "    - {name: sole, type: cone, half_size_m: [50, 0.04, 0.03], centre_m: [0, 0, 0.04], region: top}\n";
    const auto loaded = load_shoe_yaml_text(text, "bad-shoe.yaml", "");
    QVERIFY(!loaded.ok());
    QCOMPARE(Texts::config_errors(loaded.errors), QString::fromStdString(loaded.error_text()).trimmed());
    const QString english = Texts::config_errors(loaded.errors);
    for (const char* part : {"shoe.primitives[1].type: expected box or ellipsoid, got 'cone'",
                             "shoe.primitives[1].half_size_m[0]: must be at most 0.3 m (metres, not millimetres), got 50",
                             "shoe.primitives[1].region: unknown region 'top' (expected sole, toe, vamp, quarters or heel)"})
      QVERIFY2(english.contains(QString::fromUtf8(part)), qPrintable(english));
    Language::set(QStringLiteral("cs"));
    const QString czech = Texts::config_errors(loaded.errors);
    Language::set(QStringLiteral("en"));
    for (const char* part : {"shoe.primitives[1].type: očekáváno box nebo ellipsoid, zadáno „cone“",
                             "shoe.primitives[1].half_size_m[0]: musí být nejvýše 0,3 m (v metrech, ne v milimetrech), "
                             "zadáno 50",
                             "shoe.primitives[1].region: neznámá oblast „top“ (očekáváno sole, toe, vamp, quarters nebo "
                             "heel)"})
      QVERIFY2(czech.contains(QString::fromUtf8(part)), qPrintable(czech));
    QVERIFY2(!czech.contains(QStringLiteral("expected")) && !czech.contains(QStringLiteral("must")), qPrintable(czech));
  }

  // The robot's FRI period refused (the stop banner's reason, ControllerFacade::period_refusal):
  // the settings' own problems inside it as they are; and a session at another period than an
  // experiment's, as the experiment runner refuses it.
  void periodRefusalInBothLanguages() {
    ControllerSettings settings;
    const ControllerSettings before = settings;
    Phrase why;
    QVERIFY(!fri::follow_robot_period(0.0125, settings, &why));
    QCOMPARE(settings.period_s, before.period_s);
    const std::string english = to_string(why);
    const std::string prefix = "the robot's FRI period is 12.5 ms, at which the controller settings are not valid: ";
    QVERIFY2(english.starts_with(prefix + "period_s: "), english.c_str());
    const QString problems = QString::fromStdString(english.substr(prefix.size()));
    QCOMPARE(Texts::phrase(why), QString::fromStdString(english));

    Phrase other;
    QVERIFY(!fri::session_period_matches(0.0025, 0.002, &other));
    QCOMPARE(to_string(other), std::string("the robot's FRI period is 2.5 ms, the loop's 2 ms"));
    const ActivityNote note = ActivityNote::with(ActivityNote::Code::Settings, other);
    QCOMPARE(Texts::activity_note(note), QString::fromStdString(to_string(note)));

    Language::set(QStringLiteral("cs"));
    const QString czech = Texts::phrase(why);
    const QString czech_note = Texts::activity_note(note);
    Language::set(QStringLiteral("en"));
    // The settings' problems inside it in Czech too, the names as the file's keys.
    QCOMPARE(problems, QStringLiteral("period_s: must lie in [0.001, 0.01], got 0.0125"));
    QCOMPARE(czech, QStringLiteral("perioda FRI robota je 12,5 ms a nastavení regulátoru při ní není platné: period_s: "
                                   "musí být v rozsahu 0,001 až 0,01, zadáno 0,0125"));
    QCOMPARE(czech_note,
             QStringLiteral("nastavení regulátoru není platné: perioda FRI robota je 2,5 ms, perioda smyčky 2 ms"));
  }

  // The recorder's errors (the recording panel's and an activity's "cannot record"): a folder that
  // cannot be made, and a disk that is full, the CSV writer's own reason inside the recorder's.
  // The paths and the system's texts as they are.
  void recorderErrorsInBothLanguages() {
    QTemporaryDir dir;
    QFile plain(dir.filePath(QStringLiteral("plain")));
    QVERIFY(plain.open(QIODevice::WriteOnly));
    plain.close();
    const std::string sub = plain.fileName().toStdString() + "/sub";
    Recorder recorder;
    Phrase cannot;
    QVERIFY(!recorder.start(sub, true, RunMeta{}, &cannot));
    const std::string english = to_string(cannot);
    const std::string prefix = "cannot create directory '" + sub + "': ";
    QVERIFY2(english.starts_with(prefix) && english.size() > prefix.size(), english.c_str());
    const QString os_text = QString::fromStdString(english.substr(prefix.size()));
    QCOMPARE(to_string(recorder.error()), english);
    QCOMPARE(Texts::phrase(cannot), QString::fromStdString(english));
    const ActivityNote note = ActivityNote::with(ActivityNote::Code::CannotRecord, cannot);
    QCOMPARE(Texts::activity_note(note), QString::fromStdString(to_string(note)));

    RecorderOptions full;
    full.csv_path_override = "/dev/full";  // every write fails with ENOSPC
    full.ring_capacity = 1024;
    Recorder failing(full);
    Phrase start_error;
    QVERIFY2(failing.start(dir.path().toStdString(), false, RunMeta{}, &start_error), to_string(start_error).c_str());
    for (int i = 0; failing.error().empty() && i < 20000; ++i) {
      Sample sample;
      sample.t_s = 1e-3 * i;
      failing.push(sample);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    failing.stop();
    const Phrase failed = failing.error();
    const std::string full_english = to_string(failed);
    const std::string full_prefix = "cannot write '/dev/full': write failed: ";
    QVERIFY2(full_english.starts_with(full_prefix) && full_english.size() > full_prefix.size(), full_english.c_str());
    const QString full_os_text = QString::fromStdString(full_english.substr(full_prefix.size()));
    QCOMPARE(Texts::phrase(failed), QString::fromStdString(full_english));

    Language::set(QStringLiteral("cs"));
    const QString czech = Texts::phrase(cannot);
    const QString czech_note = Texts::activity_note(note);
    const QString czech_full = Texts::phrase(failed);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech,
             QStringLiteral("nelze vytvořit složku '") + QString::fromStdString(sub) + QStringLiteral("': ") + os_text);
    QCOMPARE(czech_note, QStringLiteral("nelze nahrávat: ") + czech);
    QCOMPARE(czech_full, QStringLiteral("nelze zapsat '/dev/full': zápis selhal: ") + full_os_text);

    // The recording panel's error line follows a language switch.
    Console c;
    RecordingPanel* panel = c.window->recordingPanel();
    panel->setFolder(plain.fileName());
    QString panel_error;
    QVERIFY(!panel->startRecording(&panel_error));
    QCOMPARE(panel->errorText(), panel_error);
    QVERIFY2(panel_error.startsWith(QStringLiteral("cannot create directory '") + plain.fileName() + QLatin1Char('/')),
             qPrintable(panel_error));
    c.window->setLanguage(QStringLiteral("cs"));
    const QString czech_panel = panel->errorText();
    c.window->setLanguage(QStringLiteral("en"));
    QVERIFY2(czech_panel.startsWith(QStringLiteral("nelze vytvořit složku '") + plain.fileName() + QLatin1Char('/')),
             qPrintable(czech_panel));
    QCOMPARE(panel->errorText(), panel_error);
  }

  // An experiment's own check (joint-step's step above one period's travel), as the runner refuses
  // it before anything moves: English as the CLI prints it, Czech with decimal commas.
  void experimentCheckInBothLanguages() {
    const auto procedure = make_procedure("joint-step");
    QVERIFY(procedure);
    std::string error;
    const auto params = experiment_params(*procedure, {"step_rad=0.017"}, &error);
    QVERIFY2(params, error.c_str());
    const Phrase why = procedure->check(*params, RobotDescription::builtin(), 0.0025);
    QCOMPARE(
        QString::fromStdString(to_string(why)),
        QStringLiteral("step_rad: 0.017 rad on A1 is above v_max·T = 0.004272 rad at a period of 2.5 ms (1.71 rad/s)"));
    QCOMPARE(Texts::phrase(why), QString::fromStdString(to_string(why)));
    const ActivityNote note = ActivityNote::text(why);
    QCOMPARE(Texts::activity_note(note), QString::fromStdString(to_string(note)));
    QVERIFY(procedure->check(*params, RobotDescription::builtin(), 0.01).empty());

    Language::set(QStringLiteral("cs"));
    const QString czech = Texts::phrase(why);
    const QString czech_note = Texts::activity_note(note);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech, QStringLiteral(
                        "step_rad: 0,017 rad na A1 je víc než v_max·T = 0,004272 rad při periodě 2,5 ms (1,71 rad/s)"));
    QCOMPARE(czech_note, czech);
  }

  // The FRI link as the timing panel names it: the core's English, and Czech around the addresses.
  void friLinkDescriptionInBothLanguages() {
    std::vector<fri::LinkDescription> links(4);
    links[0].port = 30200;
    links[1] = {"1.15", {}, "10.0.0.2", 30200, true};
    links[2] = {"2.7", "10.0.0.2:30201", "10.0.0.2:30201", 30200, false};
    links[3] = {"1.15", {}, {}, 30205, false};
    for (const auto& l : links) QCOMPARE(Texts::fri_link(l), QString::fromStdString(to_string(l)));
    Language::set(QStringLiteral("cs"));
    QCOMPARE(Texts::fri_link(links[0]), QStringLiteral("klient KUKA FRI (verze se teprve zjistí) na portu 30200"));
    QCOMPARE(Texts::fri_link(links[1]),
             QStringLiteral("klient KUKA FRI 1.15 na portu 30200, řídicí jednotka 10.0.0.2 (zatím bez relace)"));
    QCOMPARE(Texts::fri_link(links[2]), QStringLiteral("klient KUKA FRI 2.7 (zjištěno z 10.0.0.2:30201) na portu 30200, "
                                                       "řídicí jednotka 10.0.0.2:30201"));
    Language::set(QStringLiteral("en"));
  }

  // What the FRI link refused, as the banner says it: the core's English, Czech around the figures
  // and the addresses.
  void friRefusalsInBothLanguages() {
    std::vector<fri::LinkRefusals> cases(4);
    cases[0].datagrams = 12;
    cases[0].from = "127.0.0.1:30201";
    cases[0].version = "1.15";
    cases[0].undecodable = 12;
    cases[0].why[0] = "not a monitoring message";
    cases[0].other_version = 12;
    cases[0].other = "2.7";
    cases[0].suggest_other = true;
    cases[1] = cases[0];
    cases[1].datagrams = 1;
    cases[1].undecodable = cases[1].other_version = 1;
    cases[1].several_ports = true;
    cases[1].version.clear();
    cases[1].why[1] = "frame length does not match the datagram";
    cases[2].datagrams = 40;
    cases[2].from = "10.0.0.2:30200";
    cases[2].version = "2.7";
    cases[2].idle = 30;
    cases[2].no_connection = 4;
    cases[2].ambiguous = 6;
    cases[2].undecodable = 10;
    cases[2].other_version = 3;
    cases[2].other = "1.15";
    cases[2].foreign = 2;
    cases[2].foreign_from = "10.0.0.9:5000";
    cases[2].foreign_in_session = true;
    cases[2].expected = "10.0.0.2:30200";
    cases[3].foreign = 1;
    cases[3].foreign_from = "10.0.0.9:5000";
    cases[3].expected = "10.0.0.2";
    QStringList english;
    for (const auto& r : cases) {
      english << Texts::fri_refusals(r);
      QCOMPARE(english.last(), QString::fromStdString(to_string(r)));
    }
    QVERIFY(Texts::fri_refusals(fri::LinkRefusals{}).isEmpty());
    Language::set(QStringLiteral("cs"));
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const QString cs = Texts::fri_refusals(cases[k]);
      QVERIFY2(cs != english[static_cast<int>(k)], qPrintable(cs));
      qInfo("%s", qPrintable(cs));
    }
    QVERIFY2(Texts::fri_refusals(cases[0]).contains(QStringLiteral("127.0.0.1:30201")) &&
                 Texts::fri_refusals(cases[0]).contains(QStringLiteral("12")) &&
                 Texts::fri_refusals(cases[0]).contains(QStringLiteral("--fri 2.7")),
             qPrintable(Texts::fri_refusals(cases[0])));
    Language::set(QStringLiteral("en"));
  }

  // Every hint of the connection check: the core's English, and Czech.
  // A settings file the editor's Load… (and --settings) cannot use: where, as the core writes it
  // (file:line:column, the key path), and what is wrong in the operator's language, figures in its
  // format; a list of the wrong length and a word for a number too. The English is the core's.
  void settingsFileErrorsInBothLanguages() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto write = [&](const QString& name, const QByteArray& text) {
      QFile f(dir.filePath(name));
      if (!f.open(QIODevice::WriteOnly)) return QString();
      f.write(text);
      return f.fileName();
    };
    const QString range = write(QStringLiteral("range.yaml"), "controller:\n  mode: robust\n  lowpass_hz: 80.5\n");
    const QString kinds = write(QStringLiteral("kinds.yaml"),
                                "controller:\n  kp: [0.1, 0.2]\n  stiffness: [1000, x, 1000, 5000, 5000, 5000]\n");
    QVERIFY(!range.isEmpty() && !kinds.isEmpty());
    const auto bad_range = load_controller_yaml_file(range.toStdString());
    const auto bad_kinds = load_controller_yaml_file(kinds.toStdString());
    QCOMPARE(bad_range.errors.size(), std::size_t{1});
    QCOMPARE(bad_kinds.errors.size(), std::size_t{2});
    const ConfigError& e = bad_range.errors.front();
    const QString where = QStringLiteral("%1:%2:%3: controller.lowpass_hz: ").arg(range).arg(e.line).arg(e.column);
    QCOMPARE(QString::fromStdString(e.to_string()), where + QStringLiteral("must lie in [0, 50], got 80.5"));
    QCOMPARE(Texts::config_error(e), QString::fromStdString(e.to_string()));
    QCOMPARE(Texts::config_errors(bad_kinds.errors),
             QString::fromStdString(bad_kinds.error_text()).trimmed());
    QVERIFY(QString::fromStdString(bad_kinds.error_text()).contains(QStringLiteral("expected exactly 7 entries, got 2")));

    Console c;
    SettingsEditor* editor = c.window->settingsEditor();
    QString error;
    QVERIFY(!editor->loadFile(range, &error));
    QCOMPARE(error, QString::fromStdString(e.to_string()));
    c.window->setLanguage(QStringLiteral("cs"));
    QVERIFY(!editor->loadFile(range, &error));
    QCOMPARE(error, where + QStringLiteral("musí být v rozsahu 0 až 50, zadáno 80,5"));
    const QStringList czech = Texts::config_errors(bad_kinds.errors).split(QLatin1Char('\n'));
    c.window->setLanguage(QStringLiteral("en"));
    QCOMPARE(czech.size(), 2);
    QVERIFY2(czech[0].startsWith(kinds + QLatin1Char(':')), qPrintable(czech[0]));
    QVERIFY2(czech[0].endsWith(QStringLiteral(": controller.stiffness[1]: očekáváno číslo, zadáno „x“")),
             qPrintable(czech[0]));
    QVERIFY2(czech[1].endsWith(QStringLiteral(": controller.kp: počet položek má být přesně 7, zadáno 2")),
             qPrintable(czech[1]));
  }

  // A tool the loop is given is checked as a tool file (ControllerFacade::apply_tool): its errors, and
  // an I/O box file's, with the key path as the file names it and the rest in the operator's language.
  void toolAndIoBoxErrorsInBothLanguages() {
    Console c;
    ToolDescription tool = *builtin_tool("brush");
    QVERIFY(tool.parts.size() >= 2);
    tool.parts[1].mass_kg = -2.5;
    const auto checked = load_tool_yaml_text(tool_yaml(tool), tool.name + ".yaml");
    QVERIFY(!checked.ok());
    QString error;
    QVERIFY(!c.facade->apply_tool(tool, &error));
    QCOMPARE(error, QString::fromStdString(checked.error_text()).trimmed());
    QVERIFY2(error.endsWith(QStringLiteral("tool.parts[1].mass_kg: must be positive, got -2.5")), qPrintable(error));
    std::string box = "io_box:\n  signals:\n";
    for (int i = 1; i <= kIoSignals; ++i)
      box += "    - {number: " + std::to_string(i) + ", name: s" + std::to_string(i) + ", role: " +
             (i == 8 ? "brush" : "none") + "}\n";
    const auto io = load_io_box_yaml_text(box, "io-box.yaml");
    QVERIFY(!io.ok());
    const ConfigError& e = io.errors.front();
    QCOMPARE(Texts::config_error(e), QString::fromStdString(e.to_string()));
    Language::set(QStringLiteral("cs"));
    QVERIFY(!c.facade->apply_tool(tool, &error));
    const QString czech_io = Texts::config_error(e);
    Language::set(QStringLiteral("en"));
    QVERIFY2(error.endsWith(QStringLiteral("tool.parts[1].mass_kg: musí být kladné, zadáno -2,5")), qPrintable(error));
    QCOMPARE(czech_io, QStringLiteral("io-box.yaml:%1:%2: %3: neznámá role „brush“ (none, estop_external_a, "
                                      "estop_external_b, estop_partner, brush_output)")
                           .arg(e.line)
                           .arg(e.column)
                           .arg(QString::fromStdString(e.key_path)));
  }

  // The connection check's figures and details on a real evaluation (a quiet, healthy session): the
  // English is the report's, the Czech keeps the protocol's names and writes the figures with a
  // decimal comma; every worded detail is translated.
  void checkFiguresInBothLanguages() {
    CheckSettings settings;
    settings.tool = *builtin_tool("flange");
    settings.tool_label = "flange";
    ConnectionCheck check(RobotDescription::builtin(), settings);
    for (int k = 0; k <= 100; ++k) {
      RobotState s;
      s.time_s = k * 0.01;
      s.q_rad = s.q_commanded_rad = named_pose("P3").value();
      s.quality = ConnectionQuality::Excellent;
      s.session = SessionState::MonitoringReady;
      s.drives.fill(DriveState::Active);
      for (int i : {0, 1, 2, 9, 10, 11}) s.io[static_cast<std::size_t>(i)] = true;
      s.controller_stamp_s = 1.7e9 + s.time_s;
      check.observe(s, 100 + s.time_s);
    }
    CheckLinkFigures link;
    link.send_period_ms = 10;
    link.receive_multiplier = 1;
    link.received = link.answered = 101;
    link.latency_p50_us = 60;
    link.latency_p999_us = 400;
    const CheckReport report = check.evaluate(link);
    QVERIFY(report.find("quality") && report.find("period") && report.find("payload"));
    for (const CheckFinding& f : report.findings) {
      QCOMPARE(Texts::phrase(f.figure), QString::fromStdString(to_string(f.figure)));
      QCOMPARE(Texts::phrase(f.detail), QString::fromStdString(to_string(f.detail)));
    }
    const CheckFinding& quality = *report.find("quality");
    QCOMPARE(QString::fromStdString(to_string(quality.figure)),
             QStringLiteral("EXCELLENT 100.0 %, GOOD 0.0 %, FAIR 0.0 %, POOR 0.0 % of 101 states; last EXCELLENT"));
    Language::set(QStringLiteral("cs"));
    QStringList czech_details;
    for (const CheckFinding& f : report.findings) czech_details << Texts::phrase(f.detail);
    const QString czech_quality = Texts::phrase(quality.figure);
    const QString czech_period = Texts::phrase(report.find("period")->figure);
    const QString czech_payload = Texts::phrase(report.find("payload")->figure);
    Language::set(QStringLiteral("en"));
    QCOMPARE(czech_quality,
             QStringLiteral("EXCELLENT 100,0 %, GOOD 0,0 %, FAIR 0,0 %, POOR 0,0 % (počet stavů: 101); poslední EXCELLENT"));
    QCOMPARE(czech_period,
             QStringLiteral("sendPeriod 10 ms × receiveMultiplier 1 = 10 ms (perioda v nastavení regulátoru: 10 ms)"));
    QVERIFY2(czech_payload.startsWith(QStringLiteral("rozdíl ")) && czech_payload.contains(QStringLiteral(" kg): změřeno ")),
             qPrintable(czech_payload));
    for (std::size_t i = 0; i < report.findings.size(); ++i) {
      const CheckFinding& f = report.findings[i];
      if (f.detail.verbatim()) continue;  // a text of the link's, as it gave it
      QVERIFY2(czech_details[static_cast<int>(i)] != QString::fromStdString(to_string(f.detail)),
               qPrintable(czech_details[static_cast<int>(i)]));
    }
    QCOMPARE(czech_details[static_cast<int>(report.find("estop") - report.findings.data())],
             QStringLiteral("všechny čtyři obvody po celou dobu uvolněny"));
  }

  void checkHintsInBothLanguages() {
    const int last = static_cast<int>(CheckHint::ClockSync);  // the enumeration's last
    QStringList english;
    for (int h = 1; h <= last; ++h) {
      const auto hint = static_cast<CheckHint>(h);
      english << Texts::check_hint(hint, "brush");
      QCOMPARE(english.last(), QString::fromStdString(to_string(hint, "brush")));
    }
    Language::set(QStringLiteral("cs"));
    for (int h = 1; h <= last; ++h) {
      const QString czech = Texts::check_hint(static_cast<CheckHint>(h), "brush");
      QVERIFY2(!czech.isEmpty() && czech != english[h - 1], qPrintable(english[h - 1]));
    }
    QCOMPARE(Texts::check_hint(CheckHint::BrushOff, {}), QStringLiteral("Vypněte na smartPADu výstup kartáče."));
    QVERIFY(Texts::check_hint(CheckHint::Calibrate, "brush").contains(QStringLiteral("capek calibrate --tool brush")));
    Language::set(QStringLiteral("en"));
    QVERIFY(Texts::check_hint(CheckHint::None, {}).isEmpty());
  }

  // A parameter out of range: the core's English at the field; in Czech, Czech with the bounds in
  // its number format; back to English, as before.
  void validationErrorInBothLanguages() {
    Console c;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    QVERIFY(ex->setExperiment(QStringLiteral("joint-step")));
    auto* step = ex->findChild<QLineEdit*>(QStringLiteral("param_step_rad"));
    auto* error = ex->findChild<QLabel*>(QStringLiteral("paramError_step_rad"));
    QVERIFY(step && error);
    step->setText(QStringLiteral("3"));  // checked as it changes, as when typed
    QCOMPARE(error->text(), QStringLiteral("step_rad: must be within [-0.0171, 0.0171], got 3"));
    QString why;
    QVERIFY(!ex->requestExperiment(&why));
    QCOMPARE(why, error->text());
    c.window->setLanguage(QStringLiteral("cs"));
    QTRY_COMPARE(error->text(), QStringLiteral("step_rad: musí být v rozsahu -0,0171 až 0,0171, zadáno 3"));
    step->setText(QStringLiteral("x"));
    QCOMPARE(error->text(), QStringLiteral("step_rad: očekáváno konečné číslo, zadáno „x“"));
    c.window->setLanguage(QStringLiteral("en"));
    QTRY_COMPARE(error->text(), QStringLiteral("step_rad: expected a finite number, got 'x'"));
  }

  // The start question (the plan) in Czech, answered no: refused in Czech; then in English, as the
  // core words it, answered yes: the phases as the core names them, in Czech once switched.
  void experimentPlanRefusalAndPhasesInBothLanguages() {
    Console c;
    QTemporaryDir dir;
    ExperimentsPanel* ex = c.window->experimentsPanel();
    QVERIFY(short_joint_step(ex, dir.path()));
    QStringList plans;
    bool yes = false;
    Confirmation::set_answerer([&](const QString& q) {
      plans << q;
      return yes;
    });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::experimentFinished);
    c.window->setLanguage(QStringLiteral("cs"));
    QString error;
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    QVERIFY(finished.wait(30000));
    QCOMPARE(plans.size(), 1);
    QVERIFY2(plans.last().startsWith(QStringLiteral("Spustí se joint-step (práce 9.3): robot se nejprve přesune do "
                                                    "výchozí polohy a pak se pohybuje podle procedury.")),
             qPrintable(plans.last()));
    QCOMPARE(ex->summary(), QStringLiteral("Odmítnuto: nepotvrzeno"));

    c.window->setLanguage(QStringLiteral("en"));
    yes = true;
    auto* phase = ex->findChild<QLabel*>(QStringLiteral("experimentPhase"));
    QVERIFY2(ex->requestExperiment(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(!phase_of(phase, QStringLiteral("Phase: ")).isEmpty(), 20000);
    QCOMPARE(plans.size(), 2);
    QVERIFY2(plans.last().startsWith(QStringLiteral("Run joint-step (thesis 9.3), moving the robot to its start pose "
                                                    "first; the robot moves under the procedure's control.")),
             qPrintable(plans.last()));
    const QStringList en = {QStringLiteral("moving to the start pose"), QStringLiteral("running"),
                            QStringLiteral("to P1"), QStringLiteral("plots")};
    QVERIFY2(en.contains(phase_of(phase, QStringLiteral("Phase: "))), qPrintable(phase->text()));
    c.window->setLanguage(QStringLiteral("cs"));
    const QStringList cs = {QStringLiteral("přesun do výchozí polohy"), QStringLiteral("probíhá"),
                            QStringLiteral("přesun do P1"), QStringLiteral("kreslení grafů")};
    QTRY_VERIFY2(cs.contains(phase_of(phase, QStringLiteral("Fáze: "))), qPrintable(phase->text()));
    // Aborted in the middle, in Czech: why, in Czech.
    ex->findChild<QPushButton*>(QStringLiteral("abortExperiment"))->click();
    QVERIFY(finished.wait(60000));
    Confirmation::set_answerer({});
    QVERIFY2(ex->summary().startsWith(QStringLiteral("Přerušeno: přerušeno obsluhou")), qPrintable(ex->summary()));
    c.window->setLanguage(QStringLiteral("en"));
  }

  // The cleaning's phrases: a settings problem, a plan's reason naming the touch or the stroke with
  // the planner's (or the IK's) reason inside, the shoe's fit inside the run's reason. English as the
  // core words it for `capek clean`, Czech with Czech numbers and names, and in the Clean panel.
  void cleaningPhrasesInBothLanguages() {
    CleaningSettings fast;
    fast.stroke_speed_m_s = 1;
    const std::vector<Phrase> problems = fast.validate();
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(to_string(problems.front())),
             QStringLiteral("stroke_speed_m_s: must be within 0.005–0.2 m/s"));
    QCOMPARE(Texts::phrase(problems.front()), QString::fromStdString(to_string(problems.front())));

    const RobotDescription& robot = RobotDescription::builtin();
    const RollerGeometry roller = *ToolDescription::builtin().roller;
    Pose far = builtin_shoe().pose;
    far.translation().x() = 1.3;
    Phrase touch, stroke;
    QVERIFY(!plan_cleaning(robot, builtin_shoe().mesh, far, roller, CleaningSettings{}, 0.01, &touch));
    CleaningSettings no_touches;
    no_touches.locate_shoe = false;
    QVERIFY(!plan_cleaning(robot, builtin_shoe().mesh, far, roller, no_touches, 0.01, &stroke));
    QCOMPARE(QString::fromStdString(to_string(touch)),
             QStringLiteral("touch 'heel back': no configuration reaches it"));
    QCOMPARE(QString::fromStdString(to_string(stroke)),
             QStringLiteral("stroke 'across x=-105 mm, first half': no configuration reaches it"));
    QCOMPARE(Texts::phrase(touch), QString::fromStdString(to_string(touch)));
    QCOMPARE(Texts::phrase(stroke), QString::fromStdString(to_string(stroke)));

    const ShoeFix fix =
        locate_shoe(SurfaceSamples(builtin_shoe().mesh), builtin_shoe().pose, std::vector<ProbeTouch>(3), roller);
    QVERIFY(!fix.ok);
    QCOMPARE(QString::fromStdString(to_string(fix.why)),
             QStringLiteral("only 3 touches found the shoe (4 are needed)"));
    const ActivityNote not_found = ActivityNote::with(ActivityNote::Code::ShoeNotFound, fix.why);
    QCOMPARE(Texts::activity_note(not_found), QString::fromStdString(to_string(not_found)));

    // The Clean panel's preview, refused by the settings' check, in the operator's language.
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    CleaningSettings limit_below;
    limit_below.force_n = 25;
    limit_below.force_limit_n = 20;
    panel->setSettings(limit_below);
    QString english;
    QVERIFY(!panel->requestPreview(&english));
    QCOMPARE(english, QStringLiteral("force_limit_n: must be above force_n"));
    c.window->setLanguage(QStringLiteral("cs"));
    QString czech;
    QVERIFY(!panel->requestPreview(&czech));
    QString czech_fast;
    QVERIFY(!c.facade->plan_cleaning(builtin_shoe(), fast, &czech_fast));
    const QString czech_touch = Texts::phrase(touch);
    const QString czech_stroke = Texts::phrase(stroke);
    const QString czech_note = Texts::activity_note(not_found);
    c.window->setLanguage(QStringLiteral("en"));
    QCOMPARE(czech, QStringLiteral("force_limit_n: musí být větší než force_n"));
    QCOMPARE(czech_fast, QStringLiteral("stroke_speed_m_s: musí být v rozmezí 0,005–0,2 m/s"));
    QCOMPARE(czech_note, QStringLiteral("bota nebyla nalezena tam, kde ji uvádí její popis: počet dotyků, které botu "
                                        "našly: jen 3 (potřeba jsou 4)"));
    // The touch and the stroke by their Czech names (as Texts::stroke words them), the reason in Czech.
    QCOMPARE(czech_touch, QStringLiteral("dotyk „pata zezadu“: žádná konfigurace ramene na něj nedosáhne"));
    QCOMPARE(czech_stroke,
             QStringLiteral("tah „napříč x = -105 mm, první polovina“: žádná konfigurace ramene na něj nedosáhne"));
  }

  // The calibration's phrases: its settings check, the poses it cannot plan, the fit's refusal and a
  // baseline file's problem; English as `capek calibrate` prints them, Czech in the wizard.
  void calibrationPhrasesInBothLanguages() {
    CalibrationRunSettings nothing;
    nothing.brush_off = nothing.brush_on = false;
    const Phrase none = check_calibration_settings(nothing);
    QCOMPARE(QString::fromStdString(to_string(none)),
             QStringLiteral("neither the brush off nor on: nothing to record"));
    CalibrationPoseSettings few;
    few.count = 4;
    Phrase no_poses;
    QVERIFY(calibration_poses(RobotDescription::builtin(), few, named_pose("P3").value(), &no_poses).empty());
    QCOMPARE(QString::fromStdString(to_string(no_poses)), QStringLiteral("at least 6 poses are needed, got 4"));
    PayloadEstimate tool, baseline;
    tool.ok = baseline.ok = true;
    tool.mass_kg = 1.0;
    baseline.mass_kg = 1.5;
    const PayloadEstimate less = subtract_baseline(tool, baseline);
    QVERIFY(!less.ok);
    QCOMPARE(QString::fromStdString(to_string(less.error)),
             QStringLiteral("the tool's mass less the baseline's is -0.500000 kg"));
    const ActivityNote fit = ActivityNote::text(less.error);  // as run_calibration reports it
    QCOMPARE(Texts::activity_note(fit), QString::fromStdString(to_string(fit)));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("baseline.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "capek-calibration-baseline", "mass_kg": "heavy"})");
    f.close();
    CalibrationBaseline b;
    Phrase bad;
    QVERIFY(!load_baseline(path.toStdString(), b, &bad));
    QCOMPARE(QString::fromStdString(to_string(bad)), path + QStringLiteral(": mass_kg: expected a number"));

    Console c;
    c.window->setLanguage(QStringLiteral("cs"));
    CalibrationWizard* w = c.window->openCalibrationWizard();
    QString error;
    QVERIFY(!w->setBaselineFile(path, &error));
    const QString czech_none = Texts::phrase(none);
    const QString czech_poses = Texts::phrase(no_poses);
    const QString czech_fit = Texts::activity_note(fit);
    const QString problem = w->problemText();
    w->reject();
    c.window->setLanguage(QStringLiteral("en"));
    QCOMPARE(error, path + QStringLiteral(": mass_kg: očekáváno číslo"));
    QCOMPARE(problem, QStringLiteral("Referenční měření: ") + error);
    QCOMPARE(czech_none, QStringLiteral("kartáč ani vypnutý, ani zapnutý: není co zaznamenat"));
    QCOMPARE(czech_poses, QStringLiteral("je potřeba alespoň 6 poloh, zadáno: 4"));
    QCOMPARE(czech_fit, QStringLiteral("hmotnost nástroje po odečtení referenčního měření je -0,500000 kg"));
  }

  // A cleaning answered no: its refusal in the panel is the core's English, in Czech Czech.
  void cleaningRefusalInBothLanguages() {
    Console c;
    CleanPanel* panel = c.window->cleanPanel();
    QTemporaryDir dir;
    panel->setOutputRoot(dir.path());
    CleaningSettings quick;
    quick.stroke_spacing_m = 0.09;
    panel->setSettings(quick);
    wait_controller_time(*c.facade, 0.3);
    Confirmation::set_answerer([](const QString&) { return false; });
    QSignalSpy finished(c.facade.get(), &ControllerFacade::cleaningFinished);
    QString error;
    QVERIFY2(panel->requestRun(&error), qPrintable(error));
    QVERIFY(finished.wait(60000));
    Confirmation::set_answerer({});
    QCOMPARE(panel->summary().section(QLatin1Char('\n'), 0, 0), QStringLiteral("Refused: not confirmed"));
    c.window->setLanguage(QStringLiteral("cs"));
    QTRY_COMPARE(panel->summary().section(QLatin1Char('\n'), 0, 0), QStringLiteral("Odmítnuto: nepotvrzeno"));
    c.window->setLanguage(QStringLiteral("en"));
  }

  // The calibration's first move answered no, in Czech: why it did not complete, in Czech.
  void calibrationReasonInCzech() {
    ControllerFacade::Options unpaced;
    unpaced.realtime = false;
    Console c(unpaced);
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() > 10, 10000);
    c.window->setLanguage(QStringLiteral("cs"));
    Confirmation::set_answerer([](const QString&) { return false; });
    CalibrationWizard* w = c.window->openCalibrationWizard();
    w->setPoses(6);
    w->setBrush(CalibrationWizard::Brush::Off);
    QTRY_VERIFY2(w->problemText().isEmpty(), qPrintable(w->problemText()));
    w->next();
    QTRY_VERIFY_WITH_TIMEOUT(w->finished(), 60000);
    Confirmation::set_answerer({});
    QCOMPARE(QString::fromStdString(w->result().error), QStringLiteral("the move to pose 1: not confirmed"));
    QVERIFY2(w->phaseText().startsWith(QStringLiteral("Nedokončeno: přesun do polohy 1: nepotvrzeno.")),
             qPrintable(w->phaseText()));
    w->reject();
    c.window->setLanguage(QStringLiteral("en"));
  }
};

QTEST_MAIN(CoreTextsTest)
#include "test_core_texts.moc"
