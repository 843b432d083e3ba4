#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <optional>

#include "fri/fri_link.hpp"
#include "link/robot_link.hpp"
#include "sim/simulated_cell.hpp"

namespace capek::console {

// The link under the console's one session: the embedded cell (behind a SimLink, which may be
// rebuilt for an experiment's tool) or the FriLink to the robot. The session sees only states it
// may command: over FRI, until the robot's session is COMMANDING_ACTIVE at the console's period,
// every state is answered here with the robot's own commanded position (nothing moves; the loop
// does not cycle on monitoring states, whose command would jump once commanding begins), and
// shown through `held`. Time stays monotonic across a rebuilt cell.
class ConsoleLink : public RobotLink {
 public:
  // `before_receive`: the worker's requests for the cell (e-stops, acknowledge), taken each cycle.
  // `held`: a state answered here, not given to the loop (publish it with the loop's stop state).
  ConsoleLink(std::unique_ptr<RobotLink> link, fri::FriLink* fri, double console_period_s,
              std::function<void()> before_receive, std::function<void(const RobotState&)> held);
  // Over FRI, a session at another period than the console's: `follow` is asked to take the
  // robot's period (true) or says why it cannot (false, the reason in *why), once per period a
  // session reports. Taken, the loop commands at it; refused, the session is answered, never
  // commanded, as before (issue 15: the console follows the robot's period).
  void set_period_follower(std::function<bool(double robot_period_s, Phrase* why)> follow) {
    follow_ = std::move(follow);
  }

  bool receive(RobotState& state) override;
  void send(const RobotCommand& command) override { link_->send(command); }
  double period_s() const override { return link_->period_s(); }
  std::string description() const override { return link_->description(); }
  Phrase last_error() const override { return link_->last_error(); }
  bool real_time() const override { return link_->real_time(); }

  // The embedded cell rebuilt (another tool): the next state comes from this link, its time
  // carried on from the last one the session saw.
  void replace(std::unique_ptr<RobotLink> link);
  // Over FRI: the robot's period is not the console's and could not be followed (the session is
  // answered, never commanded).
  bool period_refused() const { return period_refused_; }
  // |interval between the last two states − period|, µs (0 for the first).
  double jitter_us() const { return jitter_us_; }
  // The time the last state given to the session arrived.
  std::chrono::steady_clock::time_point received() const { return received_; }
  // Over FRI, the connection check (core/check): while set, every state is answered here with the
  // robot's own position — also a commanding one, which the loop then never sees — and shown to
  // `monitor`, after the answer; it returns false when it is done, and is dropped. Worker thread
  // only (the facade sets it from `before_receive`).
  void set_monitor(std::function<bool(const RobotState&)> monitor) { monitor_ = std::move(monitor); }
  bool monitoring() const { return static_cast<bool>(monitor_); }

 private:
  std::unique_ptr<RobotLink> link_;
  fri::FriLink* fri_;
  double console_period_s_;
  std::function<void()> before_receive_;
  std::function<void(const RobotState&)> held_;
  std::function<bool(const RobotState&)> monitor_;
  std::function<bool(double, Phrase*)> follow_;
  double refused_period_s_ = 0;  // the robot's period last refused (asked again only for another)
  bool period_refused_ = false;
  double time_offset_s_ = 0, last_time_s_ = 0;
  bool carry_time_ = false;
  double jitter_us_ = 0;
  bool have_last_ = false;
  std::chrono::steady_clock::time_point received_{};
};

}  // namespace capek::console
