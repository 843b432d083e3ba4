#include "clean/cleaning_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>

#include "analysis/spectrum.hpp"
#include "clean/shoe_locating.hpp"
#include "fri/realtime.hpp"
#include "record/recorder.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

constexpr double kSettleBandN = 1.5;        // the force has settled on the reference within this …
constexpr double kSettleHoldS = 0.3;        // … for this long, before the brushing part starts
constexpr double kSettleTimeoutS = 2.0;     // or after this long anyway
constexpr double kCoverageToleranceM = 0.004;  // how far beyond the roller's radius the bristles reach
constexpr double kTouchN = 0.5;             // a normal force above this is a touch (coverage)
constexpr double kProbeTouchN = 1.0;        // a locating touch has found the surface (the brush still) …
constexpr int kProbeBaselineCycles = 20;    // … this much above the force held out of contact before it
constexpr double kTouchSpeedMS = 0.02;      // a locating touch's seek
constexpr double kReleaseSpeedMS = 0.1;     // the compliance lets go of a press this fast
constexpr double kSettledDeflectionM = 0.001;  // the compliance has let go of a press within this …
constexpr double kSettleDeflectionS = 4.0;     // … or after this long anyway

// One run's cycling, recording and bookkeeping.
class Run {
 public:
  Run(Session& session, const CleaningHooks& hooks, Recorder& recorder, CoverageGrid& coverage, const Pose& shoe,
      const RollerGeometry& roller, double force_n)
      : session_(session), hooks_(hooks), recorder_(recorder), coverage_(coverage), shoe_inv_(shoe.inverse()),
        roller_(roller), force_n_(force_n) {}

  // One cycle recorded on the run's time base; false once the link has ended.
  bool record_cycle() {
    const bool linked = session_.cycle();
    Sample s = session_.sample();
    s.t_s = t_;
    t_ += session_.period_s();
    recorder_.push(s);
    account(s);
    return linked;
  }
  // One cycle; false once the run must end (a stop, the link, an abort).
  bool cycle() {
    if (hooks_.should_abort && hooks_.should_abort()) {
      aborted_ = true;
      session_.loop().request_stop();
    }
    const bool linked = record_cycle();
    if (!linked) {
      reason_ = ActivityNote::with(ActivityNote::Code::LinkEnded, session_.link_error());
      return false;
    }
    if (session_.loop().stopped()) {
      if (reason_.empty()) reason_ = ActivityNote::latched(ActivityNote::Code::Stopped, session_.loop());
      return false;
    }
    return true;
  }
  bool cycles(double seconds) {
    for (double t = 0; t < seconds - 1e-9; t += session_.period_s())
      if (!cycle()) return false;
    return true;
  }
  // Cycles until the loop's motion has ended.
  bool until_done() {
    if (!cycle()) return false;  // the request is taken at this cycle's start
    if (session_.loop().last_move_refused()) {
      reason_ = ActivityNote::with(ActivityNote::Code::MotionRefused, session_.loop().last_move_refusal());
      return false;
    }
    while (!session_.loop().trajectory_done())
      if (!cycle()) return false;
    return true;
  }

  // The normal force as the controller measures it: its wrench along the task frame's normal (the
  // plan's, where the stroke is now). What the run decides (contact found, settled) rests on this
  // alone, as on the robot.
  double measured_force(const Sample& s) const {
    return std::max(0.0, s.wrench_ctrl.head<3>().dot(session_.loop().task_frame().col(2)));
  }
  // The normal force the figures and the coverage count: the physics' own on the simulated cell
  // (contact_n, the shoe's parts only), else the measured one.
  double normal_force(const Sample& s) const { return std::isfinite(s.contact_n) ? s.contact_n : measured_force(s); }
  void set_brushing(StrokeOutcome* stroke) { brushing_ = stroke; }
  // Where the coverage counts the shoe from now on (on the robot: where the touches found it).
  void set_shoe_pose(const Pose& shoe) { shoe_inv_ = shoe.inverse(); }

  double t() const { return t_; }
  bool aborted() const { return aborted_; }
  const ActivityNote& reason() const { return reason_; }
  void clear_reason() { reason_ = {}; }
  bool truth() const { return truth_; }
  double max_force() const { return max_force_; }
  double rms_error() const { return contact_n_ > 0 ? std::sqrt(sq_error_ / contact_n_) : std::nan(""); }
  double contact_s() const { return contact_n_ * session_.period_s(); }
  double last_force() const { return last_force_; }
  double last_raw_force() const { return last_raw_force_; }  // signed: − pulls

 private:
  void account(const Sample& s) {
    truth_ = std::isfinite(s.contact_n);
    const double f = normal_force(s);
    last_force_ = measured_force(s);
    last_raw_force_ = s.wrench_ctrl.head<3>().dot(session_.loop().task_frame().col(2));
    max_force_ = std::max(max_force_, truth_ ? s.contact_n : s.wrench_ctrl.head<3>().norm());
    if (brushing_) brushing_->max_contact_force_n = std::max(brushing_->max_contact_force_n, f);
    if (f <= kTouchN) {
      if (brushing_) brushing_->lost_contact_s += session_.period_s();  // the RMS is over contact alone
      return;
    }
    // Where the bristles touch: the roller at the measured flange pose, in the shoe's frame.
    if (brushing_) {
      forces_.push_back(f);
      const double e = f - force_n_;
      sq_error_ += e * e;
      ++contact_n_;
      stroke_sq_ += e * e;
      ++stroke_n_;
      brushing_->contact_s = stroke_n_ * session_.period_s();
      brushing_->normal_force_rms_error_n = std::sqrt(stroke_sq_ / stroke_n_);
    }
    // Brushed only where the brush turns: a touch that finds the shoe (the brush still) cleans nothing.
    if (!s.brush_on) return;
    const KinematicState k = forward_kinematics(session_.robot(), s.q_rad);
    const Eigen::Matrix3d& r = k.flange.linear();
    const Eigen::Vector3d centre = shoe_inv_ * (k.F + r * roller_.centre_m);
    const Eigen::Vector3d axis = shoe_inv_.linear() * (r * roller_.axis());
    coverage_.mark_roller(centre, axis, roller_.length_m / 2, roller_.radius_m, kCoverageToleranceM);
  }

 public:
  void begin_stroke() {
    stroke_sq_ = 0, stroke_n_ = 0;
    forces_.clear();
  }
  // The brushing's force lines (StrokeOutcome::limit_cycle_p2p_n), around the brush frequency f_hz.
  void lines(StrokeOutcome& so, double f_hz) const {
    const double rate = 1 / session_.period_s();
    if (forces_.size() < 128) return;
    const Spectrum sp = amplitude_spectrum(forces_, rate);
    for (const auto& [lo, hi, out] : {std::tuple{1.0, f_hz - 2, &so.limit_cycle_p2p_n},
                                       std::tuple{f_hz + 2, rate / 2, &so.limit_cycle_p2p_n},
                                       std::tuple{f_hz - 2, f_hz + 2, &so.brush_line_p2p_n}}) {
      if (!(hi > lo)) continue;
      const SpectralPeak p = dominant_peak(sp, lo, hi);
      if (p.valid) *out = std::max(*out, 2 * p.amplitude);
    }
  }

 private:
  Session& session_;
  const CleaningHooks& hooks_;
  Recorder& recorder_;
  CoverageGrid& coverage_;
  Pose shoe_inv_;
  RollerGeometry roller_;
  double force_n_;
  double t_ = 0;
  bool aborted_ = false, truth_ = false;
  ActivityNote reason_;
  StrokeOutcome* brushing_ = nullptr;
  double max_force_ = 0, sq_error_ = 0, last_force_ = 0, last_raw_force_ = 0, stroke_sq_ = 0;
  std::vector<double> forces_;  // this stroke's brushing, for its spectral lines
  std::uint64_t contact_n_ = 0, stroke_n_ = 0;
};

double nan_to_null_safe(double v) {
  return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

std::string num(double v, const char* f = "%.3g") {
  if (!std::isfinite(v)) return "—";
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string report_md(const CleaningOutcome& o, const CleaningSettings& s, const std::vector<std::string>& figures) {
  std::string md = "# Shoe cleaning\n\n";
  md += o.completed ? "Completed.\n\n" : "**Not completed: " + o.reason + "**\n\n";
  md += "Normal force reference " + num(s.force_n) + " N, force limit " + num(s.force_limit_n) + " N, strokes at " +
        num(s.stroke_speed_m_s * 1000) + " mm/s.\n\n";
  md += std::string("Figures are ") +
        (o.truth ? "the physics' own (contact_n: the true brush–shoe normal force)"
                 : "the controller's estimate (the wrench along the planned normal)") +
        ".\n\n";
  md += "| metric | measured | target |\n|---|---|---|\n";
  md += "| normal-force RMS error over the contact time | " + num(o.normal_force_rms_error_n) + " N | ≤ 1 N |\n";
  md += "| largest contact force | " + num(o.max_contact_force_n) + " N | ≤ " + num(s.force_limit_n) + " N |\n";
  md += "| upper brushed | " + num(100 * o.coverage, "%.1f") + " % | ≥ 95 % |\n";
  md += "| robot time | " + num(o.duration_s, "%.1f") + " s | ≤ 180 s |\n";
  md += "| strongest line in the force (a limit cycle) | " + num(o.max_limit_cycle_p2p_n) + " N p2p | ≤ 1 N p2p |\n";
  md += "| the brush's unbalance line (forced, ±2 Hz of its speed) | " + num(o.max_brush_line_p2p_n) + " N p2p | — |\n\n";
  md += "| stroke | region | done | contact | RMS error | max force | coverage after |\n|---|---|---|---|---|---|---|\n";
  for (const auto& st : o.strokes)
    md += "| " + st.name + " | " + to_string(st.region) + " | " + (st.completed ? "yes" : "no") + " | " +
          num(st.contact_s, "%.1f") + " s | " + num(st.normal_force_rms_error_n) + " N | " +
          num(st.max_contact_force_n) + " N | " + num(100 * st.coverage_after, "%.1f") + " % |\n";
  md += "\n";
  for (const auto& f : figures) md += "![" + f + "](" + f + ")\n\n";
  md += "The record: samples.csv and meta.json beside this file; the figures as numbers in summary.json.\n";
  return md;
}

}  // namespace

ControllerSettings cleaning_controller(const ControllerSettings& base, const CleaningSettings& s, bool pressing) {
  ControllerSettings c = base;
  c.mode = ComplianceMode::Robust;
  c.stiffness[0] = c.stiffness[1] = s.tangential_stiffness_n_per_m;
  // Soft along the normal only while pressing (how far the reference seeks); otherwise as stiff
  // as along the surface, so moving between strokes holds the tool where it is sent.
  c.stiffness[2] = pressing ? s.normal_stiffness_n_per_m : s.tangential_stiffness_n_per_m;
  // Pressing, the speed the force reference seeks the surface at; otherwise the speed the
  // compliance lets go of a press at (back out along the normal, away from the shoe), quicker.
  c.approach_speed_m_s = pressing ? s.approach_speed_m_s : kReleaseSpeedMS;
  c.force_reference = {0, 0, pressing ? s.force_n : 0.0, 0, 0, 0};
  c.dead_band = {0, 0, 0, 0, 0, 0};
  return c;
}

CleaningOutcome run_cleaning(const CleaningPlan& plan, Session& session, const CleaningSettings& settings,
                             CoverageGrid& coverage, const Pose& shoe_in_base, const RollerGeometry& roller,
                             const std::string& out_dir, RunMeta meta, const CleaningHooks& hooks) {
  CleaningOutcome out;
  using C = ActivityNote::Code;
  auto refuse = [&](ActivityNote why) {
    out.refused = true;
    out.reason = to_string(why);
    out.why = std::move(why);
    return out;
  };
  ControlLoop& loop = session.loop();
  const RobotState& state = session.state();
  if (state.estop.any() || !state.drives_active() || state.safety != SafetyState::Normal)
    return refuse(ActivityNote::with(C::StopsPending));
  if (loop.stopped()) return refuse(ActivityNote::latched(C::StopLatched, loop));
  if (plan.strokes.empty()) return refuse(ActivityNote::with(C::NoStrokes));
  if (std::abs(plan.period_s - session.period_s()) > 1e-9) return refuse(ActivityNote::with(C::OtherPeriod));
  if (const auto p = settings.validate(); !p.empty()) return refuse(ActivityNote::with(C::CleaningSettings, p.front()));
  const ControllerSettings before = loop.settings();
  const double limit_before = loop.force_limit();
  const ControllerSettings free = cleaning_controller(before, settings, false);
  const ControllerSettings press = cleaning_controller(before, settings, true);
  // A locating touch seeks further than a stroke (a shoe as far off as it may be, beyond its
  // standoff, and as much again): the normal stiffness that puts the force reference that far.
  const double kTouchReachM = kTouchStandoffM + 2 * kShoePlacementUncertaintyM;
  const ControllerSettings touching = [&] {
    ControllerSettings t = press;
    t.stiffness[2] = settings.force_n / kTouchReachM;
    // … and slower: it meets the shoe wherever it is, sideways as well as from above, and the arm's own
    // lag carries it on a few cycles after it stops asking (on a shifted shoe's side up to 26 N at
    // 3 cm/s, 23 N at 2 cm/s).
    t.approach_speed_m_s = std::min(settings.approach_speed_m_s, kTouchSpeedMS);
    return t;
  }();
  for (const ControllerSettings* c : {&press, &touching})
    if (const auto p = c->problems(); !p.empty()) return refuse(ActivityNote::with(C::Controller, p.front().phrase()));

  Question q;
  q.kind = Question::Kind::StartCleaning;
  q.activity = "clean-shoe";
  q.brush_on = true;
  q.target = plan.entry;  // where the arm goes first
  q.pose = 0;
  q.poses = static_cast<int>(plan.strokes.size());
  q.duration_s = plan.estimated_s;
  q.touches = static_cast<int>(plan.probes.size());
  char text[200];
  if (plan.probes.empty())
    std::snprintf(text, sizeof text, "Brush the shoe: %zu strokes, about %.0f s, pressing %.0f N, the brush running",
                  plan.strokes.size(), plan.estimated_s, settings.force_n);
  else
    std::snprintf(text, sizeof text,
                  "Touch the shoe at %zu points to find it, then brush it: %zu strokes, about %.0f s, pressing %.0f N, "
                  "the brush running",
                  plan.probes.size(), plan.strokes.size(), plan.estimated_s, settings.force_n);
  q.text = text;
  ActivityNote why;
  if (!session.ask(q, hooks.should_abort, &why)) return refuse(std::move(why));

  Recorder recorder;
  meta.fault_codes = fault_code_table();
  meta.controller_mode = "robust";
  meta.parameters.push_back({"force_n", settings.force_n});
  meta.parameters.push_back({"force_limit_n", settings.force_limit_n});
  meta.parameters.push_back({"stroke_speed_m_s", settings.stroke_speed_m_s});
  meta.parameters.push_back({"strokes", static_cast<double>(plan.strokes.size())});
  meta.extra.emplace_back("activity", "clean-shoe");
  std::string error;
  if (Phrase why; !recorder.start(out_dir, true, meta, &why)) return refuse(ActivityNote::with(C::CannotRecord, why));

  Run run(session, hooks, recorder, coverage, shoe_in_base, roller, settings.force_n);
  auto say = [&](const std::string& what) {
    if (hooks.progress) hooks.progress(what);
  };
  loop.submit_settings(free);
  loop.set_force_limit(settings.force_limit_n);
  loop.set_compliance(true);
  // The strokes run: the plan's, or once the touches have found the shoe, those planned there.
  std::optional<CleaningPlan> located;
  const CleaningPlan* current = &plan;
  out.strokes.resize(plan.strokes.size());
  double planned_done = 0, strokes_s = 0;
  for (const Stroke& st : plan.strokes) strokes_s += st.duration_s();
  auto publish = [&](int k, double f) {
    if (!hooks.fraction) return;
    const double stroke_s = current->strokes[k].duration_s();
    // Of the strokes' own time (the transfers between them are not counted, so the whole reaches 1).
    hooks.fraction(k, std::clamp(f, 0.0, 1.0),
                   std::clamp((planned_done + f * stroke_s) / std::max(strokes_s, 1e-9), 0.0, 1.0));
  };
  JointTrajectory::Limits limits;
  limits.velocity_fraction = kCleaningTransferVelocity;
  // Cycles (holding) until the compliance has let go of what the last press deflected it by (it
  // returns at kReleaseSpeedMS): a seek that started before would measure from a moving tool, and a
  // move would carry the deflection along, towards the shoe.
  auto settle = [&]() {
    for (double t = 0; t < kSettleDeflectionS && loop.admittance().deflection().head<3>().norm() > kSettledDeflectionM;
         t += session.period_s())
      if (!run.cycle()) return false;
    return true;
  };
  auto go_to_start = [&](const Stroke& st, bool from_above) {
    for (const JointVector& via : from_above ? std::vector<JointVector>{st.lift} : st.via) {
      loop.move_to(via, limits);
      if (!run.until_done()) return false;
    }
    loop.move_to(st.approach->front(), limits);
    return run.until_done() && run.cycles(0.2);
  };

  // One touch that locates the shoe: to its start, along its normal until the bristles (still) meet
  // the surface, and back out; its travel noted, or nothing found within reach. False when interrupted.
  std::vector<std::optional<ProbeTouch>> touches(plan.probes.size());
  auto touch = [&](int j, bool from_above) -> bool {
    const Stroke& st = plan.probes[j];
    say("locating the shoe, " + std::to_string(j + 1) + "/" + std::to_string(plan.probes.size()) + ": " + st.name);
    if (hooks.touching) hooks.touching(j, static_cast<int>(plan.probes.size()));
    loop.submit_settings(free);
    if (!go_to_start(st, from_above)) return false;
    loop.follow_path(st.approach);
    if (!run.until_done() || !settle()) return false;
    // The force along the normal before the seek, held still: what the estimate reads out of contact
    // (its model's error in this pose and the move's last transient), which a touch rises above.
    double baseline = 0;
    for (int i = 0; i < kProbeBaselineCycles; ++i) {
      if (!run.cycle()) return false;
      baseline += run.last_raw_force() / kProbeBaselineCycles;
    }
    loop.submit_settings(touching);
    const Eigen::Vector3d n = loop.task_frame().col(2);
    const double timeout = kTouchReachM / touching.approach_speed_m_s + 1.0;
    double travel = 0;
    bool met = false;
    int above = 0;  // cycles in a row above the baseline by kProbeTouchN: the first of them is the touch
    for (double waited = 0; waited < timeout && !met; waited += session.period_s()) {
      if (!run.cycle()) return false;
      const Sample& s = session.sample();
      if (run.last_raw_force() - baseline >= kProbeTouchN) {
        if (above++ == 0) travel = (s.reference_p_m - s.flange_p_m).dot(n);
      } else {
        above = 0;
      }
      met = above >= 3;
    }
    loop.submit_settings(free);
    loop.follow_path(st.brush);
    if (!run.until_done()) return false;
    loop.follow_path(st.retreat);
    if (!run.until_done() || !settle()) return false;  // the next move from the tool where it is sent
    touches[j].reset();
    if (met) {
      const KinematicState k0 = forward_kinematics(session.robot(), st.approach->front());
      ProbeTouch t;
      t.start_centre = k0.F + k0.flange.linear() * roller.centre_m;
      t.axis = k0.flange.linear() * roller.axis();
      t.normal = st.normals.front();
      t.travel_m = travel;
      touches[j] = t;
    }
    return true;
  };
  // Where the touches found the shoe, and the strokes planned there. False (the reason in out) when
  // the shoe is not the one described or cannot be brushed where it is.
  auto locate = [&]() -> bool {
    std::vector<ProbeTouch> found;
    for (const auto& t : touches) {
      if (t) found.push_back(*t);
      out.touch_travel_m.push_back(t ? t->travel_m : std::nan(""));
    }
    // The bristles as they touch: the roller's capsule on the robot; on the embedded simulated cell
    // a sphere of its radius at its centre, which is what the cell's contact is (mjcf_builder.cpp:
    // a capsule lying on a box face would make two contacts, each with the full stiffness).
    RollerGeometry contact = roller;
    if (session.cell()) contact.length_m = 0;
    if (hooks.touching) hooks.touching(-1, static_cast<int>(plan.probes.size()));
    // The fit and the plan where the shoe was found take a second or two: computed beside the loop,
    // which cycles meanwhile on a robot or a paced cell (holding, its limits and the supervisor
    // running), as it does while a question is open; an unpaced cell's time stands still meanwhile.
    // The computation reads only the plan and the settings.
    const RobotDescription& robot = session.robot();
    struct Found {
      ShoeFix fix;
      std::optional<CleaningPlan> plan;  // the strokes where it was found, when it was
      Phrase why_not;                    // why they cannot be planned there
    };
    auto work = std::async(std::launch::async, [&, found, contact] {
      fri::place_beside_loop();  // 1.3 s of work: off the loop's CPU, below its priority
      Found r;
      r.fix = locate_shoe(SurfaceSamples(*plan.mesh), plan.expected_pose, found, contact, settings.locate_tolerance_m);
      if (r.fix.ok) r.plan = plan_cleaning_at(robot, plan, r.fix.pose, roller, settings, &r.why_not);
      return r;
    });
    // A stop meanwhile stays latched; the first stroke's move is then refused and the run asks to
    // resume as after any stop. Only a link that ends ends the wait.
    while (session.link().real_time() && work.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      run.cycle();
      if (session.ended()) break;
    }
    Found result = work.get();
    const ShoeFix& fix = result.fix;
    if (session.ended()) {
      out.why = run.reason();
      return false;
    }
    out.locate_tried = true;
    out.fix = fix;
    out.touches_found = static_cast<int>(found.size());
    if (!fix.ok) {
      out.why = ActivityNote::with(C::ShoeNotFound, fix.why);
      return false;
    }
    // printf's %+.1f: the sign always written, the figure in the operator's format.
    auto signed_figure = [](double v) {
      return Phrase(CAPEK_PHRASE("shoe", "%1%2"), {std::signbit(v) ? "-" : "+", Phrase::Arg::f(std::abs(v), 1)});
    };
    const Phrase found_at(
        CAPEK_PHRASE("shoe", "the shoe found %1, %2, %3 mm and %4° from where expected (fit %5 mm RMS)"),
        {signed_figure(1000 * fix.shift_m.x()), signed_figure(1000 * fix.shift_m.y()),
         signed_figure(1000 * fix.shift_m.z()), signed_figure(fix.yaw_rad * 180 / kPi),
         Phrase::Arg::f(1000 * fix.rms_residual_m, 2)});
    say(to_string(found_at));
    located = std::move(result.plan);
    if (!located || located->strokes.size() != plan.strokes.size()) {
      out.why = ActivityNote::text(Phrase(
          CAPEK_PHRASE("shoe", "%1, where it cannot be brushed: %2"),
          {found_at, located ? Phrase(CAPEK_PHRASE("shoe", "its strokes differ from the plan's")) : result.why_not}));
      located.reset();
      return false;
    }
    current = &*located;
    strokes_s = 0;
    for (const Stroke& st : current->strokes) strokes_s += st.duration_s();
    if (!run.truth()) run.set_shoe_pose(fix.pose);  // on the robot the coverage counts where it was found
    if (hooks.replanned) hooks.replanned(*current, fix);
    return true;
  };

  // One stroke: move to its approach, press, brush, retreat. False when the run was interrupted.
  auto brush_stroke = [&](int k, bool from_above) -> bool {
    const Stroke& st = current->strokes[k];
    StrokeOutcome& so = out.strokes[k];
    so.name = st.name;
    so.region = st.region;
    say("stroke " + std::to_string(k + 1) + "/" + std::to_string(current->strokes.size()) + ": " + st.name);
    loop.submit_settings(free);
    if (!go_to_start(st, from_above)) return false;
    publish(k, 0);
    loop.request_brush(true);
    loop.follow_path(st.approach);  // the task frame onto the stroke's first normal
    if (!run.until_done() || !settle()) return false;
    loop.submit_settings(press);
    // Contact: the force the reference asks for, then settled on it. The seek reaches force/K beyond
    // the reference at the approach speed.
    const double timeout = settings.force_n / settings.normal_stiffness_n_per_m / settings.approach_speed_m_s + 1.0;
    double waited = 0, settled = 0;
    while (waited < timeout && run.last_force() < 0.5 * settings.force_n) {
      if (!run.cycle()) return false;
      waited += session.period_s();
    }
    so.contact_found = run.last_force() >= 0.5 * settings.force_n;
    if (so.contact_found) {
      for (double t = 0; t < kSettleTimeoutS && settled < kSettleHoldS; t += session.period_s()) {
        if (!run.cycle()) return false;
        settled = std::abs(run.last_force() - settings.force_n) < kSettleBandN ? settled + session.period_s() : 0;
      }
      run.begin_stroke();
      run.set_brushing(&so);
      loop.follow_path(st.brush);
      if (!run.cycle()) return false;
      const double t0 = run.t();
      while (!loop.trajectory_done()) {
        publish(k, (run.t() - t0) / std::max(st.brush->duration_s(), 1e-9));
        if (!run.cycle()) return false;
      }
      run.set_brushing(nullptr);
      run.lines(so, std::isfinite(loop.notch_status().centre_hz) ? loop.notch_status().centre_hz : 24.6);
    } else {
      // Nothing within reach: up and on to the next stroke (its way there starts from above).
      say("stroke " + std::to_string(k + 1) + ": no surface within reach; skipped");
      loop.submit_settings(free);
      loop.move_to(st.lift, limits);
      if (!run.until_done()) return false;
      planned_done += st.duration_s();
      publish(k, 1);
      return true;
    }
    loop.submit_settings(free);
    loop.follow_path(st.retreat);
    if (!run.until_done() || !settle()) return false;  // the next move from the tool where it is sent
    so.completed = so.contact_found;
    so.coverage_after = coverage.fraction();
    planned_done += st.duration_s();
    publish(k, 1);
    return true;
  };

  // From wherever the arm is to above the first touch (or stroke); then the touches, one after the
  // other, the shoe located and the strokes planned again where it is, and the strokes: one
  // sequence, so that a stop in any part of it resumes from the touch or stroke it interrupted.
  loop.move_to(plan.entry, limits);
  const bool entered = run.until_done();
  const int probes = static_cast<int>(plan.probes.size()), items = probes + static_cast<int>(plan.strokes.size());
  int k = 0;
  bool resuming = false;
  if (!entered) out.stopped_in = 0;
  while (entered && k < items) {
    const bool probing = k < probes;
    const Stroke& item = probing ? plan.probes[k] : current->strokes[k - probes];
    if (probing ? touch(k, resuming) : brush_stroke(k - probes, resuming)) {
      ++k;
      resuming = false;
      if (k == probes && probes > 0 && !locate()) break;
      continue;
    }
    run.set_brushing(nullptr);
    out.stopped_in = probing ? 0 : k - probes;
    if (run.aborted() || session.ended() || !hooks.resume_after_stop) break;
    // Held under the latched stop (the brush off in its cycle); the operator acknowledges, then is
    // asked whether to resume from this touch or stroke. A request made while stopped is never kept.
    const std::string where = probing ? "touch " + std::to_string(k + 1) + " locating the shoe"
                                      : "stroke " + std::to_string(k - probes + 1);
    say("stopped in " + where + ": " + to_string(run.reason()) + "; acknowledge to resume");
    bool acknowledged = false;
    while (!acknowledged) {
      if (hooks.should_abort && hooks.should_abort()) break;
      if (!run.record_cycle()) break;
      acknowledged = !loop.stopped();
    }
    if (!acknowledged) break;
    loop.submit_settings(free);
    Question resume;
    resume.kind = Question::Kind::ResumeCleaning;
    resume.activity = "clean-shoe";
    resume.brush_on = !probing;  // the touches keep the brush still
    resume.target = item.approach->front();
    resume.pose = probing ? 0 : k - probes;
    resume.poses = static_cast<int>(plan.strokes.size());
    resume.touch = probing ? k : -1;
    resume.touches = probes;
    resume.text = "Resume the cleaning from " + where + " (" + item.name + ")";
    if (!session.ask(resume, hooks.should_abort, &why)) {
      run.clear_reason();
      out.why = ActivityNote::not_resumed(why);
      break;
    }
    run.clear_reason();
    ++out.resumes;
    if (!probing) out.strokes[k - probes] = StrokeOutcome{};
    // Off the surface first, straight out along the normal it pressed on, then straight up to the
    // height of the way over the start, then over the start: a joint move from mid-stroke to the start
    // would sweep the bristles through the shoe (the console's resume test stopped in contact tripped
    // the force limit within a second), and so may one from beside the shoe, low, to above the start
    // when the shoe's top lies between (a stop late in an arch's half, on the shoe's side).
    {
      const Eigen::Vector3d n = loop.task_frame().col(2);
      Pose out_pose = forward_kinematics(session.robot(), session.state().q_rad).flange;
      out_pose.translation() += 0.05 * n;
      Pose up_pose = out_pose;
      up_pose.translation().z() =
          std::max(out_pose.translation().z(), forward_kinematics(session.robot(), item.lift).flange.translation().z());
      loop.submit_settings(free);
      bool left = true;
      for (const Pose* p : {&out_pose, &up_pose}) {
        if (p == &up_pose && (up_pose.translation() - out_pose.translation()).norm() < 0.005) break;
        loop.move_linear(*p);
        if (!run.until_done() || !settle()) {
          left = false;
          break;
        }
      }
      if (!left) {
        if (loop.stopped() && !session.ended()) continue;  // stopped again: acknowledge, asked again
        out.why = run.reason();  // the way out refused (or the link gone): the run ends here
        break;
      }
    }
    resuming = true;
  }
  out.completed = k == items;
  out.aborted = run.aborted();
  if (!out.completed && out.why.empty()) out.why = run.reason().empty() ? ActivityNote::with(C::Ended) : run.reason();
  out.reason = to_string(out.why);
  if (out.completed) out.stopped_in = -1;

  // Back to what the session ran before.
  loop.request_brush(false);
  loop.submit_settings(before);
  loop.set_force_limit(limit_before);
  loop.set_reference_offset(Eigen::Vector3d::Zero());
  if (!session.ended()) run.record_cycle();
  recorder.stop();
  out.samples = recorder.samples_written();
  out.drops = recorder.drops();
  out.truth = run.truth();
  out.normal_force_rms_error_n = run.rms_error();
  out.max_contact_force_n = run.max_force();
  out.coverage = coverage.fraction();
  out.duration_s = run.t();
  for (const auto& st : out.strokes) {
    out.max_limit_cycle_p2p_n = std::max(out.max_limit_cycle_p2p_n, st.limit_cycle_p2p_n);
    out.max_brush_line_p2p_n = std::max(out.max_brush_line_p2p_n, st.brush_line_p2p_n);
  }

  nlohmann::ordered_json j;
  j["activity"] = "clean-shoe";
  j["completed"] = out.completed;
  j["aborted"] = out.aborted;
  if (!out.completed) j["reason"] = out.reason;
  j["force_n"] = settings.force_n;
  j["figures_from"] = out.truth ? "physics (contact_n)" : "controller estimate";
  j["normal_force_rms_error_n"] = nan_to_null_safe(out.normal_force_rms_error_n);
  j["max_contact_force_n"] = out.max_contact_force_n;
  double lost = 0;
  for (const auto& st : out.strokes) lost += st.lost_contact_s;
  j["lost_contact_s"] = lost;
  j["coverage"] = out.coverage;
  j["limit_cycle_p2p_n"] = out.max_limit_cycle_p2p_n;
  j["brush_line_p2p_n"] = out.max_brush_line_p2p_n;
  nlohmann::ordered_json regions;
  for (int r = 1; r < kShoeRegions; ++r) regions[to_string(static_cast<ShoeRegion>(r))] = coverage.fraction(static_cast<ShoeRegion>(r));
  j["coverage_by_region"] = regions;
  j["duration_s"] = out.duration_s;
  j["estimated_s"] = plan.estimated_s;
  if (out.locate_tried) {
    nlohmann::ordered_json l;
    l["found"] = out.fix.ok;
    if (!out.fix.ok) l["why"] = to_string(out.fix.why);
    l["shift_m"] = {out.fix.shift_m.x(), out.fix.shift_m.y(), out.fix.shift_m.z()};
    l["yaw_deg"] = out.fix.yaw_rad * 180 / kPi;
    l["rms_residual_mm"] = 1000 * out.fix.rms_residual_m;
    l["worst_residual_mm"] = 1000 * out.fix.worst_residual_m;
    l["touches_found"] = out.touches_found;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (std::size_t i = 0, used = 0; i < plan.probes.size() && i < out.touch_travel_m.size(); ++i) {
      nlohmann::ordered_json t;
      t["name"] = plan.probes[i].name;
      const bool met = std::isfinite(out.touch_travel_m[i]);
      t["travel_mm"] = met ? 1000 * out.touch_travel_m[i] : std::nan("");
      t["residual_mm"] = met && used < out.fix.residuals_m.size() ? 1000 * out.fix.residuals_m[used++] : std::nan("");
      list.push_back(t);
    }
    l["touches"] = list;
    j["located"] = l;
  }
  j["resumes"] = out.resumes;
  nlohmann::ordered_json strokes = nlohmann::ordered_json::array();
  for (const auto& st : out.strokes) {
    nlohmann::ordered_json s;
    s["name"] = st.name;
    s["region"] = to_string(st.region);
    s["completed"] = st.completed;
    s["contact_s"] = st.contact_s;
    s["lost_contact_s"] = st.lost_contact_s;
    s["normal_force_rms_error_n"] = st.contact_s > 0 ? st.normal_force_rms_error_n : std::nan("");
    s["max_contact_force_n"] = st.max_contact_force_n;
    s["coverage_after"] = st.coverage_after;
    s["limit_cycle_p2p_n"] = st.limit_cycle_p2p_n;
    s["brush_line_p2p_n"] = st.brush_line_p2p_n;
    strokes.push_back(s);
  }
  j["strokes"] = strokes;
  j["samples"] = out.samples;
  j["drops"] = out.drops;
  out.summary = j;
  write_text_file_atomically(out_dir + "/summary.json", json_text(j) + "\n", &error);
  if (hooks.render) out.figures = hooks.render(out_dir, coverage, shoe_in_base, &out.figure_error);
  write_text_file_atomically(out_dir + "/report.md", report_md(out, settings, out.figures), &error);
  return out;
}

}  // namespace capek
