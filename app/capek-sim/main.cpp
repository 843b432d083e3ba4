// capek-sim: the simulated cell as a KUKA controller with an FRI joint-overlay application.
// It sends monitoring messages every period to the FRI client (--client), walks the session
// through its states while the client answers, and ends it (IDLE) when the replies stop, the
// session's time is up or on SIGINT/SIGTERM. A JSON summary of the session goes to stdout.
#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "capek_version.hpp"
#include "cli_args.hpp"
#include "config/named_poses.hpp"
#include "fri/realtime.hpp"
#include "fri/simulated_controller.hpp"
#include "util/json.hpp"

namespace {

constexpr const char* kHelp =
    R"(capek-sim — the simulated cell served over KUKA FRI (a cabinet with a joint-overlay app)

Usage: capek-sim [OPTIONS]
       capek-sim --help | --version

Options (each at most once; the default in brackets):
  --port N                 the controller's own UDP port (0: any free one)            [30200]
  --client HOST:PORT       the FRI client's address (FriLink's bound port)            [127.0.0.1:30200]
  --period-ms N            sendPeriod, 1–10 ms                                        [10]
  --fri V                  protocol: 1.15 (also 1.14, 1.16: bare) or 2.7 (length+CRC) [1.15]
  --receive-multiplier N   the client answers every N-th message                      [1]
  --pose NAME              the start pose (resources/poses.yaml)                      [P3]
  --tool T                 what is mounted on the flange                              [flange]
  --operation-mode M       the mode the cabinet reports: T1 (manual reduced speed), T2, AUT [AUT]
  --session-s S            end the session (IDLE) after S seconds; 0 = run until a signal
  --drop-replies-after S   test switch: ignore every reply after S seconds
  --idle-after-missed N    missing replies in a row that end the session             [10]
  --fair-after-missed N    missing replies in a row that drop the quality to FAIR     [2]
                           (a test on a loaded machine: below GOOD the client stops)
  --await-s S              how long to wait for the client's first reply              [30]
  --seed N                 the cell's noise seed (and the timestamp jitter's)
  --jitter-timestamps-ms A test switch: space the timestamps period ± up to A ms (A below
                           the period); the messages still go out once a period      [0]
  --rt-priority N          SCHED_FIFO priority of the controller thread, 0 = normal    [80]
                           (used where the system allows it, else normal priority)
  --cpu N|none             the CPU of the controller thread: on loopback the client's
                           wake-up happens there; `capek --robot` pins its loop to the
                           last CPU, so --cpu LAST pairs them as capek bench fri --pin
                           same does (not the default: tests run several at once) [none]
  --help                   this text
  --version                the version
Exit codes: 0 session ended, 1 run-time failure, 2 bad arguments.
)";

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop = true;
}

int run(std::vector<std::string> argv) {
  using namespace capek;
  using namespace capek::fri;
  using cli::Args;
  SimControllerSettings s;
  CellSettings cell_settings = CellSettings::builtin();
  cell_settings.tool = ToolMount::Flange;
  s.realtime_priority = 80;
  std::string pose = "P3";
  Args args("", std::move(argv), "capek-sim --help");
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (args.flag("--version")) {
    std::printf("capek-sim %s\n", CAPEK_VERSION);
    return 0;
  }
  if (const auto port = args.integer("--port", 0, 65535)) s.local.port = static_cast<std::uint16_t>(*port);
  if (const auto client = args.value("--client")) {
    Phrase error;
    if (!parse_endpoint(*client, 30200, s.client, &error)) args.fail("--client: " + to_string(error));
  }
  if (const auto ms = args.integer("--period-ms", 1, 10)) s.send_period_ms = static_cast<int>(*ms);
  if (const auto v = args.value("--fri")) {
    std::string error;
    if (!parse_version(*v, s.version, &error)) args.fail("--fri: " + error);
  }
  if (const auto seed = args.integer("--seed", 0, (1LL << 53))) {
    cell_settings.seed = static_cast<std::uint64_t>(*seed);
    s.jitter_seed = cell_settings.seed;
  }
  if (const auto rm = args.integer("--receive-multiplier", 1, 100)) s.receive_multiplier = static_cast<int>(*rm);
  if (const auto v = args.value("--pose")) {
    if (!named_pose(*v)) args.fail("--pose: unknown pose '" + *v + "'");
    pose = *v;
  }
  if (const auto mode = args.choice("--operation-mode", {"T1", "T2", "AUT"}))
    cell_settings.operation_mode = std::array{OperationMode::Test1, OperationMode::Test2, OperationMode::Automatic}[*mode];
  if (const auto tool = args.choice("--tool", {"none", "flange", "brush"}))
    cell_settings.tool = std::array{ToolMount::None, ToolMount::Flange, ToolMount::Brush}[*tool];
  if (const auto t = args.number("--session-s", 0, 86400)) s.session_s = *t;
  if (const auto t = args.number("--drop-replies-after", 0, 86400)) s.drop_replies_after_s = *t;
  if (const auto a = args.number("--jitter-timestamps-ms", 0, 9.999)) {
    if (*a >= s.send_period_ms) args.fail("--jitter-timestamps-ms: must be below the period (--period-ms)");
    s.jitter_timestamps_ms = *a;
  }
  if (const auto p = args.integer("--rt-priority", 0, 99)) s.realtime_priority = static_cast<int>(*p);
  s.cpu = -1;
  if (const auto cpu = args.value("--cpu")) {
    const auto n = cli::parse_number(*cpu);
    if (*cpu == "none")
      s.cpu = -1;
    else if (n && *n >= 0 && *n <= last_cpu() && *n == static_cast<int>(*n))
      s.cpu = static_cast<int>(*n);
    else
      args.fail("--cpu: expected a CPU number 0–" + std::to_string(last_cpu()) + " or none, got '" + *cpu + "'");
  }
  if (const auto t = args.number("--await-s", 0.001, 86400)) s.await_s = *t;
  if (const auto n = args.integer("--idle-after-missed", 1, 1000000)) {
    s.idle_after_missed = static_cast<int>(*n);
    if (s.poor_after_missed > s.idle_after_missed) s.poor_after_missed = s.idle_after_missed;
    if (s.fair_after_missed > s.poor_after_missed) s.fair_after_missed = s.poor_after_missed;
  }
  if (const auto n = args.integer("--fair-after-missed", 1, 1000000)) {
    // POOR follows at the same count or later; above --idle-after-missed the settings refuse it.
    s.fair_after_missed = static_cast<int>(*n);
    s.poor_after_missed = std::max(s.poor_after_missed, s.fair_after_missed);
  }
  args.finish();
  if (const std::string problem = s.validate(); !problem.empty()) args.fail("settings: " + problem);
  cell_settings.period_s = s.send_period_ms * 1e-3;

  std::string error;
  auto cell = SimulatedCell::create(RobotDescription::builtin(), cell_settings, named_pose(pose).value(), &error);
  if (!cell) throw std::runtime_error(error);
  SimulatedController controller(*cell, s);
  if (!controller.open(&error)) throw std::runtime_error(error);
  std::fprintf(stderr, "capek-sim: FRI %s controller on port %u, sending every %d ms to %s\n", to_string(s.version),
               controller.local_port(), s.send_period_ms, s.client.to_string().c_str());

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const SimSessionSummary sum = controller.run(g_stop);
  static const char* const kStates[] = {"IDLE", "MONITORING_WAIT", "MONITORING_READY", "COMMANDING_WAIT",
                                        "COMMANDING_ACTIVE"};
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  for (int k = 1; k < 5; ++k)
    if (sum.states_seen[k]) states.push_back(kStates[k]);
  const nlohmann::ordered_json summary = {{"end", sum.end},
                                          {"messages", sum.messages},
                                          {"replies", sum.replies},
                                          {"replies_ignored", sum.replies_ignored},
                                          {"missed", sum.missed},
                                          {"longest_missed_run", sum.longest_missed_run},
                                          {"malformed", sum.malformed},
                                          {"other_version", sum.other_version},
                                          {"overruns", sum.overruns},
                                          {"states", std::move(states)},
                                          {"cell_stop", sum.cell_stop},
                                          {"motion_aborts", sum.motion_aborts},
                                          {"replies_late", sum.replies_late},
                                          {"timestamp_spacing_ms",
                                           {1e3 * sum.stamp_spacing_min_s, 1e3 * sum.stamp_spacing_max_s}},
                                          {"q_rad", json_numbers(cell->state().q_rad)}};
  std::printf("%s\n", json_text(summary).c_str());
  if (sum.other_version > 0)
    std::fprintf(stderr,
                 "capek-sim: %llu of %llu replies from %s refused: FRI %s command messages, not %s: start the "
                 "client with --fri %s or --fri auto\n",
                 static_cast<unsigned long long>(sum.other_version),
                 static_cast<unsigned long long>(sum.replies + sum.malformed + sum.replies_ignored),
                 sum.other_version_from.to_string().c_str(),
                 to_string(s.version == Version::V2_7 ? Version::V1_15 : Version::V2_7), to_string(s.version),
                 to_string(s.version));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const capek::cli::UsageError& u) {
    std::fprintf(stderr, "capek-sim: %s\n", u.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capek-sim: %s\n", e.what());
    return 1;
  }
}
