#pragma once
#include <QCoreApplication>
#include <QString>

#include "replay_data.hpp"

namespace capek::console {

class ReplayInfo {
  Q_DECLARE_TR_FUNCTIONS(ReplayInfo)
 public:
  // What a recording is, for its replay's information panel: the file (rows, duration, columns),
  // and what meta.json says — program, start, period, robot, tool, controller mode and settings,
  // the experiment's parameters, the fault codes. HTML.
  static QString html(const LoadedRecording& r);
  // The fault code's text from meta.json ("3: joint limit"), or the bare code when it lists none.
  static QString fault(const LoadedRecording& r, unsigned code);
};

}  // namespace capek::console
