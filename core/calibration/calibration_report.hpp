#pragma once
#include <string>

#include "calibration/calibration_run.hpp"
#include "control/tool.hpp"

namespace capek {

// The calibration's report (Markdown), written beside the tool file by `capek calibrate` and by the
// console's wizard alike: what was measured, how well, the resulting tool file, and the current
// one beside it. `result_tool` is null when no tool came of it (not completed, a baseline run);
// `link` names the robot link, `out` the file the result went to.
std::string calibration_report_md(const std::string& name, const CalibrationRunResult& r,
                                  const CalibrationRunSettings& s, const ToolDescription* result_tool,
                                  const ToolDescription* current, const std::string& link, const std::string& out);

}  // namespace capek
