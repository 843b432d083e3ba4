#pragma once
#include <QCoreApplication>
#include <QString>

#include "link/robot_state.hpp"
#include "safety/supervisor.hpp"

namespace capek::console {

// Operator-facing names of the core's enumerations, translated (the core's own to_string()
// and describe() stay English for logs and files).
class Texts {
  Q_DECLARE_TR_FUNCTIONS(Texts)
 public:
  static QString reason(StopReason r);
  static QString safety(SafetyState s);
  static QString mode(OperationMode m);
  static QString drive(DriveState d);
  static QString session(SessionState s);
  static QString quality(ConnectionQuality q);
};

}  // namespace capek::console
