#include "capek_version.hpp"
#include "commands.hpp"

namespace capek::cli {

RunMeta run_meta(const std::string& program, const std::vector<std::string>& command_line, std::uint64_t seed,
                 double period_s, const std::string& robot, const std::string& tool) {
  RunMeta meta;
  meta.program_name = program;
  meta.program_version = CAPEK_VERSION;
  meta.command_line = command_line;
  meta.start_time_utc = iso8601_utc(std::chrono::system_clock::now());
  meta.random_seed = seed;
  meta.period_s = period_s;
  meta.robot = robot;
  meta.tool = tool;
  return meta;
}

}  // namespace capek::cli
