#pragma once
// Connecting to a robot over FRI the way the CLI and the console do: `--robot HOST[:PORT]`
// names the controller (datagrams from elsewhere are dropped) and the local port FriLink
// binds; then the caller holds the robot until the session is commanding.
#include <memory>
#include <optional>
#include <string>

#include "control/controller_settings.hpp"
#include "fri/fri_link.hpp"

namespace capek::fri {

// Parses HOST[:PORT] into link settings (the port defaults to 30200), with the version `v` or, for
// nullopt (--fri auto), the version detected from the controller's datagrams. False with the reason.
bool robot_link_settings(const std::string& robot, std::optional<Version> v, FriLinkSettings& out, Phrase* error);

// Receives and answers with a hold (the controller's own commanded position) until the
// session reaches COMMANDING_ACTIVE with quality GOOD or better (what the supervisor requires while
// commanding); `state` is then that first state, already
// answered. False with the link's error when the session ends or `timeout_s` passes first.
bool hold_until_commanding(RobotLink& link, RobotState& state, double timeout_s, std::string* error);

// The loop follows the robot's FRI period (sendPeriod × receiveMultiplier, 1–10 ms on a cabinet):
// `settings` at that period when they are valid there, its filters then sized for it by whoever
// submits them. False with the reason, `settings` unchanged, when they are not: "the robot's FRI
// period is 2 ms, at which the controller settings are not valid: lowpass_hz: must lie in …".
bool follow_robot_period(double robot_period_s, ControllerSettings& settings, Phrase* why);

}  // namespace capek::fri
