// capek experiment NAME …: the thesis experiments as procedures on the simulated cell.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "experiments/simulated_force.hpp"
#include "fri/fri_session.hpp"
#include "fri/realtime.hpp"
#include "sim/sim_link.hpp"
#include "util/json_writer.hpp"
#include "util/text_file.hpp"

namespace capek::cli {
namespace {

struct ExperimentInfo {
  const char* name;
  const char* summary;
};
constexpr ExperimentInfo kExperiments[] = {
    {"simulated-force", "thesis 9.4: ±F simulated along one axis at P3; deflection and 63 % time constants"},
};

int simulated_force(Args& args, const std::vector<std::string>& command_line) {
  SimulatedForceParams p;
  const auto axis = args.value("--axis");
  if (!axis) args.fail("--axis x|y|z is required");
  if (*axis == "x")
    p.axis = 0;
  else if (*axis == "y")
    p.axis = 1;
  else if (*axis == "z")
    p.axis = 2;
  else
    args.fail("--axis: expected x, y or z, got '" + *axis + "'");
  ControllerSettings settings;
  if (const auto file = args.value("--settings")) {
    auto loaded = load_controller_yaml_file(*file);
    if (!loaded.ok()) args.fail("--settings: " + loaded.errors.front().to_string());
    settings = *loaded.value;
  }
  if (const auto f = args.value("--force")) {
    const auto v = parse_number(*f);
    if (!v || *v <= 0 || *v > 100) args.fail("--force: expected newtons in (0, 100], got '" + *f + "'");
    p.force_n = *v;
  }
  if (const auto k = args.value("--stiffness")) {
    const auto v = parse_number(*k);
    if (!v || *v < 10 || *v > 1e5) args.fail("--stiffness: expected N/m in [10, 100000], got '" + *k + "'");
    settings.stiffness[0] = settings.stiffness[1] = settings.stiffness[2] = *v;
  }
  if (const auto m = args.value("--mode")) {
    if (*m == "thesis")
      settings.mode = ComplianceMode::Thesis;
    else if (*m == "robust")
      settings.mode = ComplianceMode::Robust;
    else
      args.fail("--mode: expected thesis or robust, got '" + *m + "'");
  }
  if (const auto h = args.value("--hold")) {
    const auto v = parse_number(*h);
    if (!v || *v < 0.5 || *v > 60) args.fail("--hold: expected seconds in [0.5, 60], got '" + *h + "'");
    p.hold_s = *v;
  }
  CellSettings cell_settings = CellSettings::builtin();
  cell_settings.tool = ToolMount::Flange;  // thesis 9.4: the extended flange, no brush
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) cell_settings.seed = static_cast<std::uint64_t>(*seed);
  // --robot HOST[:PORT]: the real robot (or capek-sim) over FRI instead of the embedded cell.
  const auto robot_arg = args.value("--robot");
  fri::Version fri_version = fri::Version::V1_15;
  if (const auto v = args.value("--fri")) {
    if (!robot_arg) args.fail("--fri: only with --robot");
    if (*v == "2.7")
      fri_version = fri::Version::V2_7;
    else if (*v != "1.14" && *v != "1.15" && *v != "1.16")
      args.fail("--fri: expected 1.14, 1.15, 1.16 or 2.7, got '" + *v + "'");
  }
  fri::FriLinkSettings fri_settings;
  if (const auto n = args.integer("--fri-timeout-periods", 1, 100000)) {
    if (!robot_arg) args.fail("--fri-timeout-periods: only with --robot");
    fri_settings.receive_timeout_periods = static_cast<int>(*n);
  }
  if (robot_arg) {
    std::string why;
    if (!fri::robot_link_settings(*robot_arg, fri_version, fri_settings, &why)) args.fail("--robot: " + why);
  }
  const auto out = args.value("--out");
  if (!out) args.fail("--out DIR is required");
  args.finish();
  cell_settings.period_s = settings.period_s;
  if (const auto problems = settings.validate(); !problems.empty()) args.fail("settings: " + problems.front());

  const RobotDescription& robot = RobotDescription::builtin();
  std::string error;
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<RobotLink> link;
  if (robot_arg) {
    // The robot must stand at P3 (capek-sim --pose P3); the session is held until commanding.
    fri_settings.expected_period_s = settings.period_s;
    // The link's thread above the loop, the loop above everything else, where allowed.
    fri_settings.realtime_priority = 80;
    fri::try_realtime_priority(70);
    auto fri_link = std::make_unique<fri::FriLink>(fri_settings);
    if (!fri_link->start(&error)) throw std::runtime_error(error);
    RobotState first;
    if (!fri::hold_until_commanding(*fri_link, first, 60, &error)) throw std::runtime_error(error);
    if (std::abs(fri_link->period_s() - settings.period_s) > 1e-9)
      throw std::runtime_error("the robot's period " + std::to_string(fri_link->period_s()) +
                               " s differs from the controller's " + std::to_string(settings.period_s) + " s");
    link = std::move(fri_link);
  } else {
    cell = SimulatedCell::create(robot, cell_settings, named_pose("P3").value(), &error);
    if (!cell) args.fail(error);
    link = std::make_unique<SimLink>(*cell, false);
  }
  const ToolDescription tool = *builtin_tool("flange");
  RunMeta meta = run_meta("capek experiment simulated-force", command_line, cell_settings.seed, settings.period_s,
                          robot.name, tool.name);
  meta.controller_mode = to_string(settings.mode);
  meta.parameters = {{"axis", *axis}, {"force_n", p.force_n}, {"hold_s", p.hold_s}, {"pose", "P3"}};
  meta.settings_json = "\"" + settings.fingerprint() + "\"";
  meta.extra.emplace_back("controller_yaml", JsonWriter::quote(controller_yaml(settings)));
  std::error_code ec;
  std::filesystem::create_directories(*out, ec);
  if (ec) throw std::runtime_error("cannot create " + *out + ": " + ec.message());
  if (robot_arg) meta.extra.emplace_back("robot_link", JsonWriter::quote(link->description()));
  const SimulatedForceResult r = run_simulated_force(*link, robot, settings, tool, p, *out, meta);
  std::printf("%s", read_text_file(*out + "/summary.json").value_or("{}\n").c_str());
  return r.completed ? 0 : 1;
}

}  // namespace

int cmd_experiment(Args& args, const std::vector<std::string>& command_line) {
  if (args.flag("--list")) {
    args.finish();
    for (const auto& e : kExperiments) std::printf("%-18s %s\n", e.name, e.summary);
    return 0;
  }
  const auto name = args.positional();
  if (!name) args.fail("expected an experiment name (see capek experiment --list)");
  if (*name == "simulated-force") return simulated_force(args, command_line);
  args.fail("unknown experiment '" + *name + "' (see capek experiment --list)");
  return 2;
}

}  // namespace capek::cli
