#pragma once
#include <string>
#include <vector>

#include "control/tool.hpp"
#include "model/types.hpp"
#include "shoe/shoe_shape.hpp"
#include "util/phrase.hpp"

namespace capek {

// Where the shoe really is, found by touching it. Before brushing, the roller is sent along the
// outward normal of a few points of the upper (both sides, the top, the heel's back, the toe's front)
// from well outside the surface, and the distance it travelled until the bristles touched is measured
// (clean/cleaning_run.cpp). The shoe's shift and turn about the vertical are those that make the
// description's surface, so displaced, meet the roller after the same travels: a least-squares fit
// on the mesh itself (the roller as the capsule it is, swept against points of the surface), so a
// probe that lands on a curved part or past an edge is modelled as it really touched, not as if the
// surface there were a plane.
//
// A compliance absorbs what is left once the shoe is known to a millimetre; it cannot turn the
// bristles to a normal 45° off the one planned, which is what a shoe 3 cm off the plan's place asks
// of it at the edges of its arches (issue 14's note).

// One touch: the roller's centre where its travel started, its axis and the outward normal it
// travelled against, base frame, at the pose the plan expects; and how far it went until it touched.
struct ProbeTouch {
  Eigen::Vector3d start_centre = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitX(),
                  normal = Eigen::Vector3d::UnitZ();
  double travel_m = 0;
};

// Points of the shoe's surface, sole included, and of the stand's plate where it reaches beyond the
// sole (shoe frame), 3 mm apart: the surface the touches are modelled against. A touch on a shoe
// higher than expected can meet the plate's edge before the shoe.
class SurfaceSamples {
 public:
  explicit SurfaceSamples(const TriangleMesh& mesh, double spacing_m = 0.003);
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector3d> points_;
};

// How far a roller (radius, half its length; a capsule, as the cell's) at `start_centre` with axis
// `axis` goes along −normal until it meets the surface at `shoe` (base frame); max_m when it meets
// nothing that far.
double touch_travel(const SurfaceSamples& surface, const Pose& shoe, const ProbeTouch& probe, double radius_m,
                    double half_length_m, double max_m);

struct ShoeFix {
  bool ok = false;
  Phrase why;                     // when not ok
  Pose pose = Pose::Identity();   // where the shoe is (base frame)
  Eigen::Vector3d shift_m = Eigen::Vector3d::Zero();  // from the expected pose, base frame …
  double yaw_rad = 0;             // … and the turn about the vertical through its origin
  std::vector<double> residuals_m;  // each touch's travel on the fitted surface less the measured
  double rms_residual_m = 0;      // of the touches about the fitted surface
  double worst_residual_m = 0;
  int worst_touch = -1;
};

// The pose of the shoe that explains the touches, from `expected`. Not ok when fewer than 4 touches
// are given, the fit does not settle, or a touch is further than `tolerance_m` from the fitted
// surface (the shoe is not the one described, or something else was touched).
ShoeFix locate_shoe(const SurfaceSamples& surface, const Pose& expected, const std::vector<ProbeTouch>& touches,
                    const RollerGeometry& roller, double tolerance_m = 0.003);

// The expected pose displaced by `shift_m` (base frame) and turned by `yaw_rad` about its own z (the
// vertical through the sole's centre), as the simulated cell displaces its shoe (CellSettings).
Pose displaced_pose(const Pose& expected, const Eigen::Vector3d& shift_m, double yaw_rad);

}  // namespace capek
