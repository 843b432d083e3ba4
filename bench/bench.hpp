#pragma once
#include <string>
#include <vector>

namespace capek::bench {

// The subcommands; args are those after the subcommand's name. They throw UsageError on bad
// arguments and return the exit code otherwise.
int run_ik(const std::vector<std::string>& args);
int run_kinematics(const std::vector<std::string>& args);
int run_sim(const std::vector<std::string>& args);
int run_loop(const std::vector<std::string>& args);
int run_fri(const std::vector<std::string>& args);
int run_fri_session(const std::vector<std::string>& args);
int run_open(const std::vector<std::string>& args);

}  // namespace capek::bench
