#pragma once
#include <string>
#include <vector>

#include "calibration/calibration_run.hpp"

namespace capek {

// A run without a tool, kept for the runs with one (subtract_baseline): its fit and the poses it
// was recorded at, since the arm's model error it holds is only valid at those poses. The file
// (JSON, "capek-calibration-baseline") is what `capek calibrate --mount none` writes; the console's
// calibration wizard reads the same file.
struct CalibrationBaseline {
  PayloadEstimate estimate;
  std::vector<JointVector> poses;
};

std::string baseline_json(const CalibrationRunResult& r, const CalibrationPoseSettings& s);
// Reads a baseline file back; false with the reason (naming the file and key) when it is not one.
bool load_baseline(const std::string& path, CalibrationBaseline& b, Phrase* why);
// Empty when the baseline was recorded at these poses, else why not.
Phrase poses_mismatch(const std::vector<JointVector>& baseline, const std::vector<JointVector>& planned);

}  // namespace capek
