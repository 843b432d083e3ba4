#pragma once
#include <QCoreApplication>
#include <QString>

#include "model/types.hpp"

namespace capek::console {

// How a confirmation names where the arm goes and for how long: the named pose the target is
// (P1–P5, resources/poses.yaml) and its joints in degrees, the duration as planned.
class TargetText {
  Q_DECLARE_TR_FUNCTIONS(TargetText)
 public:
  static QString pose_name(const JointVector& q);   // "P2", or empty when it is none of them
  static QString joints_deg(const JointVector& q);  // "A1 0.0°, A2 22.5°, …, A7 90.0°" (no-break spaces)
  // "Target: P2 — A1 0.0°, …\nDuration: about 4 s\nThe target is shown in blue in the 3D view."
  static QString describe(const JointVector& q, double duration_s, const QString& name = {});
};

}  // namespace capek::console
