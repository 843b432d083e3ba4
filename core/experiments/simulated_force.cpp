#include "experiments/simulated_force.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/step_metrics.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"
#include "experiments/runner.hpp"

namespace capek {
namespace {

constexpr const char* kStepNames[4] = {"0→+F", "+F→0", "0→−F", "−F→0"};

struct ForceCase {
  std::string name;  // "thesis-1000"
  ControllerSettings settings;
  int axis = 0;
  double t_start = 0;  // record time of the case's first cycle
  std::vector<StepResult> steps;
};

// The force profile of one case: 0 (lead-in), +F, 0, −F, 0, each level held; the displacement
// of the flange from its reference along the axis is what the loop made of it.
bool run_case(ExperimentContext& ctx, ForceCase& c, const SimulatedForceParams& p) {
  c.t_start = ctx.now();
  const double levels[5] = {0, p.force_n, 0, -p.force_n, 0};
  const double starts[5] = {0, p.lead_in_s, p.lead_in_s + p.hold_s, p.lead_in_s + 2 * p.hold_s,
                            p.lead_in_s + 3 * p.hold_s};
  const double end_s = p.lead_in_s + 4 * p.hold_s;
  int level = -1;
  // One cycle past end_s too: the last level's window includes its end.
  return ctx.run_for(end_s + 0.5 * ctx.period_s(), [&](double t) {
    const double now = t - c.t_start;
    int want = 0;
    for (int k = 0; k < 5; ++k)
      if (now + 1e-9 >= starts[k]) want = k;
    if (want != level) {
      level = want;
      Wrench w = Wrench::Zero();
      w[c.axis] = levels[level];
      ctx.loop().set_injected_wrench(w);
    }
  });
}

// Metrics of each transition of the case that was fully recorded.
void evaluate_case(const ExperimentContext& ctx, ForceCase& c, const SimulatedForceParams& p) {
  std::vector<double> t, d;
  for (std::size_t i = 0; i < ctx.samples().size(); ++i) {
    const double now = ctx.times()[i] - c.t_start;
    if (now < -1e-9 || now > p.lead_in_s + 4 * p.hold_s + 1e-6) continue;
    t.push_back(now);
    const Sample& s = ctx.samples()[i];
    d.push_back(s.flange_p_m[c.axis] - s.reference_p_m[c.axis]);
  }
  const double levels[5] = {0, p.force_n, 0, -p.force_n, 0};
  const double k = c.settings.stiffness[c.axis];
  c.steps.clear();
  for (int step = 0; step < 4; ++step) {
    const double t0 = p.lead_in_s + step * p.hold_s;
    const double t1 = t0 + p.hold_s;
    StepResult r;
    r.step = kStepNames[step];
    r.expected_m = levels[step + 1] / k;
    // Recorded to its end, give or take a cycle (a message lost or a time stamped late); a window
    // that stops short is reported as not evaluable, not dropped (issue 15 lost "−F→0" so).
    // Its last 5 % may be missing (a loop held up at the very end: its next state, periods later,
    // is past the end): the settled value is judged over more than that.
    if (t.empty() || t.back() < t1 - std::max(1.5 * ctx.period_s(), 0.05 * p.hold_s)) {
      r.deflection_m = r.time_constant_s = r.overshoot = NAN;
      r.settled = r.evaluable = false;
      c.steps.push_back(r);
      continue;
    }
    std::vector<double> ts, ys;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0 - 0.5 && t[i] <= t1 + 1e-9) {
        ts.push_back(t[i]);
        ys.push_back(d[i]);
      }
    StepMetricsOptions o;
    o.settling_band_fraction = 0.05;
    o.settling_band_min = 2e-4;
    const StepMetrics m = step_metrics(ts, ys, t0, o);
    r.deflection_m = m.measured_final_value;
    r.time_constant_s = m.time_constant_63;
    r.overshoot = m.overshoot;
    r.settled = m.settled;
    c.steps.push_back(r);
  }
}

// The thesis's time constants (9.4) for a case and step, NaN where it gives none.
double thesis_tau(const ForceCase& c, int step) {
  if (c.settings.mode != ComplianceMode::Thesis) return NAN;
  const bool up = step == 0, down = step == 2;
  if (!up && !down) return NAN;
  if (std::abs(c.settings.stiffness[c.axis] - 1000) < 1e-9) return std::array<double, 3>{0.66, 0.27, 0.66}[c.axis];
  if (std::abs(c.settings.stiffness[c.axis] - 500) < 1e-9) {
    const double plus[3] = {1.28, 0.50, 0.13}, minus[3] = {1.46, 0.54, 0.13};
    return up ? plus[c.axis] : minus[c.axis];
  }
  return NAN;
}

class SimulatedForce : public Procedure {
 public:
  SimulatedForce() = default;
  // One fixed case: run_simulated_force's.
  SimulatedForce(const ControllerSettings& s, const SimulatedForceParams& p) : fixed_(s), fixed_params_(p) {}

  std::string name() const override { return "simulated-force"; }
  std::string summary() const override {
    return "thesis 9.4: ±F simulated along each axis at P3, K = 1000 and 500 (halved gains), both modes; 63 % "
           "time constants";
  }
  std::string thesis_section() const override { return "9.4"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    return {{"axes", K::Texts, 0, 0, {"x", "y", "z"}, "axes, in turn"},
            {"cases",
             K::Texts,
             0,
             0,
             {"thesis-1000", "thesis-500", "robust-1000", "robust-500"},
             "mode-K: translational stiffness K [N/m]; thesis mode's K_p scaled by K/1000"},
            {"force_n", K::Number, 0.1, 100, {}, "the simulated force [N]"},
            {"hold_s", K::Number, 0.5, 60, {}, "each level [s]"},
            {"lead_in_s", K::Number, 0.1, 10, {}, "before the first step [s]"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_simulated_force_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::Flange; }  // the extended flange, no brush
  JointVector start_pose(const Params&) const override { return pose_or_throw("P3"); }
  ControllerSettings settings(const Params& p, const ControllerSettings& base) const override {
    if (fixed_) return *fixed_;
    return case_settings(p.texts("cases").front(), base);
  }

  double planned_s(const Params& p, const RobotDescription&) const override {
    const SimulatedForceParams f = fixed_ ? fixed_params_ : force_params(p);
    const double one = f.lead_in_s + 4 * f.hold_s;
    if (fixed_) return one;
    return static_cast<double>(p.texts("cases").size() * p.texts("axes").size()) * one;
  }

  void run(ExperimentContext& ctx) override {
    if (fixed_) {
      cases_.push_back({"fixed", *fixed_, fixed_params_.axis, 0, {}});
      run_case(ctx, cases_.back(), fixed_params_);
      return;
    }
    const SimulatedForceParams p = force_params(ctx.params());
    const ControllerSettings base = ctx.loop().settings();  // case_settings rewrites what differs
    for (const auto& name : ctx.params().texts("cases"))
      for (const auto& axis : ctx.params().texts("axes")) {
        ForceCase c{name, case_settings(name, base), axis[0] - 'x', 0, {}};
        if (!ctx.submit_settings(c.settings)) return;
        ctx.progress({RunPhase::Code::Case, name, axis});
        cases_.push_back(c);
        if (!run_case(ctx, cases_.back(), p)) return;
      }
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& j, std::vector<ReportRow>& report) override {
    const SimulatedForceParams p = fixed_ ? fixed_params_ : force_params(ctx.params());
    nlohmann::ordered_json cases = nlohmann::ordered_json::array();
    for (auto& c : cases_) {
      evaluate_case(ctx, c, p);
      nlohmann::ordered_json steps = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < c.steps.size(); ++i) {
        const StepResult& s = c.steps[i];
        steps.push_back({{"step", s.step},
                         {"deflection_m", s.deflection_m},
                         {"expected_m", s.expected_m},
                         {"time_constant_s", s.time_constant_s},
                         {"overshoot", s.overshoot},
                         {"settled", s.settled},
                         {"evaluable", s.evaluable},
                         {"thesis_time_constant_s", thesis_tau(c, static_cast<int>(i))}});
      }
      cases.push_back({{"case", c.name},
                       {"mode", to_string(c.settings.mode)},
                       {"axis", std::string(1, "xyz"[c.axis])},
                       {"force_n", p.force_n},
                       {"stiffness_n_per_m", c.settings.stiffness[c.axis]},
                       {"steps", std::move(steps)}});
    }
    j["cases"] = std::move(cases);
    // The report side by side: one row per axis and step, every case beside the others.
    for (int axis = 0; axis < 3; ++axis)
      for (int step = 0; step < 4; ++step) {
        std::string tau, deflection, thesis;
        for (const auto& c : cases_) {
          if (c.axis != axis || step >= static_cast<int>(c.steps.size())) continue;
          const StepResult& s = c.steps[static_cast<std::size_t>(step)];
          const char* sep = tau.empty() ? "" : "; ";
          const char* none = "not evaluable (not recorded to its end)";
          tau.append(sep).append(c.name).append(" ").append(s.evaluable ? fmt(s.time_constant_s, "s") : none);
          deflection.append(sep).append(c.name).append(" ").append(s.evaluable ? fmt(1e3 * s.deflection_m, "mm") : none);
          if (std::isfinite(thesis_tau(c, step)))
            thesis.append(thesis.empty() ? "" : "; ").append(c.name).append(" ").append(fmt(thesis_tau(c, step), "s"));
        }
        if (tau.empty()) continue;
        const std::string what = std::string(1, "xyz"[axis]) + " " + kStepNames[step];
        report.push_back({what + ": τ63", tau, thesis.empty() ? "—" : thesis});
        report.push_back(
            {what + ": deflection", deflection, step % 2 == 0 ? "F/K: 25 mm at K = 1000, 50 mm at K = 500" : "0"});
      }
  }

  const std::vector<ForceCase>& cases() const { return cases_; }

  // Figure 9.4: per axis, the measured deflection of every case against the time since its start,
  // with ±F/K for each stiffness.
  std::vector<PlotSpec> plots(const ExperimentContext& ctx) const override {
    const SimulatedForceParams p = fixed_ ? fixed_params_ : force_params(ctx.params());
    const double len = p.lead_in_s + 4 * p.hold_s;
    std::vector<PlotSpec> out;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string a(1, "xyz"[axis]);
      PlotSpec spec{"simulated_force_" + a + ".png",
                    "9.4: deflection along " + a + " under ±" + fmt(p.force_n, "N") + " simulated, per case",
                    "t − case start [s]",
                    "p" + a + " − r" + a + " [mm]",
                    {},
                    0,
                    {},
                    {}};
      std::vector<double> stiffnesses;
      for (const auto& c : cases_) {
        if (c.axis != axis) continue;
        PlotSeries s = column_series(c.name, "p" + a + "_m", c.t_start, c.t_start + len, 1e3);
        s.y_minus = "r" + a + "_m";
        s.x_origin = c.t_start;
        spec.series.push_back(s);
        const double k = c.settings.stiffness[axis];
        if (std::find(stiffnesses.begin(), stiffnesses.end(), k) == stiffnesses.end()) stiffnesses.push_back(k);
      }
      for (double k : stiffnesses) {
        spec.references.push_back({"+F/K, K = " + fmt(k, "N/m", 5), 1e3 * p.force_n / k, false});
        spec.references.push_back({"−F/K, K = " + fmt(k, "N/m", 5), -1e3 * p.force_n / k, false});
      }
      if (!spec.series.empty()) out.push_back(spec);
    }
    return out;
  }

 private:
  static SimulatedForceParams force_params(const Params& p) {
    SimulatedForceParams f;
    f.force_n = p.number("force_n");
    f.hold_s = p.number("hold_s");
    f.lead_in_s = p.number("lead_in_s");
    return f;
  }
  static ControllerSettings case_settings(const std::string& name, const ControllerSettings& base) {
    const auto dash = name.find('-');
    const ComplianceMode mode = name.substr(0, dash) == "thesis" ? ComplianceMode::Thesis : ComplianceMode::Robust;
    return thesis_gains(base, mode, std::stod(name.substr(dash + 1)));
  }

  std::optional<ControllerSettings> fixed_;
  SimulatedForceParams fixed_params_;
  std::vector<ForceCase> cases_;
};

}  // namespace

std::unique_ptr<Procedure> make_simulated_force() {
  return std::make_unique<SimulatedForce>();
}

SimulatedForceResult run_simulated_force(Session& session, const ControllerSettings& settings, const ToolDescription& tool,
                                         const SimulatedForceParams& p, const std::string& out_dir, RunMeta meta,
                                         const std::function<bool()>& should_abort) {
  SimulatedForce procedure(settings, p);
  std::string error;
  const auto params = experiment_params(procedure, {}, &error);
  SimulatedForceResult result;
  if (!params) {
    result.aborted = true;
    result.abort_reason = error;
    return result;
  }
  ExperimentHooks hooks;
  hooks.should_abort = should_abort;
  const ExperimentOutcome o = run_experiment(procedure, *params, session, tool, out_dir, std::move(meta), hooks);
  result.completed = o.completed;
  result.aborted = o.aborted || o.refused;
  result.abort_reason = o.reason;
  result.samples = o.samples;
  result.drops = o.drops;
  if (!procedure.cases().empty()) result.steps = procedure.cases().front().steps;
  return result;
}

}  // namespace capek
