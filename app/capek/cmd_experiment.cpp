// capek experiment NAME …: the thesis experiments (core/experiments) on the simulated cell, or
// over FRI on the robot (or capek-sim) with --robot.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "experiments/runner.hpp"
#include "robot_link_options.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"
#include "util/number_text.hpp"
#ifdef CAPEK_HAVE_REPORT
#include "report_plots.hpp"
#endif

namespace capek::cli {
namespace {

// A parameter's compiled-in default as --param takes it ("P1,P2", "0.017"). Appended piece by
// piece: GCC 12's -Wrestrict misfires on `"literal" + std::string` (as in parameters.cpp).
std::string default_text(const Params& p, const ParamSpec& s) {
  std::string out;
  auto add = [&out](const std::string& t) {
    if (!out.empty()) out.append(",");
    out.append(t);
  };
  switch (s.kind) {
    case ParamSpec::Kind::Number: return number_text(p.number(s.key));
    case ParamSpec::Kind::Text: return p.text(s.key);
    case ParamSpec::Kind::Numbers:
      for (double v : p.numbers(s.key)) add(number_text(v));
      break;
    case ParamSpec::Kind::Texts:
      for (const auto& t : p.texts(s.key)) add(t);
      break;
  }
  return out;
}

// What values the runner accepts (parameters.cpp's checks, in words).
std::string accepted_text(const ParamSpec& s, const std::string& unit) {
  std::string out;
  if (s.kind == ParamSpec::Kind::Number || s.kind == ParamSpec::Kind::Numbers) {
    out.append(s.kind == ParamSpec::Kind::Numbers ? "numbers, each in [" : "in [");
    out.append(number_text(s.min)).append(", ").append(number_text(s.max)).append("]");
    if (!unit.empty()) out.append(" ").append(unit);
  } else if (s.choices.empty()) {
    out.append("any text");
  } else {
    out.append(s.kind == ParamSpec::Kind::Texts ? "one or more of " : "one of ");
    for (std::size_t i = 0; i < s.choices.size(); ++i) out.append(i ? ", " : "").append(s.choices[i]);
  }
  if (s.multiple > 1) out.append(", ").append(std::to_string(s.multiple)).append(" values per entry");
  return out;
}

}  // namespace

int cmd_experiment_help(const std::string& name) {
  const auto procedure = make_procedure(name);
  if (!procedure) throw UsageError("experiment: unknown experiment '" + name + "' (see capek experiment --list)");
  std::string error;
  const auto defaults = experiment_params(*procedure, {}, &error);
  if (!defaults) throw std::runtime_error(error);  // the compiled-in file: the core's tests check it
  std::printf("capek experiment %s: %s\n\n", name.c_str(), procedure->summary().c_str());
  std::printf("Usage: capek experiment %s [--param KEY=VALUE ...] --out DIR [options: capek --help]\n\n",
              name.c_str());
  std::printf("Parameters (a list as a,b,c; defaults from resources/experiments/%s.yaml):\n", name.c_str());
  // Everything from the procedure's own spec: the runner checks exactly these.
  for (const ParamSpec& s : procedure->spec()) {
    const std::string unit = param_unit(s.key);
    std::string def = default_text(*defaults, s);
    if (!unit.empty()) def.append(" ").append(unit);
    std::printf("  %-20s default %s; %s\n", s.key.c_str(), def.c_str(), accepted_text(s, unit).c_str());
    std::printf("  %-20s %s\n", "", s.help.c_str());
  }
  return 0;
}

int cmd_experiment(Args& args, const std::vector<std::string>& command_line) {
  if (args.flag("--list")) {
    args.finish();
    for (const auto& name : experiment_names())
      std::printf("%-19s %s\n", name.c_str(), make_procedure(name)->summary().c_str());
    return 0;
  }
  const auto name = args.positional();
  if (!name) args.fail("expected an experiment name (see capek experiment --list)");
  auto procedure = make_procedure(*name);
  if (!procedure) args.fail("unknown experiment '" + *name + "' (see capek experiment --list)");
  std::vector<std::string> overrides;
  while (const auto p = args.value("--param")) overrides.push_back(*p);
  // simulated-force keeps the controller issue's spelling: --axis, --force, --hold, and --mode with
  // --stiffness as one case "MODE-K" (robust and 1000 N/m when only one of them is given).
  if (*name == "simulated-force") {
    if (const auto axis = args.value("--axis")) {
      if (*axis != "x" && *axis != "y" && *axis != "z") args.fail("--axis: expected x, y or z, got '" + *axis + "'");
      overrides.push_back("axes=" + *axis);
    }
    if (const auto f = args.value("--force")) overrides.push_back("force_n=" + *f);
    if (const auto h = args.value("--hold")) overrides.push_back("hold_s=" + *h);
    const auto mode = args.value("--mode");
    const auto k = args.value("--stiffness");
    if (mode && *mode != "thesis" && *mode != "robust")
      args.fail("--mode: expected thesis or robust, got '" + *mode + "'");
    if (k && (!parse_number(*k) || *parse_number(*k) <= 0))
      args.fail("--stiffness: expected a positive stiffness in N/m, got '" + *k + "'");
    if (mode || k) overrides.push_back("cases=" + mode.value_or("robust") + "-" + k.value_or("1000"));
  }
  ControllerSettings settings;
  if (const auto file = args.value("--settings")) {
    auto loaded = load_controller_yaml_file(*file);
    if (!loaded.ok()) args.fail("--settings: " + loaded.errors.front().to_string());
    settings = *loaded.value;
  }
  CellSettings base = CellSettings::builtin();
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) base.seed = static_cast<std::uint64_t>(*seed);
  const auto robot_link = robot_link_options(args);  // --robot: over FRI instead of the embedded cell
  const auto out = args.value("--out");
  if (!out) args.fail("--out DIR is required");
  const bool plots = !args.flag("--no-plots");
  const bool progress = args.flag("--progress");
  args.finish();
  std::string error;
  const auto params = experiment_params(*procedure, overrides, &error);
  if (!params) args.fail("--param: " + error);
  // The procedure's own controller (mode, K, K_p where the thesis fixes them) over --settings.
  ControllerSettings run_settings = procedure->settings(*params, settings);
  if (const auto problems = run_settings.validate(); !problems.empty()) args.fail("--settings: " + problems.front());

  CellSettings cell_settings = experiment_cell_settings(*procedure, *params, base);
  cell_settings.period_s = run_settings.period_s;
  const RobotDescription& robot = RobotDescription::builtin();
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<RobotLink> link;
  if (robot_link) {
    // The session is held until commanding; the runner then moves to the procedure's start pose.
    link = open_robot_link(*robot_link, run_settings, nullptr);
    cell_settings.period_s = run_settings.period_s;
  } else {
    cell = SimulatedCell::create(robot, cell_settings, procedure->start_pose(*params), &error);
    if (!cell) throw std::runtime_error(error);
    link = std::make_unique<SimLink>(*cell, false);
  }
  const ToolDescription& tool = experiment_tool(cell_settings.tool);
  RunMeta meta = run_meta("capek experiment " + *name, command_line, cell_settings.seed, run_settings.period_s,
                          robot.name, tool.name);
  meta.settings = run_settings.fingerprint();
  meta.extra.emplace_back("controller_yaml", controller_yaml(run_settings));
  if (robot_link) meta.extra.emplace_back("robot_link", link->description());
  ExperimentHooks hooks;
  // On stderr, so the summary on stdout stays the JSON it is: a line per tenth of the run.
  int shown_tenths = -1;
  if (progress)
    hooks.fraction = [&shown_tenths](double f) {
      const int tenths = static_cast<int>(f * 10 + 1e-9);
      if (tenths <= shown_tenths) return;
      shown_tenths = tenths;
      std::fprintf(stderr, "capek: experiment: progress %d %%\n", 10 * tenths);
    };
#ifdef CAPEK_HAVE_REPORT
  if (plots) hooks.render_plots = report::render_plots;
#else
  (void)plots;  // built without Qt: report.md says no plots were rendered
#endif
  // This command's session: one loop over the link, with the procedure's controller and tool.
  Session session(*link, robot, run_settings, tool, cell.get());
  // The operator confirmed by typing the command; the console asks with its confirmation dialog.
  ImmediateAsker yes([](const Question&) { return true; });
  session.set_asker(&yes);
  if (!session.start(&error)) throw std::runtime_error(error);
  const ExperimentOutcome r = run_experiment(*procedure, *params, session, tool, *out, meta, hooks);
  if (r.refused) throw std::runtime_error("refused: " + r.reason);
  // The summary as data from the run (the text summary.json holds), not read back from disk.
  std::printf("%s\n", json_text(experiment_summary(*procedure, *params, r)).c_str());
  if (!r.plot_error.empty()) std::fprintf(stderr, "capek: experiment: plots: %s\n", r.plot_error.c_str());
  if (r.aborted) std::fprintf(stderr, "capek: experiment: aborted: %s\n", r.reason.c_str());
  return r.completed ? 0 : 1;
}

}  // namespace capek::cli
