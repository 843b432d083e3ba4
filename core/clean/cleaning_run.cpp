#include "clean/cleaning_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "analysis/spectrum.hpp"
#include "clean/shoe_registration.hpp"
#include "record/recorder.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

constexpr double kSettleBandN = 1.5;        // the force has settled on the reference within this …
constexpr double kSettleHoldS = 0.3;        // … for this long, before the brushing part starts
constexpr double kSettleTimeoutS = 2.0;     // or after this long anyway
constexpr double kCoverageToleranceM = 0.004;  // how far beyond the roller's radius the bristles reach
constexpr double kTouchN = 0.5;             // a normal force above this is a touch (coverage)

// One run's cycling, recording and bookkeeping.
class Run {
 public:
  Run(Session& session, const CleaningHooks& hooks, Recorder& recorder, CoverageGrid& coverage, const Pose& shoe,
      const RollerGeometry& roller, double force_n, const Pose& expected_shoe, double standoff)
      : session_(session), hooks_(hooks), recorder_(recorder), coverage_(coverage), shoe_inv_(shoe.inverse()),
        roller_(roller), force_n_(force_n), registration_(expected_shoe.translation()), standoff_(standoff) {}

  // One cycle recorded on the run's time base; false once the link has ended.
  bool record_cycle() {
    const bool linked = session_.cycle();
    Sample s = session_.sample();
    s.t_s = t_;
    t_ += session_.period_s();
    recorder_.push(s);
    account(s);
    if (learn_) register_shoe(s);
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
      reason_ = "link ended: " + session_.link_error();
      return false;
    }
    if (session_.loop().stopped()) {
      if (reason_.empty()) reason_ = "stopped: " + latched_stop_text(session_.loop());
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
      reason_ = "motion refused: " + session_.loop().last_move_refusal();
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
  void set_pressing(bool on) { pressing_ = on; }
  void set_learning(bool on) { learn_ = on; }
  const ShoeRegistration& registration() const { return registration_; }

  double t() const { return t_; }
  bool aborted() const { return aborted_; }
  const std::string& reason() const { return reason_; }
  void clear_reason() { reason_.clear(); }
  bool truth() const { return truth_; }
  double max_force() const { return max_force_; }
  double rms_error() const { return contact_n_ > 0 ? std::sqrt(sq_error_ / contact_n_) : std::nan(""); }
  double contact_s() const { return contact_n_ * session_.period_s(); }
  double last_force() const { return last_force_; }

 private:
  // While pressing and near the reference force: how far the surface is from where the plan has it,
  // along the task frame's normal (the reference runs the standoff outside it), into the estimate of
  // where the shoe is; the reference follows that estimate, filtered over 0.5 s.
  void register_shoe(const Sample& s) {
    ControlLoop& loop = session_.loop();
    if (pressing_ && loop.admittance().in_contact() && std::abs(measured_force(s) - force_n_) < 0.3 * force_n_) {
      const Eigen::Vector3d n = loop.task_frame().col(2);
      registration_.add(s.flange_p_m, n, (s.flange_p_m - s.reference_p_m).dot(n) + standoff_);
    }
    if (loop.stopped()) {
      offset_.setZero();  // the loop forgot it (hold_here); it is learnt in again after a resume
      return;
    }
    const Eigen::Vector3d target = registration_.displacement_at(s.reference_p_m);
    offset_ += (target - offset_) * std::min(1.0, session_.period_s() / 0.5);
    loop.set_reference_offset(offset_);
  }

  void account(const Sample& s) {
    truth_ = std::isfinite(s.contact_n);
    const double f = normal_force(s);
    last_force_ = measured_force(s);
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
  std::string reason_;
  StrokeOutcome* brushing_ = nullptr;
  double max_force_ = 0, sq_error_ = 0, last_force_ = 0, stroke_sq_ = 0;
  std::vector<double> forces_;  // this stroke's brushing, for its spectral lines
  ShoeRegistration registration_;
  double standoff_;
  bool pressing_ = false, learn_ = false;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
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
  c.approach_speed_m_s = s.approach_speed_m_s;
  c.force_reference = {0, 0, pressing ? s.force_n : 0.0, 0, 0, 0};
  c.dead_band = {0, 0, 0, 0, 0, 0};
  return c;
}

CleaningOutcome run_cleaning(const CleaningPlan& plan, Session& session, const CleaningSettings& settings,
                             CoverageGrid& coverage, const Pose& shoe_in_base, const RollerGeometry& roller,
                             const std::string& out_dir, RunMeta meta, const CleaningHooks& hooks) {
  CleaningOutcome out;
  auto refuse = [&](const std::string& why) {
    out.refused = true;
    out.reason = why;
    return out;
  };
  ControlLoop& loop = session.loop();
  const RobotState& state = session.state();
  if (state.estop.any() || !state.drives_active() || state.safety != SafetyState::Normal)
    return refuse("a stop is latched (emergency stop or drives off): release and reset it first");
  if (loop.stopped()) return refuse("a stop is latched (" + latched_stop_text(loop) + "): acknowledge it first");
  if (plan.strokes.empty()) return refuse("the plan has no strokes");
  if (std::abs(plan.period_s - session.period_s()) > 1e-9) return refuse("the plan was made for another period");
  if (const auto p = settings.validate(); !p.empty()) return refuse("cleaning settings: " + p.front());
  const ControllerSettings before = loop.settings();
  const double limit_before = loop.force_limit();
  const ControllerSettings free = cleaning_controller(before, settings, false);
  const ControllerSettings press = cleaning_controller(before, settings, true);
  if (const auto p = press.validate(); !p.empty()) return refuse("controller: " + p.front());

  Question q;
  q.kind = Question::Kind::StartCleaning;
  q.activity = "clean-shoe";
  q.brush_on = true;
  q.target = plan.entry;  // where the arm goes first
  q.pose = 0;
  q.poses = static_cast<int>(plan.strokes.size());
  q.duration_s = plan.estimated_s;
  char text[200];
  std::snprintf(text, sizeof text, "Brush the shoe: %zu strokes, about %.0f s, pressing %.0f N, the brush running",
                plan.strokes.size(), plan.estimated_s, settings.force_n);
  q.text = text;
  std::string why;
  if (!session.ask(q, hooks.should_abort, &why)) return refuse(why);

  Recorder recorder;
  meta.fault_codes = fault_code_table();
  meta.controller_mode = "robust";
  meta.parameters.push_back({"force_n", settings.force_n});
  meta.parameters.push_back({"force_limit_n", settings.force_limit_n});
  meta.parameters.push_back({"stroke_speed_m_s", settings.stroke_speed_m_s});
  meta.parameters.push_back({"strokes", static_cast<double>(plan.strokes.size())});
  meta.extra.emplace_back("activity", "clean-shoe");
  std::string error;
  if (!recorder.start(out_dir, true, meta, &error)) return refuse("cannot record: " + error);

  Run run(session, hooks, recorder, coverage, shoe_in_base, roller, settings.force_n, plan.shoe_pose,
          settings.standoff_m);
  run.set_learning(settings.learn_shoe_pose);
  auto say = [&](const std::string& what) {
    if (hooks.progress) hooks.progress(what);
  };
  loop.submit_settings(free);
  loop.set_force_limit(settings.force_limit_n);
  loop.set_compliance(true);
  out.strokes.resize(plan.strokes.size());
  double planned_done = 0, strokes_s = 0;
  for (const Stroke& st : plan.strokes) strokes_s += st.duration_s();
  auto publish = [&](int k, double f) {
    if (!hooks.fraction) return;
    const double stroke_s = plan.strokes[k].duration_s();
    // Of the strokes' own time (the transfers between them are not counted, so the whole reaches 1).
    hooks.fraction(k, std::clamp(f, 0.0, 1.0),
                   std::clamp((planned_done + f * stroke_s) / std::max(strokes_s, 1e-9), 0.0, 1.0));
  };

  // One stroke: move to its approach, press, brush, retreat. False when the run was interrupted.
  auto brush_stroke = [&](int k, bool from_above) -> bool {
    const Stroke& st = plan.strokes[k];
    StrokeOutcome& so = out.strokes[k];
    so.name = st.name;
    so.region = st.region;
    say("stroke " + std::to_string(k + 1) + "/" + std::to_string(plan.strokes.size()) + ": " + st.name);
    loop.submit_settings(free);
    JointTrajectory::Limits limits;
    limits.velocity_fraction = 0.3;
    for (const JointVector& via : from_above ? std::vector<JointVector>{st.lift} : st.via) {
      loop.move_to(via, limits);
      if (!run.until_done()) return false;
    }
    loop.move_to(st.approach->front(), limits);
    if (!run.until_done() || !run.cycles(0.2)) return false;
    publish(k, 0);
    loop.request_brush(true);
    loop.follow_path(st.approach);  // the task frame onto the stroke's first normal
    if (!run.until_done()) return false;
    loop.submit_settings(press);
    run.set_pressing(true);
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
      run.set_pressing(false);
      say("stroke " + std::to_string(k + 1) + ": no surface within reach; skipped");
      loop.submit_settings(free);
      loop.move_to(st.lift, limits);
      if (!run.until_done()) return false;
      planned_done += st.duration_s();
      publish(k, 1);
      return true;
    }
    run.set_pressing(false);
    loop.submit_settings(free);
    loop.follow_path(st.retreat);
    if (!run.until_done()) return false;
    so.completed = so.contact_found;
    so.coverage_after = coverage.fraction();
    planned_done += st.duration_s();
    publish(k, 1);
    return true;
  };

  // From wherever the arm is to above the first stroke.
  JointTrajectory::Limits entry_limits;
  entry_limits.velocity_fraction = 0.3;
  loop.move_to(plan.entry, entry_limits);
  const bool entered = run.until_done();
  if (!entered) out.stopped_in = 0;
  int k = 0;
  bool resuming = false;
  while (entered && k < static_cast<int>(plan.strokes.size())) {
    if (brush_stroke(k, resuming)) {
      ++k;
      resuming = false;
      continue;
    }
    run.set_brushing(nullptr);
    out.stopped_in = k;
    if (run.aborted() || session.ended() || !hooks.resume_after_stop) break;
    // Held under the latched stop (the brush off in its cycle); the operator acknowledges, then is
    // asked whether to resume from this stroke. A request made while stopped is never kept.
    say("stopped in stroke " + std::to_string(k + 1) + ": " + run.reason() + "; acknowledge to resume");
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
    resume.brush_on = true;
    resume.target = plan.strokes[k].approach->front();
    resume.pose = k;
    resume.poses = static_cast<int>(plan.strokes.size());
    resume.text = "Resume the cleaning from stroke " + std::to_string(k + 1) + " (" + plan.strokes[k].name + ")";
    if (!session.ask(resume, hooks.should_abort, &why)) {
      run.clear_reason();
      out.reason = "not resumed: " + why;
      break;
    }
    run.clear_reason();
    ++out.resumes;
    out.strokes[k] = StrokeOutcome{};
    // Off the surface first, straight out along the normal it pressed on, then over the stroke's
    // start: a joint move from mid-stroke to the start would sweep the bristles through the shoe
    // (the console's resume test stopped in contact tripped the force limit within a second).
    {
      const Eigen::Vector3d n = loop.task_frame().col(2);
      Pose out_pose = forward_kinematics(session.robot(), session.state().q_rad).flange;
      out_pose.translation() += 0.05 * n;
      loop.submit_settings(free);
      loop.move_linear(out_pose);
      if (!run.until_done()) {
        if (loop.stopped() && !session.ended()) continue;  // stopped again: acknowledge, asked again
        out.reason = run.reason();  // the way out refused (or the link gone): the run ends here
        break;
      }
    }
    resuming = true;
  }
  out.completed = entered && k == static_cast<int>(plan.strokes.size());
  out.aborted = run.aborted();
  if (!out.completed && out.reason.empty()) out.reason = run.reason().empty() ? "ended" : run.reason();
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
  if (settings.learn_shoe_pose) {
    const Eigen::Vector3d found = run.registration().shift();
    j["shoe_found_shift_m"] = {found.x(), found.y(), found.z()};
    j["shoe_found_yaw_deg"] = run.registration().yaw_rad() * 180 / 3.14159265358979323846;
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
