// capek clean --shoe FILE …: brush a shoe under force control (core/clean) on the simulated cell, or
// over FRI on the robot (or capek-sim) with --robot.
#include <cstdio>
#include <memory>

#include "clean/cleaning_plan.hpp"
#include "clean/cleaning_run.hpp"
#include "commands.hpp"
#include "robot_link_options.hpp"
#include "shoe/coverage.hpp"
#include "shoe/shoe_description.hpp"
#include "sim/sim_link.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"
#ifdef CAPEK_HAVE_REPORT
#include "cleaning_figures.hpp"
#endif

namespace capek::cli {

int cmd_clean(Args& args, const std::vector<std::string>& command_line) {
  const auto shoe_file = args.value("--shoe");
  if (!shoe_file) args.fail("--shoe FILE is required (the built-in shoe: resources/shoes/builtin.yaml)");
  CleaningSettings clean;
  if (const auto f = args.number("--force", 1, 30)) clean.force_n = *f;
  if (const auto f = args.number("--force-limit", 5, 150)) clean.force_limit_n = *f;
  if (const auto v = args.number("--speed", 0.005, 0.2)) clean.stroke_speed_m_s = *v;
  if (const auto s = args.number("--spacing", 0.01, 0.2)) clean.stroke_spacing_m = *s;
  std::optional<std::pair<Eigen::Vector3d, double>> shift;
  if (const auto s = args.value("--shoe-shift")) {
    std::string error;
    shift = parse_shoe_shift(*s, &error);
    if (!shift) args.fail(error);
  }
  const auto leather = args.number("--leather-stiffness", 2000, 20000);
  clean.locate_shoe = !args.flag("--no-locate");
  ControllerSettings settings;
  if (const auto file = args.value("--settings")) {
    auto loaded = load_controller_yaml_file(*file);
    if (!loaded.ok()) args.fail("--settings: " + loaded.errors.front().to_string());
    settings = *loaded.value;
  }
  CellSettings cell_settings = CellSettings::builtin();
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) cell_settings.seed = static_cast<std::uint64_t>(*seed);
  const auto robot_link = robot_link_options(args);
  const auto out = args.value("--out");
  if (!out) args.fail("--out DIR is required");
  const bool plots = !args.flag("--no-plots");
  const bool progress = args.flag("--progress");
  args.finish();
  if (const auto p = clean.validate(); !p.empty()) args.fail(to_string(p.front()));

  auto loaded = load_shoe_yaml_file(*shoe_file);
  if (!loaded.ok()) args.fail("--shoe: " + loaded.errors.front().to_string());
  const ShoeDescription& shoe = *loaded.value;
  if (!robot_link && shoe.primitives.empty())
    args.fail("--shoe: " + *shoe_file +
              " is a scanned mesh; the simulated cell builds shoes from primitives only (MuJoCo collides a mesh as "
              "its convex hull): brush it on the robot with --robot");
  if (robot_link && (shift || leather)) args.fail("--shoe-shift and --leather-stiffness are the simulated cell's");
  const ToolDescription& tool = ToolDescription::builtin();
  if (!tool.roller) throw std::runtime_error("the brush tool file has no roller geometry");
  const RobotDescription& robot = RobotDescription::builtin();

  std::string error;
  Phrase why;
  auto plan = plan_cleaning(robot, shoe.mesh, shoe.pose, *tool.roller, clean, settings.period_s, &why);
  if (!plan) throw std::runtime_error("the plan cannot be run: " + to_string(why));
  std::fprintf(stderr, "capek: clean: %zu touches and %zu strokes planned, about %.0f s\n", plan->probes.size(),
               plan->strokes.size(), plan->estimated_s);

  cell_settings.period_s = settings.period_s;
  cell_settings.tool = ToolMount::Brush;
  cell_settings.shoe_present = true;
  cell_settings.shoe_pose = shoe.pose;
  cell_settings.shoe_parts = shoe.primitives;
  if (shift) {
    cell_settings.shoe_shift_m = shift->first;
    cell_settings.shoe_shift_yaw_rad = shift->second;
  }
  if (leather) cell_settings.shoe_stiffness_n_per_m = *leather;
  if (const auto problems = validate(cell_settings); !problems.empty()) args.fail("the cell: " + problems.front());

  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<RobotLink> link;
  if (robot_link) {
    const double planned_period_s = settings.period_s;
    link = open_robot_link(*robot_link, settings, nullptr);
    // The loop follows the robot's period: the plan's paths are sampled at the loop's.
    if (settings.period_s != planned_period_s) {
      cell_settings.period_s = settings.period_s;
      plan = plan_cleaning(robot, shoe.mesh, shoe.pose, *tool.roller, clean, settings.period_s, &why);
      if (!plan) throw std::runtime_error("the plan cannot be run at the robot's period: " + to_string(why));
    }
  } else {
    cell = SimulatedCell::create(robot, cell_settings, plan->entry, &error);
    if (!cell) throw std::runtime_error(error);
    link = std::make_unique<SimLink>(*cell, false);
  }
  RunMeta meta = run_meta("capek clean", command_line, cell_settings.seed, settings.period_s, robot.name, tool.name);
  meta.settings = settings.fingerprint();
  meta.extra.emplace_back("shoe", shoe.source);
  if (cell) {
    const Pose actual = cell_settings.actual_shoe_pose();
    meta.extra.emplace_back("shoe_shift_m", std::vector<double>{cell_settings.shoe_shift_m.x(), cell_settings.shoe_shift_m.y(),
                                                                cell_settings.shoe_shift_m.z()});
    meta.extra.emplace_back("shoe_shift_yaw_deg", rad_to_deg(cell_settings.shoe_shift_yaw_rad));
    meta.extra.emplace_back("leather_stiffness_n_per_m", cell_settings.shoe_stiffness_n_per_m);
    (void)actual;
  } else {
    meta.extra.emplace_back("robot_link", link->description());
  }
  CleaningHooks hooks;
  int shown = -1;
  if (progress)
    hooks.fraction = [&shown](int stroke, double, double overall) {
      const int tenths = static_cast<int>(overall * 10 + 1e-9);
      if (tenths <= shown) return;
      shown = tenths;
      std::fprintf(stderr, "capek: clean: progress %d %% (stroke %d)\n", 10 * tenths, stroke + 1);
    };
  if (progress) hooks.progress = [](const std::string& what) { std::fprintf(stderr, "capek: clean: %s\n", what.c_str()); };
  // Without --progress the run's own "the shoe found …" is not printed: say it once anyway.
  if (!progress)
    hooks.replanned = [](const CleaningPlan&, const ShoeFix& fix) {
      std::fprintf(stderr, "capek: clean: the shoe found %+.1f, %+.1f, %+.1f mm and %+.2f° from where expected\n",
                   1000 * fix.shift_m.x(), 1000 * fix.shift_m.y(), 1000 * fix.shift_m.z(), rad_to_deg(fix.yaw_rad));
    };
#ifdef CAPEK_HAVE_REPORT
  if (plots) hooks.render = report::render_cleaning;
#else
  (void)plots;
#endif
  Session session(*link, robot, settings, tool, cell.get());
  ImmediateAsker yes([](const Question&) { return true; });
  session.set_asker(&yes);
  if (!session.start(&error)) throw std::runtime_error(error);
  CoverageGrid coverage(shoe.mesh);
  const Pose shoe_in_base = cell ? cell_settings.actual_shoe_pose() : shoe.pose;
  const CleaningOutcome r =
      run_cleaning(*plan, session, clean, coverage, shoe_in_base, *tool.roller, *out, meta, hooks);
  if (r.refused) throw std::runtime_error("refused: " + r.reason);
  std::printf("%s\n", json_text(r.summary).c_str());
  if (!r.figure_error.empty()) std::fprintf(stderr, "capek: clean: figures: %s\n", r.figure_error.c_str());
  if (!r.completed) std::fprintf(stderr, "capek: clean: not completed: %s\n", r.reason.c_str());
  return r.completed ? 0 : 1;
}

}  // namespace capek::cli
