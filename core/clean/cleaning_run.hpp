#pragma once
#include <functional>
#include <string>
#include <vector>

#include "clean/cleaning_plan.hpp"
#include "clean/shoe_locating.hpp"
#include "control/controller_settings.hpp"
#include "record/meta_json.hpp"
#include "session/session.hpp"
#include "shoe/coverage.hpp"
#include "util/json.hpp"

namespace capek {

struct CleaningHooks {
  std::function<bool()> should_abort;                 // polled every cycle: true ends the run under a software stop
  std::function<void(const std::string&)> progress;  // phase by phase
  // Each cycle's state of the run: the stroke (0-based), how far through it (0–1) and the whole (0–1).
  std::function<void(int stroke, double stroke_fraction, double overall)> fraction;
  // After a stop: wait (cycling, holding) for the operator's Acknowledge, then ask to resume from
  // the stroke it stopped in (the console, tests). Off: a stop ends the run (the command line).
  bool resume_after_stop = false;
  // Each touch finding the shoe as it starts (0-based, of `touches`); -1 once they are done.
  std::function<void(int touch, int touches)> touching;
  // Once the touches have found the shoe: the plan whose strokes the run brushes now, and the fix.
  std::function<void(const CleaningPlan&, const ShoeFix&)> replanned;
  // Draws report.md's figures into out_dir (report/: the normal force, the coverage map); returns
  // the files written. Unset: no figures (the core cannot draw).
  std::function<std::vector<std::string>(const std::string& out_dir, const CoverageGrid& coverage,
                                         const Pose& shoe_in_base, std::string* error)>
      render;
};

struct StrokeOutcome {
  std::string name;
  ShoeRegion region = ShoeRegion::Vamp;
  bool completed = false, contact_found = false;
  double contact_s = 0;                // time in contact while brushing
  double lost_contact_s = 0;           // time out of contact while brushing (not in the RMS)
  double normal_force_rms_error_n = 0;  // over that time; NaN without any
  double max_contact_force_n = 0;
  double coverage_after = 0;           // of the whole upper, once this stroke was done
  // The strongest spectral line in the normal force while brushing, p2p [N]: outside the brush's
  // rotation band (±2 Hz: its unbalance forces a line there, which is no limit cycle), and in it.
  double limit_cycle_p2p_n = 0, brush_line_p2p_n = 0;
};

struct CleaningOutcome {
  bool refused = false, completed = false, aborted = false;
  std::string reason;  // why refused, aborted or stopped: to_string(why)
  ActivityNote why;    // the same as data
  int stopped_in = -1;  // the stroke a stop interrupted (the one a resume starts from)
  int resumes = 0;
  bool locate_tried = false;  // the touches were all made and the shoe's pose fitted to them
  ShoeFix fix;                // that fit
  int touches_found = 0;      // of the plan's touches, those that met the shoe
  std::vector<double> touch_travel_m;  // each touch's travel until it met the shoe; NaN: it met nothing
  std::vector<StrokeOutcome> strokes;
  double normal_force_rms_error_n = 0, max_contact_force_n = 0, coverage = 0, duration_s = 0;
  double max_limit_cycle_p2p_n = 0, max_brush_line_p2p_n = 0;  // over the strokes
  bool truth = false;  // the figures are the physics' own (contact_n), not the controller's estimate
  std::uint64_t samples = 0, drops = 0;
  std::vector<std::string> figures;
  std::string figure_error;
  nlohmann::ordered_json summary;  // summary.json's document
};

// The controller a cleaning runs on, from the session's: the robust law in the task frame of the
// surface (z its outward normal), compliant along the normal, stiff along the surface; the force
// reference along the normal when `pressing`.
ControllerSettings cleaning_controller(const ControllerSettings& base, const CleaningSettings& s, bool pressing);

// Brushes `plan` as an activity of `session` (its one loop; the session's Asker confirms and is asked
// to resume): refused while a stop is latched or without confirmation. Records every cycle to out_dir
// (samples.csv with the controller columns and, on the simulated cell, contact_n; meta.json),
// keeps `coverage` (in the shoe's frame at `shoe_in_base`, where the shoe really is: the cell's on the
// simulated cell, the plan's on the robot) from where the bristles touched, and writes summary.json
// and report.md. Afterwards the loop runs its earlier settings and force limit, the brush off.
CleaningOutcome run_cleaning(const CleaningPlan& plan, Session& session, const CleaningSettings& settings,
                             CoverageGrid& coverage, const Pose& shoe_in_base, const RollerGeometry& roller,
                             const std::string& out_dir, RunMeta meta, const CleaningHooks& hooks);

}  // namespace capek
