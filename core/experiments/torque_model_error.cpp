// Thesis 9.2: the unloaded robot runs trajectory T1; τ_ext should be 0 and is not (model errors).
#include <algorithm>
#include <cmath>

#include "analysis/spectrum.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"

namespace capek {
namespace {

struct Window {
  bool rest;
  double t0, t1;
};

class TorqueModelError : public Procedure {
 public:
  std::string name() const override { return "torque-model-error"; }
  std::string summary() const override {
    return "thesis 9.2: trajectory T1 without a tool; τ_ext per joint at rest and in motion, and its spectral peaks";
  }
  std::string thesis_section() const override { return "9.2"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    ParamSpec waypoints{"waypoints_rad", K::Numbers, -3.1, 3.1, {}, "T1's rests, 7 joints each, in order"};
    waypoints.multiple = 7;
    return {waypoints,
            {"velocity_fraction", K::Number, 0.01, 0.5, {}, "of v_max, every move"},
            {"rest_s", K::Number, 0.3, 30, {}, "each rest [s]"},
            {"settle_s", K::Number, 0, 5, {}, "left out of the rest statistics after arriving [s]"},
            {"peaks", K::Number, 1, 8, {}, "spectral peaks reported per joint"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_torque_model_error_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::None; }
  JointVector start_pose(const Params& p) const override { return waypoint(p, 0); }

  double planned_s(const Params& p, const RobotDescription& robot) const override {
    const std::size_t n = p.numbers("waypoints_rad").size() / 7;
    double t = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) t += planned_move_s(robot, waypoint(p, i - 1), waypoint(p, i), p.number("velocity_fraction"), 0);
      t += p.number("rest_s");
    }
    return t;
  }

  void run(ExperimentContext& ctx) override {
    const Params& p = ctx.params();
    ctx.loop().set_compliance(false);  // the trajectory alone: nothing may react to the errors measured
    const std::size_t n = p.numbers("waypoints_rad").size() / 7;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) {
        const double t0 = ctx.now();
        ctx.progress({RunPhase::Code::TrajectoryMove, {}, {}, 1, static_cast<int>(i)});
        if (!ctx.move_to(waypoint(p, i), p.number("velocity_fraction"), 0)) return;
        windows_.push_back({false, t0, ctx.now()});
      }
      const double t0 = ctx.now();
      if (!ctx.run_for(p.number("rest_s"))) return;
      windows_.push_back({true, t0 + p.number("settle_s"), ctx.now()});
    }
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& js, std::vector<ReportRow>& report) override {
    const Params& p = ctx.params();
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (int j = 0; j < kJoints; ++j) {
      auto tau = [j](const Sample& s) { return s.tau_ext_nm[j]; };
      std::vector<double> rest, motion, longest;
      std::vector<double> rest_means;
      for (const auto& w : windows_) {
        const auto v = ctx.column(tau, w.t0, w.t1);
        (w.rest ? rest : motion).insert((w.rest ? rest : motion).end(), v.begin(), v.end());
        if (w.rest && !v.empty()) rest_means.push_back(mean(v));
        if (!w.rest && v.size() > longest.size()) longest = v;
      }
      // The spectrum of the longest motion, where the dynamic model error lives.
      std::vector<SpectralPeak> pk;
      if (longest.size() >= 16)
        pk = peaks(amplitude_spectrum(longest, 1.0 / ctx.period_s()), static_cast<int>(p.number("peaks")), 1.0,
                   1.0 / (2 * ctx.period_s()), 2.0);
      nlohmann::ordered_json peak_list = nlohmann::ordered_json::array();
      std::string peak_text;
      for (const auto& q : pk) {
        peak_list.push_back({{"frequency_hz", q.frequency_hz}, {"amplitude_nm", q.amplitude}});
        if (!peak_text.empty()) peak_text.append(", ");
        peak_text.append(fmt(q.frequency_hz, "Hz")).append(" (").append(fmt(q.amplitude, "N·m", 2)).append(")");
      }
      joints.push_back({{"joint", j + 1},
                        {"rest_mean_nm", mean(rest)},
                        {"rest_std_nm", stddev(rest)},
                        {"rest_pose_means_nm", json_numbers(rest_means)},
                        {"motion_mean_nm", mean(motion)},
                        {"motion_std_nm", stddev(motion)},
                        {"peaks", std::move(peak_list)}});
      const std::string jn = "τ_ext" + std::to_string(j + 1);
      report.push_back({jn + " at rest: mean / std", fmt(mean(rest), "N·m") + " / " + fmt(stddev(rest), "N·m"),
                        "non-zero offsets (static model error)"});
      report.push_back({jn + " in motion: mean / std", fmt(mean(motion), "N·m") + " / " + fmt(stddev(motion), "N·m"),
                        "noise (dynamic model error)"});
      report.push_back({jn + " spectral peaks in motion", peak_text.empty() ? "—" : peak_text, "8 Hz and 17 Hz"});
    }
    js["joints"] = std::move(joints);
    int rests = 0, moves = 0;
    for (const auto& w : windows_) (w.rest ? rests : moves)++;
    js["rests"] = rests;
    js["moves"] = moves;
  }

  // Figure 9.2: τ_ext of every joint over T1, and its spectrum over the longest motion.
  std::vector<PlotSpec> plots(const ExperimentContext& ctx) const override {
    PlotSpec time{
        "torque_model_tau_ext.png", "9.2: τ_ext per joint along T1 (no tool)", "t [s]", "τ_ext [N·m]", {}, 0, {}, {}};
    PlotSpec spectrum{"torque_model_spectrum.png",
                      "9.2: spectrum of τ_ext during the longest motion",
                      "f [Hz]",
                      "amplitude [N·m]",
                      PlotSpec::Kind::Spectrum,
                      std::min(60.0, 0.5 / ctx.period_s()),
                      {},
                      {}};
    const Window longest = longest_window();
    for (int j = 1; j <= kJoints; ++j) {
      const std::string c = "tau_ext" + std::to_string(j) + "_nm", label = "τ_ext" + std::to_string(j);
      time.series.push_back(column_series(label, c, -INFINITY, INFINITY));
      if (longest.t1 > longest.t0) spectrum.series.push_back(column_series(label, c, longest.t0, longest.t1));
    }
    spectrum.references = {{"thesis: 8 Hz", 8, true}, {"thesis: 17 Hz", 17, true}};
    std::vector<PlotSpec> out{time};
    if (!spectrum.series.empty()) out.push_back(spectrum);
    return out;
  }

 private:
  // The motion evaluate() takes the spectrum of: the longest.
  Window longest_window() const {
    Window best{false, 0, 0};
    for (const auto& w : windows_)
      if (!w.rest && w.t1 - w.t0 > best.t1 - best.t0) best = w;
    return best;
  }
  static JointVector waypoint(const Params& p, std::size_t i) {
    JointVector q;
    for (int j = 0; j < kJoints; ++j) q[j] = p.numbers("waypoints_rad")[7 * i + j];
    return q;
  }
  std::vector<Window> windows_;
};

}  // namespace

std::unique_ptr<Procedure> make_torque_model_error() {
  return std::make_unique<TorqueModelError>();
}

}  // namespace capek
