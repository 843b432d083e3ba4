#include "target_text.hpp"

#include <QStringList>
#include <cmath>

#include "config/named_poses.hpp"
#include "texts.hpp"

namespace capek::console {

QString TargetText::pose_name(const JointVector& q) {
  for (const auto& [name, p] : named_poses())
    if ((p - q).cwiseAbs().maxCoeff() < 1e-3) return QString::fromStdString(name);
  return {};
}

QString TargetText::joints_deg(const JointVector& q) {
  QStringList parts;
  for (int i = 0; i < kJoints; ++i)
    parts << QStringLiteral("A%1\u00A0%2°").arg(i + 1).arg(Texts::number(q[i] * 180.0 / M_PI, 1));
  return parts.join(QStringLiteral(", "));  // a no-break space in each: lines break between joints only
}

QString TargetText::describe(const JointVector& q, double duration_s, const QString& name) {
  const QString pose = name.isEmpty() ? pose_name(q) : name;
  const QString target = pose.isEmpty() ? tr("Target: %1").arg(joints_deg(q))
                                        : tr("Target: %1 — %2").arg(pose, joints_deg(q));
  QString text = target;
  if (duration_s > 0) text += QLatin1Char('\n') + tr("Duration: %1").arg(Texts::about_duration(duration_s));
  return text + QLatin1Char('\n') + tr("The target is shown in blue in the 3D view.");
}

}  // namespace capek::console
