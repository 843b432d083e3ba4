#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/tool.hpp"
#include "loop/joint_path.hpp"
#include "model/robot_description.hpp"
#include "shoe/shoe_shape.hpp"
#include "util/phrase.hpp"

namespace capek {

// How far a shoe may be from where its description has it (±3 cm, and ±5° at half a shoe's length):
// the touches that find it keep their moves this much further from it, and start from it by this
// and 2 cm more.
inline constexpr double kShoePlacementUncertaintyM = 0.035;
inline constexpr double kTouchStandoffM = kShoePlacementUncertaintyM + 0.02;

// The joint moves between strokes (and touches), as a fraction of each joint's v_max.
inline constexpr double kCleaningTransferVelocity = 0.5;

// How a shoe is brushed: the force, the speeds and the stroke layout. Defaults are the issue's.
struct CleaningSettings {
  double force_n = 10;                     // the normal force reference
  double force_limit_n = 30;               // above it the arm stops, latched (WrenchLimit)
  // of the roller's centre while brushing: at 5 cm/s the RMS error on 2 kN/m leather was 1.03 N, at
  // 4 cm/s 0.90 N (the toe's arch the worst), and the slowest run with a displaced shoe 173 s
  double stroke_speed_m_s = 0.04;
  // The strokes' reference runs this far outside the planned surface along its normal: the force
  // reference carries the roller the rest of the way (at approach_speed_m_s, up to
  // force_n / normal_stiffness beyond the reference), so it meets the surface wherever the shoe
  // really is, at a speed the contact schedule can follow, and presses from there.
  double standoff_m = 0.055;  // more than the ±3 cm, ±5° a shoe may be off: never starts inside it
  double approach_distance_m = 0.02;       // the retreat's further way out after a stroke
  double approach_speed_m_s = 0.03;        // of the seek and the retreat
  double stroke_spacing_m = 0.07;          // between neighbouring strokes' planes
  double clearance_m = 0.01;               // arm and tool (not the bristles) from the shoe and stand
  double normal_stiffness_n_per_m = 100;   // K along the normal before contact: how far it seeks
  double tangential_stiffness_n_per_m = 4000;  // K along the surface: the stroke stays where planned
  // Touch the shoe first where its description says it is (both sides, the top, the heel's back and
  // the toe's front: clean/shoe_locating.hpp), plan the strokes again where it was found, and brush
  // those, seeking from located_standoff_m. Off: the strokes as planned, seeking from standoff_m.
  bool locate_shoe = true;
  double located_standoff_m = 0.02;  // the found pose is good to a few mm; the bristles' give is 1–5 mm
  double locate_tolerance_m = 0.003;  // a touch further from the fitted surface: not this shoe

  // Every problem, "force_n: must be within 1–30 N" (a Phrase: the console words it too), empty when
  // usable.
  std::vector<Phrase> validate() const;
};

// One brushing stroke: a hold at its start (in the first contact's task frame) from which the force
// reference seeks the surface, the brushing along the surface (the roller's centre on the offset of
// the shoe's section by the bristles' radius and the standoff, the tool's orientation constant, δ
// constant: no configuration change and no wrist turn inside it), and a retreat along the last
// contact's normal. Base frame.
struct Stroke {
  std::string name;  // "across x=+35 mm, left", "toe front"
  ShoeRegion region = ShoeRegion::Vamp;
  std::vector<Eigen::Vector3d> contacts, normals;  // the planned contact points and outward normals
  double delta_rad = 0;
  double margin_rad = 0;  // the smallest joint-limit (or singularity) distance along the stroke
  std::shared_ptr<const JointPath> approach, brush, retreat;
  // The way from the stroke before (its retreat's end) to this one's start: joint moves through
  // these, then to approach->front(); empty when the direct move is clear of the shoe.
  std::vector<JointVector> via;
  // Above the stroke's start (8 cm): where the run goes when the seek finds no surface within reach.
  JointVector lift = JointVector::Zero();
  double duration_s() const;
};

struct CleaningPlan {
  // The touches that find the shoe (CleaningSettings::locate_shoe), each a stroke whose brushing is
  // 2 mm: it seeks the surface along its normal from the standoff and goes back. Planned at
  // expected_pose, their moves kept clear of the shoe anywhere within ±3.5 cm of it.
  std::vector<Stroke> probes;
  std::vector<Stroke> strokes;
  Pose expected_pose = Pose::Identity();  // where the shoe's description has it (base frame)
  Pose shoe_pose = Pose::Identity();  // where the strokes are planned: expected_pose, or where it was found
  bool located = false;               // the strokes are planned where the touches found the shoe
  std::shared_ptr<const TriangleMesh> mesh;  // the shoe's (its frame), for the plan where it is found
  // Above the first stroke's start (12 cm higher, its configuration and δ): the run comes here first
  // from wherever the arm is, then goes down to the stroke.
  JointVector entry = JointVector::Zero();
  double estimated_s = 0;             // strokes, transfers between them and the moves from and to `home`
  double period_s = 0.01;
};

// Plans the strokes over the upper of `mesh` (shoe frame, regions assigned) at `shoe_pose` for the
// brush `roller`, every waypoint through the analytic IK. Empty, with the stroke and the reason in
// *why, when a stroke cannot be reached (workspace, joint limits, configuration) or cleared, or the
// settings are invalid: nothing is half-planned.
std::optional<CleaningPlan> plan_cleaning(const RobotDescription& robot, const TriangleMesh& mesh, const Pose& shoe_pose,
                                          const RollerGeometry& roller, const CleaningSettings& settings, double period_s,
                                          Phrase* why);

// The same plan's touches, and its strokes planned again for the shoe at `found` (from its
// touches: clean/shoe_locating.hpp), seeking from located_standoff_m; the first stroke's way there
// starts at the last touch's end. Empty, with the reason, when the shoe there cannot be brushed.
std::optional<CleaningPlan> plan_cleaning_at(const RobotDescription& robot, const CleaningPlan& plan, const Pose& found,
                                             const RollerGeometry& roller, const CleaningSettings& settings,
                                             Phrase* why);

// The joint move between two strokes (and from/to the start) as the plan estimates it [s].
double transfer_s(const RobotDescription& robot, const JointVector& from, const JointVector& to);

}  // namespace capek
