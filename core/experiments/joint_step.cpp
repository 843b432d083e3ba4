// Thesis 9.3: the joint-1 step response at P1 (least loaded) and P2 (most loaded).
#include <cmath>

#include "analysis/spectrum.hpp"
#include "analysis/step_metrics.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"

namespace capek {
namespace {

struct PoseStep {
  std::string pose;
  double t_step = NAN;               // record time of the step
  std::vector<double> t, u, q, tau;  // after the lead-in, relative to the start value
  StepMetrics m;
  int order = 0;
  SpectralPeak ringing;
};

class JointStep : public Procedure {
 public:
  std::string name() const override { return "joint-step"; }
  std::string summary() const override {
    return "thesis 9.3: 0.017 rad step on one joint at P1 and P2; rise/settling time, overshoot, oscillation, model "
           "order";
  }
  std::string thesis_section() const override { return "9.3"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    return {{"poses", K::Texts, 0, 0, {"P1", "P2", "P3", "P4", "P5"}, "the poses, in turn"},
            {"joint", K::Number, 1, 7, {}, "the stepped joint, 1–7"},
            {"step_rad", K::Number, -0.0171, 0.0171, {}, "the step: at most one period's travel at v_max"},
            {"lead_s", K::Number, 0.05, 5, {}, "holding before the step [s]"},
            {"record_s", K::Number, 0.2, 10, {}, "recorded after the step [s]"},
            {"max_order", K::Number, 1, 12, {}, "the highest model order tried"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_joint_step_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::None; }
  JointVector start_pose(const Params& p) const override { return pose_or_throw(p.texts("poses").front()); }

  double planned_s(const Params& p, const RobotDescription& robot) const override {
    double t = 0;
    JointVector from = start_pose(p);
    for (const auto& pose : p.texts("poses")) {
      const JointVector q0 = pose_or_throw(pose);
      t += planned_move_s(robot, from, q0) + p.number("lead_s") + p.number("record_s") + 0.5;
      from = q0;
    }
    return t;
  }

  // The step is one period's travel at most: the loop refuses more (ControlLoop::step_to), so a
  // run at another period is refused here, before anything moves, with the limit named.
  // (The figures as fmt() writes them: 3 significant digits, 4 for the limit and v_max; all finite here.)
  Phrase check(const Params& p, const RobotDescription& robot, double period_s) const override {
    const int j = static_cast<int>(p.number("joint")) - 1;
    const double step = std::abs(p.number("step_rad"));
    const double limit = ControlLoop::step_limit_rad(robot.joints[j], period_s);
    if (step <= limit) return {};
    return {
        CAPEK_PHRASE("experiment", "step_rad: %1 rad on A%2 is above v_max·T = %3 rad at a period of %4 ms (%5 rad/s)"),
        {Phrase::Arg::g(step, 3), j + 1, Phrase::Arg::g(limit, 4), Phrase::Arg::g(period_s * 1e3, 3),
         Phrase::Arg::g(robot.joints[j].velocity_max_rad_s, 4)}};
  }

  void run(ExperimentContext& ctx) override {
    const Params& p = ctx.params();
    const int j = static_cast<int>(p.number("joint")) - 1;
    ctx.loop().set_compliance(false);  // the servo alone, as in the thesis
    for (const auto& pose : p.texts("poses")) {
      const JointVector q0 = pose_or_throw(pose);
      ctx.progress({RunPhase::Code::ToPose, pose});
      if (!ctx.move_to(q0)) return;
      PoseStep s;
      s.pose = pose;
      steps_.push_back(s);
      // A step the planned trajectory would smooth: the loop commands the joints themselves.
      if (!ctx.step_to(q0) || !ctx.run_for(p.number("lead_s"))) return;
      JointVector q1 = q0;
      q1[j] += p.number("step_rad");
      steps_.back().t_step = ctx.now();
      if (!ctx.step_to(q1) || !ctx.run_for(p.number("record_s"))) return;
      // Back by the same step, then a move (to where it is) gives the loop its trajectory back.
      if (!ctx.step_to(q0) || !ctx.run_for(0.5)) return;
      if (!ctx.move_to(q0, 0.3, 0)) return;
    }
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& js, std::vector<ReportRow>& report) override {
    const Params& p = ctx.params();
    const int j = static_cast<int>(p.number("joint")) - 1;
    const double lead = p.number("lead_s"), len = p.number("record_s");
    for (auto& s : steps_) {
      if (!std::isfinite(s.t_step)) continue;
      const auto t = ctx.times_in(s.t_step - lead, s.t_step + len);
      const auto q = ctx.column([j](const Sample& x) { return x.q_rad[j]; }, s.t_step - lead, s.t_step + len);
      const auto u = ctx.column([j](const Sample& x) { return x.qc_rad[j]; }, s.t_step - lead, s.t_step + len);
      const auto tau = ctx.column([j](const Sample& x) { return x.tau_m_nm[j]; }, s.t_step, s.t_step + len);
      if (q.empty()) continue;
      const double q0 = q.front();
      for (std::size_t i = 0; i < q.size(); ++i) {
        s.t.push_back(t[i] - s.t_step);
        s.q.push_back(q[i] - q0);
        s.u.push_back(u[i] - q0);
      }
      s.tau = tau;
      StepMetricsOptions o;
      o.settling_band_fraction = 0.02;
      s.m = step_metrics(s.t, s.q, 0.0, o);
      s.order = fitted_model_order(s.t, s.u, s.q, static_cast<int>(p.number("max_order")));
      // The ringing shows in the joint's torque (the position hardly moves): its strongest line.
      if (tau.size() >= 16) s.ringing = dominant_peak(amplitude_spectrum(tau, 1.0 / ctx.period_s()), 2, 50);
    }
    // Pose dependence: the largest difference between the responses, sample by sample.
    double diff = NAN;
    if (steps_.size() >= 2 && !steps_[0].q.empty() && !steps_[1].q.empty()) {
      diff = 0;
      for (std::size_t i = 0; i < std::min(steps_[0].q.size(), steps_[1].q.size()); ++i)
        diff = std::max(diff, std::abs(steps_[0].q[i] - steps_[1].q[i]));
    }
    js["joint"] = j + 1;
    js["step_rad"] = p.number("step_rad");
    js["pose_difference_rad"] = diff;
    nlohmann::ordered_json poses = nlohmann::ordered_json::array();
    for (const auto& s : steps_) {
      poses.push_back({{"pose", s.pose},
                       {"valid", s.m.valid},
                       {"rise_time_s", s.m.rise_time_10_90},
                       {"time_constant_s", s.m.time_constant_63},
                       {"settling_time_s", s.m.settling_time},
                       {"overshoot", s.m.overshoot},
                       {"final_value_rad", s.m.measured_final_value},
                       {"oscillation_frequency_hz", s.ringing.frequency_hz},
                       {"oscillation_amplitude_nm", s.ringing.amplitude},
                       {"model_order", s.order}});
      const std::string at = " at " + s.pose;
      report.push_back({"rise time 10–90 %" + at, fmt(s.m.rise_time_10_90, "s"), "—"});
      report.push_back({"settling time (2 %)" + at, fmt(s.m.settling_time, "s"), "reaches the target asymptotically"});
      report.push_back({"overshoot" + at, fmt(100 * s.m.overshoot, "%"), "none (asymptotic)"});
      report.push_back({"dominant oscillation (τ_m" + std::to_string(j + 1) + ")" + at,
                        fmt(s.ringing.frequency_hz, "Hz") + ", " + fmt(s.ringing.amplitude, "N·m"),
                        s.pose == "P2" ? "50 Hz" : "—"});
      report.push_back({"fitted model order" + at, std::to_string(s.order), "above 2"});
    }
    js["poses"] = std::move(poses);
    report.push_back({"largest difference P1/P2", fmt(diff, "rad"), "the response depends on the pose"});
  }

  // Figure 9.3: per pose the measured joint against its command, then the poses overlaid.
  std::vector<PlotSpec> plots(const ExperimentContext& ctx) const override {
    const Params& p = ctx.params();
    const int j = static_cast<int>(p.number("joint"));
    const std::string jn = std::to_string(j), lead = "t − t_step [s]", dq = "Δq" + jn + " from the pose [mrad]";
    const double t_lead = p.number("lead_s"), len = p.number("record_s");
    std::vector<PlotSpec> out;
    PlotSpec both{
        "joint_step_poses.png", "9.3: joint " + jn + " step response, poses compared", lead, dq, {}, 0, {}, {}};
    for (const auto& s : steps_) {
      if (!std::isfinite(s.t_step)) continue;
      const double q0 = pose_or_throw(s.pose)[j - 1];
      auto series = [&](const std::string& label, const std::string& column) {
        PlotSeries c = column_series(label, column, s.t_step - t_lead, s.t_step + len, 1e3);
        c.x_origin = s.t_step;
        c.y_origin = q0;
        return c;
      };
      PlotSpec one{"joint_step_" + s.pose + ".png", "9.3: joint " + jn + " step at " + s.pose, lead, dq, {}, 0, {}, {}};
      one.series = {series("q_c" + jn + " commanded", "qc" + jn + "_rad"),
                    series("q" + jn + " measured", "q" + jn + "_rad")};
      one.references = {{"step " + fmt(1e3 * p.number("step_rad"), "mrad"), 1e3 * p.number("step_rad"), false}};
      out.push_back(one);
      both.series.push_back(series("q" + jn + " at " + s.pose, "q" + jn + "_rad"));
    }
    if (both.series.size() > 1) {
      both.references = out.front().references;
      out.push_back(both);
    }
    return out;
  }

 private:
  std::vector<PoseStep> steps_;
};

}  // namespace

std::unique_ptr<Procedure> make_joint_step() {
  return std::make_unique<JointStep>();
}

}  // namespace capek
