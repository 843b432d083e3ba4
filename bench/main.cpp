// capek-bench: the benchmarks behind `capek bench`. It links KDL as the baseline, which is why it
// is a program of its own: KDL never enters capek_core or the capek executable.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "bench.hpp"
#include "bench_common.hpp"

namespace {

constexpr const char* kUsage = R"(capek-bench — benchmarks of the Capek core against KDL

Usage: capek-bench NAME [OPTIONS]

  ik [--poses N] [--json] [--seed S]   analytic IK (all 8 columns) vs KDL ChainIkSolverPos_NR_JL
                                       on N reachable poses (default 10000)
  kinematics [--json] [--seed S]       FK + flange Jacobian + damped pseudo-inverses vs KDL FK + Jacobian
  sim [--seconds S] [--json]           the simulated cell free-running, brush on the shoe (held, and
                                       brushing along it), vs bare MuJoCo
  loop [--json]                        one control cycle, robust mode, beside the thesis mode
  fri [--period-ms N] [--seconds S] [--fri 1.15|2.7] [--json]
      [--baseline-seconds S] [--no-realtime] [--pin same|apart|none] [--busy-poll-us N] [--mlockall]
                                       FRI reply latency and missed periods on loopback (default 1 ms,
                                       60 s) vs a bare UDP responder
  fri-session [--period-ms N] [--seconds S] [--fri 1.15|2.7] [--no-pin] [--json]
                                       the product's path: the simulated-force experiment over FRI
                                       (default 1 ms, 20 s) against capek-sim's controller, placed as
                                       `capek --robot` places it, beside the bare responder: missed
                                       replies per 10 000, longest run of misses, quality stops
  open [--rows N] [--dir D] [--keep] [--json]
                                       the replay's opening of a one-hour record (3.6 M rows at 1 kHz,
                                       the full column set) vs a plain read of the whole table as
                                       doubles: seconds and peak RSS, each in a child of its own
  help, --help                         this text

--json prints exactly one JSON object. Exit codes: 0 success, 1 run-time failure, 2 bad arguments.
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace capek::bench;
  if (argc < 2) {
    std::fputs("capek-bench: missing benchmark name: ik, kinematics, sim, loop, fri, fri-session or open (see capek-bench --help)\n",
               stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (name == "ik") return run_ik(args);
    if (name == "kinematics") return run_kinematics(args);
    if (name == "sim") return run_sim(args);
    if (name == "loop") return run_loop(args);
    if (name == "fri") return run_fri(args);
    if (name == "fri-session") return run_fri_session(args);
    if (name == "open") return run_open(args);
    throw UsageError("unknown benchmark '" + name + "' (expected ik, kinematics, sim, loop, fri, fri-session or open)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "capek-bench %s: %s\n", name.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capek-bench %s: %s\n", name.c_str(), e.what());
    return 1;
  }
}
