#pragma once
#include <string>
#include <vector>

#include "cli_args.hpp"

namespace capek::cli {
// Each returns the process exit code; a UsageError thrown from them means exit 2.
int cmd_fk(Args& args);
int cmd_ik(Args& args);
int cmd_sim(Args& args, const std::vector<std::string>& command_line);
int cmd_experiment(Args& args, const std::vector<std::string>& command_line);
int cmd_bench(int argc, char** argv);  // execs capek-bench
}  // namespace capek::cli
