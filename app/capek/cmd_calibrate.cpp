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

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
// One snprintf for the whole vector (GCC 12's -Wrestrict misfires on "[" + std::string chains).
std::string vec3(const Eigen::Vector3d& v, double scale = 1, const char* f = "%.4f") {
  const std::string pattern = std::string("[") + f + ", " + f + ", " + f + "]";
  char buf[128];
  std::snprintf(buf, sizeof buf, pattern.c_str(), scale * v.x(), scale * v.y(), scale * v.z());
  return buf;
}

std::string tool_lines(const ToolDescription& t) {
  std::string s;
  for (const auto& p : t.parts)
    s += "| " + p.name + " | " + fmt("%.4f", p.mass_kg) + " | " + vec3(p.com_m, 1e3, "%.1f") + " |\n";
  return s;
}

// The report beside the output: what was measured, how well, and the current tool file beside it.
std::string report_md(const std::string& name, const CalibrationRunResult& r, const CalibrationRunSettings& s,
                      const ToolDescription* result_tool, const ToolDescription* current, const std::string& link,
                      const std::string& out) {
  std::string md = "# Tool calibration: " + name + "\n\n";
  md += "Link: " + link + ". Poses: " + std::to_string(r.poses.size()) + ", brush " +
        (s.brush_off && s.brush_on ? "off and on"
         : s.brush_on              ? "on"
                                   : "off") +
        (s.no_tool ? ", no tool (baseline run)" : "") +
        (s.baseline ? ", baseline subtracted" : ", no baseline (the arm's model error stays in the result)") + ".\n\n";
  if (!r.completed) {
    md += "**Not completed:** " + r.error + "\n";
    return md;
  }
  md += "**Completed.** Written: `" + out + "`.\n\n";
  const PayloadEstimate& e = r.estimate;
  md += "## Estimate\n\n";
  md += "- mass: " + fmt("%.4f", e.mass_kg) + " kg\n";
  md += "- centre of mass (flange frame): " + vec3(e.com_m, 1e3, "%.1f") + " mm\n";
  md += "- wrench offset (flange frame): f " + vec3(e.offset.head<3>(), 1, "%.3f") + " N, m " +
        vec3(e.offset.tail<3>(), 1, "%.4f") + " N·m\n";
  md += "- condition number: " + fmt("%.2f", e.condition) + " (refused above " + fmt("%.0f", kMaxPayloadCondition) +
        ")\n";
  md += "- recordings repeated after a disturbance: " + std::to_string(r.repeats) + "\n";
  if (r.brush_on_offset)
    md += "- brush-on shift (flange frame): f " + vec3(r.brush_on_offset->head<3>(), 1, "%.3f") + " N, m " +
          vec3(r.brush_on_offset->tail<3>(), 1, "%.4f") + " N·m\n";
  md += "\n## Residuals per pose (after the fit)\n\n| pose | force [N] | moment [N·m] |\n|---|---|---|\n";
  for (std::size_t i = 0; i < e.residual_force_n.size(); ++i)
    md += "| " + std::to_string(i + 1) + " | " + fmt("%.3f", e.residual_force_n[i]) + " | " +
          fmt("%.4f", i < e.residual_moment_nm.size() ? e.residual_moment_nm[i] : NAN) + " |\n";
  if (result_tool) {
    md += "\n## Tool file\n\n| part | mass [kg] | centre of mass [mm] |\n|---|---|---|\n" + tool_lines(*result_tool);
    md +=
        "| total | " + fmt("%.4f", result_tool->total_mass()) + " | " + vec3(result_tool->com(), 1e3, "%.1f") + " |\n";
    if (current) {
      md += "\n## The current tool file (" + current->name +
            ")\n\n| part | mass [kg] | centre of mass [mm] |\n|---|---|---|\n" + tool_lines(*current);
      md += "| total | " + fmt("%.4f", current->total_mass()) + " | " + vec3(current->com(), 1e3, "%.1f") + " |\n";
      md += "\nbrush-on offset f " + vec3(current->brush_on_offset.head<3>(), 1, "%.3f") + " N; total mass change " +
            fmt("%+.4f", result_tool->total_mass() - current->total_mass()) + " kg.\n";
    }
  }
  return md;
}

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
    std::string why;
    if (!load_baseline(*file, baseline, &why)) args.fail("--baseline: " + why);
    have_baseline = true;
    s.baseline = baseline.estimate;
  }
  if (const std::string why = check_calibration_settings(s); !why.empty()) args.fail("--brush: " + why);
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
    const auto planned = calibration_poses(robot, s.poses, start, &error);
    if (const std::string m = poses_mismatch(baseline.poses, planned); !planned.empty() && !m.empty())
      args.fail("--baseline: " + m);
  }

  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<RobotLink> link;
  ControllerSettings loop_settings;  // over FRI at the robot's period
  if (robot_link) {
    RobotState first;
    auto fri_link = open_robot_link(*robot_link, loop_settings, &first);
    if (have_baseline) {
      const auto planned = calibration_poses(robot, s.poses, first.q_rad, &error);
      if (const std::string m = poses_mismatch(baseline.poses, planned); !planned.empty() && !m.empty())
        throw std::runtime_error("--baseline: " + m);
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
  write_file(report_path, report_md(*name, r, s, have_tool ? &tool : nullptr, current, link->description(), *out));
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
