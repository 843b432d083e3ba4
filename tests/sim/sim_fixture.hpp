#pragma once
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <vector>

#include "config/named_poses.hpp"
#include "link/state_sample.hpp"
#include "sim/simulated_cell.hpp"

namespace capek::testing {

// Runs the simulated cell holding a pose and keeps every cycle's sample, so a test can
// look at what a recording would hold.
struct SimRun {
  std::unique_ptr<SimulatedCell> cell;
  std::vector<Sample> samples;
  std::vector<RobotState> states;

  static SimRun start(const std::string& pose, CellSettings settings = CellSettings::builtin()) {
    SimRun r;
    std::string error;
    r.cell = SimulatedCell::create(RobotDescription::builtin(), settings, named_pose(pose).value(), &error);
    EXPECT_TRUE(r.cell) << error;
    return r;
  }

  // Holds `q` (the start pose unless given) for `seconds`; `each` may change the command or
  // the cell before every cycle (t is the time at the cycle's start).
  void run(double seconds, const std::function<void(double t, RobotCommand&)>& each = {}) {
    StateSampler sampler(RobotDescription::builtin());
    RobotCommand cmd;
    cmd.q_rad = states.empty() ? cell->state().q_commanded_rad : hold;
    if (states.empty()) {
      hold = cmd.q_rad;
      record(sampler, cell->state());
    }
    const int n = static_cast<int>(std::lround(seconds / cell->settings().period_s));
    for (int k = 0; k < n; ++k) {
      cmd.q_rad = hold;
      cmd.brush_on = brush;
      if (each) each(cell->time_s(), cmd);
      record(sampler, cell->step(cmd));
    }
  }

  // One column of the samples between t0 and t1.
  std::vector<double> column(const std::function<double(const Sample&)>& f, double t0 = 0, double t1 = 1e9) const {
    std::vector<double> v;
    for (const auto& s : samples)
      if (s.t_s >= t0 - 1e-9 && s.t_s < t1 - 1e-9) v.push_back(f(s));
    return v;
  }

  JointVector hold = JointVector::Zero();
  bool brush = false;

 private:
  void record(StateSampler& sampler, const RobotState& s) {
    Sample out;
    sampler.fill(s, 0, 0, out);
    samples.push_back(out);
    states.push_back(s);
  }
};

inline double average(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

}  // namespace capek::testing
