// capek-console: the operator console on the embedded simulated cell or, with --robot, on a
// robot (or capek-sim) over FRI. Wires the facade (worker thread: cell + SimLink + ControlLoop) to the main
// window; --screenshot and --bench make it scriptable.
#include <sys/resource.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QIcon>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "capek_version.hpp"
#include "config/named_poses.hpp"
#include "controller_facade.hpp"
#include "fri/fri_session.hpp"
#include "fri/realtime.hpp"
#include "language.hpp"
#include "main_window.hpp"
#include "plot_panel.hpp"
#include "sample_history.hpp"
#include "settings_editor.hpp"
#include "texts.hpp"
#include "util/json.hpp"

namespace {

// What fail() needs to show a dialog: the arguments for a QApplication of its own, the
// application checking them (which must go first), the language asked for.
int g_argc = 0;
char** g_argv = nullptr;
std::unique_ptr<QCoreApplication>* g_pre = nullptr;
QString g_language;

void set_names() {
  QCoreApplication::setOrganizationName(QStringLiteral("Capek"));
  QCoreApplication::setApplicationName(QStringLiteral("capek-console"));
  QCoreApplication::setApplicationVersion(QStringLiteral(CAPEK_VERSION));
}

// The project's icon (desktop/capek-console.svg) on every window, as the menu shows it: the PNGs
// rendered from it at build time and embedded (desktop/CMakeLists.txt), no SVG plugin needed.
void set_window_icon() {
  QIcon icon;
  for (const int size : {16, 22, 24, 32, 48, 64, 128, 256})
    icon.addFile(QStringLiteral(":/icons/%1/capek-console.png").arg(size), QSize(size, size));
  QApplication::setWindowIcon(icon);
}

// Whether a QApplication would open a window: not in a terminal without X, over ssh without a
// forwarded display, or offscreen (the tests): there stderr and the exit code are all.
bool display_available() {
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  if (platform == "offscreen" || platform == "minimal") return false;
  return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

// A bad start option: one line on stderr (English, for scripts) and exit 2; with a display also a
// dialog with the same text in the console's language (the one asked for, else the last used),
// since an operator who started the console from a launcher never sees stderr. `translated` words
// it once the console's language is set (for the dialog only).
[[noreturn]] void fail_with(const QString& option, const QString& english, const std::function<QString()>& translated) {
  std::fprintf(stderr, "capek-console: %s: %s\n", qPrintable(option), qPrintable(english));
  if (display_available()) {
    const QString language =
        g_language.isEmpty() ? QSettings().value(QStringLiteral("ui/language")).toString() : g_language;
    std::unique_ptr<QApplication> own;
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
      if (g_pre) g_pre->reset();
      own = std::make_unique<QApplication>(g_argc, g_argv);
      set_names();
      set_window_icon();
    }
    if (language != capek::console::Language::current()) capek::console::Language::set(language);
    QMessageBox box(QMessageBox::Critical, QCoreApplication::translate("main", "Capek Console cannot start"),
                    QStringLiteral("capek-console: %1: %2").arg(option, translated()));
    box.setInformativeText(QCoreApplication::translate("main", "The start options are listed by capek-console --help."));
    box.exec();
  }
  std::exit(2);
}

// fail_with() for a message that is a QT_TRANSLATE_NOOP("main", …) source with %1… for `args`
// (args given as they are: the core's reasons, already worded).
[[noreturn]] void fail(const QString& option, const char* message, const QStringList& args = {}) {
  QString english = QString::fromUtf8(message);
  for (const QString& a : args) english = english.arg(a);
  fail_with(option, english, [&] {
    QString translated = QCoreApplication::translate("main", message);
    for (const QString& a : args) translated = translated.arg(a);
    return translated;
  });
}

// A settings file that cannot be used: its file:line:column and key path as they are, what is wrong
// in the console's language (Texts::config_error), in English on stderr.
[[noreturn]] void fail(const QString& option, const capek::ConfigError& e) {
  fail_with(option, QString::fromStdString(e.to_string()), [&] { return capek::console::Texts::config_error(e); });
}

// The core's reason (a Phrase): English on stderr, the console's language in the dialog.
[[noreturn]] void fail(const QString& option, const capek::Phrase& why) {
  fail_with(option, QString::fromStdString(capek::to_string(why)), [&] { return capek::console::Texts::phrase(why); });
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double number(const QCommandLineParser& p, const QString& name, double lo, double hi) {
  bool ok = false;
  const double v = p.value(name).toDouble(&ok);
  if (!ok || !(v >= lo && v <= hi))
    fail(QStringLiteral("--") + name, QT_TRANSLATE_NOOP("main", "expected a number in [%1, %2], got '%3'"),
         {QString::number(lo), QString::number(hi), p.value(name)});
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  // The arguments are checked before any window system is touched, so --help, --version and
  // every argument error work without a display.
  auto pre = std::make_unique<QCoreApplication>(argc, argv);
  set_names();
  g_argc = argc;
  g_argv = argv;
  g_pre = &pre;

  QCommandLineParser p;
  p.setApplicationDescription(QStringLiteral(
      "The Capek operator console: live force plots, stiffness and gain editor, safety and I/O box, brush motor, "
      "experiments, 3D view and recording. Runs on the embedded simulated cell unless --robot is given."));
  p.addHelpOption();
  p.addVersionOption();
  p.addOptions({
      {QStringLiteral("sim"), QStringLiteral("Use the embedded simulated cell, paced to the wall clock (default).")},
      {QStringLiteral("robot"), QStringLiteral("Connect to a robot over FRI at HOST[:PORT] (port 30200 by default)."),
       QStringLiteral("HOST[:PORT]")},
      {QStringLiteral("fri"),
       QStringLiteral("With --robot: the FRI version, auto (default: detected from the robot's first datagrams), "
                      "1.15 (1.14 and 1.16 alike) or 2.7."),
       QStringLiteral("VERSION")},
      {QStringLiteral("no-pin"),
       QStringLiteral("With --robot: leave the loop's thread and the FRI keeper on every CPU (default: the last "
                      "CPU, as capek bench fri --pin same measures).")},
      {QStringLiteral("pose"), QStringLiteral("The simulated arm's start pose, P1…P5 (default P3)."),
       QStringLiteral("NAME"), QStringLiteral("P3")},
      {QStringLiteral("settings"), QStringLiteral("Controller settings YAML (as capek --settings) applied at start."),
       QStringLiteral("FILE")},
      {QStringLiteral("language"), QStringLiteral("en or cs (default: the last one used)."), QStringLiteral("CODE")},
      {QStringLiteral("redraw-hz"), QStringLiteral("Plot redraw rate, 25…40 Hz (default 25)."), QStringLiteral("HZ"),
       QStringLiteral("25")},
      {QStringLiteral("opengl-plots"),
       QStringLiteral("Draw the plot series with OpenGL (default: the preference, off).")},
      {QStringLiteral("software-plots"),
       QStringLiteral("Draw the plot series without OpenGL, whatever the preference.")},
      {QStringLiteral("screenshot"), QStringLiteral("Save a picture of the main window to FILE and quit."),
       QStringLiteral("FILE")},
      {QStringLiteral("after"), QStringLiteral("Seconds to run before --screenshot (default 3)."),
       QStringLiteral("SECONDS"), QStringLiteral("3")},
      {QStringLiteral("bench"),
       QStringLiteral("Run for SECONDS, then print CPU use, redraw rate and loop jitter, and quit."),
       QStringLiteral("SECONDS")},
      {QStringLiteral("json"), QStringLiteral("With --bench: print one JSON object.")},
      {QStringLiteral("open"),
       QStringLiteral("Replay a recording: a samples.csv with its meta.json, or a folder holding one (a recording, "
                      "an experiment's output, a capek sim or capek clean run)."),
       QStringLiteral("DIR|FILE")},
  });
  p.process(*pre);
  if (!p.positionalArguments().isEmpty())
    fail(p.positionalArguments().first(), QT_TRANSLATE_NOOP("main", "unexpected argument (see --help)"));

  std::optional<capek::fri::FriLinkSettings> robot;
  QString connection = QCoreApplication::translate("main", "embedded simulated cell");
  if (p.isSet(QStringLiteral("fri")) && !p.isSet(QStringLiteral("robot")))
    fail(QStringLiteral("--fri"), QT_TRANSLATE_NOOP("main", "only with --robot"));
  if (p.isSet(QStringLiteral("no-pin")) && !p.isSet(QStringLiteral("robot")))
    fail(QStringLiteral("--no-pin"), QT_TRANSLATE_NOOP("main", "only with --robot"));
  if (p.isSet(QStringLiteral("robot"))) {
    const QString target = p.value(QStringLiteral("robot"));
    static const QRegularExpression re(QStringLiteral("^([A-Za-z0-9.\\-]+)(:(\\d{1,5}))?$"));
    const auto m = re.match(target);
    if (!m.hasMatch() || (m.captured(3).size() && (m.captured(3).toInt() < 1 || m.captured(3).toInt() > 65535)))
      fail(QStringLiteral("--robot"), QT_TRANSLATE_NOOP("main", "expected HOST[:PORT] with a port in 1…65535, got '%1'"),
           {target});
    std::optional<capek::fri::Version> version;  // auto
    capek::Phrase why;
    if (p.isSet(QStringLiteral("fri")) &&
        !capek::fri::parse_client_version(p.value(QStringLiteral("fri")).toStdString(), version, &why))
      fail(QStringLiteral("--fri"), why);
    capek::fri::FriLinkSettings fs;
    if (!capek::fri::robot_link_settings(target.toStdString(), version, fs, &why)) fail(QStringLiteral("--robot"), why);
    // The worker (which does the exchange) and the keeper on the last CPU unless --no-pin.
    fs.cpu = p.isSet(QStringLiteral("no-pin")) ? -1 : capek::fri::last_cpu();
    robot = fs;
    connection = version ? QCoreApplication::translate("main", "robot %1 over FRI %2")
                               .arg(target, QString::fromLatin1(capek::fri::to_string(*version)))
                         : QCoreApplication::translate("main", "robot %1 over FRI").arg(target);
  }
  const int redraw_hz = static_cast<int>(number(p, QStringLiteral("redraw-hz"), 25, 40));
  const double after_s = number(p, QStringLiteral("after"), 0, 3600);
  const bool bench = p.isSet(QStringLiteral("bench"));
  const double bench_s = bench ? number(p, QStringLiteral("bench"), 1, 3600) : 0;
  if (p.isSet(QStringLiteral("language"))) {
    const QString code = p.value(QStringLiteral("language"));
    if (code != QLatin1String("en") && code != QLatin1String("cs"))
      fail(QStringLiteral("--language"), QT_TRANSLATE_NOOP("main", "expected en or cs, got '%1'"), {code});
    QSettings().setValue(QStringLiteral("ui/language"), code);
    g_language = code;
  }
  // The start pose before any window: a name the facade would refuse after the display opened.
  if (const QString pose = p.value(QStringLiteral("pose")); !capek::named_pose(pose.toStdString())) {
    QStringList names;
    for (const auto& [name, q] : capek::named_poses()) names << QString::fromStdString(name);
    fail(QStringLiteral("--pose"), QT_TRANSLATE_NOOP("main", "expected one of %1, got '%2'"),
         {names.join(QStringLiteral(", ")), pose});
  }
  if (p.isSet(QStringLiteral("settings"))) {
    const auto loaded = capek::load_controller_yaml_file(p.value(QStringLiteral("settings")).toStdString());
    if (!loaded.ok()) fail(QStringLiteral("--settings"), loaded.errors.front());
  }
  pre.reset();
  QApplication app(argc, argv);
  set_names();
  set_window_icon();

  capek::console::ControllerFacade::Options fo;
  fo.pose = p.value(QStringLiteral("pose"));
  fo.robot = robot;
  capek::console::ControllerFacade facade(fo);
  QString error;
  if (!facade.start(&error)) fail(robot ? QStringLiteral("--robot") : QStringLiteral("--pose"), "%1", {error});

  capek::console::MainWindowOptions wo;
  wo.redraw_hz = redraw_hz;
  wo.opengl_series = QSettings().value(QStringLiteral("plots/opengl"), false).toBool();
  if (p.isSet(QStringLiteral("opengl-plots"))) wo.opengl_series = true;
  if (p.isSet(QStringLiteral("software-plots"))) wo.opengl_series = false;
  wo.connection = connection;
  capek::console::MainWindow window(&facade, wo);
  if (p.isSet(QStringLiteral("settings"))) {
    const QString file = p.value(QStringLiteral("settings"));
    // Read again (checked before the window): a file changed since is told in English on stderr too.
    auto loaded = capek::load_controller_yaml_file(file.toStdString());
    if (!loaded.ok()) fail(QStringLiteral("--settings"), loaded.errors.front());
    if (!window.settingsEditor()->loadFile(file, &error)) fail(QStringLiteral("--settings"), "%1", {error});
    capek::ControllerSettings s = *loaded.value;
    s.period_s = facade.period_s();
    if (!facade.apply_settings(s, &error)) fail(QStringLiteral("--settings"), "%1", {error});
  }
  if (!bench) window.show();
  if (p.isSet(QStringLiteral("open"))) window.openRecording(p.value(QStringLiteral("open")));

  if (p.isSet(QStringLiteral("screenshot"))) {
    const QString file = p.value(QStringLiteral("screenshot"));
    QTimer::singleShot(static_cast<int>(after_s * 1000), &window, [&window, &facade, file] {
      const bool ok = window.grab().save(file);
      if (!ok) std::fprintf(stderr, "capek-console: --screenshot: cannot write %s\n", qPrintable(file));
      facade.shutdown();
      QCoreApplication::exit(ok ? 0 : 1);
    });
  }

  // --bench: the same run measures the loop alone (window hidden, nothing drawn) and then with
  // the window shown, so the jitter and CPU figures have their baseline beside them.
  struct Phase {
    double cpu_percent = 0, redraw_hz = 0, jitter_p99_us = 0;
    std::size_t cycles = 0;
  };
  Phase phases[2];
  double cpu0 = 0;
  std::uint64_t redraws0 = 0;
  QElapsedTimer wall;
  auto begin_phase = [&] {
    cpu0 = cpu_seconds();
    redraws0 = window.plotPanel()->redraws();
    facade.collect_jitter(true);
    wall.start();
  };
  auto end_phase = [&](Phase& ph) {
    const double seconds = wall.nsecsElapsed() * 1e-9;
    ph.cpu_percent = 100 * (cpu_seconds() - cpu0) / seconds;
    ph.redraw_hz = static_cast<double>(window.plotPanel()->redraws() - redraws0) / seconds;
    std::vector<double> j = facade.collected_jitter_us();
    ph.cycles = j.size();
    if (!j.empty()) {
      const std::size_t k = std::min(j.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(j.size())));
      std::nth_element(j.begin(), j.begin() + static_cast<std::ptrdiff_t>(k), j.end());
      ph.jitter_p99_us = j[k];
    }
  };
  if (bench) {
    // The benchmark's load (issue 6): 13 channels — the wrench and τ_ext — in a 30 s window.
    window.plotPanel()->setChartVisible(2, false);
    window.plotPanel()->setChartVisible(3, false);
    window.plotPanel()->setWindowSeconds(30);
    window.hide();
    const int ms = static_cast<int>(bench_s * 1000);
    // 1 s warm-up each, so start-up (MuJoCo, the first layout) is in neither figure.
    QTimer::singleShot(1000, &window, begin_phase);
    QTimer::singleShot(1000 + ms, &window, [&] {
      end_phase(phases[0]);
      window.show();
    });
    QTimer::singleShot(2000 + ms, &window, begin_phase);
    QTimer::singleShot(2000 + 2 * ms, &window, [&] {
      end_phase(phases[1]);
      int points = 0;  // what the plots hold at the end, all visible channels
      for (int c = 0; c < capek::console::kChannelCount; ++c) points += window.plotPanel()->pointsShown(c);
      const Phase& b = phases[0];
      const Phase& g = phases[1];
      const double ratio = b.jitter_p99_us > 0 ? g.jitter_p99_us / b.jitter_p99_us : 0;
      if (p.isSet(QStringLiteral("json")))
        std::printf("%s\n", capek::json_text({{"cpu_percent", capek::round_to(g.cpu_percent, 1)},
                                              {"redraw_hz", capek::round_to(g.redraw_hz, 1)},
                                              {"loop_jitter_us_p99", capek::round_to(g.jitter_p99_us, 0)},
                                              {"cycles", g.cycles},
                                              {"channels", window.plotPanel()->visibleChannels()},
                                              {"points", points},
                                              {"baseline_cpu_percent", capek::round_to(b.cpu_percent, 1)},
                                              {"baseline_loop_jitter_us_p99", capek::round_to(b.jitter_p99_us, 0)},
                                              {"jitter_ratio_to_baseline", capek::round_to(ratio, 2)}})
                                .c_str());
      else
        std::printf(
            "with the window: cpu %.1f %% of one core, redraw %.1f Hz, loop jitter p99 %.0f µs (%zu cycles)\n"
            "loop alone:      cpu %.1f %% of one core, loop jitter p99 %.0f µs (%zu cycles); jitter ratio %.2f\n",
            g.cpu_percent, g.redraw_hz, g.jitter_p99_us, g.cycles, b.cpu_percent, b.jitter_p99_us, b.cycles, ratio);
      std::fflush(stdout);
      facade.shutdown();
      QCoreApplication::exit(0);
    });
  }
  const int rc = QApplication::exec();
  facade.shutdown();
  return rc;
}
