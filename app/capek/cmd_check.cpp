// capek check --robot HOST[:PORT] …: the first check before anything moves (issue 15), a
// monitor-only FRI session (core/check) → DIR/report.md + DIR/summary.json. Every argument is
// checked before the link opens; bad usage writes nothing.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "check/connection_check.hpp"
#include "commands.hpp"
#include "control/builtin_tools.hpp"
#include "control/controller_settings.hpp"
#include "fri/realtime.hpp"
#include "robot_link_options.hpp"
#include "util/json.hpp"

namespace capek::cli {

int cmd_check(Args& args) {
  CheckSettings s;
  s.tool = ToolDescription::builtin();
  s.tool_label = "brush";  // the cell's default tool, as the console starts with it
  if (const auto name = args.value("--tool")) {
    if (const ToolDescription* builtin = builtin_tool(*name)) {
      s.tool = *builtin;
      s.tool_label = *name;
    } else if (std::filesystem::is_regular_file(*name)) {
      const auto loaded = load_tool_yaml_file(*name);
      if (!loaded.ok()) args.fail("--tool: " + loaded.errors.front().to_string());
      s.tool = *loaded.value;
      s.tool_label = *name;
    } else {
      args.fail("--tool: unknown tool '" + *name + "' (expected none, flange, brush or a tool file)");
    }
  }
  if (const auto t = args.number("--seconds", 0.5, 3600)) s.seconds = *t;
  auto robot_link = robot_link_options(args);
  if (!robot_link) args.fail("--robot HOST[:PORT] is required (the check runs on a robot, or capek-sim)");
  const auto out = args.value("--out");
  if (!out) args.fail("--out DIR is required");
  if (out->empty()) args.fail("--out: expected a directory");
  if (std::filesystem::exists(*out) && !std::filesystem::is_directory(*out))
    args.fail("--out: '" + *out + "' exists and is not a directory");
  args.finish();
  s.controller = ControllerSettings{};

  fri::FriLinkSettings fs = *robot_link;
  fs.expected_period_s = s.controller.period_s;
  fs.await_s = 30;  // the operator starts the FRI application on the smartPAD
  // As every --robot command: the keeper above this thread, which answers.
  fs.realtime_priority = 80;
  fri::try_realtime_priority(70);
  fri::FriLink link(fs);
  std::string error;
  if (!link.start(&error)) throw std::runtime_error(error);
  std::fprintf(stderr, "capek: check: %s, waiting for the controller (monitor only, nothing moves)\n",
               link.description().c_str());
  const CheckReport report = run_connection_check(link, RobotDescription::builtin(), s);
  link.stop();
  std::error_code ec;
  std::filesystem::create_directories(*out, ec);
  if (!write_check_report(*out, report, s, &error)) throw std::runtime_error("cannot write the report: " + error);
  nlohmann::ordered_json findings = nlohmann::ordered_json::object();
  for (const auto& f : report.findings) findings[f.key] = to_string(f.verdict);
  std::printf("%s\n", json_text({{"verdict", to_string(report.verdict)},
                                 {"findings", findings},
                                 {"report", *out + "/report.md"},
                                 {"summary", *out + "/summary.json"}})
                          .c_str());
  if (report.verdict == Verdict::Fail) {
    std::fprintf(stderr, "capek: check: failed (see %s/report.md)\n", out->c_str());
    return 1;
  }
  return 0;
}

}  // namespace capek::cli
