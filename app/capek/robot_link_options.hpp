#pragma once
#include <memory>
#include <optional>

#include "cli_args.hpp"
#include "fri/fri_session.hpp"

namespace capek::cli {

// --robot HOST[:PORT] [--fri auto|1.14|1.15|1.16|2.7] [--fri-timeout-periods N] [--no-pin]: the robot (or
// capek-sim) over FRI instead of the embedded cell, for every command that can drive it. Read with
// the other options, before args.finish(); nothing when --robot is absent (--fri, the timeout and
// --no-pin then fail). The settings' cpu is the loop's (the last CPU; -1 with --no-pin).
std::optional<fri::FriLinkSettings> robot_link_options(Args& args);

// Starts the link and holds the robot until COMMANDING_ACTIVE (its first commanding state in
// *first). The loop follows the robot's period: `loop_settings` are set to it, and a line on
// stderr says so when it differs from theirs; a period at which they are not valid is refused.
// Throws std::runtime_error ("refused: …" for that). With --fri auto, prints the version
// detected to stderr ("capek: FRI: detected 2.7 from …").
std::unique_ptr<fri::FriLink> open_robot_link(fri::FriLinkSettings settings, ControllerSettings& loop_settings,
                                              RobotState* first);

}  // namespace capek::cli
