#pragma once
#include <chrono>
#include <memory>

#include "link/robot_link.hpp"
#include "sim/simulated_cell.hpp"

namespace capek {

// The simulated cell behind the RobotLink contract: each receive() runs one control period
// with the command last sent. Free-running (as fast as it goes: tests, headless experiments)
// or paced to the wall clock like a real controller.
class SimLink : public RobotLink {
 public:
  SimLink(SimulatedCell& cell, bool realtime) : cell_(cell), realtime_(realtime) {}

  bool receive(RobotState& state) override;
  void send(const RobotCommand& command) override { pending_ = command; }
  double period_s() const override { return cell_.settings().period_s; }
  std::string description() const override { return realtime_ ? "simulated cell (real time)" : "simulated cell"; }
  bool real_time() const override { return realtime_; }
  // Paced: how often the cell fell more than two periods behind and kept its pace from then on.
  std::uint64_t late_restarts() const { return late_restarts_; }

 private:
  SimulatedCell& cell_;
  bool realtime_;
  bool started_ = false;
  RobotCommand pending_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t cycles_ = 0, late_restarts_ = 0;
};

}  // namespace capek
