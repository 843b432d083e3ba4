// Thesis 9.5: an operator pushes the flange along each axis both ways; the regulator should
// follow the deflection it computes. On the simulated cell the pushes come from a scripted
// profile (SimulatedCell::set_push, a ramp up, a hold, a ramp down); on the robot the operator
// pushes when the progress says so.
#include <cmath>

#include "analysis/spectrum.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"
#include "sim/simulated_cell.hpp"

namespace capek {
namespace {

struct Push {
  int axis;
  double sign;
  double t0, t1;  // the push's hold, where following is judged
};

class RealForce : public Procedure {
 public:
  std::string name() const override { return "real-force"; }
  std::string summary() const override {
    return "thesis 9.5: pushes on the flange along each axis both ways (scripted on the simulated cell); the "
           "deflection following the wrench";
  }
  std::string thesis_section() const override { return "9.5"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    return {{"axes", K::Texts, 0, 0, {"x", "y", "z"}, "axes, in turn"},
            {"push_n", K::Number, 1, 100, {}, "the scripted push's force [N]"},
            {"ramp_s", K::Number, 0.01, 5, {}, "the push's rise and fall [s]"},
            {"push_s", K::Number, 0.2, 30, {}, "the push held [s]"},
            {"release_s", K::Number, 0.2, 30, {}, "released, between pushes [s]"},
            {"mode", K::Text, 0, 0, {"thesis", "robust"}, "the controller mode"},
            {"stiffness_n_per_m", K::Number, 100, 10000, {}, "K, translations"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_real_force_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::Flange; }
  JointVector start_pose(const Params&) const override { return pose_or_throw("P4"); }
  ControllerSettings settings(const Params& p, const ControllerSettings& base) const override {
    return thesis_gains(base, p.text("mode") == "thesis" ? ComplianceMode::Thesis : ComplianceMode::Robust,
                        p.number("stiffness_n_per_m"));
  }

  double planned_s(const Params& p, const RobotDescription&) const override {
    const double push = 2 * p.number("ramp_s") + p.number("push_s") + p.number("release_s");
    return p.number("release_s") + 2.0 * static_cast<double>(p.texts("axes").size()) * push;
  }

  void run(ExperimentContext& ctx) override {
    const Params& p = ctx.params();
    const double f = p.number("push_n"), ramp = p.number("ramp_s"), hold = p.number("push_s");
    if (!ctx.run_for(p.number("release_s"))) return;
    for (const auto& a : p.texts("axes"))
      for (double sign : {1.0, -1.0}) {
        const int axis = a[0] - 'x';
        ctx.progress({RunPhase::Code::PushFlange, a, {}, sign > 0 ? 1 : -1});
        const double t0 = ctx.now();
        const bool ok = ctx.run_for(2 * ramp + hold, [&](double t) {
          if (!ctx.cell()) return;
          const double s = t - t0;
          const double level = std::clamp(std::min(s / ramp, (2 * ramp + hold - s) / ramp), 0.0, 1.0);
          Wrench w = Wrench::Zero();
          w[axis] = sign * f * level;
          ctx.cell()->set_push(w);
        });
        if (ctx.cell()) ctx.cell()->set_push(Wrench::Zero());
        if (!ok) return;
        pushes_.push_back({axis, sign, t0 + ramp + 0.5 * hold, t0 + ramp + hold});
        if (!ctx.run_for(p.number("release_s"))) return;
      }
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& js, std::vector<ReportRow>& report) override {
    nlohmann::ordered_json pushes = nlohmann::ordered_json::array();
    for (const auto& u : pushes_) {
      const int a = u.axis;
      const auto measured =
          ctx.column([a](const Sample& s) { return s.flange_p_m[a] - s.reference_p_m[a]; }, u.t0, u.t1);
      const auto computed = ctx.column([a](const Sample& s) { return s.deflection[a]; }, u.t0, u.t1);
      const auto force = ctx.column([a](const Sample& s) { return s.wrench_ctrl[a]; }, u.t0, u.t1);
      const auto raw = ctx.column([a](const Sample& s) { return s.wrench_raw[a]; }, u.t0, u.t1);
      std::vector<double> diff(measured.size());
      for (std::size_t i = 0; i < diff.size(); ++i) diff[i] = measured[i] - computed[i];
      const std::string dir = std::string(u.sign > 0 ? "+" : "−") + "xyz"[a];
      pushes.push_back({{"direction", dir},
                        {"force_n", mean(force)},
                        {"force_raw_std_n", stddev(raw)},
                        {"computed_deflection_m", mean(computed)},
                        {"measured_deflection_m", mean(measured)},
                        {"following_error_rms_m", rms(diff)}});
      report.push_back(
          {"push " + dir + ": F, computed / measured deflection",
           fmt(mean(force), "N") + ", " + fmt(1e3 * mean(computed), "mm") + " / " + fmt(1e3 * mean(measured), "mm"),
           "the regulator follows the computed deflection"});
      report.push_back({"push " + dir + ": following error (rms)", fmt(1e3 * rms(diff), "mm"), "—"});
    }
    js["pushes"] = std::move(pushes);
  }

  // Figure 9.5: the wrench the controller used, and the deflection it computed beside the one measured.
  std::vector<PlotSpec> plots(const ExperimentContext&) const override {
    PlotSpec wrench{"real_force_wrench.png",
                    "9.5: the pushes: flange force (tool-compensated)",
                    "t [s]",
                    "force [N]",
                    {},
                    0,
                    {},
                    {}};
    PlotSpec deflection{
        "real_force_deflection.png", "9.5: deflection following the pushes", "t [s]", "deflection [mm]", {}, 0, {}, {}};
    for (int a = 0; a < 3; ++a) {
      const std::string x(1, "xyz"[a]);
      wrench.series.push_back(column_series("f_" + x, "fc" + x + "_n", -INFINITY, INFINITY));
      deflection.series.push_back(column_series("x_d," + x + " computed", "xd" + x + "_m", -INFINITY, INFINITY, 1e3));
      PlotSeries m = column_series("p" + x + " − r" + x + " measured", "p" + x + "_m", -INFINITY, INFINITY, 1e3);
      m.y_minus = "r" + x + "_m";
      deflection.series.push_back(m);
    }
    return {wrench, deflection};
  }

 private:
  std::vector<Push> pushes_;
};

}  // namespace

std::unique_ptr<Procedure> make_real_force() {
  return std::make_unique<RealForce>();
}

}  // namespace capek
