#include "robot_link_options.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "fri/realtime.hpp"

namespace capek::cli {

std::optional<fri::FriLinkSettings> robot_link_options(Args& args) {
  const auto robot = args.value("--robot");
  std::optional<fri::Version> version;  // auto: detected from the controller's first datagrams
  if (const auto v = args.value("--fri")) {
    if (!robot) args.fail("--fri: only with --robot");
    Phrase why;
    if (!fri::parse_client_version(*v, version, &why)) args.fail("--fri: " + to_string(why));
  }
  fri::FriLinkSettings settings;
  if (const auto n = args.integer("--fri-timeout-periods", 1, 100000)) {
    if (!robot) args.fail("--fri-timeout-periods: only with --robot");
    settings.receive_timeout_periods = static_cast<int>(*n);
  }
  // The loop's thread and the keeper on the last CPU, as `capek bench fri --pin same` measures.
  const bool no_pin = args.flag("--no-pin");
  if (no_pin && !robot) args.fail("--no-pin: only with --robot");
  settings.cpu = no_pin ? -1 : fri::last_cpu();
  if (!robot) return std::nullopt;
  Phrase why;
  if (!fri::robot_link_settings(*robot, version, settings, &why)) args.fail("--robot: " + to_string(why));
  return settings;
}

std::unique_ptr<fri::FriLink> open_robot_link(fri::FriLinkSettings settings, ControllerSettings& loop_settings,
                                              RobotState* first) {
  settings.expected_period_s = loop_settings.period_s;
  // The loop (this thread: FriLink's exchange runs on it) above everything else, and the link's
  // keeper, which holds for a late loop, above the loop, where allowed; both on settings.cpu (the
  // last CPU unless --no-pin). Threads started from here on go beside it (place_beside_loop()).
  settings.realtime_priority = 80;
  fri::place_loop_thread(settings.cpu, 70);
  auto link = std::make_unique<fri::FriLink>(settings);
  std::string error;
  if (!link->start(&error)) throw std::runtime_error(error);
  RobotState state;
  const bool held = fri::hold_until_commanding(*link, state, 60, &error);
  // --fri auto: which version it took, and from where (stderr: stdout is the command's JSON).
  if (const std::string note = link->version_note(); !note.empty()) std::fprintf(stderr, "capek: %s\n", note.c_str());
  if (!held) throw std::runtime_error(error);
  const double said = loop_settings.period_s, robot = link->period_s();
  if (Phrase why; !fri::follow_robot_period(robot, loop_settings, &why))
    throw std::runtime_error("refused: " + to_string(why));
  if (!fri::session_period_matches(robot, said))
    std::fprintf(stderr, "capek: the loop follows the robot's FRI period, %g ms (the controller settings said %g ms)\n",
                 1e3 * robot, 1e3 * said);
  if (first) *first = state;
  return link;
}

}  // namespace capek::cli
