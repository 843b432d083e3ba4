#include "calibration/calibration_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "loop/control_loop.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

// The session's loop, cycled with the exit condition the calibration needs.
class Driver {
 public:
  explicit Driver(Session& session) : session_(session) {}
  // One cycle; false when the link ended or the loop stopped.
  bool cycle() {
    if (!session_.cycle()) {
      error_ = ActivityNote::with(ActivityNote::Code::AskLinkEnded, session_.link_error());
      return false;
    }
    if (session_.loop().stopped()) {
      error_ = ActivityNote::latched(ActivityNote::Code::Stopped, session_.loop());
      return false;
    }
    return true;
  }
  ControlLoop& loop() { return session_.loop(); }
  const RobotState& state() const { return session_.state(); }
  const Sample& sample() const { return session_.sample(); }
  double period() const { return session_.period_s(); }
  ActivityNote error_;

  // Holds where it is after an abort: the software stop, a few cycles for it to take.
  void hold() {
    session_.loop().request_stop();
    for (int k = 0; k < 3; ++k)
      if (!session_.cycle()) return;
  }

 private:
  Session& session_;
};

}  // namespace

const char* to_string(CalibrationPhase p) {
  switch (p) {
    case CalibrationPhase::Moving: return "moving";
    case CalibrationPhase::SpinningUp: return "spinning up";
    case CalibrationPhase::Settling: return "settling";
    case CalibrationPhase::Repeating: return "repeating";
    case CalibrationPhase::Recording: return "recording";
  }
  return "?";
}

Phrase check_calibration_settings(const CalibrationRunSettings& s) {
  if (!s.brush_off && !s.brush_on)
    return Phrase(CAPEK_PHRASE("calibration", "neither the brush off nor on: nothing to record"));
  if (s.brush_on && s.no_tool)
    return Phrase(CAPEK_PHRASE("calibration", "the brush on without a tool: the motor is not mounted"));
  if (s.brush_on && !s.brush_off && !s.baseline)
    return Phrase(
        CAPEK_PHRASE("calibration",
                     "the brush on alone needs a baseline: without a motor-off run the motor's switch-on shift "
                     "cannot be told from the arm's offset (record the brush off and on, or give a baseline)"));
  return {};
}

CalibrationRunResult run_calibration(Session& session, const CalibrationRunSettings& s, const CalibrationHooks& hooks) {
  CalibrationRunResult out;
  out.origin = session.cell() ? "the simulated cell" : session.link().description();
  using C = ActivityNote::Code;
  auto fail = [&out](ActivityNote why) {
    out.error = to_string(why);
    out.why = std::move(why);
    return out;
  };
  if (Phrase why = check_calibration_settings(s); !why.empty()) return fail(ActivityNote::text(std::move(why)));
  if (session.loop().stopped()) return fail(ActivityNote::latched(C::RefusedStopLatched, session.loop()));
  const RobotDescription& robot = session.robot();
  Driver d(session);
  Phrase no_poses;
  out.poses = calibration_poses(robot, s.poses, d.state().q_rad, &no_poses);
  if (out.poses.empty()) return fail(ActivityNote::text(std::move(no_poses)));
  // A joint-position robot: the calibration must not move with the wrench it measures.
  session.loop().set_compliance(false);
  struct Restore {  // however it ends: compliance back on, the motor off
    ControlLoop& loop;
    ~Restore() {
      loop.request_brush(false);
      loop.set_compliance(true);
    }
  } restore{session.loop()};
  bool brush_running = false;
  bool moved = false;

  bool pass_on = false;  // the pass's brush (the motor itself starts after the pass's first move)
  auto progress = [&](int pose, CalibrationPhase phase) {
    if (hooks.progress) hooks.progress({pose, static_cast<int>(out.poses.size()), pass_on, phase});
  };
  auto aborted = [&] { return hooks.should_abort && hooks.should_abort(); };
  auto give_up = [&](ActivityNote why, bool abort) {
    out.aborted = abort;
    if (moved) d.hold();
    return fail(std::move(why));
  };
  auto by_operator = [](const ActivityNote& why) { return why.code == C::AbortedByOperator; };
  const int per_second = static_cast<int>(std::lround(1.0 / d.period()));
  // Cycles until `done` holds; false (with the reason) on an abort, a stop or the timeout.
  auto run_until = [&](const std::function<bool()>& done, double timeout_s, ActivityNote* why) {
    const int limit = static_cast<int>(std::lround(timeout_s * per_second));
    for (int k = 0; k < limit; ++k) {
      if (aborted()) return *why = ActivityNote::with(C::AbortedByOperator), false;
      if (!d.cycle()) return *why = d.error_, false;
      if (done()) return true;
    }
    return *why = ActivityNote::with(C::TimedOut), false;
  };

  std::vector<bool> passes;
  if (s.brush_off) passes.push_back(false);
  if (s.brush_on) passes.push_back(true);
  for (bool brush : passes) {
    pass_on = brush;
    for (int i = 0; i < static_cast<int>(out.poses.size()); ++i) {
      const JointVector& q = out.poses[i];
      Question question;
      question.kind = Question::Kind::CalibrationMove;
      question.activity = "calibration";
      question.text = "Move to calibration pose " + std::to_string(i + 1) + " of " + std::to_string(out.poses.size()) +
                      (brush ? " (the brush motor running)" : "");
      question.target = q;
      question.brush_on = brush;
      question.pose = i;
      question.poses = static_cast<int>(out.poses.size());
      ActivityNote asked;
      if (!session.ask(question, aborted, &asked)) return give_up(ActivityNote::pose_not_confirmed(i + 1, asked), true);
      progress(i, CalibrationPhase::Moving);
      d.loop().move_to(q);
      moved = true;
      ActivityNote why;
      if (!run_until([&] { return d.loop().trajectory_done(); }, 60, &why)) return give_up(why, by_operator(why));
      if (brush && !brush_running) {
        brush_running = true;
        d.loop().request_brush(true);
        progress(i, CalibrationPhase::SpinningUp);
        int spun = 0;
        if (!run_until([&] { return ++spun >= s.spinup_s * per_second; }, s.spinup_s + 1, &why))
          return give_up(why, by_operator(why));
      }
      CalibrationPoseRecord rec;
      rec.pose = i;
      rec.brush_on = brush;
      for (rec.attempts = 1;; ++rec.attempts) {
        // Still: the joints within still_rad of where they were a settle window ago. The force
        // over the window's last part is kept: a recording must read the same level.
        progress(i, rec.attempts == 1 ? CalibrationPhase::Settling : CalibrationPhase::Repeating);
        const int window = std::max(1, static_cast<int>(std::lround(s.settle_s * per_second)));
        std::vector<JointVector> recent;
        std::vector<Eigen::Vector3d> recent_f;
        auto still = [&] {
          recent.push_back(d.state().q_rad);
          recent_f.push_back(d.sample().wrench_raw.head<3>());
          if (static_cast<int>(recent.size()) <= window) return false;
          recent.erase(recent.begin());
          recent_f.erase(recent_f.begin());
          double moved = 0;
          for (const auto& p : recent) moved = std::max(moved, (p - recent.front()).cwiseAbs().maxCoeff());
          return moved < s.still_rad;
        };
        if (!run_until(still, s.settle_timeout_s, &why))
          return give_up(why.code == C::TimedOut ? ActivityNote(C::NotAtRest, {}, {}, C::None, i + 1) : why,
                         by_operator(why));
        Eigen::Vector3d before = Eigen::Vector3d::Zero();
        for (const auto& f : recent_f) before += f / static_cast<double>(recent_f.size());
        // Record: the mean raw wrench, the force's spread, the two halves' means, the arm's motion.
        progress(i, CalibrationPhase::Recording);
        const int n = std::max(2, static_cast<int>(std::lround(s.record_s * per_second)));
        Wrench sum = Wrench::Zero();
        Eigen::Vector3d half[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        double sum_f = 0, sum_f2 = 0, moved = 0;
        const JointVector q0 = d.state().q_rad;
        for (int k = 0; k < n; ++k) {
          if (aborted()) return give_up(ActivityNote::with(C::AbortedByOperator), true);
          if (!d.cycle()) return give_up(d.error_, false);
          const Wrench& w = d.sample().wrench_raw;
          sum += w;
          half[2 * k >= n] += w.head<3>() / (n / 2.0);
          const double f = w.head<3>().norm();
          sum_f += f;
          sum_f2 += f * f;
          moved = std::max(moved, (d.state().q_rad - q0).cwiseAbs().maxCoeff());
        }
        const double mean_f = sum_f / n;
        rec.force_std_n = std::sqrt(std::max(0.0, sum_f2 / n - mean_f * mean_f));
        // A disturbance changes the level the tool's weight sets: between the settling and the
        // recording, or between the recording's halves. (Not the spread: the running brush alone
        // shakes the flange by 1.4 N, and that averages out.)
        const Eigen::Vector3d mean = sum.head<3>() / n;
        const double level_change = std::max((mean - before).norm(), (half[1] - half[0]).norm());
        if (level_change <= s.disturbed_n && moved < s.still_rad) {
          rec.q = q0;
          KinematicState fk;
          forward_kinematics(robot, q0, fk);
          rec.observation.r_base_flange = fk.flange.linear();
          rec.observation.wrench = sum / n;
          break;
        }
        // Disturbed (someone leaned on the tool, the arm was knocked): this recording is worth nothing.
        ++out.repeats;
        if (rec.attempts >= s.max_attempts)
        {
          ActivityNote disturbed(C::Disturbed, {}, {}, C::None, i + 1);
          disturbed.count = rec.attempts;
          disturbed.value = level_change;
          return give_up(std::move(disturbed), false);
        }
      }
      out.records.push_back(rec);
      if (hooks.recorded) hooks.recorded(rec);
    }
  }
  d.loop().request_brush(false);
  for (int k = 0; k < 3; ++k) d.cycle();

  std::vector<PayloadObservation> off, on;
  for (const auto& r : out.records) (r.brush_on ? on : off).push_back(r.observation);
  // The weight from the motor-off pass; with only the motor-on pass, from that (offset and all).
  const PayloadEstimate raw = identify_payload(off.empty() ? on : off, s.no_tool);
  out.estimate = s.baseline && raw.ok ? subtract_baseline(raw, *s.baseline) : raw;
  if (!out.estimate.ok) return fail(ActivityNote::text(out.estimate.error));
  if (!off.empty() && !on.empty()) {
    // The motor's shift: the running pass's offset less the still pass's, both with the arm's
    // error in them (it cancels), the weight from the still pass.
    const Wrench running = fit_wrench_offset(on, raw.mass_kg, raw.first_moment);
    out.brush_on_offset = Wrench(running - raw.offset);
  } else if (off.empty()) {
    // The brush on alone, a baseline subtracted (check_calibration_settings): the offset left is
    // the motor's, stored as its switch-on shift; with the motor off the tool reads nothing extra.
    out.brush_on_offset = out.estimate.offset;
    out.estimate.offset = Wrench::Zero();
  }
  out.completed = true;
  return out;
}

ToolDescription calibrated_tool(const std::string& name, const CalibrationRunResult& r, const ToolDescription& current,
                                const std::optional<ToolPartSpec>& base, const std::string& rest_name) {
  ToolDescription t;
  t.name = name;
  const double m = r.estimate.mass_kg;
  const Eigen::Vector3d first = r.estimate.first_moment;
  if (base && base->mass_kg < m) {
    t.parts.push_back(*base);
    const double rest = m - base->mass_kg;
    t.parts.push_back({rest_name, rest, (first - base->mass_kg * base->com_m) / rest});
  } else {
    t.parts.push_back({name, m, r.estimate.com_m});
  }
  t.wrench_offset = r.estimate.offset;
  t.brush_on_offset = r.brush_on_offset ? *r.brush_on_offset : current.brush_on_offset;
  t.roller = current.roller;  // the calibration weighs the tool; its geometry stays what it was
  return t;
}

std::string calibrated_tool_yaml(const ToolDescription& tool, const CalibrationRunResult& r) {
  char condition[32];
  std::snprintf(condition, sizeof condition, "%.2f", r.estimate.condition);
  const bool on = std::any_of(r.records.begin(), r.records.end(), [](const auto& p) { return p.brush_on; });
  const bool off = std::any_of(r.records.begin(), r.records.end(), [](const auto& p) { return !p.brush_on; });
  const char* brush = on && off ? "off and on" : on ? "on" : "off";
  return tool_yaml(tool,
                   "Calibrated by Capek on " + r.origin + " (" + std::to_string(r.poses.size()) + " poses, the brush " +
                       brush + ", condition " + condition + ")" +
                       (r.brush_on_offset ? "" : "\nbrush_on_offset: not measured, kept from the tool file in use"));
}

}  // namespace capek
