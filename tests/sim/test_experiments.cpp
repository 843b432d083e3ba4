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

#include "calibration/calibration_run.hpp"
#include "config/named_poses.hpp"
#include "experiments/runner.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "test_session.hpp"
#include "util/json.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

struct Run {
  ExperimentOutcome outcome;
  std::vector<Question> asked;
  nlohmann::ordered_json summary;  // summary.json as read back
  std::string summary_text;        // experiment_summary() of the outcome, as text
  std::string dir;
  std::unique_ptr<SimulatedCell> cell;
  ~Run() { std::filesystem::remove_all(dir); }
};

std::string out_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("capek_exp_" + std::to_string(getpid()) + "_" + name)).string();
}

// The CLI's path in code: defaults + overrides, the procedure's cell at its start pose, a runner.
std::unique_ptr<Run> run(const std::string& name, const std::vector<std::string>& overrides, ExperimentHooks hooks = {},
                         const std::function<void(SimulatedCell&)>& before = {},
                         const std::function<bool(const Question&)>& answer = {},
                         const std::function<void(Session&)>& before_run = {}) {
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
  TestSession test(link, r->cell.get(), procedure->settings(*params, ControllerSettings{}), experiment_tool(cs.tool));
  if (answer) test.answer = answer;
  if (before_run) before_run(test.session);
  r->outcome = run_experiment(*procedure, *params, test.session, experiment_tool(cs.tool), r->dir, RunMeta{}, hooks);
  r->asked = test.asked;
  if (!r->outcome.refused) r->summary_text = json_text(experiment_summary(*procedure, *params, r->outcome)) + "\n";
  if (const auto text = read_text_file(r->dir + "/summary.json")) {
    std::string why;
    auto v = parse_json(*text, r->dir + "/summary.json", &why);
    EXPECT_TRUE(v) << why;
    if (v) r->summary = std::move(*v);
  }
  return r;
}

double num(const nlohmann::ordered_json& v) {
  return v.is_number() ? v.get<double>() : NAN;
}

// Every run's output: a CSV in the sample format with the controller columns (and, the cell being
// simulated, the contact truth), meta.json naming
// the experiment and its parameters, summary.json, report.md.
void expect_valid_output(const Run& r, bool completed) {
  const CsvTable t = read_csv_file(r.dir + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(true, /*contact_column=*/true));  // the cell knows its contacts
  EXPECT_GT(t.row_count, 10u);
  EXPECT_EQ(static_cast<double>(t.row_count), num(r.summary.at("samples")));
  std::string why;
  const auto meta = parse_json(read_text_file(r.dir + "/meta.json").value_or(""), "meta.json", &why);
  ASSERT_TRUE(meta.has_value()) << why;
  EXPECT_EQ(meta->at("experiment").get<std::string>(), r.summary.at("experiment").get<std::string>());
  EXPECT_GT(meta->at("parameters").size(), 0u);
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary.at("completed").get<bool>(), completed);
  EXPECT_EQ(r.summary.at("aborted").get<bool>(), !completed);
  EXPECT_EQ(num(r.summary.at("drops")), 0);
  // The outcome carries the metrics summary.json holds (the same text: NaN is null in both).
  ASSERT_TRUE(r.outcome.metrics.is_object());
  EXPECT_EQ(json_text(r.outcome.metrics), json_text(r.summary.at("metrics")));
  EXPECT_EQ(r.summary_text, read_text_file(r.dir + "/summary.json").value_or("")) << "the summary as data is the file";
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
  const nlohmann::ordered_json& levels = r->summary.at("metrics").at("levels");
  ASSERT_EQ(levels.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double xd = num(levels.at(i).at("xd_m")), e = num(levels.at(i).at("error_m"));
    std::printf("jacobian-check %s |x_d| %.3f m: error %.2f mm\n", levels.at(i).at("axis").get<std::string>().c_str(),
                xd, 1e3 * e);
    EXPECT_LT(e, 0.1 * std::abs(xd) + 0.001);
  }
  EXPECT_GT(num(levels.at(1).at("error_m")), num(levels.at(0).at("error_m")));  // x: 40 mm worse than 5 mm
}

// 9.2: with no tool, τ_ext is not zero — offsets at rest from the controller model's error.
TEST(Experiments, TorqueModelErrorSeesTheModelsOffsetsAtRestAndNoiseInMotion) {
  auto r = run("torque-model-error", {"rest_s=1", "velocity_fraction=0.2"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const nlohmann::ordered_json& m = r->summary.at("metrics");
  EXPECT_EQ(num(m.at("rests")), 3);
  EXPECT_EQ(num(m.at("moves")), 2);
  ASSERT_EQ(m.at("joints").size(), 7u);
  double largest_offset = 0;
  for (std::size_t j = 0; j < 7; ++j) {
    const nlohmann::ordered_json& jj = m.at("joints").at(j);
    EXPECT_GT(num(jj.at("rest_std_nm")), 0) << j;
    EXPECT_GT(num(jj.at("motion_std_nm")), 0) << j;
    EXPECT_EQ(jj.at("rest_pose_means_nm").size(), 3u);
    EXPECT_EQ(jj.at("peaks").size(), 2u) << j;
    largest_offset = std::max(largest_offset, std::abs(num(jj.at("rest_mean_nm"))));
  }
  EXPECT_GT(largest_offset, 0.05);  // N·m: the perturbed model of the cell
}

// 9.3: order above two, and the response depends on the pose.
TEST(Experiments, JointStepOrderAboveTwoAndPoseDependent) {
  auto r = run("joint-step", {"record_s=1.2"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const nlohmann::ordered_json& m = r->summary.at("metrics");
  ASSERT_EQ(m.at("poses").size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const nlohmann::ordered_json& p = m.at("poses").at(i);
    std::printf("joint-step %s: rise %.3f s, settling %.3f s, overshoot %.1f %%, %.1f Hz, order %g\n",
                p.at("pose").get<std::string>().c_str(), num(p.at("rise_time_s")), num(p.at("settling_time_s")),
                100 * num(p.at("overshoot")), num(p.at("oscillation_frequency_hz")), num(p.at("model_order")));
    EXPECT_GT(num(p.at("model_order")), 2);
    EXPECT_NEAR(num(p.at("final_value_rad")), 0.017, 2e-4);
    EXPECT_GT(num(p.at("rise_time_s")), 0);
    EXPECT_LT(num(p.at("overshoot")), 0.05);
  }
  EXPECT_GT(num(m.at("pose_difference_rad")), 0.017 * 0.002);
  // The loaded pose rings harder.
  EXPECT_GT(num(m.at("poses").at(1).at("oscillation_amplitude_nm")),
            num(m.at("poses").at(0).at("oscillation_amplitude_nm")));
}

// 9.4 side by side: thesis mode within ±20 % of the thesis's τ, robust mode faster on every axis.
TEST(Experiments, SimulatedForceThesisModeMatchesAndRobustIsFasterOnEveryAxis) {
  auto r = run("simulated-force", {"hold_s=4", "cases=thesis-1000,robust-1000,thesis-500,robust-500"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const nlohmann::ordered_json& cases = r->summary.at("metrics").at("cases");
  ASSERT_EQ(cases.size(), 12u);
  auto tau = [&](const std::string& name, const std::string& axis, std::size_t step) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (cases.at(i).at("case").get<std::string>() == name && cases.at(i).at("axis").get<std::string>() == axis)
        return num(cases.at(i).at("steps").at(step).at("time_constant_s"));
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
  const nlohmann::ordered_json& pushes = r->summary.at("metrics").at("pushes");
  ASSERT_EQ(pushes.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const nlohmann::ordered_json& p = pushes.at(i);
    const double sign = i % 2 == 0 ? 1 : -1;
    EXPECT_NEAR(num(p.at("force_n")), sign * 15, 1.0) << p.at("direction").get<std::string>();
    EXPECT_NEAR(num(p.at("computed_deflection_m")), sign * 0.015, 0.0015) << p.at("direction").get<std::string>();
    EXPECT_NEAR(num(p.at("measured_deflection_m")), num(p.at("computed_deflection_m")), 0.002)
        << p.at("direction").get<std::string>();
  }
}

// 9.6: the brush's 24.6 Hz, the offset shift, then the brush on the shoe.
TEST(Experiments, BrushNoiseAt24_6HzShiftsTheOffsetThenTouchesTheShoe) {
  auto r = run("brush-noise", {"on_s=2", "off_s=6", "after_s=0.5", "contact_s=1.5"});
  ASSERT_TRUE(r->outcome.completed) << r->outcome.reason;
  expect_valid_output(*r, true);
  const nlohmann::ordered_json& m = r->summary.at("metrics");
  std::printf("brush-noise: %.2f Hz, x shift %.3f N, contact force %.2f N\n", num(m.at("noise_frequency_hz")),
              num(m.at("axes").at(0).at("offset_shift_n")), num(m.at("contact").at("contact_force_mean_n")));
  EXPECT_NEAR(num(m.at("noise_frequency_hz")), 24.6, 0.3);
  EXPECT_GT(std::abs(num(m.at("axes").at(0).at("offset_shift_n"))), 0.15);
  EXPECT_GT(num(m.at("axes").at(0).at("noise_amplitude_n")), 0.5);
  EXPECT_GT(num(m.at("contact").at("contact_force_mean_n")), 1.0);  // the brush is on the shoe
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
    const double recorded = num(r->summary.at("samples")) * ControllerSettings{}.period_s;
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
  EXPECT_NE(r->summary.at("abort_reason").get<std::string>().find("aborted"), std::string::npos);
  // What was recorded is kept: about the 2.5 s plus the hold after the stop.
  EXPECT_NEAR(num(r->summary.at("samples")), 261, 5);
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
  EXPECT_TRUE(r->outcome.metrics.is_null());  // nothing measured
  EXPECT_FALSE(std::filesystem::exists(r->dir));
  // The session's own loop stopped (the operator's software stop): refused, nothing asked.
  auto l = run("joint-step", {}, {}, {}, {}, [](Session& session) {
    session.loop().request_stop();
    session.cycle();
  });
  EXPECT_TRUE(l->outcome.refused);
  EXPECT_NE(l->outcome.reason.find("software stop"), std::string::npos) << l->outcome.reason;
  EXPECT_TRUE(l->asked.empty());
  EXPECT_FALSE(std::filesystem::exists(l->dir));
  auto d = run("joint-step", {}, {}, {}, [](const Question&) { return false; });
  EXPECT_TRUE(d->outcome.refused);
  ASSERT_EQ(d->asked.size(), 1u);
  EXPECT_NE(d->asked.front().text.find("joint-step"), std::string::npos) << d->asked.front().text;
  EXPECT_EQ(d->asked.front().kind, Question::Kind::StartExperiment);
  EXPECT_FALSE(std::filesystem::exists(d->dir));
}

// A step beyond v_max·T of the period in force is refused before anything moves, the limit named;
// the thesis's 0.017 rad at 10 ms runs.
TEST(Experiments, JointStepBeyondOnePeriodsTravelIsRefusedWithTheLimit) {
  for (const double period : {0.001, 0.002, 0.005}) {
    auto procedure = make_procedure("joint-step");
    std::string error;
    const auto params = experiment_params(*procedure, {"poses=P1"}, &error);
    ASSERT_TRUE(params) << error;
    CellSettings cs = experiment_cell_settings(*procedure, *params, CellSettings::builtin());
    cs.period_s = period;
    auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, procedure->start_pose(*params), &error);
    ASSERT_TRUE(cell) << error;
    SimLink link(*cell, false);
    ControllerSettings settings;
    settings.period_s = period;
    TestSession test(link, cell.get(), settings, experiment_tool(cs.tool));
    const JointVector q0 = cell->state().q_rad;
    const std::string dir = out_dir("step_refused");
    const ExperimentOutcome o =
        run_experiment(*procedure, *params, test.session, experiment_tool(cs.tool), dir, {}, {});
    EXPECT_TRUE(o.refused) << period;
    EXPECT_NE(o.reason.find("v_max·T"), std::string::npos) << o.reason;
    EXPECT_NE(o.reason.find("A1"), std::string::npos) << o.reason;
    EXPECT_TRUE(test.asked.empty());
    EXPECT_LT((cell->state().q_rad - q0).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_FALSE(std::filesystem::exists(dir));
  }
}

// Every activity that moves the arm, at 1, 2, 5 and 10 ms: each command the cell gets is the
// loop's, within v_max·T of the one before, and the cell never stops for a jump — the joint step
// (run at 10 ms, refused before any motion at the shorter periods), an experiment's planned moves
// (torque-model-error) and the calibration's.
TEST(Activities, NoCommandJumpsBeyondVmaxTAtAnyPeriod) {
  const RobotDescription& robot = RobotDescription::builtin();
  for (const double period : {0.001, 0.002, 0.005, 0.01}) {
    for (const std::string activity : {"joint-step", "torque-model-error", "calibration"}) {
      CellSettings cs = CellSettings::builtin();
      std::unique_ptr<Procedure> procedure;
      std::optional<Params> params;
      JointVector start = named_pose("P3").value();
      std::string error;
      if (activity != "calibration") {
        procedure = make_procedure(activity);
        params = experiment_params(
            *procedure, activity == "joint-step" ? std::vector<std::string>{"poses=P1"} : std::vector<std::string>{},
            &error);
        ASSERT_TRUE(params) << error;
        cs = experiment_cell_settings(*procedure, *params, cs);
        start = procedure->start_pose(*params);
      }
      cs.period_s = period;
      auto cell = SimulatedCell::create(robot, cs, start, &error);
      ASSERT_TRUE(cell) << error;
      SimLink link(*cell, false);
      ControllerSettings settings;
      settings.period_s = period;
      TestSession test(link, cell.get(), settings, experiment_tool(cs.tool));
      double worst = 0;  // the largest step of any joint, as a fraction of its v_max·T
      bool first = true;
      JointVector previous;
      long commands = 0;
      test.session.set_observer([&](const Session& s) {
        const JointVector& q = s.command().q_rad;
        if (!first)
          for (int i = 0; i < kJoints; ++i)
            worst = std::max(worst, std::abs(q[i] - previous[i]) / (robot.joints[i].velocity_max_rad_s * period));
        first = false;
        previous = q;
        ++commands;
      });
      bool ran = false;
      if (procedure) {
        const std::string dir = out_dir("jumps");
        const ExperimentOutcome o =
            run_experiment(*procedure, *params, test.session, experiment_tool(cs.tool), dir, RunMeta{}, {});
        std::filesystem::remove_all(dir);
        if (activity == "joint-step" && period < 0.01) {
          EXPECT_TRUE(o.refused) << period;
        } else {
          EXPECT_TRUE(o.completed) << activity << " at " << period << ": " << o.reason;
          ran = true;
        }
      } else {
        CalibrationRunSettings s;
        s.poses.count = 6;
        const CalibrationRunResult r = run_calibration(test.session, s);
        EXPECT_TRUE(r.completed) << period << ": " << r.error;
        ran = true;
      }
      EXPECT_EQ(cell->stop_reason(), "") << activity << " at " << period;
      EXPECT_LE(worst, 1.0) << activity << " at " << period;
      if (ran) {
        EXPECT_GT(commands, 100) << activity << " at " << period;
      }
      std::printf("%s at %g ms: %ld commands, largest step %.3f of v_max·T\n", activity.c_str(), 1e3 * period, commands,
                  worst);
    }
  }
}

// The brush output, decided in the loop's cycle only: in an experiment that runs the motor and in
// the calibration's motor-on pass, a software stop while it runs switches it off in the very cycle
// that latches the stop, and it stays off (the activity ends; nothing switches it on again).
TEST(Activities, TheBrushIsOffInTheCycleOfAStop) {
  for (const std::string activity : {"brush-noise", "calibration"}) {
    const RobotDescription& robot = RobotDescription::builtin();
    CellSettings cs = CellSettings::builtin();
    std::unique_ptr<Procedure> procedure;
    std::optional<Params> params;
    std::string error;
    if (activity == "brush-noise") {
      procedure = make_procedure(activity);
      params = experiment_params(*procedure, {"on_s=0.5", "off_s=3", "after_s=0.2", "contact_s=0"}, &error);
      ASSERT_TRUE(params) << error;
      cs = experiment_cell_settings(*procedure, *params, cs);
    }
    auto cell =
        SimulatedCell::create(robot, cs, procedure ? procedure->start_pose(*params) : named_pose("P3").value(), &error);
    ASSERT_TRUE(cell) << error;
    SimLink link(*cell, false);
    TestSession test(link, cell.get(), ControllerSettings{}, experiment_tool(cs.tool));
    long brush_cycles = 0, stopped_cycles = 0, stopped_with_brush = 0;
    test.session.set_observer([&](const Session& s) {
      const bool stopped = s.loop().supervisor().stopped();
      if (s.command().brush_on) ++brush_cycles;
      if (stopped) ++stopped_cycles;
      if (stopped && s.command().brush_on) ++stopped_with_brush;
      // The operator's software stop after the motor has run for 0.3 s.
      if (brush_cycles == 30) test.session.loop().request_stop();
    });
    if (procedure) {
      const std::string dir = out_dir("brush_stop");
      const ExperimentOutcome o =
          run_experiment(*procedure, *params, test.session, experiment_tool(cs.tool), dir, RunMeta{}, {});
      std::filesystem::remove_all(dir);
      EXPECT_TRUE(o.aborted) << o.reason;
      EXPECT_NE(o.reason.find("software stop"), std::string::npos) << o.reason;
    } else {
      CalibrationRunSettings s;
      s.poses.count = 6;
      s.brush_on = true;  // off, then on: the stop comes in the motor-on pass
      const CalibrationRunResult r = run_calibration(test.session, s);
      EXPECT_FALSE(r.completed);
    }
    for (int k = 0; k < 20; ++k) {  // the session goes on idle, stopped
      test.session.cycle();
      if (test.session.command().brush_on) ++stopped_with_brush;
    }
    std::printf("%s: %ld cycles with the brush on before the stop, %ld stopped cycles\n", activity.c_str(),
                brush_cycles, stopped_cycles);
    EXPECT_EQ(brush_cycles, 30) << activity;  // on until the stop, never after
    EXPECT_GT(stopped_cycles, 0) << activity;
    EXPECT_EQ(stopped_with_brush, 0) << activity;
  }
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
