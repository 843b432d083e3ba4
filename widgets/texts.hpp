#pragma once
#include <QCoreApplication>
#include <QString>

#include "link/robot_state.hpp"
#include "session/session.hpp"
#include "shoe/shoe_shape.hpp"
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
  static QString region(ShoeRegion r);
  // "about 2 min 40 s", "about 45 s".
  static QString about_duration(double seconds);
  // A cleaning's question (Question::Kind::StartCleaning or ResumeCleaning) as the operator reads it:
  // the strokes, the time, the force, the brush; or from which stroke it resumes (`stroke_name`).
  static QString cleaning_question(const Question& q, double force_n, const QString& stroke_name);
};

}  // namespace capek::console
