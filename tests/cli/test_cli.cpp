// The capek command line as a script uses it: real processes, JSON on stdout, one-line
// errors naming the argument and exit code 2.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "capek_version.hpp"
#include "control/tool.hpp"
#include "experiments/runner.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "model/forward_kinematics.hpp"
#include "process.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "util/json.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

testing::ProcessResult capek(const std::vector<std::string>& args, const std::string& input = "") {
  return testing::run_process(CAPEK_EXE, args, input);
}

using Json = nlohmann::ordered_json;

// The document, or null (and a failure) when it is not JSON.
Json json(const std::string& text, const std::string& source = "stdout") {
  std::string err;
  auto v = parse_json(text, source, &err);
  EXPECT_TRUE(v.has_value()) << err << " in: " << text;
  return v.value_or(Json());
}

Json json_file(const std::string& path) {
  const auto text = read_text_file(path);
  EXPECT_TRUE(text.has_value()) << path;
  return json(text.value_or(""), path);
}

void expect_usage_error(const std::vector<std::string>& args, const std::string& names) {
  const auto r = capek(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(names), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

const JointVector kP3 = (JointVector() << 0, 0.3928, 0, -1.1781, 0, 1.5709, 0).finished();

TEST(Cli, FkAnswersOneJsonObject) {
  const auto r = capek({"fk", "--joints", "0", "0.3928", "0", "-1.1781", "0", "1.5709", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json v = json(r.out);
  ASSERT_EQ(v.at("T").size(), 16u);
  const KinematicState k = forward_kinematics(RobotDescription::builtin(), kP3);
  for (int i = 0; i < 16; ++i) EXPECT_DOUBLE_EQ(v.at("T").at(i).get<double>(), k.flange.matrix()(i / 4, i % 4));
  EXPECT_DOUBLE_EQ(v.at("points").at("W").at(2).get<double>(), k.W.z());
  EXPECT_DOUBLE_EQ(v.at("points").at("S").at(2).get<double>(), 0.34);
  EXPECT_NEAR(v.at("delta").get<double>(), 0, 1e-12);
  // Comma-separated joints are the same call.
  EXPECT_EQ(capek({"fk", "--joints", "0,0.3928,0,-1.1781,0,1.5709,0"}).out, r.out);
}

TEST(Cli, IkAnswersEightColumnsAndRecoversFk) {
  const RobotDescription& robot = RobotDescription::builtin();
  const JointVector q = (JointVector() << 0.3, 0.7, 0.1, -1.2, 0.5, 0.9, -0.6).finished();  // q3 flipped by π: -174°
  const Pose t = forward_kinematics(robot, q).flange;
  std::vector<std::string> args{"ik", "--pose"};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      std::ostringstream s;
      s.precision(17);
      s << t.matrix()(r, c);
      args.push_back(s.str());
    }
  std::ostringstream d;
  d.precision(17);
  d << arm_angle(robot, q);
  args.insert(args.end(), {"--delta", d.str()});
  const auto r = capek(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json v = json(r.out);
  ASSERT_EQ(v.at("solutions").size(), 8u);
  int recovered = 0, invalid_with_q = 0;
  for (const auto& s : v.at("solutions")) {
    ASSERT_TRUE(s.at("valid").is_boolean());
    ASSERT_TRUE(s.at("reason").is_string());
    if (!s.at("valid").get<bool>()) {
      EXPECT_FALSE(s.at("reason").get<std::string>().empty());
      invalid_with_q += s.at("q").size() == 7;
      continue;
    }
    ASSERT_EQ(s.at("q").size(), 7u);
    double err = 0;
    for (int i = 0; i < 7; ++i) err = std::max(err, std::abs(s.at("q").at(i).get<double>() - q[i]));
    recovered += err < 1e-10;
  }
  EXPECT_EQ(recovered, 1);
  EXPECT_GT(invalid_with_q, 0);  // limit-violating columns still carry their q
}

TEST(Cli, IkBatchStreamsOneLinePerInputLineInOrder) {
  std::string input;
  const RobotDescription& robot = RobotDescription::builtin();
  std::vector<JointVector> qs;
  for (int n = 0; n < 5; ++n) {
    JointVector q = kP3;
    q[0] = -0.8 + 0.4 * n;
    qs.push_back(q);
    const Pose t = forward_kinematics(robot, q).flange;
    std::ostringstream s;
    s.precision(17);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) s << t.matrix()(r, c) << ' ';
    s << arm_angle(robot, q) << '\n';
    input += s.str();
  }
  const auto r = capek({"ik", "--batch", "-"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const Json v = json(line);
    ASSERT_LT(n, 5);
    const ArmConfiguration cfg = configuration_of(robot, qs[n]);
    const Json& col = v.at("solutions").at(static_cast<std::size_t>(cfg.column()));
    ASSERT_TRUE(col.at("valid").get<bool>()) << line;
    EXPECT_NEAR(col.at("q").at(0).get<double>(), qs[n][0], 1e-10);
    ++n;
  }
  EXPECT_EQ(n, 5);
  // A bad line: an error object in its place, a message naming the line, exit code 2.
  const auto bad = capek({"ik", "--batch", "-"}, input.substr(0, input.find('\n') + 1) + "1 2 3\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("-:2"), std::string::npos) << bad.err;
  EXPECT_NE(bad.out.find("\"error\""), std::string::npos);
}

TEST(Cli, BadArgumentsNameTheArgument) {
  expect_usage_error({"fk", "--joints", "1", "2", "3"}, "--joints");
  expect_usage_error({"fk", "--joints", "0", "0", "0", "0", "0", "0", "nan"}, "--joints");
  expect_usage_error({"fk"}, "--joints");
  expect_usage_error({"fk", "--joints", "0,0,0,0,0,0,0", "--bogus"}, "--bogus");
  expect_usage_error({"ik", "--pose", "1", "0", "0", "0.5"}, "--pose");
  expect_usage_error({"ik", "--pose", "1", "0", "0", "0.5", "0", "1", "0", "0", "0", "0", "1", "0.5"}, "--delta");
  expect_usage_error({"ik", "--batch", "/nonexistent/file"}, "--batch");
  expect_usage_error({"fk", "--description", "/nonexistent.yaml", "--joints", "0,0,0,0,0,0,0"}, "--description");
  expect_usage_error({"frobnicate"}, "frobnicate");
}

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("capek_cli_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(CliSim, WritesTheSampleFormatAndMeta) {
  const std::string out = temp_dir("sim");
  const auto r =
      capek({"sim", "--pose", "P3", "--duration", "1", "--push", "0,0,-20@0.5-0.8", "--seed", "3", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv_file(out + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  // The simulated cell knows its contacts: the record carries them (contact_n).
  EXPECT_EQ(t.names, CsvSampleWriter::header(false, /*contact_column=*/true));
  EXPECT_EQ(t.rows(), 101u);  // t = 0 … 1 s at 10 ms
  EXPECT_DOUBLE_EQ(t.column("t_s")->back(), 1.0);
  EXPECT_NEAR(t.column("fz_n")->at(70) - t.column("fz_n")->at(40), -20, 1.5);
  const Json meta = json_file(out + "/meta.json");
  ASSERT_TRUE(meta.is_object());
  EXPECT_EQ(meta.at("random_seed").get<double>(), 3);
  EXPECT_EQ(meta.at("tool").get<std::string>(), "brush");
  EXPECT_DOUBLE_EQ(meta.at("period_s").get<double>(), 0.01);
  std::filesystem::remove_all(out);
}

TEST(CliSim, SameSeedGivesByteIdenticalSamples) {
  const std::string a = temp_dir("det_a"), b = temp_dir("det_b");
  for (const auto& out : {a, b}) {
    const auto r =
        capek({"sim", "--pose", "P5", "--duration", "1.5", "--brush", "on@0.5", "--seed", "11", "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(read_text_file(a + "/samples.csv").value(), read_text_file(b + "/samples.csv").value());
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(CliSim, EStopIsRecordedAndReleased) {
  const std::string out = temp_dir("estop");
  const auto r = capek({"sim", "--pose", "P3", "--duration", "1", "--estop", "external@0.3-0.6", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv_file(out + "/samples.csv");
  const auto& estop = *t.column("estop");
  EXPECT_EQ(estop.at(20), 0);
  EXPECT_EQ(estop.at(40), 1);
  EXPECT_EQ(estop.at(80), 0);
  const Json meta = json_file(out + "/meta.json");
  EXPECT_NE(meta.at("cabinet_events").at(0).at("event").get<std::string>().find("emergency stop"), std::string::npos);
  std::filesystem::remove_all(out);
}

TEST(CliSim, BadArgumentsAndSettingsWriteNothing) {
  const std::string out = temp_dir("bad");
  const std::string settings = out + "_cell.yaml";
  std::string cell = read_text_file(std::string(CAPEK_SOURCE_DIR) + "/resources/sim/cell.yaml").value();
  cell.replace(cell.find("mass_kg: 2.645"), 14, "mass_kg: -2.645");
  {
    std::ofstream f(settings);
    f << cell;
  }
  const std::vector<std::vector<std::string>> cases = {
      {"sim", "--pose", "P9", "--duration", "1", "--out", out},
      {"sim", "--pose", "P3", "--duration", "1", "--push", "25,0,0", "--out", out},
      {"sim", "--pose", "P3", "--duration", "-1", "--out", out},
      {"sim", "--pose", "P3", "--duration", "1", "--tool", "none", "--brush", "on", "--out", out},
      {"sim", "--pose", "P3", "--duration", "1", "--estop", "door@1", "--out", out},
      {"sim", "--pose", "P3", "--duration", "1", "--step", "9,0.01@0.2", "--out", out},
      {"sim", "--pose", "P3", "--duration", "1", "--settings", settings, "--out", out},
      {"sim", "--pose", "P3", "--duration", "1"},
  };
  const std::vector<std::string> names = {"--pose",  "--push", "--duration",          "--brush",
                                          "--estop", "--step", "brush_motor.mass_kg", "--out"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    expect_usage_error(cases[i], names[i]);
    EXPECT_FALSE(std::filesystem::exists(out)) << "case " << i << " created output";
  }
  std::filesystem::remove(settings);
}

TEST(CliExperiment, ListNamesEveryExperimentOnALineEach) {
  const auto list = capek({"experiment", "--list"});
  EXPECT_EQ(list.exit_code, 0) << list.err;
  const std::vector<std::string> names = {"jacobian-check",  "torque-model-error", "joint-step",
                                          "simulated-force", "real-force",         "brush-noise"};
  EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), static_cast<long>(names.size())) << list.out;
  std::size_t at = 0;
  for (const auto& n : names) {
    const std::size_t line = list.out.find(n + " ", at);
    ASSERT_NE(line, std::string::npos) << n << " in\n" << list.out;
    EXPECT_TRUE(line == 0 || list.out[line - 1] == '\n') << n;
    at = line;
  }
}

TEST(CliExperiment, RunsSimulatedForceWithParams) {
  const std::string out = temp_dir("sf");
  const auto r = capek({"experiment", "simulated-force", "--param", "cases=robust-1000", "--param", "axes=z", "--param",
                        "hold_s=1.5", "--seed", "3", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = json_file(out + "/summary.json");
  ASSERT_TRUE(summary.is_object());
  EXPECT_EQ(r.out, read_text_file(out + "/summary.json").value());
  EXPECT_TRUE(summary.at("completed").get<bool>());
  const Json& c = summary.at("metrics").at("cases");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.at(0).at("axis").get<std::string>(), "z");
  ASSERT_EQ(c.at(0).at("steps").size(), 4u);
  EXPECT_NEAR(c.at(0).at("steps").at(0).at("deflection_m").get<double>(), 25.0 / 1000, 0.002);
  EXPECT_EQ(summary.at("drops").get<double>(), 0);
  const CsvTable t = read_csv_file(out + "/samples.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(true, /*contact_column=*/true));  // on the simulated cell
  const Json meta = json_file(out + "/meta.json");
  ASSERT_TRUE(meta.is_object());
  EXPECT_EQ(meta.at("controller_mode").get<std::string>(), "robust");
  EXPECT_EQ(meta.at("random_seed").get<double>(), 3);
  EXPECT_EQ(meta.at("experiment").get<std::string>(), "simulated-force");
  EXPECT_EQ(meta.at("parameters").at("hold_s").get<double>(), 1.5);
  // What shared/docs/sample-format.md says meta.json records, each with its type: program version,
  // settings (robot, tool, controller mode and gains, period), the seed, the start time, the fault
  // codes and, for an experiment, its parameters.
  EXPECT_TRUE(meta.at("program").is_string());
  EXPECT_EQ(meta.at("program_version").get<std::string>(), CAPEK_VERSION);  // the build's one version (issue 17)
  EXPECT_TRUE(meta.at("command_line").is_array());
  EXPECT_EQ(meta.at("robot").get<std::string>(), RobotDescription::builtin().name);
  EXPECT_FALSE(meta.at("tool").get<std::string>().empty());
  EXPECT_TRUE(meta.at("settings").is_string());  // the controller's fingerprint; its gains in controller_yaml
  EXPECT_NE(meta.at("controller_yaml").get<std::string>().find("  stiffness: [1000, 1000, 1000,"), std::string::npos)
      << meta.at("controller_yaml");
  EXPECT_DOUBLE_EQ(meta.at("period_s").get<double>(), 0.01);
  EXPECT_TRUE(meta.at("random_seed").is_number_unsigned());
  EXPECT_EQ(meta.at("start_time_utc").get<std::string>().size(), 24u);  // 2024-01-02T03:04:05.678Z
  EXPECT_TRUE(meta.at("fault_codes").is_object());
  EXPECT_TRUE(meta.at("fault_codes").at("0").is_string());
  EXPECT_TRUE(meta.at("parameters").is_object());
  EXPECT_EQ(meta.at("samples").get<double>(), summary.at("samples").get<double>());
  EXPECT_FALSE(meta.contains("meta_warnings"));
  // summary.json: the run, its parameters as meta.json has them, then the metrics.
  std::vector<std::string> keys;
  for (const auto& [k, v] : summary.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"experiment", "thesis_section", "completed", "aborted", "samples", "drops",
                                            "parameters", "metrics"}));
  EXPECT_EQ(summary.at("parameters"), meta.at("parameters"));
  const std::string report = read_text_file(out + "/report.md").value_or("");
  EXPECT_NE(report.find("# simulated-force (thesis 9.4)"), std::string::npos) << report;
  EXPECT_NE(report.find("**Completed.**"), std::string::npos) << report;
  std::filesystem::remove_all(out);
}

// The controller issue's spelling of simulated-force (--axis, --force, --stiffness, --mode, --hold)
// is the same run as its --param form.
TEST(CliExperiment, SimulatedForceTakesTheControllerIssuesOptions) {
  const std::string out = temp_dir("sf_options");
  const auto r = capek({"experiment", "simulated-force", "--axis", "x", "--force", "10", "--stiffness", "500", "--mode",
                        "robust", "--hold", "1.5", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = json_file(out + "/summary.json");
  ASSERT_TRUE(summary.is_object());
  const Json& c = summary.at("metrics").at("cases");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.at(0).at("case").get<std::string>(), "robust-500");
  EXPECT_EQ(c.at(0).at("axis").get<std::string>(), "x");
  EXPECT_NEAR(c.at(0).at("steps").at(0).at("deflection_m").get<double>(), 10.0 / 500, 0.001);
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--axis", "w"}, {"--mode", "fast"}, {"--stiffness", "-5"}}) {
    std::vector<std::string> args = {"experiment", "simulated-force", "--out", out + "_bad"};
    args.insert(args.end(), bad.begin(), bad.end());
    const auto e = capek(args);
    EXPECT_EQ(e.exit_code, 2) << bad[0];
    EXPECT_EQ(e.err.rfind("capek: experiment: " + bad[0] + ": ", 0), 0u) << e.err;
    EXPECT_FALSE(std::filesystem::exists(out + "_bad"));
  }
  std::filesystem::remove_all(out);
}

TEST(CliExperiment, NoPlotsWritesNoPngAndSaysSo) {
  const std::string out = temp_dir("np");
  const auto r =
      capek({"experiment", "joint-step", "--param", "poses=P1", "--param", "record_s=0.3", "--no-plots", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& e : std::filesystem::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".png") << e.path();
  const std::string report = read_text_file(out + "/report.md").value_or("");
  EXPECT_NE(report.find("## Plots\n\nNo plots were rendered for this run."), std::string::npos) << report;
  EXPECT_EQ(report.find("!["), std::string::npos) << report;
  std::filesystem::remove_all(out);
}

TEST(CliExperiment, ProgressPrintsEveryTenthUpToAHundredOnStderr) {
  const std::string out = temp_dir("progress");
  const auto r = capek({"experiment", "joint-step", "--param", "poses=P1", "--param", "record_s=0.3", "--no-plots",
                        "--progress", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<int> shown;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    int p = -1;
    if (std::sscanf(line.c_str(), "capek: experiment: progress %d %%", &p) == 1) shown.push_back(p);
  }
  ASSERT_GE(shown.size(), 5u) << r.err;
  EXPECT_EQ(shown.front(), 0);
  EXPECT_EQ(shown.back(), 100);
  for (std::size_t i = 1; i < shown.size(); ++i) {
    EXPECT_EQ(shown[i] % 10, 0);
    EXPECT_GT(shown[i], shown[i - 1]);
  }
  EXPECT_EQ(r.out.front(), '{');  // stdout is still the summary
  std::filesystem::remove_all(out);
}

TEST(CliExperiment, BadArgumentsNameTheArgument) {
  const std::string out = temp_dir("exp_bad");
  const std::string settings = out + "_controller.yaml";
  {
    std::ofstream f(settings);
    f << "not: [a controller\n";
  }
  expect_usage_error({"experiment", "joint-step", "--param", "step_rad=3", "--out", out}, "--param: step_rad");
  expect_usage_error({"experiment", "joint-step", "--param", "wobble=1", "--out", out}, "--param: wobble");
  expect_usage_error({"experiment", "joint-step", "--param", "poses=P1,P9", "--out", out}, "P9");
  expect_usage_error({"experiment", "joint-step", "--param", "step_rad", "--out", out}, "--param");
  expect_usage_error({"experiment", "joint-step", "--param"}, "--param: missing value");
  expect_usage_error({"experiment", "joint-step", "--seed", "x", "--out", out}, "--seed");
  expect_usage_error({"experiment", "joint-step", "--settings", settings, "--out", out}, "--settings");
  expect_usage_error({"experiment", "joint-step", "--bogus", "--out", out}, "--bogus");
  expect_usage_error({"experiment", "joint-step", "--no-plots=1", "--out", out}, "--no-plots");
  expect_usage_error({"experiment", "joint-step"}, "--out");
  expect_usage_error({"experiment", "dance", "--out", out}, "dance");
  expect_usage_error({"experiment", "--out", out}, "experiment name");
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(settings);
}

const std::string kShoe = std::string(CAPEK_SOURCE_DIR) + "/resources/shoes/builtin.yaml";

TEST(CliClean, BrushesTheBuiltinShoeAndWritesItsRecord) {
  const std::string out = temp_dir("clean");
  const auto r = capek({"clean", "--shoe", kShoe, "--out", out, "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = json(r.out);
  EXPECT_EQ(summary["completed"], true);
  EXPECT_GE(summary["coverage"].get<double>(), 0.95);
  EXPECT_LE(summary["normal_force_rms_error_n"].get<double>(), 1.0);
  EXPECT_LE(summary["max_contact_force_n"].get<double>(), 30.0);
  EXPECT_LE(summary["duration_s"].get<double>(), 180.0);
  EXPECT_EQ(summary["strokes"].size(), 10u);
  EXPECT_EQ(json_file(out + "/summary.json"), summary);
  const Json meta = json_file(out + "/meta.json");
  EXPECT_EQ(meta["activity"], "clean-shoe");
  const CsvTable t = read_csv_file(out + "/samples.csv");
  ASSERT_TRUE(t.error.empty()) << t.error;
  EXPECT_NE(t.column("contact_n"), nullptr);
  const auto report = read_text_file(out + "/report.md");
  ASSERT_TRUE(report.has_value());
  EXPECT_NE(report->find("upper brushed"), std::string::npos);
}

TEST(CliClean, BadArgumentsNameTheArgumentAndWriteNothing) {
  const std::string out = temp_dir("clean_bad");
  expect_usage_error({"clean", "--out", out}, "--shoe");
  expect_usage_error({"clean", "--shoe", kShoe}, "--out");
  expect_usage_error({"clean", "--shoe", kShoe, "--force", "50", "--out", out}, "--force");
  expect_usage_error({"clean", "--shoe", kShoe, "--shoe-shift", "0.01,0.02", "--out", out}, "--shoe-shift");
  expect_usage_error({"clean", "--shoe", kShoe, "--shoe-shift", "0,0.2,0", "--out", out}, "--shoe-shift");
  expect_usage_error({"clean", "--shoe", kShoe, "--leather-stiffness", "50", "--out", out}, "--leather-stiffness");
  expect_usage_error({"clean", "--shoe", out + "_missing.yaml", "--out", out}, "--shoe");
  expect_usage_error({"clean", "--shoe", kShoe, "--force", "20", "--force-limit", "15", "--out", out}, "force_limit_n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// The calibration as the lab would run it on the simulated cell: the arm without a tool first (the
// baseline: its model error), then the brush tool with the motor off and on, split into the parts.
TEST(CliCalibrate, BaselineThenBrushRunGivesTheToolFileWithinOnePercent) {
  const std::string dir = temp_dir("cal");
  std::filesystem::create_directories(dir);
  const auto base = capek({"calibrate", "--tool", "none", "--mount", "none", "--out", dir + "/base.json"});
  ASSERT_EQ(base.exit_code, 0) << base.err;
  const Json b = json_file(dir + "/base.json");
  ASSERT_TRUE(b.is_object());
  EXPECT_EQ(b.at("format").get<std::string>(), "capek-calibration-baseline");
  EXPECT_EQ(b.at("poses").size(), 8u);
  EXPECT_LT(std::abs(b.at("mass_kg").get<double>()), 0.1);  // no tool: only the arm's error pulls
  EXPECT_TRUE(std::filesystem::exists(dir + "/base.report.md"));

  const std::string flange = std::string(CAPEK_SOURCE_DIR) + "/resources/tools/flange.yaml";
  const auto r = capek({"calibrate", "--tool", "brush", "--brush", "both", "--baseline", dir + "/base.json",
                        "--flange-part", flange, "--out", dir + "/brush.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = json(r.out);
  EXPECT_TRUE(summary.at("completed").get<bool>());
  EXPECT_LT(summary.at("condition").get<double>(), 30);
  const auto tool = load_tool_yaml_file(dir + "/brush.yaml");
  ASSERT_TRUE(tool.ok()) << tool.error_text();
  std::printf("capek calibrate: total mass %.4f kg (true 2.991), condition %.2f, worst pose residual %.3f N\n",
              tool.value->total_mass(), summary.at("condition").get<double>(),
              summary.at("worst_residual_force_n").get<double>());
  EXPECT_NEAR(tool.value->total_mass(), 2.991, 0.01 * 2.991);
  ASSERT_EQ(tool.value->parts.size(), 2u);
  EXPECT_EQ(tool.value->parts[0].name, "flange");
  EXPECT_NEAR(tool.value->parts[0].mass_kg, 0.346, 1e-9);
  EXPECT_EQ(tool.value->parts[1].name, "brush_motor");
  EXPECT_GT(tool.value->brush_on_offset.head<3>().norm(), 0.05);  // the cell's motor shifts the wrench
  const std::string report = read_text_file(dir + "/brush.report.md").value_or("");
  for (const char* w :
       {"**Completed.**", "condition number", "brush-on shift", "Residuals per pose", "The current tool file (brush)"})
    EXPECT_NE(report.find(w), std::string::npos) << w << " in\n" << report;

  // The baseline holds the arm's error at its own 8 poses only.
  expect_usage_error(
      {"calibrate", "--tool", "brush", "--poses", "10", "--baseline", dir + "/base.json", "--out", dir + "/other.yaml"},
      "--baseline: recorded at 8 poses");
  EXPECT_FALSE(std::filesystem::exists(dir + "/other.yaml"));
  std::filesystem::remove_all(dir);
}

// What a run does not measure is kept from the tool in use, as the console's wizard keeps it: a
// motor-off run leaves the shipped brush file's brush-on offset in the file, and says so. (The
// shipped file's offset is zero, what the command wrote before; the CLI names no other tool in use.)
TEST(CliCalibrate, AMotorOffRunKeepsTheToolFilesBrushOnOffset) {
  const std::string dir = temp_dir("cal_off");
  std::filesystem::create_directories(dir);
  const auto r = capek({"calibrate", "--tool", "brush", "--brush", "off", "--poses", "6", "--out", dir + "/off.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto tool = load_tool_yaml_file(dir + "/off.yaml");
  ASSERT_TRUE(tool.ok()) << tool.error_text();
  const auto shipped = load_tool_yaml_file(std::string(CAPEK_SOURCE_DIR) + "/resources/tools/brush.yaml");
  ASSERT_TRUE(shipped.ok()) << shipped.error_text();
  EXPECT_EQ(tool.value->brush_on_offset, shipped.value->brush_on_offset);
  EXPECT_NE(read_text_file(dir + "/off.yaml").value_or("").find("brush_on_offset: not measured, kept"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CliCalibrate, BadArgumentsNameTheArgumentAndWriteNothing) {
  const std::string dir = temp_dir("cal_bad");
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/t.yaml";
  {
    std::ofstream f(dir + "/junk.json");
    f << "{\"format\": \"something else\"}";
    std::ofstream g(dir + "/cut.json");
    g << "{\"format\": \"capek-calibration-baseline\",\n \"mass_kg\": 0.01,\n \"offset\": [1, 2";
  }
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"calibrate", "--out", out}, "--tool"},
      {{"calibrate", "--tool", "brush", "--poses", "3", "--out", out}, "--poses"},
      {{"calibrate", "--tool", "brush", "--brush", "sideways", "--out", out}, "--brush"},
      {{"calibrate", "--tool", "brush", "--mount", "none", "--brush", "on", "--out", out}, "--brush"},
      // The brush on alone: its shift cannot be told from the arm's offset without a baseline.
      {{"calibrate", "--tool", "brush", "--brush", "on", "--out", out}, "--brush"},
      {{"calibrate", "--tool", "brush", "--mount", "table", "--out", out}, "--mount"},
      {{"calibrate", "--tool", "brush", "--baseline", dir + "/nowhere.json", "--out", out}, "--baseline"},
      {{"calibrate", "--tool", "brush", "--baseline", dir + "/junk.json", "--out", out}, "--baseline"},
      // Not JSON: the file, line and column where it stops being JSON.
      {{"calibrate", "--tool", "brush", "--baseline", dir + "/cut.json", "--out", out},
       "--baseline: " + dir + "/cut.json:3:17: not JSON: syntax error"},
      {{"calibrate", "--tool", "brush", "--flange-part", dir + "/nowhere.yaml", "--out", out}, "--flange-part"},
      {{"calibrate", "--tool", "brush", "--fri", "2.7", "--out", out}, "--fri"},
      {{"calibrate", "--tool", "brush", "--robot", "a:99999", "--out", out}, "--robot"},
      {{"calibrate", "--tool", "brush", "--out", dir + "/nowhere/t.yaml"}, "--out"},
      {{"calibrate", "--tool", "brush"}, "--out"},
      {{"calibrate", "--tool", "brush", "--bogus", "--out", out}, "--bogus"},
  };
  for (const auto& [args, name] : cases) expect_usage_error(args, name);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2);
  std::filesystem::remove_all(dir);
}

// The parsing both programs share (app/cli): a value is never another option, whatever order the
// options are read in; unknown options, missing values, bad numbers and repeated options are each
// one line naming the option, exit code 2, and nothing is written.
TEST(CliArgs, AnOptionIsNeverTakenAsAValue) {
  const std::string out = temp_dir("args");
  // --seed is read before --out: it must not leave --out the stray argument after it.
  expect_usage_error({"experiment", "joint-step", "--out", "--seed", "3", out},
                     "experiment: --out: missing value (the next argument, '--seed', is an option)");
  expect_usage_error({"experiment", "joint-step", "--seed", "3", "--out", "--no-plots"},
                     "experiment: --out: missing value (the next argument, '--no-plots', is an option)");
  expect_usage_error({"sim", "--pose", "--duration", "1", "--out", out}, "sim: --pose: missing value");
  expect_usage_error({"calibrate", "--tool", "--out", out + "/t.yaml"}, "calibrate: --tool: missing value");
  expect_usage_error({"experiment", "simulated-force", "--robot", "--fri", "2.7", "--out", out},
                     "experiment: --robot: missing value");
  expect_usage_error({"fk", "--joints", "--json"}, "fk: --joints: missing value");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists("--seed"));
  // Negative numbers and "-" (standard input) are values, not options.
  const auto neg = capek({"fk", "--joints", "-0.1", "0.3928", "0", "-1.1781", "0", "1.5709", "-.2"});
  EXPECT_EQ(neg.exit_code, 0) << neg.err;
  expect_usage_error({"experiment", "simulated-force", "--stiffness", "-5", "--out", out},
                     "experiment: --stiffness: expected a positive stiffness");
}

TEST(CliArgs, UnknownMissingBadAndRepeatedOptionsNameTheOption) {
  const std::string out = temp_dir("args2");
  expect_usage_error({"sim", "--pose", "P3", "--duration", "1", "--wobble", "--out", out},
                     "sim: --wobble: unknown option (see capek --help)");
  expect_usage_error({"experiment", "joint-step", "--axis", "x", "--out", out}, "experiment: --axis: unknown option");
  expect_usage_error({"sim", "--pose", "P3", "--duration", "1", "--out"}, "sim: --out: missing value");
  expect_usage_error({"calibrate", "--tool", "brush", "--out", out + "/t.yaml", "--poses"},
                     "calibrate: --poses: missing value");
  expect_usage_error({"sim", "--pose", "P3", "--duration", "ten", "--out", out}, "sim: --duration: expected seconds");
  expect_usage_error({"sim", "--pose", "P3", "--duration", "1", "--tool", "mop", "--out", out},
                     "sim: --tool: expected none, flange or brush, got 'mop'");
  expect_usage_error({"calibrate", "--tool", "brush", "--poses", "8.5", "--out", out + "/t.yaml"},
                     "calibrate: --poses: expected an integer in [6, 24], got '8.5'");
  expect_usage_error({"experiment", "joint-step", "--seed", "1e3", "--out", out},
                     "experiment: --seed: expected an integer");
  expect_usage_error({"experiment", "joint-step", "--seed", "1", "--seed", "2", "--out", out},
                     "experiment: --seed: given more than once");
  expect_usage_error({"experiment", "joint-step", "stray", "--out", out}, "experiment: unexpected argument 'stray'");
  EXPECT_FALSE(std::filesystem::exists(out));
}

testing::ProcessResult capek_sim(const std::vector<std::string>& args) {
  return testing::run_process(CAPEK_SIM_EXE, args);
}

void expect_sim_usage_error(const std::vector<std::string>& args, const std::string& message) {
  const auto r = capek_sim(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("capek-sim: " + message, 0), 0u) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST(CliArgs, CapekSimSharesTheParsing) {
  // A value that is an option (capek-sim used to take "--port" as the client's address).
  expect_sim_usage_error({"--client", "--port", "0"},
                         "--client: missing value (the next argument, '--port', is an option)");
  expect_sim_usage_error({"--port", "0", "--period-ms", "--fri", "2.7"}, "--period-ms: missing value");
  expect_sim_usage_error({"--frobnicate", "--port", "0"}, "--frobnicate: unknown option (see capek-sim --help)");
  expect_sim_usage_error({"--port", "0", "--session-s"}, "--session-s: missing value");
  expect_sim_usage_error({"--session-s", "ten"}, "--session-s: expected a number in [0, 86400], got 'ten'");
  expect_sim_usage_error({"--await-s", "0"}, "--await-s: expected a number in [0.001, 86400], got '0'");
  expect_sim_usage_error({"--receive-multiplier", "2.5"},
                         "--receive-multiplier: expected an integer in [1, 100], got '2.5'");
  expect_sim_usage_error({"--port", "1", "--port", "2"}, "--port: given more than once");
  expect_sim_usage_error({"--fri", "2.8"}, "--fri: expected 1.14, 1.15, 1.16 or 2.7, got '2.8'");
  expect_sim_usage_error({"--pose", "P9"}, "--pose: unknown pose 'P9'");
  expect_sim_usage_error({"--tool", "brushes"}, "--tool: expected none, flange or brush, got 'brushes'");
  expect_sim_usage_error({"30200"}, "unexpected argument '30200'");
}

// The option itself, not a longer one it begins ("--fri" in "--fri-timeout-periods").
bool names_option(const std::string& text, const std::string& option) {
  for (auto at = text.find(option); at != std::string::npos; at = text.find(option, at + 1)) {
    const char next = at + option.size() < text.size() ? text[at + option.size()] : ' ';
    if (next != '-' && !std::isalnum(static_cast<unsigned char>(next))) return true;
  }
  return false;
}

TEST(CliArgs, CapekSimHelpListsEveryOption) {
  const auto r = capek_sim({"--port", "0", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* o :
       {"--port", "--client", "--period-ms", "--fri", "--seed", "--receive-multiplier", "--pose", "--tool",
        "--session-s", "--drop-replies-after", "--idle-after-missed", "--await-s", "--fair-after-missed",
        "--rt-priority", "--jitter-timestamps-ms", "--operation-mode"})
    EXPECT_TRUE(names_option(r.out, std::string("  ") + o)) << o;
  EXPECT_EQ(capek_sim({"-h"}).out, r.out);
}

TEST(Cli, HelpListsTheCommands) {
  const auto r = capek({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* w :
       {"fk", "ik", "--batch", "sim", "--estop", "experiment", "simulated-force", "calibrate", "--baseline", "bench"})
    EXPECT_NE(r.out.find(w), std::string::npos) << w;
  // Every option the commands read.
  for (const char* o :
       {"--joints",      "--pose",  "--delta",     "--description", "--duration", "--out",      "--tool",
        "--brush",       "--push",  "--step",      "--estop",       "--seed",     "--realtime", "--settings",
        "--list",        "--param", "--no-plots",  "--progress",    "--robot",    "--fri",      "--fri-timeout-periods",
        "--axis",        "--force", "--stiffness", "--mode",        "--hold",     "--poses",    "--baseline",
        "--flange-part", "--mount"})
    EXPECT_TRUE(names_option(r.out, o)) << o;
  // After a command, --help is the same text (not an unknown option).
  for (const char* command : {"fk", "sim", "experiment", "calibrate"}) {
    const auto c = capek({command, "--help"});
    EXPECT_EQ(c.exit_code, 0) << command << ": " << c.err;
    EXPECT_EQ(c.out, r.out) << command;
  }
}

// The names between "expected " and the next ';' or ')' of a usage error: "a, b, c or d".
std::vector<std::string> expected_names(const std::string& err) {
  const auto from = err.find("expected ");
  if (from == std::string::npos) return {};
  const auto to = err.find_first_of(";)", from);
  std::string list = err.substr(from + 9, to - from - 9);
  for (auto at = list.find(" or "); at != std::string::npos; at = list.find(" or ")) list.replace(at, 4, ", ");
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(0, item.find_first_not_of(' '));
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Every command the dispatcher accepts (its own list, from an unknown command's error) is in the
// help, as a line of its own, and is accepted with --help.
TEST(Cli, HelpNamesEveryCommandTheDispatcherAccepts) {
  const auto unknown = capek({"no-such-command"});
  EXPECT_EQ(unknown.exit_code, 2);
  const auto commands = expected_names(unknown.err);
  ASSERT_GE(commands.size(), 8u) << unknown.err;
  const std::string help = capek({"--help"}).out;
  for (const auto& c : commands) {
    EXPECT_TRUE(names_option(help, std::string("\n  ").append(c))) << c << " is not in capek --help";
    if (c == "bench") continue;  // capek-bench has its own help
    EXPECT_EQ(capek({c, "--help"}).exit_code, 0) << c;
  }
  for (const char* c : {"fk", "ik", "sim", "experiment", "calibrate", "clean", "check", "bench"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), c), commands.end()) << c;
}

// capek bench's benchmarks, from capek-bench's own list, each a line of capek --help.
TEST(Cli, HelpNamesEveryBenchmark) {
  const auto unknown = capek({"bench", "no-such-bench"});
  if (unknown.err.find("is not built") != std::string::npos) GTEST_SKIP() << unknown.err;
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  const auto benches = expected_names(unknown.err);
  ASSERT_GE(benches.size(), 6u) << unknown.err;
  const std::string help = capek({"--help"}).out;
  for (const auto& b : benches) EXPECT_TRUE(names_option(help, std::string("\n  bench ").append(b))) << "bench " << b;
}

// capek experiment NAME --help: each parameter of the procedure's spec on a line of its own with
// its compiled-in default, its unit and the range (or choices) the runner accepts, and its help.
TEST(CliExperiment, HelpListsEveryParameterWithDefaultUnitAndRange) {
  for (const std::string& name : experiment_names()) {
    const auto r = capek({"experiment", name, "--help"});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto procedure = make_procedure(name);
    std::string error;
    const auto defaults = experiment_params(*procedure, {}, &error);
    ASSERT_TRUE(defaults) << error;
    EXPECT_NE(r.out.find(procedure->summary()), std::string::npos) << name;
    for (const ParamSpec& s : procedure->spec()) {
      const auto at = r.out.find(std::string("\n  ").append(s.key).append(" "));
      ASSERT_NE(at, std::string::npos) << name << ": " << s.key << " missing in:\n" << r.out;
      const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
      // Built by appending: GCC 12's -Wrestrict misfires on `"literal" + std::string`.
      std::string unit;
      if (const std::string u = param_unit(s.key); !u.empty()) unit.append(" ").append(u);
      const std::string range = std::string("[").append(number_text(s.min)).append(", ").append(number_text(s.max)).append("]");
      if (s.kind == ParamSpec::Kind::Number) {
        const std::string def = std::string("default ").append(number_text(defaults->number(s.key))).append(unit);
        EXPECT_NE(line.find(def), std::string::npos) << line;
        EXPECT_NE(line.find(std::string(range).append(unit)), std::string::npos) << line;
      } else if (s.kind == ParamSpec::Kind::Numbers) {
        EXPECT_NE(line.find(range), std::string::npos) << line;
      } else {
        for (const auto& c : s.choices) EXPECT_NE(line.find(c), std::string::npos) << line;
      }
      EXPECT_NE(r.out.find(s.help, at), std::string::npos) << name << ": " << s.key << "'s help";
    }
  }
  // Without a name, --help is capek's own text; an unknown name is a usage error.
  EXPECT_EQ(capek({"experiment", "--help"}).out, capek({"--help"}).out);
  expect_usage_error({"experiment", "no-such", "--help"}, "no-such");
}

}  // namespace
}  // namespace capek
