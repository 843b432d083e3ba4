#include "fri/fri_session.hpp"

#include <chrono>
#include <cstdio>

namespace capek::fri {
namespace {
// "10" rather than std::to_string's "10.000000".
inline std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}
}  // namespace

bool robot_link_settings(const std::string& robot, std::optional<Version> v, FriLinkSettings& out, Phrase* error) {
  Endpoint e;
  if (!parse_endpoint(robot, 30200, e, error)) return false;
  out.version = v.value_or(Version::V1_15);
  out.detect_version = !v;
  out.controller_address = e.address;
  out.port = e.port;
  out.bind_address = 0;
  return true;
}

bool hold_until_commanding(RobotLink& link, RobotState& state, double timeout_s, std::string* error) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (link.receive(state)) {
    link.send(RobotCommand{state.q_commanded_rad, false});  // the brush runs only once the loop commands it
    // The supervisor stops a commanding session below GOOD: hand it over only once it is there
    // (a cabinet may enter COMMANDING_ACTIVE while its quality is still FAIR).
    if (state.session == SessionState::CommandingActive && state.quality >= ConnectionQuality::Good) return true;
    if (std::chrono::steady_clock::now() > until) {
      if (error)
        *error =
            "FRI: the session did not reach COMMANDING_ACTIVE at GOOD quality within " + seconds_text(timeout_s) + " s";
      return false;
    }
  }
  if (error) *error = to_string(link.last_error());
  return false;
}

bool follow_robot_period(double robot_period_s, ControllerSettings& settings, Phrase* why) {
  ControllerSettings at = settings;
  at.period_s = robot_period_s;
  const std::vector<SettingsProblem> problems = at.problems();
  if (!problems.empty()) {
    if (why)
      *why = Phrase(CAPEK_PHRASE("link",
                                 "the robot's FRI period is %1 ms, at which the controller settings are not "
                                 "valid: %2"),
                    {Phrase::Arg::g(1e3 * robot_period_s), listed(problems)});
    return false;
  }
  settings = at;
  return true;
}

}  // namespace capek::fri
