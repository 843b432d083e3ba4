// capek: the headless command line of Capek Console, for scripts. Output is JSON or CSV,
// errors are one line on stderr naming the argument, and bad usage exits with 2.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "capek_version.hpp"
#include "commands.hpp"

namespace {

constexpr const char* kHelp = R"(capek — headless command line of Capek Console (KUKA LBR iiwa 7 shoe-cleaning cell)

Usage: capek COMMAND [OPTIONS]

Commands:
  fk --joints q1 … q7            forward kinematics (radians) → JSON {T, delta, points{S,E,W,F}}
  ik --pose r11 r12 r13 px r21 r22 r23 py r31 r32 r33 pz --delta D
                                 the 8 analytic IK solutions → JSON {solutions: [8 × {q, valid, reason}]}
  ik --batch FILE|-              one line of 13 numbers (12 pose values, then δ) per solve; one JSON line each
  sim --pose NAME|q1,…,q7 --duration S --out DIR [--tool none|flange|brush] [--brush on|off|on@T[-T2]]
      [--push FX,FY,FZ@T0-T1]… [--step JOINT,RAD@T] [--estop SOURCE@T[-T2]]… [--seed N] [--realtime]
      [--settings CELL.yaml]     hold a pose on the simulated cell → DIR/samples.csv + DIR/meta.json
                                 (SOURCE: smartpad, external, external-a, external-b, partner; released at T2)
  experiment --list              the experiments, one line each
  experiment NAME --help         that experiment's parameters: defaults, units and accepted ranges
  experiment NAME [--param KEY=VALUE ...] [--settings CONTROLLER.yaml] [--seed N] --out DIR
                                 a thesis experiment on the simulated cell (jacobian-check, torque-model-error,
                                 joint-step, simulated-force, real-force, brush-noise; defaults from
                                 resources/experiments/NAME.yaml, a list as a,b,c) → DIR/samples.csv,
                                 meta.json, summary.json, report.md; runs without asking (the command confirms)
      [--no-plots]               without the report's PNG plots (DIR/*.png, drawn offscreen, linked from report.md)
      [--progress]               the run's progress on stderr, a line per 10 % ("capek: experiment: progress 40 %")
      [--robot HOST[:PORT] [--fri auto|1.15|2.7] [--fri-timeout-periods N] [--no-pin]]
  experiment simulated-force [--axis x|y|z] [--force N] [--stiffness K] [--mode thesis|robust] [--hold S] …
                                 the same as --param axes=…, force_n=…, cases=MODE-K, hold_s=…
                                 over FRI to the controller HOST (FriLink bound to PORT [30200]) instead of
                                 the embedded cell; the link ends after N silent periods [5]; the loop's
                                 thread and the link's keeper run on the last CPU at SCHED_FIFO 70/80 where
                                 allowed (as bench fri --pin same measures), --no-pin leaves them on every CPU; --fri auto
                                 (the default) takes the version from the controller's first datagrams and
                                 says which on stderr ("capek: FRI: detected 2.7 from HOST:PORT")
  calibrate --tool NAME --out FILE [--poses N] [--brush off|on|both] [--baseline FILE]
      [--flange-part FILE] [--mount none|flange|brush] [--seed N] [--robot HOST[:PORT] [--fri auto|1.15|2.7] [--fri-timeout-periods N] [--no-pin]]
                                 payload calibration (mass, centre of mass, wrench offset, brush-on shift) on
                                 the simulated cell (carrying --mount [brush]) or over FRI → the tool YAML in
                                 FILE and FILE's stem + .report.md; --mount none (no tool) is the baseline run
                                 and writes the baseline JSON, which --baseline subtracts (the arm's own error);
                                 --flange-part (a tool file) splits the result into flange + brush_motor;
                                 --brush on alone needs --baseline (the motor's shift is stored as brush-on offset)
  clean --shoe FILE --out DIR [--force N] [--force-limit N] [--speed M/S] [--spacing M] [--seed N]
      [--shoe-shift DX,DY,DZ[,YAW_DEG]] [--leather-stiffness N/M] [--settings CONTROLLER.yaml] [--no-plots]
      [--no-locate] [--progress] [--robot HOST[:PORT] [--fri auto|1.15|2.7] [--fri-timeout-periods N] [--no-pin]]
                                 brush the shoe (resources/shoes/builtin.yaml: the built-in one) under force
                                 control: strokes over its upper pressing N [10] newtons along the normal, a stop
                                 above the force limit [30 N]; first touches the shoe at 6 points and plans the
                                 strokes where it is found (--no-locate: where the file has it); on the simulated
                                 cell the shoe may be displaced (m, degrees about z) → DIR/samples.csv (with
                                 contact_n on the cell), meta.json, summary.json, report.md
  check --robot HOST[:PORT] [--fri auto|1.15|2.7] [--seconds S] [--tool NAME|FILE] --out DIR [--fri-timeout-periods N]
                                 the first check before anything moves: a monitor-only FRI session of S [5]
                                 seconds that answers with the robot's own position and never commands motion
                                 (nor the brush); judges the period and receive multiplier, quality, reply
                                 latency and missed periods, safety state, operation mode, drives, control mode,
                                 the joints' limit margins, τ_ext at rest against the tool (none, flange, brush
                                 or a tool file; default brush) as a force at the flange, the e-stop circuits
                                 and I/O box signals, and the controller's clock → DIR/report.md +
                                 DIR/summary.json, each finding pass / warn / fail with its figure; exit 1 on
                                 a fail, 0 on pass or warn (the verdict is in the JSON on stdout)
  bench NAME [OPTIONS]           the benchmarks (capek-bench, built beside capek; capek bench --help: all options):
  bench ik [--poses N] [--json]  analytic IK against KDL on the same poses
  bench kinematics [--json]      FK + Jacobian + pseudo-inverses
  bench sim [--seconds S] [--json]
                                 the simulated cell free-running, brush on the shoe, vs bare MuJoCo
  bench loop [--json]            one control cycle, robust mode, beside the thesis mode
  bench fri [--period-ms N] [--seconds S] [--fri 1.15|2.7] [--json] …
                                 FRI reply latency and missed periods on loopback vs a bare UDP responder
  bench fri-session [--period-ms N] [--seconds S] [--json] …
                                 the simulated-force experiment over FRI (the product's path) beside the bare
                                 responder: missed replies per 10 000, longest run of misses, quality stops
  bench open [--rows N] [--dir D] [--keep] [--json]
                                 the console's replay opening a one-hour 1 kHz record (3.6 M rows) vs a plain
                                 read as doubles: seconds and peak memory
  help, --help, COMMAND --help   this text
  --version                      the version

Common options:
  --description FILE             robot description YAML (default: the built-in resources/robots/iiwa7.yaml)

Joint values accept "q1 q2 … q7" or "q1,q2,…,q7". Angles are radians, lengths metres.
Options come in any order, each once (--param, --push, --estop: as often as needed); a value is
never another option ("--out --seed 3" is an error naming --out), while negative numbers and "-" are values.
Exit codes: 0 success, 1 run-time failure, 2 bad arguments or settings.
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace capek::cli;
  if (argc < 2) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "help" || command == "--help" || command == "-h") {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("capek %s\n", CAPEK_VERSION);
    return 0;
  }
  try {
    if (command == "bench") return cmd_bench(argc, argv);  // capek-bench reads its own options
    const std::vector<std::string> rest(argv + 2, argv + argc);
    // "capek experiment NAME --help": that experiment's parameters; "capek COMMAND --help": the
    // same text as capek --help, which lists every command's options.
    for (const auto& a : rest)
      if (a == "--help" || a == "-h") {
        if (command == "experiment" && !rest.empty() && !rest.front().empty() && rest.front()[0] != '-')
          return cmd_experiment_help(rest.front());
        std::fputs(kHelp, stdout);
        return 0;
      }
    const std::vector<std::string> command_line(argv, argv + argc);
    // The dispatcher's one list: an unknown command's error names them all (the CLI tests check
    // every one against the help text from there).
    struct Command {
      const char* name;
      std::function<int(Args&)> run;
    };
    const Command commands[] = {
        {"fk", [](Args& a) { return cmd_fk(a); }},
        {"ik", [](Args& a) { return cmd_ik(a); }},
        {"sim", [&](Args& a) { return cmd_sim(a, command_line); }},
        {"experiment", [&](Args& a) { return cmd_experiment(a, command_line); }},
        {"calibrate", [](Args& a) { return cmd_calibrate(a); }},
        {"clean", [&](Args& a) { return cmd_clean(a, command_line); }},
        {"check", [](Args& a) { return cmd_check(a); }},
    };
    Args args(command, rest, "capek --help");
    std::string names;
    for (const Command& c : commands) {
      if (command == c.name) return c.run(args);
      names += std::string(c.name) + ", ";
    }
    throw UsageError("unknown command '" + command + "' (expected " + names + "bench, help or --version; see capek --help)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "capek: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capek: %s: %s\n", command.c_str(), e.what());
    return 1;
  }
}
