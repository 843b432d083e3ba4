#pragma once
#include <functional>
#include <string>
#include <vector>

#include "control/controller_settings.hpp"
#include "control/tool.hpp"
#include "link/robot_link.hpp"
#include "model/robot_description.hpp"
#include "record/meta_json.hpp"
#include "session/session.hpp"

namespace capek {

// Thesis 9.4: at the working pose, a force is simulated (added to the measured wrench) along
// one axis: 0 → +F → 0 → −F → 0, each held until the deflection settles. What the loop makes
// of it is measured on the robot: the flange's displacement from its reference.
struct SimulatedForceParams {
  int axis = 0;  // 0 x, 1 y, 2 z
  double force_n = 25;
  double hold_s = 5;     // each level
  double lead_in_s = 1;  // before the first step
};

struct StepResult {
  std::string step;            // "0→+F", "+F→0", "0→−F", "−F→0"
  double deflection_m = 0;     // measured displacement at the end of the level, along the axis
  double expected_m = 0;       // F/K for this level
  double time_constant_s = 0;  // to 63 % of the change
  double overshoot = 0;        // fraction of the change
  bool settled = false;
  // False when the level's window was not recorded to its end (the run stopped first): the step is
  // still reported, unsettled and with NaN figures, never left out.
  bool evaluable = true;
};

struct SimulatedForceResult {
  std::vector<StepResult> steps;
  bool completed = false;
  bool aborted = false;
  std::string abort_reason;
  std::uint64_t samples = 0, drops = 0;
};

// One case (these settings, one axis) through the common runner (experiments/runner.hpp) as an
// activity of `session`, whose arm is already at the working pose (the caller moved it there; its
// Asker confirms), recording every cycle to
// out_dir (samples.csv with the controller columns, meta.json) and writing summary.json and
// report.md. The procedure `simulated-force` runs the thesis's cases side by side the same way. `should_abort` is
// polled every cycle: the robot then holds and the output says it was aborted, keeping what was recorded.
SimulatedForceResult run_simulated_force(Session& session, const ControllerSettings& settings, const ToolDescription& tool,
                                         const SimulatedForceParams& params, const std::string& out_dir, RunMeta meta,
                                         const std::function<bool()>& should_abort = {});

}  // namespace capek
