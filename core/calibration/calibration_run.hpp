#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/calibration_poses.hpp"
#include "calibration/payload_identification.hpp"
#include "control/tool.hpp"
#include "link/robot_link.hpp"
#include "session/session.hpp"

namespace capek {

struct CalibrationRunSettings {
  CalibrationPoseSettings poses;
  bool brush_off = true;     // record every pose with the motor off (the weight)
  bool brush_on = false;     // … and with it running (the switch-on offset, thesis 9.6)
  double spinup_s = 1.5;     // the motor reaching speed before the first recording with it on
  double settle_s = 0.6;     // still for this long after a move before recording
  double record_s = 1.0;     // averaged per pose (24 periods of the brush's 24.6 Hz)
  double still_rad = 2e-4;   // largest joint motion over a window that counts as still
  double disturbed_n = 0.5;  // the force's level changing by more during a recording: disturbed
  int max_attempts = 3;      // per pose, before the calibration gives up
  double settle_timeout_s = 5;
  // A run without the tool at the same poses (same start pose, same settings): its fit is taken
  // off (subtract_baseline). Without it the arm's model error stays in the result (~1 % of mass).
  std::optional<PayloadEstimate> baseline;
  bool no_tool = false;  // this run IS the baseline: no tool mounted, any apparent mass is a result
};

// Empty when these settings can be run, else why not (checked before any motion). The brush on
// alone needs a baseline: without a motor-off run the fitted offset is the arm's error plus the
// motor's shift, and only the baseline tells the two apart.
Phrase check_calibration_settings(const CalibrationRunSettings& s);

enum class CalibrationPhase { Moving, SpinningUp, Settling, Repeating, Recording };
const char* to_string(CalibrationPhase p);  // "moving", "spinning up", "settling", "repeating", "recording"

struct CalibrationProgress {
  int pose = 0, poses = 0;
  bool brush_on = false;  // the pass's brush (the motor runs from the pass's first arrival on)
  CalibrationPhase phase = CalibrationPhase::Moving;
};

struct CalibrationPoseRecord;

// Every move is asked of the session's Asker first (Question::Kind::CalibrationMove: the pose, the
// target joints, whether the brush runs); a no aborts with nothing moved further.
struct CalibrationHooks {
  std::function<bool()> should_abort;                          // polled every cycle
  std::function<void(const CalibrationProgress&)> progress;    // at every phase change
  std::function<void(const CalibrationPoseRecord&)> recorded;  // after every accepted recording
};

struct CalibrationPoseRecord {
  int pose = 0;
  bool brush_on = false;
  JointVector q = JointVector::Zero();
  PayloadObservation observation;
  double force_std_n = 0;
  int attempts = 1;
};

struct CalibrationRunResult {
  bool completed = false, aborted = false;
  std::string error;  // why it did not complete: to_string(why)
  ActivityNote why;   // the same as data
  std::vector<JointVector> poses;
  std::vector<CalibrationPoseRecord> records;
  PayloadEstimate estimate;
  // Flange frame. With the brush on and off: the running pass's offset less the still pass's. With
  // the brush on alone (a baseline given): the whole offset beyond the baseline — a rigid tool at
  // rest adds nothing but its weight, so what is left is the motor's — and estimate.offset is zero.
  std::optional<Wrench> brush_on_offset;
  int repeats = 0;     // recordings repeated after a disturbance
  std::string origin;  // where it ran: "the simulated cell", or the robot link's description
};

// An activity of `session` (its one loop, which must hold still and have no stop latched): plans
// the poses (all checked before the first motion), asks and moves to each with a joint move
// (compliance off), waits until the arm is still, records the raw wrench, repeats a recording that
// was disturbed, and identifies the payload. An abort, a refused confirmation or any stop leaves
// the robot holding under a latched stop once it has moved. Afterwards the loop has compliance on
// and the brush off again.
CalibrationRunResult run_calibration(Session& session, const CalibrationRunSettings& settings,
                                     const CalibrationHooks& hooks = {});

// The tool file the calibration yields: one part named after the tool, or — when `base` (a part
// already calibrated, e.g. the extended flange alone) is given — that part and the rest as
// `rest_name` (the brush motor), so the file keeps the parts apart (thesis 0.346 + 2.645 kg).
// What the run did not measure is kept from `current` (the tool file in use): the brush-on
// offset of a run with the brush off only. The one policy of both front ends.
ToolDescription calibrated_tool(const std::string& name, const CalibrationRunResult& result,
                                const ToolDescription& current, const std::optional<ToolPartSpec>& base = std::nullopt,
                                const std::string& rest_name = "brush_motor");
// The tool file's text for that tool, its header naming where and how it was calibrated: the same
// bytes from `capek calibrate` and the console's wizard for the same result.
std::string calibrated_tool_yaml(const ToolDescription& tool, const CalibrationRunResult& result);

}  // namespace capek
