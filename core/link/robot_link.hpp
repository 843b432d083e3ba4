#pragma once
#include <string>

#include "link/robot_state.hpp"
#include "util/phrase.hpp"

namespace capek {

// The contract between the control loop and a robot, simulated or real. One exchange per
// cycle: exchange() blocks until this cycle's state is there, then the caller sends the
// command for it. The loop cannot tell the simulated cell from the FRI link.
class RobotLink {
 public:
  virtual ~RobotLink() = default;

  // Waits for the state of the next cycle. Returns false when the link has ended (session
  // over, link lost); `state` then holds the last state with the reason in last_error().
  virtual bool receive(RobotState& state) = 0;
  // The command for the cycle just received.
  virtual void send(const RobotCommand& command) = 0;

  virtual double period_s() const = 0;
  virtual std::string description() const = 0;
  // Why the link ended, in English by to_string() and in the console's language by Texts::phrase.
  virtual Phrase last_error() const { return {}; }
  // Whether time passes on its own (a robot, a paced cell): an activity that computes for a while
  // must keep the loop cycling meanwhile. False for a simulation stepped by the cycles, whose time
  // stands still while nothing cycles.
  virtual bool real_time() const { return true; }
};

}  // namespace capek
