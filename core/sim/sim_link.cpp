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
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(cell_.settings().period_s));
    const auto due = start_ + period * static_cast<std::int64_t>(cycles_);
    const auto now = std::chrono::steady_clock::now();
    // A cycle that came late (a slow disk, a descheduled thread) is not made up by running the
    // following ones flat out: a cell more than two periods behind starts its clock again from
    // now, so the simulated time keeps the wall clock's pace — as a real cabinet, whose periods
    // come at their rate whatever the client did.
    if (now > due + 2 * period) {
      start_ = now - period * static_cast<std::int64_t>(cycles_);
      ++late_restarts_;
    } else {
      std::this_thread::sleep_until(due);
    }
  }
  return true;
}

}  // namespace capek
