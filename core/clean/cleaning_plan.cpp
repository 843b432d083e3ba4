#include "clean/cleaning_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "kinematics/inverse_kinematics.hpp"
#include "loop/joint_trajectory.hpp"
#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

const Eigen::Vector3d& kPlateHalf = kStandPlate.half_size_m;  // the stand's plate (shoe/shoe_shape.hpp)
const Eigen::Vector3d& kPlateCentre = kStandPlate.centre_m;
constexpr double kStepRad = deg_to_rad(2);    // between neighbouring directions of a stroke's sweep
constexpr double kSampleS = 0.02;             // spacing of a path's samples in time
constexpr double kMaxJointStep = 0.08;        // rad between neighbouring sweep samples: more is a flip
constexpr double kContactWaitS = 1.6;         // the plan's estimate of finding the surface and settling
constexpr double kTouchWaitS = 1.9;           // … and of a touch's seek over its standoff
constexpr double kMinMarginRad = deg_to_rad(5);  // from a joint's limit along a stroke: the stop's is 2°
constexpr double kViaMarginRad = deg_to_rad(3);  // … and at a way point between strokes (no press moves it)

// printf's %+.*f as a phrase: the sign always written, the figure in the operator's format.
Phrase signed_figure(double v, int decimals) {
  return Phrase(CAPEK_PHRASE("cleaning", "%1%2"), {std::signbit(v) ? "-" : "+", Phrase::Arg::f(std::abs(v), decimals)});
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The mesh's nearest point to a query, with a bounding-sphere cull per triangle.
class MeshQuery {
 public:
  explicit MeshQuery(const TriangleMesh& mesh) : mesh_(mesh) {
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
      const Eigen::Vector3d c = mesh.centroid(t);
      double r = 0;
      for (int k = 0; k < 3; ++k) r = std::max(r, (mesh.vertices[mesh.triangles[t][k]] - c).norm());
      centre_.push_back(c);
      radius_.push_back(r);
    }
  }
  // The nearest point and its triangle.
  std::pair<Eigen::Vector3d, int> nearest(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d at = p;
    int which = -1;
    for (int t = 0; t < static_cast<int>(centre_.size()); ++t) {
      if ((p - centre_[t]).norm() - radius_[t] > best) continue;
      const auto& f = mesh_.triangles[t];
      const Eigen::Vector3d q = closest_on_triangle(p, mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]]);
      const double d = (p - q).norm();
      if (d < best) {
        best = d;
        at = q;
        which = t;
      }
    }
    return {at, which};
  }

 private:
  const TriangleMesh& mesh_;
  std::vector<Eigen::Vector3d> centre_;
  std::vector<double> radius_;
};

double box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  const Eigen::Vector3d d = ((p - centre).cwiseAbs() - half).cwiseMax(0.0);
  return d.norm();
}

// The bristles' sphere (radius, centre *c) brought onto the mesh: its nearest point *q, the normal
// *n from it to the centre, *c moved to touch there, `iterations` times. The triangle touched, or −1
// when none is, or when *c lies on the surface (no normal to go by) and `on_surface_fails`.
int touch_mesh(const MeshQuery& query, double radius, int iterations, bool on_surface_fails, Eigen::Vector3d* c,
               Eigen::Vector3d* q, Eigen::Vector3d* n) {
  int tri = -1;
  for (int it = 0; it < iterations; ++it) {
    const auto [nearest, t] = query.nearest(*c);
    *q = nearest;
    tri = t;
    if ((*c - *q).norm() < 1e-9) return on_surface_fails ? -1 : tri;
    *n = (*c - *q).normalized();
    *c = *q + radius * *n;
  }
  return tri;
}

// A stroke before IK: the roller's axis (shoe frame) and the centre path with its contacts.
struct Sweep {
  std::string name;
  Phrase label;          // the name as a phrase, for a reason that names the stroke (to_string(label) == name)
  Eigen::Vector3d axis;  // the roller's, shoe frame (horizontal)
  std::vector<Eigen::Vector3d> centres, contacts, normals;  // shoe frame
  ShoeRegion region = ShoeRegion::Vamp;
};

// The roller's centre path over the section of the shoe by the plane through `origin` normal to
// `axis`: for each direction d(θ) = cos θ·up + sin θ·side in that plane, the section's farthest point
// along d (the roller rolls over the section's convex hull, never into a hollow it cannot enter),
// then corrected in 3D to touch the mesh's nearest point along its normal.
Sweep sweep(const Phrase& name, const TriangleMesh& mesh, const MeshQuery& query, const Eigen::Vector3d& axis,
            double offset, const Eigen::Vector3d& side, double from_deg, double to_deg, double radius,
            bool extend_front = true, bool extend_back = true) {
  Sweep s;
  s.name = to_string(name);
  s.label = name;
  s.axis = axis;
  std::vector<Eigen::Vector3d> section;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = mesh.vertices[f[k]];
      const Eigen::Vector3d& b = mesh.vertices[f[(k + 1) % 3]];
      const double da = a.dot(axis) - offset, db = b.dot(axis) - offset;
      if ((da <= 0) == (db <= 0)) continue;
      section.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  if (section.empty()) return s;
  std::array<int, kShoeRegions> votes{};
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double step = to_deg > from_deg ? rad_to_deg(kStepRad) : -rad_to_deg(kStepRad);
  for (double deg = from_deg; step > 0 ? deg <= to_deg + 1e-9 : deg >= to_deg - 1e-9; deg += step) {
    const double th = deg_to_rad(deg);
    const Eigen::Vector3d d = std::cos(th) * up + std::sin(th) * side;
    const Eigen::Vector3d* best = &section.front();
    for (const auto& p : section)
      if (p.dot(d) > best->dot(d)) best = &p;
    Eigen::Vector3d c = *best + radius * d;
    Eigen::Vector3d q = *best, n = d;
    const int tri = touch_mesh(query, radius, 3, false, &c, &q, &n);
    if (tri < 0 || mesh.regions.empty()) continue;
    const ShoeRegion region = mesh.regions[tri];
    // Not the sole, and clear of the stand's plate by a few mm.
    if (region == ShoeRegion::Sole) continue;
    if (box_distance(c, kPlateCentre, kPlateHalf) < radius + 0.004) continue;
    if (!s.centres.empty() && (c - s.centres.back()).norm() < 0.001) continue;
    s.centres.push_back(c);
    s.contacts.push_back(q);
    s.normals.push_back(n);
    ++votes[static_cast<int>(region)];
  }
  // The hull's directions cross a flat face in one step, leaving the stroke's end wherever on the
  // face the farthest point happened to be: each end goes on along its own direction, the roller
  // kept on the surface, down to the sole or the stand's plate (or 6 cm).
  auto touch = [&](Eigen::Vector3d c, Eigen::Vector3d& q, Eigen::Vector3d& n) {
    return touch_mesh(query, radius, 3, true, &c, &q, &n);
  };
  auto extend = [&](bool front) {
    for (int k = 0; k < 30 && s.centres.size() >= 2; ++k) {
      const std::size_t last = front ? 0 : s.centres.size() - 1, prev = front ? 1 : s.centres.size() - 2;
      const Eigen::Vector3d t = (s.centres[last] - s.centres[prev]).normalized();
      Eigen::Vector3d q, n;
      const int tri = touch(s.centres[last] + 0.002 * t, q, n);
      if (tri < 0 || mesh.regions[tri] == ShoeRegion::Sole) return;
      const Eigen::Vector3d c = q + radius * n;
      if (box_distance(c, kPlateCentre, kPlateHalf) < radius + 0.004) return;
      if ((c - s.centres[last]).dot(t) < 0.001 || n.dot(s.normals[last]) < 0.7) return;
      const auto at = [&](auto& v) { return front ? v.begin() : v.end(); };
      s.centres.insert(at(s.centres), c);
      s.contacts.insert(at(s.contacts), q);
      s.normals.insert(at(s.normals), n);
    }
  };
  if (extend_front) extend(true);
  if (extend_back) extend(false);
  s.region = static_cast<ShoeRegion>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  return s;
}

// The flange's orientation for a roller axis `a` (base frame, horizontal): the tool points straight
// down (flange z = −z), the motor's 45° mount turning the roller's axis onto a. The bristles then
// touch wherever around the roller the surface's normal says (top faces below it, walls beside it):
// a stroke never turns the wrist.
Eigen::Matrix3d flange_rotation(const Eigen::Vector3d& a, const RollerGeometry& roller) {
  const Eigen::Vector3d z(0, 0, -1);
  const Eigen::Vector3d b = z.cross(a);
  const double al = deg_to_rad(roller.axis_deg);
  Eigen::Matrix3d r;
  r.col(0) = std::cos(al) * a - std::sin(al) * b;
  r.col(1) = std::sin(al) * a + std::cos(al) * b;
  r.col(2) = z;
  return r;
}

// The task frame: z the outward normal, x the roller's axis across it.
Eigen::Quaterniond task_frame(const Eigen::Vector3d& n, const Eigen::Vector3d& a) {
  Eigen::Vector3d x = a - a.dot(n) * n;
  if (x.norm() < 1e-6) x = n.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = n.cross(x);
  r.col(2) = n;
  return Eigen::Quaterniond(r);
}

// How far q is from its joint limits [rad].
double limit_margin(const RobotDescription& robot, const JointVector& q) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kJoints; ++i)
    m = std::min({m, q[i] - robot.joints[i].position_min_rad, robot.joints[i].position_max_rad - q[i]});
  return m;
}

// … and from the singular A4 = 0 and A6 = 0 [rad]; the plan's score.
double margin(const RobotDescription& robot, const JointVector& q) {
  return std::min({limit_margin(robot, q), std::abs(q[3]), std::abs(q[5])});
}

// The arm and the tool's body as capsules (segment, radius), base frame; the bristles excluded.
struct Capsule {
  Eigen::Vector3d a, b;
  double r;
};
std::array<Capsule, 6> body_capsules(const RobotDescription& robot, const JointVector& q, const RollerGeometry& roller) {
  const KinematicState k = forward_kinematics(robot, q);
  const Eigen::Matrix3d& r = k.flange.linear();
  const Eigen::Vector3d z = r.col(2);
  const Eigen::Vector3d motor_axis = r * roller.axis();
  // The motor beside the flange axis, as the cell builds it (cell.yaml's brush_motor CoM).
  const Eigen::Vector3d motor = k.F + r * Eigen::Vector3d(0.025, 0.025, 0.085);
  return {{{k.S, k.E, 0.07},
           {k.E, k.W, 0.07},
           {k.W, k.F, 0.07},
           {k.F, k.F + 0.03 * z, 0.045},
           {k.F + 0.03 * z, k.F + 0.13 * z, 0.03},
           {motor - 0.06 * motor_axis, motor + 0.06 * motor_axis, 0.045}}};
}

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Points standing for the shoe and the stand's plate, base frame, for the clearance check.
std::vector<Eigen::Vector3d> obstacle_points(const TriangleMesh& mesh, const Pose& shoe) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& v : mesh.vertices) pts.push_back(shoe * v);
  for (double x = -kPlateHalf.x(); x <= kPlateHalf.x() + 1e-9; x += 0.01)
    for (double y = -kPlateHalf.y(); y <= kPlateHalf.y() + 1e-9; y += 0.01) pts.push_back(shoe * Eigen::Vector3d(x, y, 0));
  return pts;
}

// The smallest clearance of the arm and tool body to the obstacles at q [m].
double clearance(const RobotDescription& robot, const JointVector& q, const RollerGeometry& roller,
                 const std::vector<Eigen::Vector3d>& obstacles) {
  double c = std::numeric_limits<double>::infinity();
  for (const Capsule& k : body_capsules(robot, q, roller))
    for (const auto& p : obstacles) c = std::min(c, segment_distance(p, k.a, k.b) - k.r);
  return c;
}

// The time scaling of a path of length L at speed v with acceleration a: arc length at each sample.
std::vector<double> trapezoid(double length, double v, double a, double dt) {
  const double ta = std::min(v / a, std::sqrt(length / a));
  const double vp = a * ta;
  const double tc = std::max(0.0, (length - vp * ta) / vp);
  const double total = 2 * ta + tc;
  std::vector<double> s;
  const int n = std::max(2, static_cast<int>(std::ceil(total / dt)) + 1);
  for (int i = 0; i < n; ++i) {
    const double t = std::min(total, i * dt);
    double x;
    if (t < ta)
      x = 0.5 * a * t * t;
    else if (t < ta + tc)
      x = 0.5 * a * ta * ta + vp * (t - ta);
    else {
      const double r = total - t;
      x = length - 0.5 * a * r * r;
    }
    s.push_back(std::clamp(x, 0.0, length));
  }
  s.back() = length;
  return s;
}

// Points of a polyline at the arc lengths `at`, with each one's index of the segment it lies on.
std::vector<std::pair<Eigen::Vector3d, double>> resample(const std::vector<Eigen::Vector3d>& line,
                                                         const std::vector<double>& at) {
  std::vector<double> cum(1, 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) cum.push_back(cum.back() + (line[i] - line[i - 1]).norm());
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  std::size_t k = 0;
  for (double s : at) {
    while (k + 2 < line.size() && cum[k + 1] < s) ++k;
    const double seg = std::max(cum[k + 1] - cum[k], 1e-12);
    const double u = std::clamp((s - cum[k]) / seg, 0.0, 1.0);
    out.emplace_back(line[k] + u * (line[k + 1] - line[k]), static_cast<double>(k) + u);
  }
  return out;
}

double polyline_length(const std::vector<Eigen::Vector3d>& line) {
  double l = 0;
  for (std::size_t i = 1; i < line.size(); ++i) l += (line[i] - line[i - 1]).norm();
  return l;
}

struct Candidate {
  double score = -std::numeric_limits<double>::infinity();
  int column = -1;
  double delta = 0, sign = 1;
};

}  // namespace

std::vector<Phrase> CleaningSettings::validate() const {
  std::vector<Phrase> p;
  auto within = [&](const char* name, double v, double lo, double hi, const char* unit) {
    if (!(v >= lo && v <= hi))
      p.emplace_back(CAPEK_PHRASE("cleaning", "%1: must be within %2–%3 %4"),
                     std::vector<Phrase::Arg>{name, Phrase::Arg::g(lo), Phrase::Arg::g(hi), unit});
  };
  within("force_n", force_n, 1, 30, "N");
  within("force_limit_n", force_limit_n, 5, 150, "N");
  if (force_limit_n <= force_n) p.emplace_back(CAPEK_PHRASE("cleaning", "force_limit_n: must be above force_n"));
  within("stroke_speed_m_s", stroke_speed_m_s, 0.005, 0.2, "m/s");
  within("standoff_m", standoff_m, 0, 0.06, "m");
  within("located_standoff_m", located_standoff_m, 0.005, 0.06, "m");
  within("locate_tolerance_m", locate_tolerance_m, 0.0005, 0.02, "m");
  within("approach_distance_m", approach_distance_m, 0.005, 0.15, "m");
  within("approach_speed_m_s", approach_speed_m_s, 0.005, 0.1, "m/s");
  within("stroke_spacing_m", stroke_spacing_m, 0.01, 0.2, "m");
  within("clearance_m", clearance_m, 0, 0.1, "m");
  within("normal_stiffness_n_per_m", normal_stiffness_n_per_m, 50, 5000, "N/m");
  if (force_n / normal_stiffness_n_per_m < standoff_m + 0.03)
    p.emplace_back(CAPEK_PHRASE(
        "cleaning",
        "normal_stiffness_n_per_m: force_n / normal_stiffness_n_per_m must reach 3 cm beyond the standoff"));
  within("tangential_stiffness_n_per_m", tangential_stiffness_n_per_m, 500, 20000, "N/m");
  return p;
}

double Stroke::duration_s() const {
  double d = 0;
  for (const auto* p : {&approach, &brush, &retreat})
    if (*p) d += (*p)->duration_s();
  return d;
}

double transfer_s(const RobotDescription& robot, const JointVector& from, const JointVector& to) {
  JointTrajectory::Limits limits;
  limits.velocity_fraction = kCleaningTransferVelocity;
  return JointTrajectory::duration(from, to, robot, limits) + 0.3;
}

namespace {

constexpr double kUncertaintyM = kShoePlacementUncertaintyM;
constexpr double kBristleGiveM = 0.01;  // how far the bristles (and the leather) may let a stroke in

// Where a touch goes on the upper, as fractions of its extent in the shoe frame, with the direction it
// comes from and the roller's axis: the heel's back, the side facing +y behind and in front, the
// top, the toe's front, the side facing −y. Together they fix the shift along x, y and z and the turn
// about z; ordered for short moves between them. The touches from the sides go in at three quarters
// of the upper's height: the roller's lowest point then stays above the stand's plate (which
// reaches 2 cm beyond the sole) even with the shoe 3 cm lower than expected.
struct ProbeSpec {
  const char *context, *name;  // CAPEK_PHRASE: a reason names the touch in the operator's language
  Eigen::Vector3d at;    // fractions of the extent, 0–1, of the point aimed at
  Eigen::Vector3d from;  // the direction it is aimed from
  Eigen::Vector3d axis;  // the roller's, shoe frame
};
const ProbeSpec kProbes[] = {
    {CAPEK_PHRASE("cleaning", "heel back"), {0.0, 0.5, 0.75}, {-1, 0, 0}, {0, 1, 0}},
    {CAPEK_PHRASE("cleaning", "side +y, behind"), {0.1, 1.0, 0.75}, {0, 1, 0}, {1, 0, 0}},
    {CAPEK_PHRASE("cleaning", "side +y, in front"), {0.35, 1.0, 0.75}, {0, 1, 0}, {1, 0, 0}},
    {CAPEK_PHRASE("cleaning", "top"), {0.3, 0.5, 1.0}, {0, 0, 1}, {1, 0, 0}},
    {CAPEK_PHRASE("cleaning", "toe front"), {1.0, 0.5, 0.75}, {1, 0, 0}, {0, 1, 0}},
    {CAPEK_PHRASE("cleaning", "side -y"), {0.4, 0.0, 0.75}, {0, -1, 0}, {1, 0, 0}},
};

std::optional<CleaningPlan> plan_impl(const RobotDescription& robot, const TriangleMesh& mesh, const Pose& expected,
                                      const Pose& shoe, double stroke_standoff, bool with_probes,
                                      const RollerGeometry& roller, const CleaningSettings& settings, double period_s,
                                      Phrase* why) {
  auto fail = [&](const Phrase& w) {
    if (why) *why = w;
    return std::optional<CleaningPlan>();
  };
  if (const auto p = settings.validate(); !p.empty())
    return fail(Phrase(CAPEK_PHRASE("cleaning", "cleaning settings: %1"), {p.front()}));
  if (mesh.triangles.empty() || mesh.regions.size() != mesh.triangles.size())
    return fail(Phrase(CAPEK_PHRASE("cleaning", "the shoe has no surface with regions to plan on")));
  if (!analytic_ik_supported(robot))
    return fail(Phrase(CAPEK_PHRASE("cleaning", "the robot is not of the iiwa's structure: no analytic IK")));

  // The upper's extent in the shoe frame.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    if (mesh.regions[t] == ShoeRegion::Sole) continue;
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices[mesh.triangles[t][k]]);
      hi = hi.cwiseMax(mesh.vertices[mesh.triangles[t][k]]);
    }
  }
  if (!(hi.x() > lo.x())) return fail(Phrase(CAPEK_PHRASE("cleaning", "the shoe has no upper above its sole")));
  const MeshQuery query(mesh);
  const double r = roller.radius_m;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY();

  // The sweeps: arches across the shoe (the roller along it) from heel to toe, alternating their
  // direction, then the toe's front and the heel's back (the roller across the shoe).
  struct Spec {
    Phrase name;
    Eigen::Vector3d axis, side;
    double offset, from_deg, to_deg;
  };
  std::vector<Spec> specs;
  const double length = hi.x() - lo.x();
  const int arches = std::max(2, static_cast<int>(std::ceil(length / settings.stroke_spacing_m)));
  for (int k = 0; k < arches; ++k) {
    const double x = lo.x() + (k + 0.5) * length / arches;
    const bool forward = k % 2 == 0;
    const Phrase name(CAPEK_PHRASE("cleaning", "across x=%1 mm"), {signed_figure(1000 * x, 0)});
    specs.push_back({name, ex, ey, x, forward ? -110.0 : 110.0, forward ? 110.0 : -110.0});
  }
  const double width = hi.y() - lo.y();
  const int ends = std::max(1, static_cast<int>(std::ceil(width / (1.6 * settings.stroke_spacing_m))));
  for (int j = 0; j < ends; ++j) {
    const double y = lo.y() + (j + 0.5) * width / ends;
    const Phrase name(CAPEK_PHRASE("cleaning", "toe front y=%1 mm"), {signed_figure(1000 * y, 0)});
    specs.push_back({name, ey, ex, y, 20, 115});
  }
  for (int j = 0; j < ends; ++j) {
    const double y = lo.y() + (j + 0.5) * width / ends;
    const Phrase name(CAPEK_PHRASE("cleaning", "heel back y=%1 mm"), {signed_figure(1000 * y, 0)});
    specs.push_back({name, ey, ex, y, -20, -115});
  }

  const auto obstacles = obstacle_points(mesh, shoe), expected_obstacles = obstacle_points(mesh, expected);
  CleaningPlan plan;
  std::vector<Phrase> labels;  // the touches' and strokes' names, in plan.probes' then plan.strokes' order
  plan.expected_pose = expected;
  plan.shoe_pose = shoe;
  plan.period_s = period_s;
  // One sweep into a stroke, the shoe at `shoe` (its obstacle points `obstacles`), the reference
  // `standoff` outside the surface; nothing (and *problem) when no way round, configuration and δ
  // reaches and clears all of it.
  auto plan_stroke_at = [&](const Sweep& s, const Pose& shoe, const std::vector<Eigen::Vector3d>& obstacles,
                            double standoff, double deepest, Phrase* stroke_problem) -> std::optional<Stroke> {
    // Base frame.
    std::vector<Eigen::Vector3d> centres, contacts, normals;
    for (std::size_t i = 0; i < s.centres.size(); ++i) {
      centres.push_back(shoe * s.centres[i]);
      contacts.push_back(shoe * s.contacts[i]);
      normals.push_back(shoe.linear() * s.normals[i]);
    }
    // The reference: the planned centres the standoff out; the retreat further out still.
    std::vector<Eigen::Vector3d> offset = centres;
    for (std::size_t i = 0; i < offset.size(); ++i) offset[i] += standoff * normals[i];
    const Eigen::Vector3d start_out = offset.front();
    const Eigen::Vector3d end_out = offset.back() + settings.approach_distance_m * normals.back();
    // Which way round the roller, which configuration and which δ: the best worst-case margin over
    // the stroke's samples, every one reachable and clear.
    Candidate best;
    Phrase last_problem(CAPEK_PHRASE("cleaning", "no configuration reaches it"));
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d a = sign * (shoe.linear() * s.axis);
      const Eigen::Matrix3d rf = flange_rotation(a, roller);
      auto flange_at = [&](const Eigen::Vector3d& c) {
        Pose f = Pose::Identity();
        f.linear() = rf;
        f.translation() = c - rf * roller.centre_m;
        return f;
      };
      std::vector<Pose> checks;
      checks.push_back(flange_at(start_out));
      for (std::size_t i = 0; i < centres.size(); i += std::max<std::size_t>(1, centres.size() / 12))
        checks.push_back(flange_at(centres[i]));
      checks.push_back(flange_at(centres.back()));
      for (std::size_t i = 0; i < offset.size(); i += std::max<std::size_t>(1, offset.size() / 6))
        checks.push_back(flange_at(offset[i]));
      checks.push_back(flange_at(end_out));
      // Reached (not cleared: the roller is in the shoe's place) as far as the seek may go in: a shoe
      // further away than planned.
      std::vector<Pose> reach = checks;
      for (std::size_t i = 0; i < centres.size(); i += std::max<std::size_t>(1, centres.size() / 6))
        reach.push_back(flange_at(centres[i] - deepest * normals[i]));
      for (double deg = -180; deg < 180; deg += 10) {
        const double delta = deg_to_rad(deg);
        std::array<double, 8> score;
        score.fill(std::numeric_limits<double>::infinity());
        for (const Pose& f : reach) {
          const IkResult ik = solve_ik(robot, f, delta);
          for (int c = 0; c < 8; ++c)
            score[c] = ik.columns[c].valid() ? std::min(score[c], margin(robot, ik.columns[c].q))
                                             : -std::numeric_limits<double>::infinity();
        }
        for (int c = 0; c < 8; ++c) {
          if (score[c] <= best.score) continue;
          if (score[c] < kMinMarginRad) {
            last_problem = Phrase(CAPEK_PHRASE("cleaning", "a joint would come within %1° of its limit"),
                                  {Phrase::Arg::f(rad_to_deg(kMinMarginRad), 0)});
            continue;
          }
          // Clear of the shoe at the checked samples.
          bool clear = true;
          for (const Pose& f : checks) {
            const IkResult ik = solve_ik(robot, f, delta);
            if (clearance(robot, ik.columns[c].q, roller, obstacles) < settings.clearance_m) {
              clear = false;
              last_problem =
                  Phrase(CAPEK_PHRASE("cleaning", "the arm or the tool's body comes closer to the shoe than %1 mm"),
                         {Phrase::Arg::f(1000 * settings.clearance_m, 0)});
              break;
            }
          }
          if (clear) best = {score[c], c, delta, sign};
        }
      }
    }
    if (best.column < 0) {
      *stroke_problem = last_problem;
      return std::nullopt;
    }

    // The paths, every sample through the IK in the chosen configuration at the chosen δ.
    const Eigen::Vector3d a = best.sign * (shoe.linear() * s.axis);
    const Eigen::Matrix3d rf = flange_rotation(a, roller);
    const ArmConfiguration config = ArmConfiguration::from_column(best.column);
    Phrase problem;
    std::string path_problem;  // JointPath's (loop/joint_path), in its own English
    auto joints = [&](const Eigen::Vector3d& c) -> std::optional<JointVector> {
      Pose f = Pose::Identity();
      f.linear() = rf;
      f.translation() = c - rf * roller.centre_m;
      const IkSolution sol = solve_ik(robot, f, best.delta).in_configuration(config);
      if (!sol.valid()) {
        problem = sol.reason();
        return std::nullopt;
      }
      return sol.q;
    };
    auto make_path = [&](const std::vector<Eigen::Vector3d>& line, const std::vector<Eigen::Vector3d>& line_normals,
                         double speed) -> std::shared_ptr<const JointPath> {
      const double l = polyline_length(line);
      const auto at = trapezoid(l, speed, 0.2, kSampleS);
      std::vector<JointVector> q;
      std::vector<Eigen::Quaterniond> frames;
      for (const auto& [c, u] : resample(line, at)) {
        const auto j = joints(c);
        if (!j) return nullptr;
        if (!q.empty() && (*j - q.back()).cwiseAbs().maxCoeff() > kMaxJointStep) {
          problem = Phrase(CAPEK_PHRASE("cleaning", "the arm would change its configuration inside the stroke"));
          return nullptr;
        }
        q.push_back(*j);
        const std::size_t k = std::min(static_cast<std::size_t>(u), line_normals.size() - 1);
        const std::size_t k1 = std::min(k + 1, line_normals.size() - 1);
        const double w = u - static_cast<double>(k);
        frames.push_back(task_frame(((1 - w) * line_normals[k] + w * line_normals[k1]).normalized(), a));
      }
      auto path = JointPath::make(robot, std::move(q), std::move(frames), kSampleS, 0.5, &path_problem);
      if (!path) problem = Phrase(path_problem);
      return path ? std::make_shared<const JointPath>(std::move(*path)) : nullptr;
    };
    Stroke stroke;
    stroke.name = s.name;
    stroke.region = s.region;
    stroke.contacts = contacts;
    stroke.normals = normals;
    stroke.delta_rad = best.delta;
    stroke.margin_rad = best.score;
    // The approach is a hold at the stroke's start that turns the task frame onto its first normal.
    if (const auto q0 = joints(start_out)) {
      auto hold = JointPath::make(robot, {*q0, *q0}, {task_frame(normals.front(), a), task_frame(normals.front(), a)},
                                  kSampleS, 0.5, &path_problem);
      if (hold)
        stroke.approach = std::make_shared<const JointPath>(std::move(*hold));
      else
        problem = Phrase(path_problem);
    }
    if (stroke.approach) stroke.brush = make_path(offset, normals, settings.stroke_speed_m_s);
    if (stroke.brush)
      stroke.retreat =
          make_path({offset.back(), end_out}, {normals.back(), normals.back()}, settings.approach_speed_m_s);
    if (!stroke.retreat) {
      *stroke_problem = problem;
      return std::nullopt;
    }
    return stroke;
  };
  auto plan_stroke = [&](const Sweep& s, Phrase* problem) {
    return plan_stroke_at(s, shoe, obstacles, stroke_standoff, kBristleGiveM, problem);
  };
  // The touches, at the expected pose, seeking from the full standoff (the shoe may be ±3 cm off).
  if (with_probes) {
    for (const ProbeSpec& p : kProbes) {
      const Eigen::Vector3d aim = lo + p.at.cwiseProduct(hi - lo) + 0.3 * p.from;
      Sweep s;
      s.name = std::string("touch ") + p.name;
      s.label = Phrase(p.context, p.name);
      s.axis = p.axis;
      Eigen::Vector3d c = aim, q = aim, n = p.from;
      const int tri = touch_mesh(query, r, 4, false, &c, &q, &n);
      if (tri < 0)
        return fail(Phrase(CAPEK_PHRASE("cleaning", "touch '%1': the shoe has no surface there"), {s.label}));
      s.region = mesh.regions[tri];
      const Eigen::Vector3d along = n.cross(p.axis).normalized();
      s.centres = {c, c + 0.002 * along};
      s.contacts = {q, q};
      s.normals = {n, n};
      Phrase problem;
      auto st = plan_stroke_at(s, expected, expected_obstacles, kTouchStandoffM, kUncertaintyM, &problem);
      if (!st) return fail(Phrase(CAPEK_PHRASE("cleaning", "touch '%1': %2"), {s.label, problem}));
      plan.probes.push_back(std::move(*st));
      labels.push_back(s.label);
    }
  }
  // A sweep the arm cannot brush in one piece (an arch whose far side would put the motor over the
  // shoe) is brushed as two halves that overlap at the top, each with the roller turned its own way.
  for (const Spec& spec : specs) {
    const Sweep whole = sweep(spec.name, mesh, query, spec.axis, spec.offset, spec.side, spec.from_deg, spec.to_deg, r);
    if (whole.centres.size() < 3) continue;  // a plane that misses the upper
    Phrase problem;
    if (auto st = plan_stroke(whole, &problem)) {
      plan.strokes.push_back(std::move(*st));
      labels.push_back(whole.label);
      continue;
    }
    if (std::abs(spec.to_deg - spec.from_deg) < 120)
      return fail(Phrase(CAPEK_PHRASE("cleaning", "stroke '%1': %2"), {whole.label, problem}));
    const double mid = 0.5 * (spec.from_deg + spec.to_deg), lap = spec.to_deg > spec.from_deg ? 10 : -10;
    const Sweep halves[2] = {sweep(Phrase(CAPEK_PHRASE("cleaning", "%1, first half"), {spec.name}), mesh, query,
                                   spec.axis, spec.offset, spec.side, spec.from_deg, mid + lap, r, true, false),
                             sweep(Phrase(CAPEK_PHRASE("cleaning", "%1, second half"), {spec.name}), mesh, query,
                                   spec.axis, spec.offset, spec.side, mid - lap, spec.to_deg, r, false, true)};
    for (const Sweep& h : halves) {
      if (h.centres.size() < 3) continue;
      auto st = plan_stroke(h, &problem);
      if (!st) return fail(Phrase(CAPEK_PHRASE("cleaning", "stroke '%1': %2"), {h.label, problem}));
      plan.strokes.push_back(std::move(*st));
      labels.push_back(h.label);
    }
  }
  if (plan.strokes.empty()) return fail(Phrase(CAPEK_PHRASE("cleaning", "no stroke reaches the shoe's upper")));
  // The moves between strokes: straight in joint space where that keeps the arm, the tool and the
  // bristles clear of the shoe at every one of 24 samples; otherwise by way of the two ends lifted
  // (8 cm, then 16 cm) in their strokes' configurations. Before the shoe is found (to and between
  // the touches) clear of it wherever it may be: kUncertaintyM more from where it is expected.
  auto clear_move = [&](const JointVector& a, const JointVector& b, bool unknown) {
    const Pose& at = unknown ? expected : shoe;
    const Pose at_inv = at.inverse();
    const double extra = unknown ? kUncertaintyM : 0.0;
    for (int k = 0; k <= 24; ++k) {
      const JointVector q = a + (b - a) * (k / 24.0);
      if (clearance(robot, q, roller, unknown ? expected_obstacles : obstacles) < settings.clearance_m + extra)
        return false;
      const KinematicState fk = forward_kinematics(robot, q);
      const Eigen::Vector3d centre = at_inv * (fk.F + fk.flange.linear() * roller.centre_m);
      if ((centre - query.nearest(centre).first).norm() < r + 0.005 + extra) return false;
      if (box_distance(centre, kPlateCentre, kPlateHalf) < r + 0.005 + extra) return false;
    }
    return true;
  };
  auto lifted = [&](const JointVector& q, double up, const Stroke& st) -> std::optional<JointVector> {
    Pose f = forward_kinematics(robot, q).flange;
    f.translation().z() += up;
    const IkSolution sol = solve_ik(robot, f, st.delta_rad).in_configuration(configuration_of(robot, q));
    // Clear of the joints' limits (a joint move passes a singular pose without harm).
    if (!sol.valid() || limit_margin(robot, sol.q) < kViaMarginRad) return std::nullopt;
    return sol.q;
  };
  // The touches, then the strokes: one sequence to route.
  std::vector<Stroke*> seq;
  for (Stroke& st : plan.probes) seq.push_back(&st);
  for (Stroke& st : plan.strokes) seq.push_back(&st);
  const std::size_t probes = plan.probes.size();
  // A touch's name says it is one ("touch top"); a stroke's is a place ("across x=+35 mm").
  auto what = [&](std::size_t i) {
    return i < probes ? Phrase(CAPEK_PHRASE("cleaning", "'touch %1'"), {labels[i]})
                      : Phrase(CAPEK_PHRASE("cleaning", "stroke '%1'"), {labels[i]});
  };
  for (std::size_t i = 1; i < seq.size(); ++i) {
    const bool unknown = i < probes;  // to a touch: the shoe not yet found
    const JointVector from = seq[i - 1]->retreat->back(), to = seq[i]->approach->front();
    if (clear_move(from, to, unknown)) continue;
    bool found = false;
    for (const double up : {0.08, 0.16}) {
      const auto a = lifted(from, up, *seq[i - 1]), b = lifted(to, up, *seq[i]);
      if (a && b && clear_move(from, *a, unknown) && clear_move(*a, *b, unknown) && clear_move(*b, to, unknown)) {
        seq[i]->via = {*a, *b};
        found = true;
        break;
      }
    }
    if (!found)
      return fail(i <= probes
                      ? Phrase(CAPEK_PHRASE("cleaning", "%1: no clear way to it from the touch before"), {what(i)})
                      : Phrase(CAPEK_PHRASE("cleaning", "%1: no clear way to it from the stroke before"), {what(i)}));
  }
  for (std::size_t i = 0; i < seq.size(); ++i) {
    Stroke& st = *seq[i];
    // 8 cm up; at the edge of the workspace (a shoe found far and high) less, or more.
    bool lifted_clear = false;
    for (const double h : {0.08, 0.05, 0.12}) {
      const auto up = lifted(st.approach->front(), h, st);
      if (!up || !clear_move(st.approach->front(), *up, i < probes)) continue;
      st.lift = *up;
      lifted_clear = true;
      break;
    }
    if (!lifted_clear) return fail(Phrase(CAPEK_PHRASE("cleaning", "%1: no clear way up from its start"), {what(i)}));
  }
  const auto entry = lifted(seq.front()->approach->front(), 0.12, *seq.front());
  if (!entry || !clear_move(*entry, seq.front()->approach->front(), probes > 0))
    return fail(Phrase(CAPEK_PHRASE("cleaning", "%1: no clear way down to it from above"), {what(0)}));
  plan.entry = *entry;
  double t = transfer_s(robot, plan.entry, seq.front()->approach->front());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    t += seq[i]->duration_s() + (i < probes ? kTouchWaitS : kContactWaitS);
    if (i == 0) continue;
    JointVector at = seq[i - 1]->retreat->back();
    for (const JointVector& v : seq[i]->via) {
      t += transfer_s(robot, at, v);
      at = v;
    }
    t += transfer_s(robot, at, seq[i]->approach->front());
  }
  plan.estimated_s = t;
  return plan;
}

}  // namespace

std::optional<CleaningPlan> plan_cleaning(const RobotDescription& robot, const TriangleMesh& mesh, const Pose& shoe,
                                          const RollerGeometry& roller, const CleaningSettings& settings,
                                          double period_s, Phrase* why) {
  // With the touches first, the strokes are brushed where the shoe is found, seeking from the
  // located standoff: planned so here too, so that the preview and the estimate are of what runs.
  auto plan = plan_impl(robot, mesh, shoe, shoe, settings.locate_shoe ? settings.located_standoff_m : settings.standoff_m,
                        settings.locate_shoe, roller, settings, period_s, why);
  if (plan) plan->mesh = std::make_shared<const TriangleMesh>(mesh);
  return plan;
}

std::optional<CleaningPlan> plan_cleaning_at(const RobotDescription& robot, const CleaningPlan& plan, const Pose& found,
                                             const RollerGeometry& roller, const CleaningSettings& settings,
                                             Phrase* why) {
  if (!plan.mesh) {
    if (why) *why = Phrase(CAPEK_PHRASE("cleaning", "the plan has no shoe to plan again"));
    return std::nullopt;
  }
  auto again = plan_impl(robot, *plan.mesh, plan.expected_pose, found, settings.located_standoff_m, !plan.probes.empty(),
                         roller, settings, plan.period_s, why);
  if (!again) return again;
  again->mesh = plan.mesh;
  again->located = true;
  return again;
}

}  // namespace capek
