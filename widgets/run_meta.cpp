#include "run_meta.hpp"

#include <QCoreApplication>

#include "capek_version.hpp"
#include "safety/supervisor.hpp"

namespace capek::console {

RunMeta console_meta(const char* what, const RobotDescription& robot, const ToolDescription& tool,
                     const ControllerSettings& s, std::uint64_t seed) {
  RunMeta meta;
  meta.program_name = what;
  meta.program_version = CAPEK_VERSION;
  for (const QString& a : QCoreApplication::arguments()) meta.command_line.push_back(a.toStdString());
  meta.random_seed = seed;
  meta.period_s = s.period_s;
  meta.robot = robot.name;
  meta.tool = tool.name;
  meta.controller_mode = to_string(s.mode);
  meta.fault_codes = fault_code_table();
  meta.settings = s.fingerprint();
  meta.extra.emplace_back("controller_yaml", controller_yaml(s));
  return meta;
}

}  // namespace capek::console
