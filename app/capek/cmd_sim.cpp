// capek sim: holds a pose (or steps a joint) on the simulated cell with scripted brush,
// pushes and e-stops, and records every cycle as samples.csv + meta.json.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "config/named_poses.hpp"
#include "config/robot_yaml.hpp"
#include "link/state_sample.hpp"
#include "record/csv_sample_writer.hpp"
#include "record/meta_json.hpp"
#include "sim/simulated_cell.hpp"
#include "util/json.hpp"

namespace capek::cli {
namespace {

struct TimeRange {
  double t0 = 0, t1 = INFINITY;
};

// "T" or "T0-T1" (seconds, T1 > T0).
std::optional<TimeRange> parse_range(const std::string& s, bool allow_open) {
  const auto dash = s.find('-', 1);
  TimeRange r;
  const auto a = parse_number(s.substr(0, dash));
  if (!a || *a < 0) return std::nullopt;
  r.t0 = *a;
  if (dash == std::string::npos) return allow_open ? std::optional<TimeRange>(r) : std::nullopt;
  const auto b = parse_number(s.substr(dash + 1));
  if (!b || *b <= *a) return std::nullopt;
  r.t1 = *b;
  return r;
}

struct Push {
  Eigen::Vector3d force;
  TimeRange when;
};
struct EStop {
  std::vector<EStopSource> sources;
  TimeRange when;  // pressed at t0, released (and the cabinet reset) at t1
};
struct Step {
  int joint = 0;
  double rad = 0, t = 0;
};

struct SimPlan {
  JointVector q0;
  std::string pose_label;
  double duration_s = 0;
  std::optional<bool> brush_constant;
  std::optional<TimeRange> brush_on;
  std::vector<Push> pushes;
  std::vector<EStop> estops;
  std::optional<Step> step;
  bool realtime = false;
  std::string out;
};

std::vector<EStopSource> estop_sources(const std::string& name) {
  if (name == "smartpad") return {EStopSource::SmartPad};
  if (name == "external") return {EStopSource::ExternalA, EStopSource::ExternalB};
  if (name == "external-a") return {EStopSource::ExternalA};
  if (name == "external-b") return {EStopSource::ExternalB};
  if (name == "partner") return {EStopSource::Partner};
  return {};
}

}  // namespace

int cmd_sim(Args& args, const std::vector<std::string>& command_line) {
  RobotDescription robot = RobotDescription::builtin();
  if (const auto file = args.value("--description")) {
    auto loaded = load_robot_yaml_file(*file);
    if (!loaded.ok()) args.fail("--description: " + loaded.errors.front().to_string());
    robot = *loaded.value;
  }
  CellSettings settings = CellSettings::builtin();
  if (const auto file = args.value("--settings")) {
    auto loaded = load_cell_yaml_file(*file);
    if (!loaded.ok()) args.fail("--settings: " + loaded.errors.front().to_string());
    settings = *loaded.value;
  }
  SimPlan plan;
  const auto pose = args.value("--pose");
  if (!pose) args.fail("--pose NAME|q1,…,q7 is required (named: P1…P5)");
  if (const auto named = named_pose(*pose)) {
    plan.q0 = *named;
  } else {
    const auto parts = split(*pose, ',');
    if (parts.size() != kJoints)
      args.fail("--pose: unknown pose '" + *pose + "' (named: P1…P5, or 7 comma-separated radians)");
    for (int i = 0; i < kJoints; ++i) {
      const auto v = parse_number(parts[i]);
      if (!v) args.fail("--pose: '" + parts[i] + "' is not a number");
      plan.q0[i] = *v;
    }
    if (!robot.within_limits(plan.q0)) args.fail("--pose: outside the joint limits");
  }
  plan.pose_label = *pose;
  const auto duration = args.value("--duration");
  if (!duration) args.fail("--duration SECONDS is required");
  const auto d = parse_number(*duration);
  if (!d || *d <= 0 || *d > 3600) args.fail("--duration: expected seconds in (0, 3600], got '" + *duration + "'");
  plan.duration_s = *d;
  if (const auto tool = args.choice("--tool", {"none", "flange", "brush"}))
    settings.tool = std::array{ToolMount::None, ToolMount::Flange, ToolMount::Brush}[*tool];
  if (const auto brush = args.value("--brush")) {
    if (*brush == "on" || *brush == "off") {
      plan.brush_constant = *brush == "on";
    } else if (brush->rfind("on@", 0) == 0) {
      plan.brush_on = parse_range(brush->substr(3), true);
      if (!plan.brush_on) args.fail("--brush: expected on, off, on@T or on@T0-T1, got '" + *brush + "'");
    } else {
      args.fail("--brush: expected on, off, on@T or on@T0-T1, got '" + *brush + "'");
    }
    if (settings.tool != ToolMount::Brush && (plan.brush_on || plan.brush_constant.value_or(false)))
      args.fail("--brush: the brush motor is not mounted (--tool " + std::string(to_string(settings.tool)) + ")");
  }
  while (const auto push = args.value("--push")) {
    const auto at = push->find('@');
    if (at == std::string::npos) args.fail("--push: expected FX,FY,FZ@T0-T1 (newtons, seconds), got '" + *push + "'");
    const auto f = split(push->substr(0, at), ',');
    const auto when = parse_range(push->substr(at + 1), false);
    if (f.size() != 3 || !when) args.fail("--push: expected FX,FY,FZ@T0-T1 (newtons, seconds), got '" + *push + "'");
    Push p{Eigen::Vector3d::Zero(), *when};
    for (int k = 0; k < 3; ++k) {
      const auto v = parse_number(f[k]);
      if (!v || std::abs(*v) > 500) args.fail("--push: force '" + f[k] + "' is not a number within ±500 N");
      p.force[k] = *v;
    }
    plan.pushes.push_back(p);
  }
  if (const auto step = args.value("--step")) {
    const auto at = step->find('@');
    const auto parts = split(step->substr(0, at == std::string::npos ? step->size() : at), ',');
    long long j = 0;
    double rad = NAN, t = -1;
    if (parts.size() == 2) {
      j = parse_integer(parts[0]).value_or(0);
      rad = parse_number(parts[1]).value_or(NAN);
    }
    if (at != std::string::npos) t = parse_number(step->substr(at + 1)).value_or(-1);
    if (j < 1 || j > kJoints || !std::isfinite(rad) || t < 0)
      args.fail("--step: expected JOINT,RAD@T (joint 1–7, radians, seconds), got '" + *step + "'");
    plan.step = Step{static_cast<int>(j) - 1, rad, t};
    JointVector target = plan.q0;
    target[plan.step->joint] += rad;
    if (!robot.within_limits(target)) args.fail("--step: the step leaves joint " + parts[0] + "'s limits");
  }
  while (const auto estop = args.value("--estop")) {
    const auto at = estop->find('@');
    const auto sources = estop_sources(estop->substr(0, at));
    const auto when = at == std::string::npos ? std::nullopt : parse_range(estop->substr(at + 1), true);
    if (sources.empty() || !when)
      args.fail(
          "--estop: expected SOURCE@T or SOURCE@T0-T1 with SOURCE smartpad, external, external-a, external-b "
          "or partner, got '" +
          *estop + "'");
    plan.estops.push_back({sources, *when});
  }
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) settings.seed = static_cast<std::uint64_t>(*seed);
  plan.realtime = args.flag("--realtime");
  const auto out = args.value("--out");
  if (!out) args.fail("--out DIR is required");
  plan.out = *out;
  args.finish();

  std::string error;
  auto cell = SimulatedCell::create(robot, settings, plan.q0, &error);
  if (!cell) args.fail(error);

  // Every argument is good: only now does anything touch the disk.
  std::error_code ec;
  std::filesystem::create_directories(plan.out, ec);
  if (ec) throw std::runtime_error("cannot create " + plan.out + ": " + ec.message());
  CsvSampleWriter csv(plan.out + "/samples.csv", false);
  if (!csv.ok()) throw std::runtime_error(to_string(csv.error()));

  StateSampler sampler(robot);
  Sample sample;
  RobotCommand command;
  command.q_rad = plan.q0;
  std::vector<std::pair<double, std::string>> stops;
  std::string last_reason;
  const auto clock_start = std::chrono::steady_clock::now();
  const std::string started_utc = iso8601_utc(std::chrono::system_clock::now());
  const long cycles = std::lround(plan.duration_s / settings.period_s);
  auto write = [&](const RobotState& s) {
    sampler.fill(s, 0, 0, sample);
    if (!csv.write(sample)) throw std::runtime_error(to_string(csv.error()));
  };
  write(cell->state());
  for (long k = 1; k <= cycles; ++k) {
    const double t = cell->time_s();  // commands for the period starting now
    command.q_rad = plan.q0;
    if (plan.step && t + 1e-9 >= plan.step->t) command.q_rad[plan.step->joint] += plan.step->rad;
    command.brush_on = plan.brush_constant.value_or(false) ||
                       (plan.brush_on && t + 1e-9 >= plan.brush_on->t0 && t + 1e-9 < plan.brush_on->t1);
    Wrench push = Wrench::Zero();
    for (const auto& p : plan.pushes)
      if (t + 1e-9 >= p.when.t0 && t + 1e-9 < p.when.t1) push.head<3>() += p.force;
    cell->set_push(push);
    for (const auto& e : plan.estops) {
      const bool pressed = t + 1e-9 >= e.when.t0 && t + 1e-9 < e.when.t1;
      for (auto src : e.sources) cell->set_estop(src, pressed);
    }
    if (!cell->stop_reason().empty()) cell->reset();  // the operator resets once every cause is gone
    write(cell->step(command));
    if (cell->stop_reason() != last_reason) {
      last_reason = cell->stop_reason();
      stops.emplace_back(cell->time_s(), last_reason.empty() ? "drives back after reset" : last_reason);
    }
    if (plan.realtime)
      std::this_thread::sleep_until(clock_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                      std::chrono::duration<double>(k * settings.period_s)));
  }
  if (!csv.close()) throw std::runtime_error(to_string(csv.error()));

  RunMeta meta =
      run_meta("capek sim", command_line, settings.seed, settings.period_s, robot.name, to_string(settings.tool));
  meta.fault_codes[0] = "none (capek sim runs no supervisor)";
  meta.parameters = {
      {"pose", plan.pose_label}, {"duration_s", plan.duration_s}, {"realtime", plan.realtime ? 1.0 : 0.0}};
  meta.settings = {{"timestep_s", settings.timestep_s},
                   {"smoothing_s", settings.smoothing_s},
                   {"kp_nm_per_rad", json_numbers(settings.kp_nm_per_rad)},
                   {"kd_nms_per_rad", json_numbers(settings.kd_nms_per_rad)},
                   {"torque_noise_nm", json_numbers(settings.torque_noise_nm)},
                   {"flange_mass_kg", settings.flange.mass_kg},
                   {"brush_motor_mass_kg", settings.brush_motor.mass_kg},
                   {"brush_speed_rpm", settings.brush_speed_rpm},
                   {"shoe_stiffness_n_per_m", settings.shoe_stiffness_n_per_m}};
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& [t, what] : stops) events.push_back({{"t_s", t}, {"event", what}});
  meta.extra.emplace_back("cabinet_events", std::move(events));
  if (!write_text_file_atomically(plan.out + "/meta.json", meta_json(meta), &error)) throw std::runtime_error(error);
  std::printf("%s\n", json_text({{"samples", cycles + 1}, {"out", plan.out}}).c_str());
  return 0;
}

}  // namespace capek::cli
