#pragma once
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "record/meta_json.hpp"

namespace capek::cli {
// Each returns the process exit code; a UsageError thrown from them means exit 2.
int cmd_fk(Args& args);
int cmd_ik(Args& args);
int cmd_sim(Args& args, const std::vector<std::string>& command_line);
int cmd_experiment(Args& args, const std::vector<std::string>& command_line);
// capek experiment NAME --help: its parameters from the procedure's spec, defaults, units, ranges.
int cmd_experiment_help(const std::string& name);
int cmd_calibrate(Args& args);
int cmd_clean(Args& args, const std::vector<std::string>& command_line);
int cmd_check(Args& args);
int cmd_bench(int argc, char** argv);  // execs capek-bench
// What every run's meta.json begins with: this program, its version and command line, the start
// time, the seed, period, robot and tool.
RunMeta run_meta(const std::string& program, const std::vector<std::string>& command_line, std::uint64_t seed,
                 double period_s, const std::string& robot, const std::string& tool);
}  // namespace capek::cli
