// The supervisor's causes (core/safety/stop_cause.hpp) in the operator's words and numbers: the
// core gives figures, the console words them in the current language (the core's own English
// detail stays for logs and the CLI).
#include <cmath>

#include "language.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QString joint(int index) {
  return index >= 0 ? QStringLiteral("A%1").arg(index + 1) : QStringLiteral("?");
}

QString degrees(double rad, int decimals) {
  return Texts::number(rad * 180.0 / M_PI, decimals) + QStringLiteral(" °");
}

// A non-finite value names its field as the sample columns do (q_rad A7): the figures a log has.
QString field_value(const StopCause& c) {
  static const char* const kWrench[6] = {"f_x", "f_y", "f_z", "m_x", "m_y", "m_z"};
  QString where = QString::fromLatin1(to_string(c.field));
  if (c.field == CauseField::ControllerWrench && c.index >= 0 && c.index < 6)
    where += QLatin1Char(' ') + QLatin1String(kWrench[c.index]);
  else if (c.index >= 0)
    where += QLatin1Char(' ') + joint(c.index);
  return where + QStringLiteral(" = ") + QString::number(c.value);  // nan / inf
}

}  // namespace

QString Texts::number(double value, int decimals) {
  return Language::locale().toString(value, 'f', decimals);
}

QString Texts::cause(const StopCause& c) {
  switch (c.reason) {
    case StopReason::None: return tr("no stop");
    case StopReason::SoftwareStop: return tr("software stop pressed on the console");
    case StopReason::EStopSmartPad: return tr("smartPAD e-stop pressed");
    case StopReason::EStopExternal:
      if (c.channel_a && c.channel_b) return tr("external e-stop channels A and B open");
      return c.channel_a ? tr("external channel A open") : tr("external channel B open");
    case StopReason::EStopPartner: return tr("partner robot's e-stop pressed, or the jumper plug removed");
    case StopReason::RobotSafetyStop: return tr("robot controller in %1").arg(safety(c.safety));
    // The supervisor names the first joint whose drive is not on (an e-stop switches all off).
    case StopReason::DrivesOff: return tr("drives not all on (%1 %2)").arg(joint(c.index), drive(c.drive));
    case StopReason::LinkSilent: return tr("link silent");
    case StopReason::LinkLost: return tr("link to the robot lost: no state since the session ended");
    case StopReason::NonFiniteState: return tr("invalid measurement %1").arg(field_value(c));
    case StopReason::NonFiniteCommand: return tr("the controller computed an invalid command %1").arg(field_value(c));
    case StopReason::CommandStepTooLarge:
      if (c.field == CauseField::PeriodS) return tr("control period %1 s is not valid").arg(Language::locale().toString(c.value, 'g', 4));
      return tr("command step of %1 is %2, more than its velocity limit allows (%3)")
          .arg(joint(c.index), degrees(c.value, 3), degrees(c.limit, 3));
    case StopReason::JointLimitMargin:
      if (c.command)
        return tr("%1 commanded to %2, outside its range %3 to %4")
            .arg(joint(c.index), degrees(c.value, 1), degrees(c.limit, 1), degrees(c.extra, 1));
      return tr("%1 at %2, within %3 of its limit %4")
          .arg(joint(c.index), degrees(c.value, 1), degrees(c.extra, 1), degrees(c.limit, 1));
    case StopReason::WrenchLimit:
      if (c.torque) return tr("torque %1 N m over the limit %2 N m").arg(number(c.value, 1), number(c.limit, 1));
      return tr("force %1 N over the limit %2 N").arg(number(c.value, 1), number(c.limit, 1));
    case StopReason::ConnectionQuality:
      return tr("FRI link quality %1 while %2; good or better is needed").arg(quality(c.quality), session(c.session));
  }
  return reason(c.reason);
}

QString Texts::causes(const StopCauses& all) {
  QStringList words;
  for (const StopCause& c : all) words << cause(c);
  return words.join(QStringLiteral("; "));
}

}  // namespace capek::console
