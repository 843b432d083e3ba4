#include "kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/forward_kinematics.hpp"

namespace capek {
namespace {

constexpr double kSingular = 1e-10;    // thesis: |AE₀°| < 1e−10, |R33 ± 1| < 1e−10
constexpr double kLimitSlack = 1e-9;   // a solution this close outside a limit is put on it
constexpr double kOrthonormal = 1e-6;  // tolerance of RᵀR = I for an input rotation

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

double wrap(double a) {
  if (a > kPi) return a - 2 * kPi;
  if (a <= -kPi) return a + 2 * kPi;
  return a;
}

// What solve_ik derives from the pose alone, before δ and the configuration.
struct ArmGeometry {
  IkStatus status = IkStatus::Valid;
  Mat3 r07;
  Vec3 s, w;
  Vec3 u;         // unit S→W
  Vec3 centre;    // centre of the elbow circle on SW
  double radius;  // its radius
  Vec3 p, q;      // in-plane axes of the circle: p at δ = 0 (towards +z), q = u × p
  double c4, s4;  // cos and |sin| of θ4
  double d3, d5;
};

ArmGeometry arm_geometry(const RobotDescription& robot, const Pose& flange) {
  ArmGeometry g;
  if (!analytic_ik_supported(robot)) {
    g.status = IkStatus::UnsupportedRobot;
    return g;
  }
  if (!flange.matrix().allFinite()) {
    g.status = IkStatus::InvalidPose;
    return g;
  }
  const Mat3 r = flange.linear();
  if ((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > kOrthonormal || r.determinant() < 0) {
    g.status = IkStatus::InvalidPose;
    return g;
  }
  const Pose t07 = flange * robot.flange_from_frame7.inverse();
  g.r07 = t07.linear();
  const double d1 = robot.joints[0].d_m, d7 = robot.joints[6].d_m;
  g.d3 = robot.joints[2].d_m;
  g.d5 = robot.joints[4].d_m;
  g.s = Vec3(0, 0, d1);
  g.w = t07.translation() - d7 * g.r07.col(2);
  const Vec3 sw = g.w - g.s;
  const double len = sw.norm();
  if (len > g.d3 + g.d5 + 1e-12 || len < std::abs(g.d3 - g.d5) - 1e-12) {
    g.status = IkStatus::Unreachable;
    return g;
  }
  if (len < kSingular) {
    g.status = IkStatus::ShoulderSingular;
    return g;
  }
  g.u = sw / len;
  const double along = (g.d3 * g.d3 - g.d5 * g.d5 + len * len) / (2 * len);  // |S→centre|
  g.radius = std::sqrt(std::max(0.0, g.d3 * g.d3 - along * along));
  g.centre = g.s + along * g.u;
  g.c4 = std::clamp((len * len - g.d3 * g.d3 - g.d5 * g.d5) / (2 * g.d3 * g.d5), -1.0, 1.0);
  g.s4 = std::sqrt(std::max(0.0, 1 - g.c4 * g.c4));
  if (g.radius < kSingular) {
    g.status = IkStatus::ElbowSingular;
    return g;
  }
  // δ = 0 where the circle meets the vertical plane through S and W, above the centre.
  const Vec3 up = Vec3::UnitZ() - g.u.z() * g.u;
  const double up_norm = up.norm();
  if (up_norm < kSingular) {
    g.status = IkStatus::ShoulderSingular;  // W on the base axis: the reference plane is undefined
    return g;
  }
  g.p = up / up_norm;
  g.q = g.u.cross(g.p);
  return g;
}

// R03 (columns x3, y3, z3) and R47 for one δ and elbow sign. y3 points S→E; x3 is fixed by
// W − E = d5 (c4·y3 − s4·x3), which follows from the DH chain of joints 3 and 4.
struct ArmFrames {
  Mat3 r03, r47;
  double theta4;
};

ArmFrames arm_frames(const ArmGeometry& g, double delta, int elbow) {
  ArmFrames f;
  const Vec3 e = g.centre + g.radius * (std::cos(delta) * g.p + std::sin(delta) * g.q);
  const Vec3 y3 = (e - g.s) / g.d3;
  const Vec3 ew = g.w - e;
  const Vec3 x3 = -elbow * (ew - ew.dot(y3) * y3).normalized();
  f.r03.col(0) = x3;
  f.r03.col(1) = y3;
  f.r03.col(2) = x3.cross(y3);
  const double s4 = elbow * g.s4;
  f.theta4 = std::atan2(s4, g.c4);
  Mat3 r34;  // Rz(θ4)·Rx(−π/2)
  r34 << g.c4, 0, -s4, s4, 0, g.c4, 0, -1, 0;
  f.r47.noalias() = (f.r03 * r34).transpose() * g.r07;
  return f;
}

// The seven DH angles for shoulder = wrist = +1; the other configurations follow by symmetry.
struct BaseAngles {
  JointVector th;
  bool shoulder_singular, wrist_singular;
};

BaseAngles base_angles(const ArmFrames& f) {
  BaseAngles b;
  const Mat3& r = f.r03;
  // Column 2 of R03 is z2 = [c1 s2, s1 s2, c2]; row 3 is [−s2 c3, c2, −s2 s3].
  const double s2 = std::sqrt(r(0, 1) * r(0, 1) + r(1, 1) * r(1, 1));
  b.th[0] = std::atan2(r(1, 1), r(0, 1));
  b.th[1] = std::atan2(s2, r(2, 1));
  b.th[2] = std::atan2(-r(2, 2), -r(2, 0));
  b.th[3] = f.theta4;
  // R47 = Rz(θ5)Rx(−π/2)Rz(θ6)Rx(π/2)Rz(θ7): column 3 [c5 s6, s5 s6, c6], row 3 [−s6 c7, s6 s7, c6].
  const Mat3& w = f.r47;
  const double s6 = std::sqrt(w(0, 2) * w(0, 2) + w(1, 2) * w(1, 2));
  b.th[4] = std::atan2(w(1, 2), w(0, 2));
  b.th[5] = std::atan2(s6, w(2, 2));
  b.th[6] = std::atan2(w(2, 1), -w(2, 0));
  b.shoulder_singular = s2 < kSingular;
  b.wrist_singular = s6 < kSingular;
  return b;
}

// A negative shoulder sign is the same arm reached with θ1 + π, −θ2, θ3 + π (atan2 of the
// negated arguments); a negative wrist sign likewise turns θ5, θ6, θ7.
IkStatus joint_angles(const BaseAngles& b, const ArmConfiguration& c, JointVector& th) {
  th = b.th;
  if (c.shoulder < 0) {
    th[0] = wrap(th[0] + kPi);
    th[1] = -th[1];
    th[2] = wrap(th[2] + kPi);
  }
  if (c.wrist < 0) {
    th[4] = wrap(th[4] + kPi);
    th[5] = -th[5];
    th[6] = wrap(th[6] + kPi);
  }
  if (b.shoulder_singular) return IkStatus::ShoulderSingular;
  if (b.wrist_singular) return IkStatus::WristSingular;
  return IkStatus::Valid;
}

// Turns DH angles into joint values and checks the limits.
void finish_solution(const RobotDescription& robot, const JointVector& th, IkSolution& sol) {
  sol.has_q = true;
  sol.status = IkStatus::Valid;
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = robot.joints[i];
    double q = wrap(th[i] - j.theta_offset_rad);
    if (q < j.position_min_rad && q > j.position_min_rad - kLimitSlack) q = j.position_min_rad;
    if (q > j.position_max_rad && q < j.position_max_rad + kLimitSlack) q = j.position_max_rad;
    sol.q[i] = q;
    if ((q < j.position_min_rad || q > j.position_max_rad) && sol.status == IkStatus::Valid) {
      sol.status = IkStatus::JointLimit;
      sol.joint = i;
    }
  }
}

IkSolution solve_column(const RobotDescription& robot, const BaseAngles& b, const ArmConfiguration& c) {
  IkSolution sol;
  JointVector th;
  const IkStatus singular = joint_angles(b, c, th);
  if (singular != IkStatus::Valid) {
    sol.status = singular;
    return sol;
  }
  finish_solution(robot, th, sol);
  return sol;
}

}  // namespace

Phrase IkSolution::reason() const {
  switch (status) {
    case IkStatus::Valid: return {};
    case IkStatus::JointLimit: return {CAPEK_PHRASE("ik", "joint %1 outside its limits"), {joint + 1}};
    case IkStatus::ShoulderSingular:
      return {CAPEK_PHRASE("ik", "shoulder singularity (joints 1 and 3 aligned, or W on the base axis)")};
    case IkStatus::ElbowSingular: return {CAPEK_PHRASE("ik", "elbow singularity (arm stretched)")};
    case IkStatus::WristSingular: return {CAPEK_PHRASE("ik", "wrist singularity (joints 5 and 7 aligned)")};
    case IkStatus::Unreachable: return {CAPEK_PHRASE("ik", "unreachable: the wrist point is out of the arm's reach")};
    case IkStatus::InvalidPose:
      return {CAPEK_PHRASE("ik", "invalid pose: NaN/Inf, or the rotation is not orthonormal")};
    case IkStatus::UnsupportedRobot:
      return {CAPEK_PHRASE("ik", "the robot description is not of the iiwa's structure")};
  }
  return {CAPEK_PHRASE("ik", "unknown")};
}

ArmConfiguration ArmConfiguration::from_column(int column) {
  return {(column & 4) ? -1 : 1, (column & 2) ? -1 : 1, (column & 1) ? -1 : 1};
}

ArmConfiguration configuration_of(const RobotDescription& robot, const JointVector& q) {
  auto sign = [&](int i) { return q[i] + robot.joints[i].theta_offset_rad < 0 ? -1 : 1; };
  return {sign(1), sign(3), sign(5)};
}

bool analytic_ik_supported(const RobotDescription& robot) {
  static constexpr double kAlpha[kJoints] = {-kPi / 2, kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, 0};
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = robot.joints[i];
    if (std::abs(j.a_m) > 1e-12 || std::abs(j.alpha_rad - kAlpha[i]) > 1e-12) return false;
    if (i % 2 == 1 && std::abs(j.d_m) > 1e-12) return false;
  }
  return robot.joints[2].d_m > 0 && robot.joints[4].d_m > 0;
}

std::optional<JointVector> IkResult::nearest(const JointVector& seed) const {
  std::optional<JointVector> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& c : columns) {
    if (!c.valid()) continue;
    const double d = (c.q - seed).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = c.q;
    }
  }
  return best;
}

IkResult solve_ik(const RobotDescription& robot, const Pose& flange, double delta) {
  IkResult result;
  const ArmGeometry g = arm_geometry(robot, flange);
  IkStatus status = g.status;
  if (status == IkStatus::Valid && !std::isfinite(delta)) status = IkStatus::InvalidPose;
  if (status != IkStatus::Valid) {
    for (auto& c : result.columns) c.status = status;
    return result;
  }
  for (int elbow : {1, -1}) {
    const BaseAngles b = base_angles(arm_frames(g, delta, elbow));
    for (int shoulder : {1, -1})
      for (int wrist : {1, -1}) {
        const ArmConfiguration c{shoulder, elbow, wrist};
        result.columns[c.column()] = solve_column(robot, b, c);
      }
  }
  return result;
}

double arm_angle(const RobotDescription& robot, const JointVector& q) {
  const KinematicState k = forward_kinematics(robot, q);
  const Vec3 sw = k.W - k.S;
  const double len = sw.norm();
  if (len < kSingular) return std::numeric_limits<double>::quiet_NaN();
  const Vec3 u = sw / len;
  const Vec3 up = Vec3::UnitZ() - u.z() * u;
  if (up.norm() < kSingular) return std::numeric_limits<double>::quiet_NaN();
  const Vec3 p = up.normalized();
  const Vec3 qa = u.cross(p);
  const Vec3 se = k.E - k.S;
  const Vec3 ce = se - se.dot(u) * u;  // centre → E
  if (ce.norm() < kSingular) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(qa.dot(ce), p.dot(ce));
}

bool DeltaInterval::contains(double delta) const {
  const double d = wrap(delta);
  return (d >= lo && d <= hi) || (d + 2 * kPi >= lo && d + 2 * kPi <= hi);
}

namespace {

// f(δ) = a sin δ + b cos δ + c, its coefficients found from three evaluations.
struct Harmonic {
  double a = 0, b = 0, c = 0;
  static Harmonic fit(double f0, double f_half_pi, double f_pi) {
    Harmonic h;
    h.c = 0.5 * (f0 + f_pi);
    h.b = 0.5 * (f0 - f_pi);
    h.a = f_half_pi - h.c;
    return h;
  }
  Harmonic operator*(double k) const { return {a * k, b * k, c * k}; }
  Harmonic operator-(const Harmonic& o) const { return {a - o.a, b - o.b, c - o.c}; }
  Harmonic operator-(double k) const { return {a, b, c - k}; }
  void roots(std::vector<double>& out) const {
    const double amp = std::hypot(a, b);
    if (amp < 1e-14 || std::abs(c) > amp) return;
    const double phi = std::atan2(b, a);  // a sin δ + b cos δ = amp · sin(δ + φ)
    const double s = std::asin(std::clamp(-c / amp, -1.0, 1.0));
    out.push_back(wrap(s - phi));
    out.push_back(wrap(kPi - s - phi));
  }
};

}  // namespace

std::vector<DeltaInterval> feasible_delta_intervals(const RobotDescription& robot, const Pose& flange,
                                                    const ArmConfiguration& config) {
  std::vector<DeltaInterval> out;
  const ArmGeometry g = arm_geometry(robot, flange);
  if (g.status != IkStatus::Valid) return out;

  // Every entry of R03(δ) and R47(δ) is a·sin δ + b·cos δ + c: S and W stay put while the
  // triangle S-E-W turns rigidly about SW, and so do frames 3 and 4 attached to it.
  const ArmFrames f0 = arm_frames(g, 0, config.elbow);
  const ArmFrames f1 = arm_frames(g, kPi / 2, config.elbow);
  const ArmFrames f2 = arm_frames(g, kPi, config.elbow);
  auto h03 = [&](int r, int c) { return Harmonic::fit(f0.r03(r, c), f1.r03(r, c), f2.r03(r, c)); };
  auto h47 = [&](int r, int c) { return Harmonic::fit(f0.r47(r, c), f1.r47(r, c), f2.r47(r, c)); };
  const double sh = config.shoulder, wr = config.wrist;

  std::vector<double> cuts = {-kPi, kPi};
  // A pivot joint θ = atan2(n, d) reaches a limit L where n cos L − d sin L = 0.
  auto pivot = [&](int joint, const Harmonic& n, const Harmonic& d) {
    for (double lim : {robot.joints[joint].position_min_rad, robot.joints[joint].position_max_rad}) {
      const double th = lim + robot.joints[joint].theta_offset_rad;
      (n * std::cos(th) - d * std::sin(th)).roots(cuts);
    }
    n.roots(cuts);  // where θ may jump (n = d = 0 lies among these)
    d.roots(cuts);
  };
  // A hinge joint θ = ±acos(h) reaches a limit L where h = cos L.
  auto hinge = [&](int joint, const Harmonic& h) {
    for (double lim : {robot.joints[joint].position_min_rad, robot.joints[joint].position_max_rad})
      (h - std::cos(lim + robot.joints[joint].theta_offset_rad)).roots(cuts);
  };
  pivot(0, h03(1, 1) * sh, h03(0, 1) * sh);
  hinge(1, h03(2, 1));
  pivot(2, h03(2, 2) * -sh, h03(2, 0) * -sh);
  pivot(4, h47(1, 2) * wr, h47(0, 2) * wr);
  hinge(5, h47(2, 2));
  pivot(6, h47(2, 1) * wr, h47(2, 0) * -wr);

  std::sort(cuts.begin(), cuts.end());
  // Between two consecutive crossings feasibility cannot change: test each piece once.
  std::vector<DeltaInterval> pieces;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1];
    if (hi - lo < 1e-12) continue;
    const double mid = 0.5 * (lo + hi);
    if (solve_column(robot, base_angles(arm_frames(g, mid, config.elbow)), config).valid()) {
      if (!pieces.empty() && std::abs(pieces.back().hi - lo) < 1e-12)
        pieces.back().hi = hi;
      else
        pieces.push_back({lo, hi});
    }
  }
  // Join the piece ending at +π with the one starting at −π.
  if (pieces.size() >= 2 && pieces.front().lo <= -kPi + 1e-12 && pieces.back().hi >= kPi - 1e-12) {
    pieces.back().hi = pieces.front().hi + 2 * kPi;
    pieces.erase(pieces.begin());
  }
  return pieces;
}

}  // namespace capek
