#pragma once
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>
#include <memory>

#include "confirmation.hpp"
#include "controller_facade.hpp"
#include "experiment_form.hpp"
#include "experiments_panel.hpp"
#include "language.hpp"
#include "main_window.hpp"

// One console as the program builds it: the facade on the embedded simulated cell (real time
// unless the options say otherwise)
// and the main window, with QSettings in QStandardPaths' test location.
struct Console {
  explicit Console(capek::console::ControllerFacade::Options options = {}) {
    facade = std::make_unique<capek::console::ControllerFacade>(options);
    QString error;
    started = facade->start(&error);
    capek::console::MainWindowOptions o;
    o.connection = QStringLiteral("embedded simulated cell");
    window = std::make_unique<capek::console::MainWindow>(facade.get(), o);
    window->show();
  }
  ~Console() {
    window->close();
    window.reset();
    facade->shutdown();
  }
  std::unique_ptr<capek::console::ControllerFacade> facade;
  std::unique_ptr<capek::console::MainWindow> window;
  bool started = false;
};

// Each test program its own QSettings file: ctest runs them in parallel, and one's clear() must not
// reach another's settings between a write and the read back (settingsSurviveARestart failed so).
inline void use_test_settings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("CapekTest"));
  QCoreApplication::setApplicationName(QStringLiteral("capek-console-test-") +
                                       QFileInfo(QCoreApplication::applicationFilePath()).baseName());
}

// Each test from the same start: no settings kept, English, the real confirmation dialog again
// (a test installs its own answerer).
inline void fresh_test_state() {
  QSettings().clear();
  capek::console::Language::set(QStringLiteral("en"));
  capek::console::Confirmation::set_answerer({});
}

// Waits until the controller's clock has advanced by `seconds` (the loop runs in real time).
inline void wait_controller_time(const capek::console::ControllerFacade& f, double seconds) {
  const double until = f.status().time_s + seconds;
  QTRY_VERIFY_WITH_TIMEOUT(f.status().time_s >= until, 20000);
}

// The experiments panel set for a short joint-step run (one pose, P1) writing into `dir`; false
// when the panel does not know the procedure or its parameter.
inline bool short_joint_step(capek::console::ExperimentsPanel* ex, const QString& dir) {
  ex->setOutputRoot(dir);
  return ex->setExperiment(QStringLiteral("joint-step")) &&
         ex->form()->setValue(QStringLiteral("poses"), QStringLiteral("P1"));
}
