#include "sim/sim_link.hpp"

#include <thread>

namespace capek {

bool SimLink::receive(RobotState& state) {
  if (!started_) {
    // The first exchange reports the cell as it stands; the command starts as a hold.
    started_ = true;
    start_ = std::chrono::steady_clock::now();
    pending_.q_rad = cell_.state().q_commanded_rad;
    pending_.brush_on = cell_.state().brush_output;
    state = cell_.state();
    return true;
  }
  state = cell_.step(pending_);
  ++cycles_;
  if (realtime_) {
    const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(cycles_ * cell_.settings().period_s));
    std::this_thread::sleep_until(due);
  }
  return true;
}

}  // namespace capek
