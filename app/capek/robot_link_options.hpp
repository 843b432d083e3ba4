#pragma once
#include <memory>
#include <optional>

#include "cli_args.hpp"
#include "fri/fri_session.hpp"

namespace capek::cli {

// --robot HOST[:PORT] [--fri auto|1.14|1.15|1.16|2.7] [--fri-timeout-periods N]: the robot (or capek-sim)
// over FRI instead of the embedded cell, for every command that can drive it. Read with the other
// options, before args.finish(); nothing when --robot is absent (--fri and the timeout then fail).
std::optional<fri::FriLinkSettings> robot_link_options(Args& args);

// Starts the link, holds the robot until COMMANDING_ACTIVE (its first commanding state in
// *first) and refuses a robot whose period is not the controller's. Throws std::runtime_error.
// With --fri auto, prints the version detected to stderr ("capek: FRI: detected 2.7 from …").
std::unique_ptr<fri::FriLink> open_robot_link(fri::FriLinkSettings settings, double period_s, RobotState* first);

}  // namespace capek::cli
