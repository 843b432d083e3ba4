// Thesis 9.6: the brush motor on at P5 — the noise it puts into the measured wrench and the
// offset it shifts — then the brush on the shoe, where the slow z axis did not follow.
#include <algorithm>
#include <cmath>

#include "analysis/spectrum.hpp"
#include "capek/resources/embedded.hpp"
#include "experiments/procedures.hpp"
#include "sim/simulated_cell.hpp"

namespace capek {
namespace {

class BrushNoise : public Procedure {
 public:
  std::string name() const override { return "brush-noise"; }
  std::string summary() const override {
    return "thesis 9.6: brush motor on/off at P5; noise frequency, mean/std per axis, offset shift; then contact "
           "with the shoe";
  }
  std::string thesis_section() const override { return "9.6"; }
  std::vector<ParamSpec> spec() const override {
    using K = ParamSpec::Kind;
    ParamSpec contact{"contact_pose_rad", K::Numbers, -3.1, 3.1, {}, "the brush on the shoe's vamp"};
    contact.multiple = 7;
    return {{"on_s", K::Number, 0.5, 60, {}, "motor on at [s]"},
            {"off_s", K::Number, 1, 120, {}, "motor off at [s], after on_s + 1"},
            {"after_s", K::Number, 0.2, 60, {}, "recorded after switching off [s]"},
            {"spinup_s", K::Number, 0, 5, {}, "left out after switching on [s]"},
            {"stiffness_n_per_m", K::Number, 100, 10000, {}, "K, translations (K_p scaled by K/1000)"},
            {"mode", K::Text, 0, 0, {"thesis", "robust"}, "the controller mode"},
            contact,
            {"contact_s", K::Number, 0, 60, {}, "the brush running on the shoe [s]; 0 skips the contact"}};
  }
  std::string_view default_yaml() const override { return resources::builtin_experiment_brush_noise_yaml(); }
  ToolMount tool(const Params&) const override { return ToolMount::Brush; }
  bool uses_brush(const Params&) const override { return true; }
  JointVector start_pose(const Params&) const override { return pose_or_throw("P5"); }
  ControllerSettings settings(const Params& p, const ControllerSettings& base) const override {
    return thesis_gains(base, p.text("mode") == "thesis" ? ComplianceMode::Thesis : ComplianceMode::Robust,
                        p.number("stiffness_n_per_m"));
  }

  double planned_s(const Params& p, const RobotDescription& robot) const override {
    const double on = p.number("on_s"), off = std::max(p.number("off_s"), on + 1);
    double t = off + p.number("after_s");
    if (p.number("contact_s") > 0) {
      JointVector q;
      for (int j = 0; j < kJoints; ++j) q[j] = p.numbers("contact_pose_rad")[j];
      t += planned_move_s(robot, start_pose(p), q, 0.05, 0.5) + p.number("contact_s") + 0.3;
    }
    return t;
  }

  void run(ExperimentContext& ctx) override {
    const Params& p = ctx.params();
    on_ = p.number("on_s");
    off_ = std::max(p.number("off_s"), on_ + 1);
    t_begin_ = ctx.now();
    ctx.progress({RunPhase::Code::MotorOff});
    if (!ctx.run_for(on_)) return;
    ctx.progress({RunPhase::Code::MotorOn});
    ctx.set_brush(true);
    if (!ctx.run_for(off_ - on_)) return;
    ctx.set_brush(false);
    ctx.progress({RunPhase::Code::MotorOff});
    if (!ctx.run_for(p.number("after_s"))) return;
    noise_done_ = true;
    if (p.number("contact_s") <= 0) return;
    JointVector q;
    for (int j = 0; j < kJoints; ++j) q[j] = p.numbers("contact_pose_rad")[j];
    ctx.progress({RunPhase::Code::OntoShoe});
    if (!ctx.move_to(q, 0.05, 0.5)) return;
    ctx.set_brush(true);
    contact_t0_ = ctx.now() + 0.5;  // after the spin-up
    ctx.progress({RunPhase::Code::BrushingShoe});
    if (!ctx.run_for(p.number("contact_s"), [&](double t) {
          if (ctx.cell() && t >= contact_t0_) contact_force_.push_back(ctx.cell()->brush_contact_force().norm());
        }))
      return;
    ctx.set_brush(false);
    contact_t1_ = ctx.now();
    ctx.run_for(0.3);
  }

  void evaluate(const ExperimentContext& ctx, nlohmann::ordered_json& js, std::vector<ReportRow>& report) override {
    const double rate = 1.0 / ctx.period_s();
    const double t_on = t_begin_ + on_ + ctx.params().number("spinup_s"), t_off = t_begin_ + off_;
    const double before0 = t_begin_ + std::min(1.0, 0.5 * on_);
    auto raw = [](int a) { return [a](const Sample& s) { return s.wrench_raw[a]; }; };
    SpectralPeak peak;
    if (noise_done_) peak = dominant_peak(amplitude_spectrum(ctx.column(raw(0), t_on, t_off), rate), 2, rate / 2 - 0.5);
    js["noise_frequency_hz"] = peak.frequency_hz;
    js["noise_rpm"] = 60 * peak.frequency_hz;
    report.push_back({"noise frequency",
                      fmt(peak.frequency_hz, "Hz") + " (" + fmt(60 * peak.frequency_hz, "rpm", 4) + ")",
                      "24.6 Hz (1476 rpm)"});
    const double thesis_mean[3] = {1.376, 0.06, 0.5746}, thesis_std[3] = {0.052, 0.002, 0.021};
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (int a = 0; a < 3; ++a) {
      const auto on = noise_done_ ? ctx.column(raw(a), t_on, t_off) : std::vector<double>{};
      const auto off = ctx.column(raw(a), before0, t_begin_ + on_);
      const SpectralPeak pa =
          on.size() >= 16 && std::isfinite(peak.frequency_hz)
              ? dominant_peak(amplitude_spectrum(on, rate), peak.frequency_hz - 1, peak.frequency_hz + 1)
              : SpectralPeak{};
      const double shift = mean(on) - mean(off);
      axes.push_back({{"axis", std::string(1, "xyz"[a])},
                      {"on_mean_n", mean(on)},
                      {"on_std_n", stddev(on)},
                      {"off_mean_n", mean(off)},
                      {"off_std_n", stddev(off)},
                      {"offset_shift_n", shift},
                      {"noise_amplitude_n", pa.amplitude}});
      const std::string an = std::string("f_") + "xyz"[a];
      report.push_back({an + " motor on: |mean − motor off| / std",
                        fmt(std::abs(shift), "N") + " / " + fmt(stddev(on), "N"),
                        fmt(thesis_mean[a], "N") + " / " + fmt(thesis_std[a], "N")});
      report.push_back({an + " noise amplitude at the noise frequency", fmt(pa.amplitude, "N"), "—"});
    }
    js["axes"] = std::move(axes);
    // In contact: does z follow its computed deflection?
    nlohmann::ordered_json contact = nlohmann::ordered_json::object();
    if (std::isfinite(contact_t1_)) {
      auto col = [&](auto f) { return ctx.column(f, contact_t0_, contact_t1_); };
      const auto measured = col([](const Sample& s) { return s.flange_p_m[2] - s.reference_p_m[2]; });
      const auto computed = col([](const Sample& s) { return s.deflection[2]; });
      const auto fz = col([](const Sample& s) { return s.wrench_ctrl[2]; });
      std::vector<double> diff(measured.size());
      for (std::size_t i = 0; i < diff.size(); ++i) diff[i] = measured[i] - computed[i];
      contact = {{"fz_mean_n", mean(fz)},
                 {"fz_std_n", stddev(fz)},
                 {"contact_force_mean_n", mean(contact_force_)},
                 {"z_computed_m", mean(computed)},
                 {"z_measured_m", mean(measured)},
                 {"z_following_error_rms_m", rms(diff)}};
      report.push_back({"on the shoe: f_z mean / std", fmt(mean(fz), "N") + " / " + fmt(stddev(fz), "N"), "—"});
      report.push_back({"on the shoe: z computed / measured deflection",
                        fmt(1e3 * mean(computed), "mm") + " / " + fmt(1e3 * mean(measured), "mm"),
                        "z did not follow its computed deflection"});
      report.push_back({"on the shoe: z following error (rms)", fmt(1e3 * rms(diff), "mm"), "—"});
      if (!contact_force_.empty())
        report.push_back({"on the shoe: contact force (simulated cell)", fmt(mean(contact_force_), "N"), "—"});
    }
    js["contact"] = std::move(contact);
  }

  // Figure 9.6: f_x, f_y, f_z around the motor switching on, and their spectrum while it runs.
  std::vector<PlotSpec> plots(const ExperimentContext& ctx) const override {
    const double t_switch = t_begin_ + on_, t_on = t_switch + ctx.params().number("spinup_s"), t_off = t_begin_ + off_;
    PlotSpec time{"brush_noise_force.png",
                  "9.6: flange force around the brush motor switching on (P5)",
                  "t − t_motor_on [s]",
                  "force [N]",
                  {},
                  0,
                  {},
                  {}};
    PlotSpec spectrum{"brush_noise_spectrum.png",
                      "9.6: spectrum of the flange force, motor on",
                      "f [Hz]",
                      "amplitude [N]",
                      PlotSpec::Kind::Spectrum,
                      0,
                      {},
                      {}};
    for (int a = 0; a < 3; ++a) {
      const std::string c = std::string("f") + "xyz"[a] + "_n", label = std::string("f_") + "xyz"[a];
      PlotSeries s = column_series(label, c, t_switch - 1, std::min(t_switch + 2, t_off));
      s.x_origin = t_switch;
      time.series.push_back(s);
      if (noise_done_) spectrum.series.push_back(column_series(label, c, t_on, t_off));
    }
    spectrum.references = {{"thesis: 24.6 Hz", 24.6, true}};
    std::vector<PlotSpec> out{time};
    if (noise_done_) out.push_back(spectrum);
    return out;
  }

 private:
  double on_ = 0, off_ = 0, t_begin_ = 0;
  bool noise_done_ = false;
  double contact_t0_ = NAN, contact_t1_ = NAN;
  std::vector<double> contact_force_;
};

}  // namespace

std::unique_ptr<Procedure> make_brush_noise() {
  return std::make_unique<BrushNoise>();
}

}  // namespace capek
