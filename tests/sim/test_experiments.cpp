// The thesis experiments (core/experiments) run through the common runner on the simulated cell:
// each to completion, its metrics where the cell was built to put them; abort, refusal and the
// parameters' errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <unistd.h>

#include "experiments/runner.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json_value.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

struct Run {
  ExperimentOutcome outcome;
  JsonValue summary;
  std::string dir;
  std::unique_ptr<SimulatedCell> cell;
  ~Run() { std::filesystem::remove_all(dir); }
};

std::string out_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("capek_exp_" + std::to_string(getpid()) + "_" + name)).string();
}

// The CLI's path in code: defaults + overrides, the procedure's cell at its start pose, a runner.
std::unique_ptr<Run> run(const std::string& name, const std::vector<std::string>& overrides, ExperimentHooks hooks = {},
                         const std::function<void(SimulatedCell&)>& before = {}) {
  auto r = std::make_unique<Run>();
  auto procedure = make_procedure(name);
  EXPECT_TRUE(procedure) << name;
  if (!procedure) return r;
  std::string error;
  const auto params = experiment_params(*procedure, overrides, &error);
  EXPECT_TRUE(params) << error;
  if (!params) return r;
  const CellSettings cs = experiment_cell_settings(*procedure, *params, CellSettings::builtin());
  r->cell = SimulatedCell::create(RobotDescription::builtin(), cs, procedure->start_pose(*params), &error);
  EXPECT_TRUE(r->cell) << error;
  if (!r->cell) return r;
  if (before) before(*r->cell);
  SimLink link(*r->cell, false);
  r->dir = out_dir(name);
  std::filesystem::remove_all(r->dir);
  if (!hooks.confirm) hooks.confirm = [](const std::string&) { return true; };
  r->outcome = run_experiment(*procedure, *params, link, r->cell.get(), RobotDescription::builtin(),
                              ControllerSettings{}, experiment_tool(cs.tool), r->dir, RunMeta{}, hooks);
  if (const auto text = read_text_file(r->dir + "/summary.json"))
    if (auto v = JsonValue::parse(*text)) r->summary = std::move(*v);
  return r;
}

double num(const JsonValue& v) {
  return v.is_number() ? v.as_number() : NAN;
}

// Every run's output: a CSV in the sample format with the controller columns, meta.json naming
// the experiment and its parameters, summary.json, report.md.
void expect_valid_output(const Run& r, bool completed) {
  const CsvTable t = read_csv_file(r.dir + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(true));
  EXPECT_GT(t.row_count, 10u);
  EXPECT_EQ(static_cast<double>(t.row_count), num(r.summary["samples"]));
  const auto meta = JsonValue::parse(read_text_file(r.dir + "/meta.json").value_or(""));
  ASSERT_TRUE(meta.has_value());
  EXPECT_EQ((*meta)["experiment"].as_string(), r.summary["experiment"].as_string());
  EXPECT_GT((*meta)["parameters"].size(), 0u);
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["completed"].as_bool(), completed);
  EXPECT_EQ(r.summary["aborted"].as_bool(), !completed);
  EXPECT_EQ(num(r.summary["drops"]), 0);
  const std::string report = read_text_file(r.dir + "/report.md").value_or("");
  EXPECT_NE(report.find("| metric | this run | thesis |"), std::string::npos);
  EXPECT_EQ(report.find("ABORTED") != std::string::npos, !completed);
}

TEST(Experiments, RegistryNamesEveryThesisExperimentAndTheirDefaultsLoad) {
  const std::vector<std::string> expected = {"jacobian-check",  "torque-model-error", "joint-step",
                                             "simulated-force", "real-force",         "brush-noise"};
  EXPECT_EQ(experiment_names(), expected);
  for (const auto& n : expected) {
    auto p = make_procedure(n);
    ASSERT_TRUE(p) << n;
    std::string error;
    EXPECT_TRUE(experiment_params(*p, {}, &error)) << n << ": " << error;
  }
  EXPECT_FALSE(make_procedure("dance"));
}

// 9.1: the deflection the robot makes is the commanded one within a few millimetres, and the
// error grows with |x_d| (the Jacobian is linearised at the working point).
TEST(Experiments, JacobianCheckMeasuresTheDeflectionErrorPerStep) {
  auto r = run("jacobian-check", {"axes=x,z", "deflections_m=0.005,0.04", "hold_s=2.5"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& levels = r->summary["metrics"]["levels"];
  ASSERT_EQ(levels.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double xd = num(levels[i]["xd_m"]), e = num(levels[i]["error_m"]);
    std::printf("jacobian-check %s |x_d| %.3f m: error %.2f mm\n", levels[i]["axis"].as_string().c_str(), xd, 1e3 * e);
    EXPECT_LT(e, 0.1 * std::abs(xd) + 0.001);
  }
  EXPECT_GT(num(levels[1]["error_m"]), num(levels[0]["error_m"]));  // x: 40 mm worse than 5 mm
}

// 9.2: with no tool, τ_ext is not zero — offsets at rest from the controller model's error.
TEST(Experiments, TorqueModelErrorSeesTheModelsOffsetsAtRestAndNoiseInMotion) {
  auto r = run("torque-model-error", {"rest_s=1", "velocity_fraction=0.2"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& m = r->summary["metrics"];
  EXPECT_EQ(num(m["rests"]), 3);
  EXPECT_EQ(num(m["moves"]), 2);
  ASSERT_EQ(m["joints"].size(), 7u);
  double largest_offset = 0;
  for (std::size_t j = 0; j < 7; ++j) {
    const JsonValue& jj = m["joints"][j];
    EXPECT_GT(num(jj["rest_std_nm"]), 0) << j;
    EXPECT_GT(num(jj["motion_std_nm"]), 0) << j;
    EXPECT_EQ(jj["rest_pose_means_nm"].size(), 3u);
    EXPECT_EQ(jj["peaks"].size(), 2u) << j;
    largest_offset = std::max(largest_offset, std::abs(num(jj["rest_mean_nm"])));
  }
  EXPECT_GT(largest_offset, 0.05);  // N·m: the perturbed model of the cell
}

// 9.3: order above two, and the response depends on the pose.
TEST(Experiments, JointStepOrderAboveTwoAndPoseDependent) {
  auto r = run("joint-step", {"record_s=1.2"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& m = r->summary["metrics"];
  ASSERT_EQ(m["poses"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const JsonValue& p = m["poses"][i];
    std::printf("joint-step %s: rise %.3f s, settling %.3f s, overshoot %.1f %%, %.1f Hz, order %g\n",
                p["pose"].as_string().c_str(), num(p["rise_time_s"]), num(p["settling_time_s"]),
                100 * num(p["overshoot"]), num(p["oscillation_frequency_hz"]), num(p["model_order"]));
    EXPECT_GT(num(p["model_order"]), 2);
    EXPECT_NEAR(num(p["final_value_rad"]), 0.017, 2e-4);
    EXPECT_GT(num(p["rise_time_s"]), 0);
    EXPECT_LT(num(p["overshoot"]), 0.05);
  }
  EXPECT_GT(num(m["pose_difference_rad"]), 0.017 * 0.002);
  // The loaded pose rings harder.
  EXPECT_GT(num(m["poses"][1]["oscillation_amplitude_nm"]), num(m["poses"][0]["oscillation_amplitude_nm"]));
}

// 9.4 side by side: thesis mode within ±20 % of the thesis's τ, robust mode faster on every axis.
TEST(Experiments, SimulatedForceThesisModeMatchesAndRobustIsFasterOnEveryAxis) {
  auto r = run("simulated-force", {"hold_s=4", "cases=thesis-1000,robust-1000,thesis-500,robust-500"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& cases = r->summary["metrics"]["cases"];
  ASSERT_EQ(cases.size(), 12u);
  auto tau = [&](const std::string& name, const std::string& axis, std::size_t step) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (cases[i]["case"].as_string() == name && cases[i]["axis"].as_string() == axis)
        return num(cases[i]["steps"][step]["time_constant_s"]);
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double thesis[3] = {0.66, 0.27, 0.66};
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    for (std::size_t step : {0u, 2u}) {
      std::printf(
          "simulated-force %s step %zu: τ63 thesis-1000 %.3f, robust-1000 %.3f, thesis-500 %.3f, robust-500 "
          "%.3f s\n",
          axis.c_str(), step, tau("thesis-1000", axis, step), tau("robust-1000", axis, step),
          tau("thesis-500", axis, step), tau("robust-500", axis, step));
      EXPECT_NEAR(tau("thesis-1000", axis, step), thesis[a], 0.2 * thesis[a]) << axis << step;
      EXPECT_LT(tau("robust-1000", axis, step), tau("thesis-1000", axis, step)) << axis << step;
      EXPECT_LT(tau("robust-500", axis, step), tau("thesis-500", axis, step)) << axis << step;
    }
  }
}

// 9.5: the scripted pushes read back as the force, and the flange follows the computed deflection.
TEST(Experiments, RealForceFollowsTheScriptedPushes) {
  auto r = run("real-force", {"push_s=2", "release_s=1"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& pushes = r->summary["metrics"]["pushes"];
  ASSERT_EQ(pushes.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const JsonValue& p = pushes[i];
    const double sign = i % 2 == 0 ? 1 : -1;
    EXPECT_NEAR(num(p["force_n"]), sign * 15, 1.0) << p["direction"].as_string();
    EXPECT_NEAR(num(p["computed_deflection_m"]), sign * 0.015, 0.0015) << p["direction"].as_string();
    EXPECT_NEAR(num(p["measured_deflection_m"]), num(p["computed_deflection_m"]), 0.002) << p["direction"].as_string();
  }
}

// 9.6: the brush's 24.6 Hz, the offset shift, then the brush on the shoe.
TEST(Experiments, BrushNoiseAt24_6HzShiftsTheOffsetThenTouchesTheShoe) {
  auto r = run("brush-noise", {"on_s=2", "off_s=6", "after_s=0.5", "contact_s=1.5"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const JsonValue& m = r->summary["metrics"];
  std::printf("brush-noise: %.2f Hz, x shift %.3f N, contact force %.2f N\n", num(m["noise_frequency_hz"]),
              num(m["axes"][0]["offset_shift_n"]), num(m["contact"]["contact_force_mean_n"]));
  EXPECT_NEAR(num(m["noise_frequency_hz"]), 24.6, 0.3);
  EXPECT_GT(std::abs(num(m["axes"][0]["offset_shift_n"])), 0.15);
  EXPECT_GT(num(m["axes"][0]["noise_amplitude_n"]), 0.5);
  EXPECT_GT(num(m["contact"]["contact_force_mean_n"]), 1.0);  // the brush is on the shoe
}

// Every procedure's plan matches its run (its recorded length within 1 %, as README states), and the
// progress it gives the runner climbs from 0, never back, to 1 once the run has completed.
TEST(Experiments, ProgressClimbsToOneAndThePlanMatchesTheRun) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {"jacobian-check", {"axes=x", "deflections_m=0.01", "hold_s=0.5"}},
      {"torque-model-error", {"rest_s=0.3", "velocity_fraction=0.5"}},
      {"joint-step", {"poses=P1,P2", "lead_s=0.1", "record_s=0.3"}},
      {"simulated-force", {"cases=robust-1000", "axes=z", "hold_s=0.5", "lead_in_s=0.1"}},
      {"real-force", {"axes=x", "push_s=0.2", "release_s=0.2", "ramp_s=0.05"}},
      {"brush-noise", {"on_s=0.5", "off_s=1.5", "after_s=0.2", "contact_s=0.3"}}};
  for (const auto& [name, overrides] : runs) {
    std::vector<double> fractions;
    ExperimentHooks hooks;
    hooks.fraction = [&fractions](double f) { fractions.push_back(f); };
    auto r = run(name, overrides, hooks);
    ASSERT_TRUE(r->outcome.completed) << name << ": " << r->outcome.reason;
    ASSERT_GE(fractions.size(), 10u) << name;
    EXPECT_EQ(fractions.front(), 0.0) << name;
    EXPECT_EQ(fractions.back(), 1.0) << name;
    for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]) << name << " " << i;
    EXPECT_LE(fractions[fractions.size() - 2], 0.99) << name;  // below 1 until the run is over
    const auto procedure = make_procedure(name);
    const auto params = experiment_params(*procedure, overrides, nullptr);
    const double planned = procedure->planned_s(*params, RobotDescription::builtin());
    const double recorded = num(r->summary["samples"]) * ControllerSettings{}.period_s;
    std::printf("%s: planned %.3f s, recorded %.3f s (ratio %.4f), last fraction before 1: %.3f\n", name.c_str(),
                planned, recorded, recorded / planned, fractions[fractions.size() - 2]);
    EXPECT_NEAR(recorded / planned, 1.0, 0.01) << name;
  }
  // Aborted: it never reaches 1.
  std::vector<double> fractions;
  ExperimentHooks hooks;
  int cycles = 0;
  hooks.should_abort = [&] { return ++cycles > 100; };
  hooks.fraction = [&fractions](double f) { fractions.push_back(f); };
  auto r = run("simulated-force", {"cases=thesis-1000", "axes=x", "hold_s=1"}, hooks);
  EXPECT_TRUE(r->outcome.aborted);
  ASSERT_FALSE(fractions.empty());
  EXPECT_LT(fractions.back(), 0.5);
}

// Stopped at any moment: the robot holds, the output is whole and says it was aborted.
TEST(Experiments, AnAbortedRunHoldsAndLeavesAValidMarkedOutput) {
  int cycles = 0;
  ExperimentHooks hooks;
  hooks.should_abort = [&] { return ++cycles > 250; };  // 2.5 s: during the first case's +F level
  auto r = run("simulated-force", {"cases=thesis-1000", "axes=x"}, hooks);
  EXPECT_FALSE(r->outcome.completed);
  EXPECT_TRUE(r->outcome.aborted);
  EXPECT_NE(r->outcome.reason.find("aborted"), std::string::npos) << r->outcome.reason;
  expect_valid_output(*r, false);
  EXPECT_NE(r->summary["abort_reason"].as_string().find("aborted"), std::string::npos);
  // What was recorded is kept: about the 2.5 s plus the hold after the stop.
  EXPECT_NEAR(num(r->summary["samples"]), 261, 5);
  // The robot holds: the last recorded cycles do not move.
  const CsvTable t = read_csv_file(r->dir + "/samples.csv");
  ASSERT_TRUE(t.ok());
  const auto q1 = std::find(t.names.begin(), t.names.end(), "q1_rad") - t.names.begin();
  const auto& col = t.columns[static_cast<std::size_t>(q1)];
  EXPECT_LT(std::abs(col.back() - col[col.size() - 3]), 1e-5);
}

TEST(Experiments, RefusesWhileAStopIsLatchedOrWithoutConfirmation) {
  // Pressed and released again: the cabinet stays stopped until reset, and so does the run.
  auto r = run("joint-step", {}, {}, [](SimulatedCell& c) {
    RobotCommand hold;
    hold.q_rad = c.state().q_commanded_rad;
    c.set_estop(EStopSource::SmartPad, true);
    c.step(hold);
    c.set_estop(EStopSource::SmartPad, false);
    c.step(hold);
  });
  EXPECT_TRUE(r->outcome.refused);
  EXPECT_NE(r->outcome.reason.find("stop is latched"), std::string::npos) << r->outcome.reason;
  EXPECT_FALSE(std::filesystem::exists(r->dir));
  ExperimentHooks latched;
  latched.latched_stop = [] { return std::string("software stop"); };
  auto l = run("joint-step", {}, latched);
  EXPECT_TRUE(l->outcome.refused);
  EXPECT_NE(l->outcome.reason.find("software stop"), std::string::npos) << l->outcome.reason;
  EXPECT_FALSE(std::filesystem::exists(l->dir));
  std::string asked;
  ExperimentHooks no;
  no.confirm = [&](const std::string& plan) {
    asked = plan;
    return false;
  };
  auto d = run("joint-step", {}, no);
  EXPECT_TRUE(d->outcome.refused);
  EXPECT_NE(asked.find("joint-step"), std::string::npos) << asked;
  EXPECT_FALSE(std::filesystem::exists(d->dir));
}

TEST(ExperimentParams, ErrorsNameFileLineColumnAndKeyPath) {
  const std::vector<ParamSpec> spec = {{"step_rad", ParamSpec::Kind::Number, 0, 0.1, {}, ""},
                                       {"poses", ParamSpec::Kind::Texts, 0, 0, {"P1", "P2"}, ""}};
  auto bad = load_params_yaml("joint-step:\n  step_rad: 3\n  poses: [P1]\n", "f.yaml", "joint-step", spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors.front().to_string(), "f.yaml:2:13: joint-step.step_rad: must be within [0, 0.1], got 3");
  auto unknown =
      load_params_yaml("joint-step:\n  step_rad: 0.01\n  poses: [P1, P7]\n  extra: 1\n", "f.yaml", "joint-step", spec);
  ASSERT_EQ(unknown.errors.size(), 2u) << unknown.error_text();
  EXPECT_NE(unknown.errors[0].to_string().find("f.yaml:3:10: joint-step.poses: expected one of P1, P2, got 'P7'"),
            std::string::npos)
      << unknown.error_text();
  EXPECT_NE(unknown.errors[1].to_string().find("joint-step.extra: unknown parameter"), std::string::npos);
  auto missing = load_params_yaml("joint-step:\n  step_rad: 0.01\n", "f.yaml", "joint-step", spec);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.errors.front().to_string().find("joint-step.poses: missing parameter"), std::string::npos);
  auto good = load_params_yaml("joint-step:\n  step_rad: 0.01\n  poses: [P1, P2]\n", "f.yaml", "joint-step", spec);
  ASSERT_TRUE(good.ok()) << good.error_text();
  Params p = *good.value;
  EXPECT_EQ(apply_param_override(p, spec, "step_rad=0.2").value_or(""), "step_rad: must be within [0, 0.1], got 0.2");
  EXPECT_EQ(p.number("step_rad"), 0.01);  // unchanged
  EXPECT_TRUE(apply_param_override(p, spec, "nope").has_value());
  EXPECT_FALSE(apply_param_override(p, spec, "poses=P2").has_value());
  EXPECT_EQ(p.texts("poses"), std::vector<std::string>{"P2"});
}

}  // namespace
}  // namespace capek
