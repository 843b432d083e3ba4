// Thesis 9.1: simulated deflections x_d → Θ_d through J⁺ computed each cycle from Θ_m → the
// deflection the robot really makes. The deflection is commanded as the wrench K·x_d added to the
// estimate, so x_d = K⁻¹F is exactly the commanded one and the loop's own J⁺ does the conversion.
#include <cmath>

#include "analysis/spectrum.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"

namespace capek {
namespace {

struct Level {
  int axis;
  double xd_m;
  double t0, t1;  // the averaging window: the level's last part
};

class JacobianCheck : public Procedure {
 public:
  std::string name() const override { return "jacobian-check"; }
  std::string summary() const override {
    return "thesis 9.1: deflections x_d in steps along each axis through J⁺; the measured deflection's error vs |x_d|";
  }
  std::string thesis_section() const override { return "9.1"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    return {{"axes", K::Texts, 0, 0, {"x", "y", "z"}, "axes, in turn"},
            {"deflections_m", K::Numbers, -0.1, 0.1, {}, "the steps of x_d along each axis [m]"},
            {"mode", K::Text, 0, 0, {"thesis", "robust"}, "the controller mode"},
            {"stiffness_n_per_m", K::Number, 100, 10000, {}, "K, translations"},
            {"hold_s", K::Number, 0.3, 30, {}, "each level [s]"},
            {"average_s", K::Number, 0.05, 5, {}, "the level's last part averaged [s]"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_jacobian_check_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::Flange; }
  JointVector start_pose(const Params&) const override { return pose_or_throw("P3"); }
  ControllerSettings settings(const Params& p, const ControllerSettings& base) const override {
    return thesis_gains(base, p.text("mode") == "thesis" ? ComplianceMode::Thesis : ComplianceMode::Robust,
                        p.number("stiffness_n_per_m"));
  }

  double planned_s(const Params& p, const RobotDescription&) const override {
    const double per_axis = (static_cast<double>(p.numbers("deflections_m").size()) + 1) * p.number("hold_s");
    return static_cast<double>(p.texts("axes").size()) * per_axis;
  }

  void run(ExperimentContext& ctx) override {
    const Params& p = ctx.params();
    const double k = p.number("stiffness_n_per_m"), hold = p.number("hold_s");
    for (const auto& a : p.texts("axes")) {
      const int axis = a[0] - 'x';
      ctx.progress({RunPhase::Code::Axis, a});
      for (double xd : p.numbers("deflections_m")) {
        Wrench w = Wrench::Zero();
        w[axis] = k * xd;
        ctx.loop().set_injected_wrench(w);
        const double t0 = ctx.now();
        if (!ctx.run_for(hold)) return;
        levels_.push_back({axis, xd, t0 + hold - p.number("average_s"), ctx.now()});
      }
      ctx.loop().set_injected_wrench(Wrench::Zero());
      if (!ctx.run_for(hold)) return;
    }
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& js, std::vector<ReportRow>& report) override {
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    double worst = 0;
    for (const auto& l : levels_) {
      Eigen::Vector3d measured = Eigen::Vector3d::Zero(), computed = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        measured[c] =
            mean(ctx.column([c](const Sample& s) { return s.flange_p_m[c] - s.reference_p_m[c]; }, l.t0, l.t1));
        computed[c] = mean(ctx.column([c](const Sample& s) { return s.deflection[c]; }, l.t0, l.t1));
      }
      Eigen::Vector3d xd = Eigen::Vector3d::Zero();
      xd[l.axis] = l.xd_m;
      const double error = (measured - xd).norm();
      worst = std::max(worst, error);
      levels.push_back({{"axis", std::string(1, "xyz"[l.axis])},
                        {"xd_m", l.xd_m},
                        {"measured_m", json_numbers(measured)},
                        {"computed_m", json_numbers(computed)},
                        {"error_m", error},
                        {"relative_error", error / std::abs(l.xd_m)}});
      errors_.push_back({l.axis, std::abs(l.xd_m), error});
      report.push_back({std::string("|x_d| = ") + fmt(std::abs(l.xd_m), "m") + " along " + "xyz"[l.axis] +
                            ": error of the measured deflection",
                        fmt(1e3 * error, "mm"), "good enough; grows with |x_d|"});
    }
    js["levels"] = std::move(levels);
    js["worst_error_m"] = worst;
    report.push_back({"worst error", fmt(1e3 * worst, "mm"), "Jacobian conversion error 0.1 mm (9.4)"});
  }

  // Figure 9.1: the error against |x_d| per axis; and the deflections in time, commanded and made.
  std::vector<PlotSpec> plots(const ExperimentContext&) const override {
    PlotSpec error{"jacobian_error.png",
                   "9.1: error of the measured deflection vs |x_d|",
                   "|x_d| [mm]",
                   "error [mm]",
                   {},
                   0,
                   {},
                   {}};
    for (int axis = 0; axis < 3; ++axis) {
      PlotSeries s;
      s.label = std::string("along ") + "xyz"[axis];
      s.markers = true;
      for (const auto& e : errors_)
        if (e.axis == axis) {
          s.xs.push_back(1e3 * e.xd_abs_m);
          s.ys.push_back(1e3 * e.error_m);
        }
      if (!s.xs.empty()) error.series.push_back(s);
    }
    error.references = {{"thesis: J conversion error 0.1 mm", 0.1, false}};
    PlotSpec time{"jacobian_deflection.png",
                  "9.1: deflection x_d commanded and measured",
                  "t [s]",
                  "deflection [mm]",
                  {},
                  0,
                  {},
                  {}};
    for (int axis = 0; axis < 3; ++axis) {
      const std::string a(1, "xyz"[axis]);
      time.series.push_back(column_series("x_d," + a + " commanded", "xd" + a + "_m", -INFINITY, INFINITY, 1e3));
      PlotSeries m = column_series("p" + a + " − r" + a + " measured", "p" + a + "_m", -INFINITY, INFINITY, 1e3);
      m.y_minus = "r" + a + "_m";
      time.series.push_back(m);
    }
    return {error, time};
  }

 private:
  struct Error {
    int axis;
    double xd_abs_m, error_m;
  };
  std::vector<Level> levels_;
  std::vector<Error> errors_;  // evaluate()'s, for the plot
};

}  // namespace

std::unique_ptr<Procedure> make_jacobian_check() {
  return std::make_unique<JacobianCheck>();
}

}  // namespace capek
