#pragma once
#include <string>
#include <vector>

#include <QImage>

#include "model/types.hpp"
#include "shoe/coverage.hpp"

namespace capek::report {

// A shoe cleaning's figures in out_dir (CleaningHooks::render): normal_force.png, the normal force
// over time from samples.csv (the physics' contact_n where the record has it, else the magnitude of
// the controller's wrench), and coverage_map.png, the coverage grid as the shoe seen from above,
// from both sides, from the toe and from the heel, each cell green where the bristles touched and red
// where they did not. Returns the files written; *error names what could not be drawn.
std::vector<std::string> render_cleaning(const std::string& out_dir, const CoverageGrid& coverage,
                                         const Pose& shoe_in_base, std::string* error);

// The coverage map alone (the console draws it too), `width` pixels wide.
QImage coverage_map_image(const CoverageGrid& coverage, int width = 1200);

}  // namespace capek::report
