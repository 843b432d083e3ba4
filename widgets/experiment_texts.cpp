// The thesis procedures' operator texts, keyed by the procedure's and the parameter's id: the core
// (core/experiments) names and describes them in English for `capek experiment --list` and its
// files; the console shows these, translated. An id not listed here shows the core's own text.
#include "texts.hpp"

namespace capek::console {

QString Texts::experiment_title(const QString& name) {
  if (name == QLatin1String("jacobian-check")) return tr("Jacobian check");
  if (name == QLatin1String("torque-model-error")) return tr("Torque model error");
  if (name == QLatin1String("joint-step")) return tr("Joint step response");
  if (name == QLatin1String("simulated-force")) return tr("Simulated force");
  if (name == QLatin1String("real-force")) return tr("Real force");
  if (name == QLatin1String("brush-noise")) return tr("Brush noise");
  return name;
}

QString Texts::experiment_summary(const QString& name, const QString& english) {
  if (name == QLatin1String("jacobian-check"))
    return tr("Thesis 9.1: deflections x_d in steps along each axis through J⁺; the error of the measured deflection "
              "against |x_d|.");
  if (name == QLatin1String("torque-model-error"))
    return tr("Thesis 9.2: trajectory T1 without a tool; τ_ext of each joint at rest and in motion, and its spectral "
              "peaks.");
  if (name == QLatin1String("joint-step"))
    return tr("Thesis 9.3: a 0.017 rad step of one joint at P1 and P2; rise and settling time, overshoot, oscillation, "
              "model order.");
  if (name == QLatin1String("simulated-force"))
    return tr("Thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % time "
              "constants.");
  if (name == QLatin1String("real-force"))
    return tr("Thesis 9.5: pushes on the flange along each axis, both ways (scripted on the simulated cell); the "
              "deflection following the wrench.");
  if (name == QLatin1String("brush-noise"))
    return tr("Thesis 9.6: the brush motor on and off at P5; noise frequency, mean and deviation per axis, offset "
              "shift; then contact with the shoe.");
  return english;
}

QString Texts::parameter_name(const QString& key) {
  static const struct {
    const char* key;
    const char* text;
  } kNames[] = {
      {"axes", QT_TR_NOOP("Axes")},
      {"deflections_m", QT_TR_NOOP("Deflections [m]")},
      {"mode", QT_TR_NOOP("Controller mode")},
      {"stiffness_n_per_m", QT_TR_NOOP("Stiffness K [N/m]")},
      {"hold_s", QT_TR_NOOP("Each level [s]")},
      {"average_s", QT_TR_NOOP("Averaged [s]")},
      {"poses", QT_TR_NOOP("Poses")},
      {"joint", QT_TR_NOOP("Joint")},
      {"step_rad", QT_TR_NOOP("Step [rad]")},
      {"lead_s", QT_TR_NOOP("Before the step [s]")},
      {"record_s", QT_TR_NOOP("After the step [s]")},
      {"max_order", QT_TR_NOOP("Highest model order")},
      {"push_n", QT_TR_NOOP("Push [N]")},
      {"ramp_s", QT_TR_NOOP("Rise and fall [s]")},
      {"push_s", QT_TR_NOOP("Push held [s]")},
      {"release_s", QT_TR_NOOP("Between pushes [s]")},
      {"cases", QT_TR_NOOP("Cases")},
      {"force_n", QT_TR_NOOP("Force [N]")},
      {"lead_in_s", QT_TR_NOOP("Before the first step [s]")},
      {"waypoints_rad", QT_TR_NOOP("Rests [rad]")},
      {"velocity_fraction", QT_TR_NOOP("Speed (fraction of v_max)")},
      {"rest_s", QT_TR_NOOP("Each rest [s]")},
      {"settle_s", QT_TR_NOOP("Settling left out [s]")},
      {"peaks", QT_TR_NOOP("Spectral peaks")},
      {"on_s", QT_TR_NOOP("Motor on at [s]")},
      {"off_s", QT_TR_NOOP("Motor off at [s]")},
      {"after_s", QT_TR_NOOP("Recorded after off [s]")},
      {"spinup_s", QT_TR_NOOP("Spin-up left out [s]")},
      {"contact_pose_rad", QT_TR_NOOP("Contact pose [rad]")},
      {"contact_s", QT_TR_NOOP("On the shoe [s]")},
  };
  for (const auto& n : kNames)
    if (key == QLatin1String(n.key)) return tr(n.text);
  return key;
}

QString Texts::parameter_help(const QString& experiment, const QString& key, const QString& english) {
  // The same key means the same in every procedure, except where the core says more.
  if (key == QLatin1String("stiffness_n_per_m") && experiment == QLatin1String("brush-noise"))
    return tr("K of the translations (K_p scaled by K/1000)");
  static const struct {
    const char* key;
    const char* text;
  } kHelp[] = {
      {"axes", QT_TR_NOOP("the axes, in turn")},
      {"deflections_m", QT_TR_NOOP("the steps of x_d along each axis [m]")},
      {"mode", QT_TR_NOOP("the controller mode")},
      {"stiffness_n_per_m", QT_TR_NOOP("K of the translations")},
      {"hold_s", QT_TR_NOOP("each level [s]")},
      {"average_s", QT_TR_NOOP("the last part of each level, averaged [s]")},
      {"poses", QT_TR_NOOP("the poses, in turn")},
      {"joint", QT_TR_NOOP("the stepped joint, 1–7")},
      {"step_rad", QT_TR_NOOP("the step: at most one period's travel at v_max")},
      {"lead_s", QT_TR_NOOP("holding before the step [s]")},
      {"record_s", QT_TR_NOOP("recorded after the step [s]")},
      {"max_order", QT_TR_NOOP("the highest model order tried")},
      {"push_n", QT_TR_NOOP("the scripted push's force [N]")},
      {"ramp_s", QT_TR_NOOP("the push's rise and fall [s]")},
      {"push_s", QT_TR_NOOP("the push held [s]")},
      {"release_s", QT_TR_NOOP("released, between pushes [s]")},
      {"cases", QT_TR_NOOP("mode-K: translational stiffness K [N/m]; the thesis mode's K_p scaled by K/1000")},
      {"force_n", QT_TR_NOOP("the simulated force [N]")},
      {"lead_in_s", QT_TR_NOOP("before the first step [s]")},
      {"waypoints_rad", QT_TR_NOOP("T1's rests, 7 joints each, in order")},
      {"velocity_fraction", QT_TR_NOOP("of v_max, every move")},
      {"rest_s", QT_TR_NOOP("each rest [s]")},
      {"settle_s", QT_TR_NOOP("left out of the rest statistics after arriving [s]")},
      {"peaks", QT_TR_NOOP("spectral peaks reported per joint")},
      {"on_s", QT_TR_NOOP("motor on at [s]")},
      {"off_s", QT_TR_NOOP("motor off at [s], after on_s + 1")},
      {"after_s", QT_TR_NOOP("recorded after switching off [s]")},
      {"spinup_s", QT_TR_NOOP("left out after switching on [s]")},
      {"contact_pose_rad", QT_TR_NOOP("the brush on the shoe's vamp")},
      {"contact_s", QT_TR_NOOP("the brush running on the shoe [s]; 0 skips the contact")},
  };
  for (const auto& h : kHelp)
    if (key == QLatin1String(h.key)) return tr(h.text);
  return english;
}

}  // namespace capek::console
