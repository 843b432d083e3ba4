// capek bench NAME …: runs the benchmark program built beside capek. The baselines the
// benchmarks compare against (KDL) are linked there, never into capek itself.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace capek::cli {

int cmd_bench(int argc, char** argv) {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) self = argv[0];
  const std::string bench = (self.parent_path() / "capek-bench").string();
  if (!std::filesystem::exists(bench))
    throw UsageError("bench: " + bench +
                     " is not built (configure with -DCAPEK_BUILD_BENCH=ON; the benchmarks run "
                     "from the build folder and are never installed)");
  std::vector<char*> child{const_cast<char*>(bench.c_str())};
  for (int i = 2; i < argc; ++i) child.push_back(argv[i]);
  child.push_back(nullptr);
  execv(bench.c_str(), child.data());
  throw UsageError("bench: cannot run " + bench + ": " + std::strerror(errno));
}

}  // namespace capek::cli
