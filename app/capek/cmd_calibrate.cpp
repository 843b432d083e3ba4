// capek calibrate --tool NAME …: the payload calibration (core/calibration) headless, on the
// embedded simulated cell or over FRI. Writes the tool file (or, for a run without a tool, the
// baseline file) and a report beside it; every argument is checked before anything moves.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "calibration/calibration_baseline.hpp"
#include "calibration/calibration_report.hpp"
#include "calibration/calibration_run.hpp"
#include "commands.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "control/controller_settings.hpp"
#include "robot_link_options.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"
#include "util/text_file.hpp"

namespace capek::cli {
namespace {

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

}  // namespace

int cmd_calibrate(Args& args) {
  const auto name = args.value("--tool");
  if (!name) args.fail("--tool NAME is required");
  if (name->empty()) args.fail("--tool: expected a name");
  CalibrationRunSettings s;
  if (const auto n = args.integer("--poses", 6, 24)) s.poses.count = static_cast<int>(*n);
  CellSettings cell_settings = CellSettings::builtin();
  cell_settings.tool = ToolMount::Brush;
  if (const auto mount = args.choice("--mount", {"none", "flange", "brush"}))
    cell_settings.tool = std::array{ToolMount::None, ToolMount::Flange, ToolMount::Brush}[*mount];
  s.no_tool = cell_settings.tool == ToolMount::None;
  if (const auto brush = args.value("--brush")) {
    if (*brush == "on") {
      s.brush_off = false;
      s.brush_on = true;
    } else if (*brush == "both") {
      s.brush_on = true;
    } else if (*brush != "off") {
      args.fail("--brush: expected off, on or both, got '" + *brush + "'");
    }
    if (s.brush_on && cell_settings.tool != ToolMount::Brush)
      args.fail("--brush: the brush motor is not mounted (--mount " + std::string(to_string(cell_settings.tool)) + ")");
  }
  CalibrationBaseline baseline;
  bool have_baseline = false;
  if (const auto file = args.value("--baseline")) {
    if (s.no_tool) args.fail("--baseline: not with --mount none (that run makes the baseline)");
    Phrase why;
    if (!load_baseline(*file, baseline, &why)) args.fail("--baseline: " + to_string(why));
    have_baseline = true;
    s.baseline = baseline.estimate;
  }
  if (const Phrase why = check_calibration_settings(s); !why.empty()) args.fail("--brush: " + to_string(why));
  ToolPartSpec flange_part;
  bool have_flange = false;
  if (const auto file = args.value("--flange-part")) {
    if (s.no_tool) args.fail("--flange-part: not with --mount none");
    const auto loaded = load_tool_yaml_file(*file);
    if (!loaded.ok()) args.fail("--flange-part: " + loaded.errors.front().to_string());
    const auto& parts = loaded.value->parts;
    const auto it = std::find_if(parts.begin(), parts.end(), [](const ToolPartSpec& p) { return p.name == "flange"; });
    if (it == parts.end() && parts.size() != 1) args.fail("--flange-part: " + *file + ": no part named 'flange'");
    flange_part = it != parts.end() ? *it : parts.front();
    have_flange = true;
  }
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) cell_settings.seed = static_cast<std::uint64_t>(*seed);
  const auto robot_link = robot_link_options(args);  // --robot: over FRI instead of the embedded cell
  const auto out = args.value("--out");
  if (!out) args.fail("--out FILE is required");
  const std::filesystem::path out_path(*out);
  const std::filesystem::path dir = out_path.has_parent_path() ? out_path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) args.fail("--out: directory '" + dir.string() + "' does not exist");
  if (out_path.stem().empty()) args.fail("--out: expected a file name");
  args.finish();
  const std::string report_path = (dir / (out_path.stem().string() + ".report.md")).string();

  const RobotDescription& robot = RobotDescription::builtin();
  const JointVector start = named_pose("P3").value();  // the cell's rest above the shoe stand
  std::string error;
  // The baseline holds the arm's error at its own poses only: refuse a run that would plan others.
  if (have_baseline && !robot_link) {
    const auto planned = calibration_poses(robot, s.poses, start);
    if (const Phrase m = poses_mismatch(baseline.poses, planned); !planned.empty() && !m.empty())
      args.fail("--baseline: " + to_string(m));
  }

  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<RobotLink> link;
  ControllerSettings loop_settings;  // over FRI at the robot's period
  if (robot_link) {
    RobotState first;
    auto fri_link = open_robot_link(*robot_link, loop_settings, &first);
    if (have_baseline) {
      const auto planned = calibration_poses(robot, s.poses, first.q_rad);
      if (const Phrase m = poses_mismatch(baseline.poses, planned); !planned.empty() && !m.empty())
        throw std::runtime_error("--baseline: " + to_string(m));
    }
    link = std::move(fri_link);
  } else {
    cell = SimulatedCell::create(robot, cell_settings, start, &error);
    if (!cell) throw std::runtime_error(error);
    link = std::make_unique<SimLink>(*cell, false);
  }

  CalibrationHooks hooks;
  hooks.progress = [](const CalibrationProgress& p) {
    std::fprintf(stderr, "pose %d/%d%s: %s\n", p.pose, p.poses, p.brush_on ? " (brush on)" : "", to_string(p.phase));
  };
  // This command's session: one loop over the link (the calibration reads the raw wrench, so the
  // loop's tool does not enter the result). The operator confirmed every move by typing the
  // command; the console asks pose by pose.
  Session session(*link, robot, loop_settings, ToolDescription::none(), cell.get());
  ImmediateAsker yes([](const Question&) { return true; });
  session.set_asker(&yes);
  if (!session.start(&error)) throw std::runtime_error(error);
  const CalibrationRunResult r = run_calibration(session, s, hooks);
  const ToolDescription* current = builtin_tool(*name);
  const bool have_tool = r.completed && !s.no_tool;
  const ToolDescription tool =
      have_tool ? calibrated_tool(*name, r, current ? *current : ToolDescription::none(),
                                  have_flange ? std::optional<ToolPartSpec>(flange_part) : std::nullopt)
                : ToolDescription::none();
  write_file(report_path, calibration_report_md(*name, r, s, have_tool ? &tool : nullptr, current, link->description(), *out));
  if (!r.completed) {
    std::fprintf(stderr, "capek: calibrate: %s (report: %s)\n", r.error.c_str(), report_path.c_str());
    return 1;
  }
  const std::string text = s.no_tool ? baseline_json(r, s.poses) : calibrated_tool_yaml(tool, r);
  if (!write_file(*out, text)) throw std::runtime_error("cannot write " + *out);
  double worst = 0;
  for (double v : r.estimate.residual_force_n) worst = std::max(worst, v);
  nlohmann::ordered_json summary = {{"completed", true},
                                    {"baseline_run", s.no_tool},
                                    {"mass_kg", r.estimate.mass_kg},
                                    {"com_m", json_numbers(r.estimate.com_m)},
                                    {"condition", r.estimate.condition},
                                    {"worst_residual_force_n", worst},
                                    {"repeats", r.repeats}};
  if (r.brush_on_offset) summary["brush_on_offset"] = json_numbers(*r.brush_on_offset);
  summary["out"] = *out;
  summary["report"] = report_path;
  std::printf("%s\n", json_text(summary).c_str());
  return 0;
}

}  // namespace capek::cli
