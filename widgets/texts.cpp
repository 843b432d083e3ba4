#include "texts.hpp"

#include <QRegularExpression>
#include <cmath>

namespace capek::console {

QString Texts::reason(StopReason r) {
  switch (r) {
    case StopReason::None: return tr("no stop");
    case StopReason::SoftwareStop: return tr("software stop (console)");
    case StopReason::EStopSmartPad: return tr("smartPAD emergency stop");
    case StopReason::EStopExternal: return tr("external emergency stop");
    case StopReason::EStopPartner: return tr("partner robot's emergency stop");
    case StopReason::RobotSafetyStop: return tr("robot safety stop");
    case StopReason::DrivesOff: return tr("drives off");
    case StopReason::LinkSilent: return tr("link silent");
    case StopReason::NonFiniteState: return tr("non-finite measurement");
    case StopReason::NonFiniteCommand: return tr("non-finite command");
    case StopReason::CommandStepTooLarge: return tr("command step too large");
    case StopReason::JointLimitMargin: return tr("joint limit margin");
    case StopReason::WrenchLimit: return tr("force/torque limit");
    case StopReason::ConnectionQuality: return tr("connection quality too low");
    case StopReason::LinkLost: return tr("link lost");
  }
  return tr("unknown (%1)").arg(static_cast<int>(r));
}

QString Texts::safety(SafetyState s) {
  switch (s) {
    case SafetyState::Normal: return tr("normal");
    case SafetyState::StopLevel0: return tr("safety stop 0");
    case SafetyState::StopLevel1: return tr("safety stop 1");
    case SafetyState::StopLevel2: return tr("safety stop 2");
  }
  return QStringLiteral("?");
}

QString Texts::mode(OperationMode m) {
  switch (m) {
    case OperationMode::Test1: return tr("T1 (reduced speed)");
    case OperationMode::Test2: return tr("T2");
    case OperationMode::Automatic: return tr("automatic");
  }
  return QStringLiteral("?");
}

QString Texts::drive(DriveState d) {
  switch (d) {
    case DriveState::Off: return tr("off");
    case DriveState::Transitioning: return tr("switching");
    case DriveState::Active: return tr("on");
  }
  return QStringLiteral("?");
}

QString Texts::session(SessionState s) {
  switch (s) {
    case SessionState::Idle: return tr("idle");
    case SessionState::MonitoringWait: return tr("monitoring (wait)");
    case SessionState::MonitoringReady: return tr("monitoring (ready)");
    case SessionState::CommandingWait: return tr("commanding (wait)");
    case SessionState::CommandingActive: return tr("commanding (active)");
  }
  return QStringLiteral("?");
}

QString Texts::quality(ConnectionQuality q) {
  switch (q) {
    case ConnectionQuality::Poor: return tr("poor");
    case ConnectionQuality::Fair: return tr("fair");
    case ConnectionQuality::Good: return tr("good");
    case ConnectionQuality::Excellent: return tr("excellent");
  }
  return QStringLiteral("?");
}

}  // namespace capek::console

namespace capek::console {

QString Texts::region(ShoeRegion r) {
  switch (r) {
    case ShoeRegion::Sole: return tr("sole");
    case ShoeRegion::Toe: return tr("toe");
    case ShoeRegion::Vamp: return tr("vamp");
    case ShoeRegion::Quarters: return tr("quarters");
    case ShoeRegion::Heel: return tr("heel");
  }
  return QStringLiteral("?");
}

QString Texts::minutes_seconds(double seconds) {
  const long s = std::max(0L, std::lround(seconds));
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString Texts::about_duration(double seconds) {
  const long s = std::max(0L, std::lround(seconds));
  if (s < 60) return tr("about %1 s").arg(s);
  if (s % 60 == 0) return tr("about %1 min").arg(s / 60);
  return tr("about %1 min %2 s").arg(s / 60).arg(s % 60);
}

QString Texts::cleaning_question(const Question& q, double force_n, const QString& stroke_name) {
  const QString keep_clear = tr("The arm's first target is shown in blue in the 3D view. Keep clear of the arm.");
  if (q.kind == Question::Kind::ResumeCleaning && q.touch >= 0)
    return tr("Resume finding the shoe from touch %1 of %2? The brush stays still until the strokes.")
               .arg(q.touch + 1)
               .arg(q.touches) +
           QStringLiteral("\n\n") + keep_clear;
  if (q.kind == Question::Kind::ResumeCleaning)
    return tr("Resume from stroke %1 of %2 (%3)? The brush runs again, pressing %4 N.")
               .arg(q.pose + 1)
               .arg(q.poses)
               .arg(stroke_name)
               .arg(force_n, 0, 'f', 0) +
           QStringLiteral("\n\n") + keep_clear;
  if (q.touches > 0)
    return tr("Find the shoe by touching it at %1 points, then brush it where it is: %2 strokes, %3, pressing %4 N, "
              "the brush running.")
               .arg(q.touches)
               .arg(q.poses)
               .arg(about_duration(q.duration_s))
               .arg(force_n, 0, 'f', 0) +
           QStringLiteral("\n\n") + keep_clear;
  return tr("Brush the shoe: %1 strokes, %2, pressing %3 N, the brush running.")
             .arg(q.poses)
             .arg(about_duration(q.duration_s))
             .arg(force_n, 0, 'f', 0) +
         QStringLiteral("\n\n") + keep_clear;
}

}  // namespace capek::console

namespace capek::console {

QString Texts::stroke(const std::string& core_name) {
  // The core's names are built in core/clean/cleaning_plan.cpp (the specs and kProbes).
  const QString name = QString::fromStdString(core_name);
  static const QRegularExpression re(
      QStringLiteral("^(across x|toe front y|heel back y)=([+-]?\\d+) mm(, first half|, second half)?$"));
  if (const auto m = re.match(name); m.hasMatch()) {
    const QString where = m.captured(1), mm = m.captured(2), half = m.captured(3);
    QString t = where == QLatin1String("across x")    ? tr("across x = %1 mm").arg(mm)
                : where == QLatin1String("toe front y") ? tr("toe front y = %1 mm").arg(mm)
                                                        : tr("heel back y = %1 mm").arg(mm);
    if (half == QLatin1String(", first half")) t = tr("%1, first half").arg(t);
    if (half == QLatin1String(", second half")) t = tr("%1, second half").arg(t);
    return t;
  }
  if (name == QLatin1String("touch heel back")) return tr("touch: heel back");
  if (name == QLatin1String("touch side +y, behind")) return tr("touch: side +y, behind");
  if (name == QLatin1String("touch side +y, in front")) return tr("touch: side +y, in front");
  if (name == QLatin1String("touch top")) return tr("touch: top");
  if (name == QLatin1String("touch toe front")) return tr("touch: toe front");
  if (name == QLatin1String("touch side -y")) return tr("touch: side -y");
  return name;
}

QString Texts::connection(const QString& english) {
  const QByteArray source = english.toUtf8();
  const QString exact = QCoreApplication::translate("main", source.constData());
  if (exact != english) return exact;
  static const QRegularExpression robot(QStringLiteral("^robot (\\S+) over FRI(?: (\\S+))?$"));
  if (const auto m = robot.match(english); m.hasMatch())
    return m.captured(2).isEmpty() ? QCoreApplication::translate("main", "robot %1 over FRI").arg(m.captured(1))
                                   : QCoreApplication::translate("main", "robot %1 over FRI %2")
                                         .arg(m.captured(1), m.captured(2));
  return english;
}

}  // namespace capek::console
