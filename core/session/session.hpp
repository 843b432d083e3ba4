#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "link/robot_link.hpp"
#include "loop/control_loop.hpp"
#include "model/robot_description.hpp"
#include "session/activity_note.hpp"

namespace capek {

class SimulatedCell;

// What an activity asks the operator before the robot does something: typed, so each front end
// words it itself (the console in its language, with a ghost of `target` in the 3D view).
struct Question {
  enum class Kind { StartExperiment, CalibrationMove, StartCleaning, ResumeCleaning };
  Kind kind = Kind::StartExperiment;
  std::string text;                   // the plan in one English sentence (the CLI's log, tests)
  std::string activity;               // "joint-step", "calibration"
  std::optional<JointVector> target;  // where the arm goes first, when it moves
  bool brush_on = false;              // the brush motor runs during what is asked
  int pose = -1, poses = 0;           // a calibration move: pose index (0-based) of `poses`;
                                      // cleaning: the stroke it starts from (0-based) of `poses`
  int touch = -1, touches = 0;        // cleaning: the touch finding the shoe it resumes from (0-based)
                                      // of `touches` (-1: a stroke); a start: how many touches first
  double duration_s = 0;              // what is asked takes about this long (cleaning, experiment), 0: not said
};

// The one way an activity asks. Neither call blocks: the session keeps cycling (the robot holds,
// a paced cell keeps real time) between asking and the answer.
class Asker {
 public:
  virtual ~Asker() = default;
  virtual void ask(const Question& q) = 0;
  virtual std::optional<bool> answer() = 0;  // nullopt while the question is open
  virtual void withdraw() {}                 // the activity stopped waiting (abort, stop, link end)
};

// Answers every question at once with a function: the command line (its operator started the
// run on purpose) and tests.
class ImmediateAsker : public Asker {
 public:
  explicit ImmediateAsker(std::function<bool(const Question&)> f) : f_(std::move(f)) {}
  void ask(const Question& q) override { answer_ = f_ && f_(q); }
  std::optional<bool> answer() override { return answer_; }

 private:
  std::function<bool(const Question&)> f_;
  std::optional<bool> answer_;
};

// One session: one RobotLink, one ControlLoop for its whole life, one cycle function. Every
// command the robot gets is the loop's (its law, limits and supervisor): activities (experiments,
// calibration, cleaning) only make requests of the loop and call cycle(), which exchanges one
// period with the robot. The console's worker and each `capek` command hold one.
class Session {
 public:
  Session(RobotLink& link, const RobotDescription& robot, const ControllerSettings& settings,
          const ToolDescription& tool, SimulatedCell* cell = nullptr);

  // The first state; false (with the reason) when the robot sends none.
  bool start(std::string* error = nullptr);
  // A new robot session after the link ended (FRI): the loop starts afresh from the new first
  // state (ControlLoop::restart), LinkLost still latched until Acknowledge.
  bool restart(std::string* error = nullptr) {
    loop_.restart();
    return start(error);
  }
  // The embedded cell rebuilt under the link (another tool mounted).
  void set_cell(SimulatedCell* cell) { cell_ = cell; }
  ControlLoop& loop() { return loop_; }
  const ControlLoop& loop() const { return loop_; }
  const RobotDescription& robot() const { return robot_; }
  SimulatedCell* cell() const { return cell_; }  // the simulated cell behind the link, null on the real robot
  RobotLink& link() { return link_; }
  double period_s() const { return link_.period_s(); }
  // The state the next cycle runs on (the last one received).
  const RobotState& state() const { return state_; }
  // The command and sample of the cycle run last.
  const RobotCommand& command() const { return *command_; }
  const Sample& sample() const { return loop_.sample(); }

  // One period: the loop on state(), its command to the robot, then the next state. False once
  // the link has ended (link_error() says why); the loop then has LinkLost latched.
  bool cycle();
  Phrase link_error() const { return link_error_; }
  bool ended() const { return ended_; }  // the link ended at the last start() or cycle()
  // Called after each cycle's command went out, on the cycling thread (the console publishes).
  void set_observer(std::function<void(const Session&)> f) { observer_ = std::move(f); }

  // Asks and cycles until the answer: true for yes. No (false, `why` says which) when the answer
  // is no, `should_abort` says so, the link ends, or a stop is latched by the time of the answer:
  // a yes given while stopped is refused, never kept for after the Acknowledge.
  void set_asker(Asker* asker) { asker_ = asker; }
  bool ask(const Question& q, const std::function<bool()>& should_abort, std::string* why);
  // The same, `why` as data (its English: to_string).
  bool ask(const Question& q, const std::function<bool()>& should_abort, ActivityNote* why);

 private:
  RobotLink& link_;
  const RobotDescription& robot_;
  SimulatedCell* cell_;
  ControlLoop loop_;
  RobotState state_;
  const RobotCommand* command_;
  RobotCommand initial_command_;
  Phrase link_error_;
  bool ended_ = true;
  std::function<void(const Session&)> observer_;
  Asker* asker_ = nullptr;
};

// The reason a stop is latched as the loop sees it ("software stop: …"), or empty.
std::string latched_stop_text(const ControlLoop& loop);

}  // namespace capek
