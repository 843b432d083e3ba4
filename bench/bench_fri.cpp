// capek-bench fri: FRI on loopback at sendPeriod (1 ms by default): capek-sim's controller in
// this process sending monitoring messages, FriLink answering with the control loop's command
// (robust mode at P3), the loop's cycle on the thread that receives, as in the console and the
// CLI. Reply latency is FriLink's own histogram (the monitoring message's arrival in the kernel →
// reply sent, so the wait for the thread to be scheduled counts), the loop's cycle its share;
// "missed" counts the periods whose reply did not reach the controller before its next message.
// Baseline in the same run: a bare UDP responder answering the same datagrams at once (no codec,
// no loop), measured the same way, with the same scheduling. The real-time measures are options
// so each one's effect can be measured: SCHED_FIFO (--no-realtime), CPU pinning (--pin: the
// client on the controller's CPU, as a client on the CPU that takes the NIC's interrupt; apart;
// or none),
// busy-polling before the message is due (--busy-poll-us), locked memory (--mlockall).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"
#include "config/named_poses.hpp"
#include "control/builtin_tools.hpp"
#include "experiments/runner.hpp"
#include "fri/fri_codec.hpp"
#include "fri/fri_link.hpp"
#include "fri/fri_session.hpp"
#include "fri/realtime.hpp"
#include "fri/simulated_controller.hpp"
#include "loop/control_loop.hpp"
#include "session/session.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

constexpr std::uint32_t kLoopback = 0x0100007f;

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct Figures {
  double p50 = 0, p999 = 0;
  std::uint64_t count = 0;
  std::uint64_t missed = 0, overruns = 0;  // counted as the simulated controller counts them
  double seconds = 0;
  std::uint64_t messages = 0, longest_missed_run = 0;
};

struct Scheduling {
  bool realtime = true;  // SCHED_FIFO where permitted
  // same: the controller and the client on the last CPU (on loopback the sender's CPU is where the
  // datagram "arrives", so the wake-up is local); apart: the controller on the first; none.
  std::string pin = "same";
  int busy_poll_us = 0;
  bool mlockall = false;
};

// The controller's CPU and the client's: apart, where there are two.
int client_cpu(const Scheduling& s) {
  return s.pin == "none" ? -1 : fri::last_cpu();
}
void place_controller(const Scheduling& s) {
  if (s.pin != "none") fri::try_pin_to_cpu(s.pin == "apart" ? 0 : fri::last_cpu());
  if (s.realtime) fri::try_realtime_priority(85);
}

// The 1-minute load average, quoted with every figure (the machine is shared).
double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = -1;
  f >> l;
  return l;
}

// The same monitoring datagram every period, answered by a bare responder thread.
Figures baseline(int period_ms, double seconds, fri::Version v, const Scheduling& sched) {
  fri::UdpSocket controller, responder;
  std::string error;
  if (!controller.open({kLoopback, 0}, &error) || !responder.open({kLoopback, 0}, &error))
    throw std::runtime_error(error);
  std::array<std::uint8_t, fri::kMaxDatagram> monitor{}, reply{};
  fri::MonitorMessage m;
  m.has_connection = true;
  m.session = SessionState::CommandingActive;
  m.has_monitor_data = m.measured_q.present = m.measured_tau.present = m.external_tau.present = true;
  const std::size_t n = fri::encode(v, m, monitor);
  fri::CommandMessage c;
  c.has_command_data = c.q.present = true;
  const std::size_t rn = fri::encode(v, c, reply);
  std::atomic<bool> stop{false};
  fri::LatencyHistogram h;
  std::uint64_t missed = 0, overruns = 0, messages = 0, run = 0, longest = 0;
  std::thread t([&] {
    if (sched.realtime) fri::try_realtime_priority(70);
    if (client_cpu(sched) >= 0) fri::try_pin_to_cpu(client_cpu(sched));
    std::array<std::uint8_t, fri::kMaxDatagram + 1> buf{};
    while (!stop) {
      fri::Endpoint from;
      std::int64_t arrival_ns = 0;
      if (responder.receive(buf, from, 20000, &arrival_ns) <= 0) continue;
      responder.send({reply.data(), rn}, from);
      h.add(static_cast<double>(realtime_ns() - arrival_ns) * 1e-3);  // from arrival, as FriLink measures
    }
  });
  std::thread controller_thread([&] {
    place_controller(sched);
    const auto period = std::chrono::milliseconds(period_ms);
    auto tick = Clock::now();
    const auto end = tick + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    std::array<std::uint8_t, fri::kMaxDatagram + 1> buf{};
    while (Clock::now() < end) {
      controller.send({monitor.data(), n}, {kLoopback, responder.local_port()});
      ++messages;
      fri::Endpoint from;
      bool got = false;
      tick += period;
      // A controller held up past its tick slips its clock (an overrun, not a missed reply).
      if (Clock::now() >= tick) {
        ++overruns;
        tick = Clock::now() + period;
      }
      while (Clock::now() < tick)
        if (controller.receive(buf, from,
                               std::chrono::duration_cast<std::chrono::microseconds>(tick - Clock::now()).count()) > 0)
          got = true;
      while (controller.receive(buf, from, 0) > 0) got = true;  // arrived while this thread was late
      if (!got) {
        ++missed;
        longest = std::max(longest, ++run);
      } else {
        run = 0;
      }
    }
  });
  controller_thread.join();
  stop = true;
  t.join();
  return {h.percentile_us(0.5), h.percentile_us(0.999), h.count, missed, overruns, seconds, messages, longest};
}

}  // namespace

int run_fri(const std::vector<std::string>& args) {
  int period_ms = 1;
  double seconds = 60, baseline_seconds = 10;
  bool json = false;
  fri::Version version = fri::Version::V1_15;
  Scheduling sched;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--period-ms") {
      period_ms = static_cast<int>(parse_integer(a, option_value(args, i), 1, 10));
    } else if (a == "--seconds") {
      seconds = static_cast<double>(parse_integer(a, option_value(args, i), 1, 3600));
    } else if (a == "--baseline-seconds") {
      baseline_seconds = static_cast<double>(parse_integer(a, option_value(args, i), 1, 3600));
    } else if (a == "--no-realtime") {
      sched.realtime = false;
    } else if (a == "--pin") {
      sched.pin = option_value(args, i);
      if (sched.pin != "same" && sched.pin != "apart" && sched.pin != "none")
        throw UsageError("--pin: expected same, apart or none, got '" + sched.pin + "'");
    } else if (a == "--mlockall") {
      sched.mlockall = true;
    } else if (a == "--busy-poll-us") {
      sched.busy_poll_us = static_cast<int>(parse_integer(a, option_value(args, i), 0, 500));
    } else if (a == "--fri") {
      std::string why;
      if (!fri::parse_version(option_value(args, i), version, &why)) throw UsageError("--fri: " + why);
    } else {
      throw UsageError("unknown argument '" + a +
                       "' (usage: capek-bench fri [--period-ms N] [--seconds S] [--fri 1.15|2.7] [--no-realtime] "
                       "[--pin same|apart|none] "
                       "[--busy-poll-us N] [--mlockall] [--json])");
    }
  }
  const bool locked = sched.mlockall && fri::try_lock_memory();
  const double load_before = load_average();
  const Figures base = baseline(period_ms, std::min(seconds, baseline_seconds), version, sched);

  CellSettings cs = CellSettings::builtin();
  cs.period_s = period_ms * 1e-3;
  cs.tool = ToolMount::Flange;
  std::string error;
  auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, named_pose("P3").value(), &error);
  if (!cell) throw std::runtime_error(error);

  fri::FriLinkSettings ls;
  ls.version = version;
  ls.bind_address = ls.controller_address = kLoopback;
  ls.port = 0;
  ls.expected_period_s = cs.period_s;
  ls.realtime_priority = sched.realtime ? 80 : 0;  // the keeper above the loop, so it can hold for it
  ls.receive_timeout_periods = 100;                // measure, do not end the run on one stall
  ls.busy_poll_us = sched.busy_poll_us;
  // The loop (and the keeper that holds for it) on the last CPU; the controller, another machine
  // in reality, on the first.
  const int loop_cpu = client_cpu(sched);
  ls.cpu = loop_cpu;
  fri::FriLink link(ls);
  if (!link.start(&error)) throw std::runtime_error(error);

  fri::SimControllerSettings ss;
  ss.version = version;
  ss.local = {kLoopback, 0};
  ss.client = {kLoopback, link.local_port()};
  ss.send_period_ms = period_ms;
  ss.idle_after_missed = 1 << 30;  // a benchmark counts misses, it does not end on them
  ss.poor_after_missed = ss.fair_after_missed = 1 << 29;
  ss.realtime_priority = sched.realtime ? 85 : 0;
  ss.session_s = seconds;
  fri::SimulatedController controller(*cell, ss);
  if (!controller.open(&error)) throw std::runtime_error(error);

  // The loop: robust mode, holding P3, on its own thread like the console's.
  ControllerSettings settings;
  settings.period_s = cs.period_s;
  std::atomic<bool> active{false}, loop_realtime{false};
  std::uint64_t cycles = 0, losses = 0;
  std::string link_lost;  // why the link was lost last, if it was (a stall of 100 periods)
  std::thread loop_thread([&] {
    if (sched.realtime) loop_realtime = fri::try_realtime_priority(70);
    if (loop_cpu >= 0) fri::try_pin_to_cpu(loop_cpu);
    ControlLoop loop(RobotDescription::builtin(), settings, SupervisorSettings{}, *builtin_tool("flange"));
    RobotState st;
    while (true) {
      if (!link.receive(st)) {
        // The controller's IDLE ends the run; a lost link is counted and reopened, as the
        // console does after acknowledge, so one stall does not end the measurement.
        const std::string why = to_string(link.last_error());
        if (why.find("IDLE") != std::string::npos || why.find("stopped") != std::string::npos) break;
        ++losses;
        link_lost = why;
        link.reopen();
        continue;
      }
      if (st.session == SessionState::CommandingActive) active = true;
      link.send(loop.cycle(st));
      ++cycles;
    }
  });
  std::atomic<bool> stop{false};
  fri::SimSessionSummary sum;
  std::thread controller_thread([&] {
    if (sched.pin != "none") fri::try_pin_to_cpu(sched.pin == "apart" ? 0 : fri::last_cpu());
    sum = controller.run(stop);
  });
  controller_thread.join();
  link.stop();
  loop_thread.join();
  const fri::FriLinkStats st = link.stats();
  const double p50 = st.latency.percentile_us(0.5), p999 = st.latency.percentile_us(0.999);
  const double load_after = load_average();

  if (json) {
    const nlohmann::ordered_json out = {{"latency_us_p50", p50},
                                        {"latency_us_p999", p999},
                                        {"missed", sum.missed},
                                        {"controller_overruns", sum.overruns},
                                        {"late_commands", st.late_commands},
                                        {"replies", st.answered},
                                        {"messages", sum.messages},
                                        {"received", st.received},
                                        {"dropped", st.dropped_foreign + st.dropped_malformed},
                                        {"period_ms", period_ms},
                                        {"fri", fri::to_string(version)},
                                        {"realtime", loop_realtime.load()},
                                        {"keeper_realtime", st.realtime},
                                        {"pin", sched.pin},
                                        {"busy_poll_us", sched.busy_poll_us},
                                        {"mlockall", locked},
                                        {"loop_cycle_us_p50", st.cycle.percentile_us(0.5)},
                                        {"loop_cycle_us_p999", st.cycle.percentile_us(0.999)},
                                        {"answered_on_receiving_thread", st.answered_on_receiving_thread},
                                        {"load_before", load_before},
                                        {"load_after", load_after},
                                        {"commanding_reached", active.load()},
                                        {"loop_cycles", cycles},
                                        {"link_losses", losses},
                                        {"link_lost", link_lost},
                                        {"baseline_latency_us_p50", base.p50},
                                        {"baseline_latency_us_p999", base.p999},
                                        {"baseline_missed", base.missed},
                                        {"baseline_controller_overruns", base.overruns},
                                        {"baseline_seconds", base.seconds},
                                        {"ratio_p50_to_baseline", round_to(p50 / std::max(base.p50, 1.0), 2)},
                                        {"ratio_p999_to_baseline", round_to(p999 / std::max(base.p999, 1.0), 2)}};
    std::printf("%s\n", json_text(out).c_str());
    return 0;
  }
  std::printf("capek-bench fri: FRI %s on loopback, sendPeriod %d ms, %.0f s (%llu messages, %llu replies)%s%s%s\n",
              fri::to_string(version), period_ms, seconds, static_cast<unsigned long long>(sum.messages),
              static_cast<unsigned long long>(st.answered), loop_realtime ? ", SCHED_FIFO" : ", normal priority",
              sched.pin == "none" ? "" : (", pinned " + sched.pin).c_str(), locked ? ", mlockall" : "");
  if (sched.busy_poll_us > 0)
    std::printf("  busy-poll %d us either side of the message's due time\n", sched.busy_poll_us);
  std::printf("  load average %.2f before, %.2f after\n", load_before, load_after);
  std::printf("  reply latency  p50 %6.0f us   p99.9 %6.0f us   (target, not asserted: p99.9 <= 200 us)\n", p50, p999);
  std::printf("  the loop's cycle (receive() returned → send())  p50 %6.0f us   p99.9 %6.0f us\n",
              st.cycle.percentile_us(0.5), st.cycle.percentile_us(0.999));
  std::printf("  missed periods %llu   late loop commands %llu   controller overruns %llu   link lost %llu\n",
              static_cast<unsigned long long>(sum.missed), static_cast<unsigned long long>(st.late_commands),
              static_cast<unsigned long long>(sum.overruns), static_cast<unsigned long long>(losses));
  std::printf("  bare UDP responder  p50 %6.0f us   p99.9 %6.0f us   ratio FRI/bare p50 %.2f, p99.9 %.2f\n", base.p50,
              base.p999, p50 / std::max(base.p50, 1.0), p999 / std::max(base.p999, 1.0));
  std::printf("  bare UDP responder  missed %llu, controller overruns %llu in %.0f s\n",
              static_cast<unsigned long long>(base.missed), static_cast<unsigned long long>(base.overruns),
              base.seconds);
  return 0;
}

// capek-bench fri-session: the product's own path (issue 15), not a loop written for the bench. The
// simulated-force experiment over FRI at 1 ms as `capek experiment simulated-force --robot` runs it:
// the link and the loop's thread placed as open_robot_link() places them (the last CPU unless
// --no-pin; SCHED_FIFO 70, the keeper 80, where allowed), held until COMMANDING_ACTIVE at GOOD, one
// Session, the runner with its recorder, the supervisor that stops on a quality below GOOD. The
// controller is capek-sim's (SimulatedController with capek-sim's defaults: FAIR after 2 missing
// replies in a row, which stops the run), in this process as in bench fri, on the loop's CPU.
// Beside it, in the same run, the bare responder for as long. A benchmark: nothing is asserted.
int run_fri_session(const std::vector<std::string>& args) {
  int period_ms = 1;
  double seconds = 20;
  bool json = false, pin = true;
  fri::Version version = fri::Version::V1_15;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--period-ms") {
      period_ms = static_cast<int>(parse_integer(a, option_value(args, i), 1, 10));
    } else if (a == "--seconds") {
      seconds = static_cast<double>(parse_integer(a, option_value(args, i), 6, 3600));
    } else if (a == "--no-pin") {
      pin = false;
    } else if (a == "--fri") {
      std::string why;
      if (!fri::parse_version(option_value(args, i), version, &why)) throw UsageError("--fri: " + why);
    } else {
      throw UsageError("unknown argument '" + a +
                       "' (usage: capek-bench fri-session [--period-ms N] [--seconds S] [--fri 1.15|2.7] [--no-pin] "
                       "[--json])");
    }
  }
  Scheduling sched;
  sched.pin = pin ? "same" : "none";
  const double load_before = load_average();
  const Figures base = baseline(period_ms, seconds, version, sched);

  // The experiment: one axis, one case, as long as asked (lead-in 1 s, four levels).
  auto procedure = make_procedure("simulated-force");
  std::string error;
  const double hold_s = std::max(0.5, (seconds - 1) / 4);
  const auto params = experiment_params(
      *procedure, {"axes=x", "cases=robust-1000", "lead_in_s=1", "hold_s=" + std::to_string(hold_s)}, &error);
  if (!params) throw std::runtime_error(error);
  ControllerSettings settings;  // the 1 ms controller YAML: the defaults at this period
  settings.period_s = period_ms * 1e-3;
  const ControllerSettings run_settings = procedure->settings(*params, settings);
  const CellSettings cell_settings = experiment_cell_settings(*procedure, *params, CellSettings::builtin());
  const ToolDescription& tool = experiment_tool(cell_settings.tool);

  CellSettings cs = cell_settings;
  cs.period_s = run_settings.period_s;
  auto cell = SimulatedCell::create(RobotDescription::builtin(), cs, named_pose("P3").value(), &error);
  if (!cell) throw std::runtime_error(error);

  // As robot_link_options() and open_robot_link() set it up for --robot 127.0.0.1.
  fri::FriLinkSettings ls;
  ls.version = version;
  ls.controller_address = kLoopback;
  ls.port = 0;
  ls.expected_period_s = run_settings.period_s;
  ls.realtime_priority = 80;
  ls.cpu = pin ? fri::last_cpu() : -1;
  fri::FriLink link(ls);
  if (!link.start(&error)) throw std::runtime_error(error);

  fri::SimControllerSettings ss;  // capek-sim's defaults
  ss.version = version;
  ss.local = {kLoopback, 0};
  ss.client = {kLoopback, link.local_port()};
  ss.send_period_ms = period_ms;
  ss.realtime_priority = 80;
  fri::SimulatedController controller(*cell, ss);
  if (!controller.open(&error)) throw std::runtime_error(error);
  std::atomic<bool> stop{false};
  fri::SimSessionSummary sum;
  std::thread controller_thread([&] {
    if (pin) fri::try_pin_to_cpu(fri::last_cpu());
    sum = controller.run(stop);
  });

  const auto out = std::filesystem::temp_directory_path() / ("capek-bench-fri-session-" + std::to_string(getpid()));
  fri::Placement placed;
  ExperimentOutcome outcome;
  std::string failure;
  double ran_s = 0;
  std::thread product([&] {
    placed = fri::place_loop_thread(ls.cpu, 70);
    RobotState first;
    std::string why;
    if (!fri::hold_until_commanding(link, first, 60, &why)) {
      failure = why;
      return;
    }
    if (Phrase refusal; !fri::session_period_matches(link.period_s(), run_settings.period_s, &refusal)) {
      failure = "refused: " + to_string(refusal);
      return;
    }
    Session session(link, RobotDescription::builtin(), run_settings, tool, nullptr);
    ImmediateAsker yes([](const Question&) { return true; });
    session.set_asker(&yes);
    if (!session.start(&why)) {
      failure = why;
      return;
    }
    RunMeta meta;
    meta.program_name = "capek-bench fri-session";
    meta.period_s = run_settings.period_s;
    const auto t0 = Clock::now();
    outcome = run_experiment(*procedure, *params, session, tool, out.string(), meta, ExperimentHooks{});
    ran_s = std::chrono::duration<double>(Clock::now() - t0).count();
  });
  product.join();
  stop = true;
  controller_thread.join();
  link.stop();
  std::error_code ec;
  std::filesystem::remove_all(out, ec);
  if (!failure.empty()) throw std::runtime_error(failure);

  const fri::FriLinkStats st = link.stats();
  const double load_after = load_average();
  const auto per_10k = [](std::uint64_t missed, std::uint64_t messages) {
    return messages ? round_to(1e4 * static_cast<double>(missed) / static_cast<double>(messages), 2) : 0.0;
  };
  const double missed_10k = per_10k(sum.missed, sum.messages), base_10k = per_10k(base.missed, base.messages);
  const bool quality_stop = outcome.aborted && outcome.reason.find("quality") != std::string::npos;
  const double p50 = st.latency.percentile_us(0.5), p999 = st.latency.percentile_us(0.999);
  const nlohmann::ordered_json out_json = {
      {"period_ms", period_ms},
      {"seconds", seconds},
      {"fri", fri::to_string(version)},
      {"pinned", placed.pinned},
      {"realtime", placed.realtime},
      {"keeper_realtime", st.realtime},
      {"completed", outcome.completed},
      {"quality_stops", quality_stop ? 1 : 0},
      {"stop_reason", outcome.aborted ? outcome.reason : std::string()},
      {"experiment_s", round_to(ran_s, 2)},
      {"messages", sum.messages},
      {"missed", sum.missed},
      {"missed_per_10k", missed_10k},
      {"longest_missed_run", sum.longest_missed_run},
      {"controller_overruns", sum.overruns},
      {"late_commands", st.late_commands},
      {"held_for_stalled_loop", st.held_for_stalled_loop},
      {"replies", st.answered},
      {"answered_on_receiving_thread", st.answered_on_receiving_thread},
      {"latency_us_p50", p50},
      {"latency_us_p999", p999},
      {"loop_cycle_us_p50", st.cycle.percentile_us(0.5)},
      {"loop_cycle_us_p999", st.cycle.percentile_us(0.999)},
      {"baseline_messages", base.messages},
      {"baseline_missed", base.missed},
      {"baseline_missed_per_10k", base_10k},
      {"baseline_longest_missed_run", base.longest_missed_run},
      {"baseline_latency_us_p50", base.p50},
      {"baseline_latency_us_p999", base.p999},
      {"ratio_missed_to_baseline", round_to(static_cast<double>(sum.missed + 1) / static_cast<double>(base.missed + 1), 2)},
      {"ratio_p50_to_baseline", round_to(p50 / std::max(base.p50, 1.0), 2)},
      {"ratio_p999_to_baseline", round_to(p999 / std::max(base.p999, 1.0), 2)},
      {"load_before", load_before},
      {"load_after", load_after}};
  if (json) {
    std::printf("%s\n", json_text(out_json).c_str());
    return 0;
  }
  std::printf("capek-bench fri-session: simulated-force over FRI %s, sendPeriod %d ms, %.0f s%s%s\n",
              fri::to_string(version), period_ms, seconds, placed.realtime ? ", SCHED_FIFO" : ", normal priority",
              placed.pinned ? ", pinned (the last CPU)" : ", not pinned");
  std::printf("  load average %.2f before, %.2f after\n", load_before, load_after);
  std::printf("  experiment %s after %.1f s%s%s\n", outcome.completed ? "completed" : "stopped", ran_s,
              outcome.aborted ? ": " : "", outcome.aborted ? outcome.reason.c_str() : "");
  std::printf("  missed %llu of %llu (%.2f per 10 000), longest run %llu, quality stops %d, late commands %llu\n",
              static_cast<unsigned long long>(sum.missed), static_cast<unsigned long long>(sum.messages), missed_10k,
              static_cast<unsigned long long>(sum.longest_missed_run), quality_stop ? 1 : 0,
              static_cast<unsigned long long>(st.late_commands));
  std::printf("  reply latency  p50 %6.0f us   p99.9 %6.0f us\n", p50, p999);
  std::printf("  bare UDP responder: missed %llu of %llu (%.2f per 10 000), longest run %llu, p50 %.0f us, p99.9 %.0f us\n",
              static_cast<unsigned long long>(base.missed), static_cast<unsigned long long>(base.messages), base_10k,
              static_cast<unsigned long long>(base.longest_missed_run), base.p50, base.p999);
  std::printf("  ratio to the bare responder: missed (+1) %.2f, p50 %.2f, p99.9 %.2f\n",
              static_cast<double>(sum.missed + 1) / static_cast<double>(base.missed + 1), p50 / std::max(base.p50, 1.0),
              p999 / std::max(base.p999, 1.0));
  return 0;
}

}  // namespace capek::bench
