#include "clean/shoe_locating.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace capek {
namespace {

constexpr int kParameters = 4;      // shift x, y, z; the turn
constexpr double kLeverM = 0.1;     // a turn weighs as the displacement it makes this far from the origin
// The prior: no displacement, within about kPriorM, against touches good to kTouchM: it only fixes
// what no touch sees.
constexpr double kPriorM = 0.2, kTouchM = 0.0005;
constexpr double kPriorWeight = (kTouchM / kPriorM) * (kTouchM / kPriorM);
constexpr int kIterations = 30;

using Vector4 = Eigen::Matrix<double, kParameters, 1>;

Pose pose_of(const Pose& expected, const Vector4& x) {
  return displaced_pose(expected, x.head<3>(), x[3] / kLeverM);
}

}  // namespace

Pose displaced_pose(const Pose& expected, const Eigen::Vector3d& shift_m, double yaw_rad) {
  return Eigen::Translation3d(shift_m) * expected * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
}

SurfaceSamples::SurfaceSamples(const TriangleMesh& mesh, double spacing_m) {
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing_m)));
    // A barycentric grid: its points on the triangle's edges are shared with the neighbours', which
    // only repeats them.
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) points_.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
  }
  // The plate's top and its four sides (the points under the sole are never met first: harmless).
  const Eigen::Vector3d& h = kStandPlate.half_size_m;
  const Eigen::Vector3d& o = kStandPlate.centre_m;
  for (double x = -h.x(); x <= h.x() + 1e-9; x += spacing_m)
    for (double y = -h.y(); y <= h.y() + 1e-9; y += spacing_m) {
      points_.push_back(o + Eigen::Vector3d(x, y, h.z()));
      if (std::abs(std::abs(x) - h.x()) < spacing_m || std::abs(std::abs(y) - h.y()) < spacing_m)
        for (double z = -h.z(); z < h.z(); z += spacing_m) points_.push_back(o + Eigen::Vector3d(x, y, z));
    }
}

double touch_travel(const SurfaceSamples& surface, const Pose& shoe, const ProbeTouch& probe, double radius_m,
                    double half_length_m, double max_m) {
  const Eigen::Vector3d e = probe.axis.normalized(), n = probe.normal.normalized();
  // The roller moves by −t·n: a surface point v then sits at u + t·n from its centre. The first t at
  // which that is within the capsule: the cylinder between its ends, or one of the two end spheres.
  const Eigen::Vector3d np = n - n.dot(e) * e;
  const double r2 = radius_m * radius_m;
  double best = max_m;
  auto first_root = [&](const Eigen::Vector3d& w0, const Eigen::Vector3d& d, double* t) {
    const double a = d.squaredNorm();
    if (a < 1e-12) return false;
    const double b = w0.dot(d), c = w0.squaredNorm() - r2;
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    // Both roots behind: the roller has passed the point (it lies on the side it travels away from).
    if ((-b + std::sqrt(disc)) / a < 0) return false;
    *t = (-b - std::sqrt(disc)) / a;
    return true;
  };
  for (const Eigen::Vector3d& p : surface.points()) {
    const Eigen::Vector3d u = shoe * p - probe.start_centre;
    // A point beyond the roller's ends along its axis (more than its radius) is never met.
    if (std::abs(u.dot(e)) > half_length_m + radius_m) continue;
    double t;
    const Eigen::Vector3d w0 = u - u.dot(e) * e;
    if (first_root(w0, np, &t) && t < best && std::abs((u + t * n).dot(e)) <= half_length_m) best = t;
    for (const double end : {-half_length_m, half_length_m})
      if (first_root(u - end * e, n, &t) && t < best) best = t;
  }
  return best;
}

ShoeFix locate_shoe(const SurfaceSamples& surface, const Pose& expected, const std::vector<ProbeTouch>& touches,
                    const RollerGeometry& roller, double tolerance_m) {
  ShoeFix fix;
  if (touches.size() < kParameters) {
    fix.why = Phrase(CAPEK_PHRASE("shoe", "only %1 touches found the shoe (4 are needed)"), {touches.size()});
    return fix;
  }
  const double h = roller.length_m / 2, r = roller.radius_m;
  const double reach = 0.2;  // a travel the model cannot reach counts as this (a touch that missed)
  auto residuals = [&](const Vector4& x) {
    const Pose shoe = pose_of(expected, x);
    Eigen::VectorXd f(touches.size());
    for (std::size_t i = 0; i < touches.size(); ++i)
      f[i] = touch_travel(surface, shoe, touches[i], r, h, reach) - touches[i].travel_m;
    return f;
  };
  // Gauss–Newton with a Levenberg damping and the weak prior, the Jacobian by differences (the
  // travel is the smallest over points of the surface: piecewise smooth). From no displacement and
  // from turns of ±5°: on a curved upper a turn and a shift along the shoe can explain the same few
  // touches nearly as well, and the lowest of the minima is the shoe.
  auto fit = [&](Vector4 x, Eigen::VectorXd* f_out) {
    Eigen::VectorXd f = residuals(x);
    double cost = f.squaredNorm() + kPriorWeight * x.squaredNorm();
    double lambda = 1e-3;
    bool settled = false;
    for (int it = 0; it < kIterations && !settled; ++it) {
      Eigen::MatrixXd jac(touches.size(), kParameters);
      for (int k = 0; k < kParameters; ++k) {
        Vector4 xs = x;
        xs[k] += 5e-4;
        jac.col(k) = (residuals(xs) - f) / 5e-4;
      }
      const Eigen::Matrix4d prior = Eigen::Matrix4d::Identity() * kPriorWeight;
      const Eigen::Matrix4d jtj = jac.transpose() * jac + prior;
      const Vector4 g = jac.transpose() * f + prior * x;
      for (int tries = 0; tries < 8; ++tries) {
        Eigen::Matrix4d a = jtj;
        a.diagonal() *= 1 + lambda;
        const Vector4 step = -a.ldlt().solve(g);
        const Vector4 xn = x + step;
        const Eigen::VectorXd fn = residuals(xn);
        const double cn = fn.squaredNorm() + kPriorWeight * xn.squaredNorm();
        if (cn <= cost) {
          settled = step.norm() < 2e-5;
          x = xn, f = fn, cost = cn;
          lambda = std::max(1e-6, lambda / 3);
          break;
        }
        lambda *= 10;
        if (tries == 7) settled = true;  // no step makes it better: at the minimum the differences see
      }
    }
    *f_out = f;
    return std::pair{x, cost};
  };
  Vector4 x = Vector4::Zero();
  Eigen::VectorXd f;
  double best = std::numeric_limits<double>::infinity();
  for (const double yaw_deg : {0.0, -5.0, 5.0}) {
    Vector4 start = Vector4::Zero();
    start[3] = yaw_deg * kPi / 180 * kLeverM;
    Eigen::VectorXd fs;
    const auto [xs, cost] = fit(start, &fs);
    if (cost < best) best = cost, x = xs, f = fs;
  }
  fix.shift_m = x.head<3>();
  fix.yaw_rad = x[3] / kLeverM;
  fix.pose = pose_of(expected, x);
  fix.residuals_m.assign(f.data(), f.data() + f.size());
  fix.rms_residual_m = std::sqrt(f.squaredNorm() / f.size());
  for (int i = 0; i < f.size(); ++i)
    if (std::abs(f[i]) > fix.worst_residual_m) fix.worst_residual_m = std::abs(f[i]), fix.worst_touch = i;
  if (fix.worst_residual_m > tolerance_m) {
    fix.why = Phrase(
        CAPEK_PHRASE("shoe",
                     "touch %1 is %2 mm from the shoe's surface as fitted (more than %3 mm): the shoe "
                     "is not the one described, or something else was touched"),
        {fix.worst_touch + 1, Phrase::Arg::f(1000 * fix.worst_residual_m, 1), Phrase::Arg::f(1000 * tolerance_m, 1)});
    return fix;
  }
  fix.ok = true;
  return fix;
}

}  // namespace capek
