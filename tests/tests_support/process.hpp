#pragma once
#include <string>
#include <vector>

namespace capek::testing {

struct ProcessResult {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out, err;
};

// Runs a program with arguments (no shell), feeding `input` on its standard input.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& args,
                          const std::string& input = "");

}  // namespace capek::testing
