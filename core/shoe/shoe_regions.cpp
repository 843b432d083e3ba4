#include "shoe/shoe_regions.hpp"

#include <cmath>

namespace capek {
namespace {

constexpr double kSoleHeight = 0.12;  // of the shoe's height, from the lowest point
constexpr double kFacingDown = -0.5;  // n_z below this faces the stand: the sole's underside and welt
// Boundaries from the toe's tip, as fractions of the length.
constexpr double kToeEnd = 0.18;
constexpr double kVampEnd = 0.55;
constexpr double kQuartersEnd = 0.85;

}  // namespace

ShoeRegion region_at(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  const Eigen::Vector3d size = hi - lo;
  if (p.z() <= lo.z() + kSoleHeight * size.z() || n.z() < kFacingDown) return ShoeRegion::Sole;
  const double from_toe = size.x() > 0 ? (hi.x() - p.x()) / size.x() : 0;
  if (from_toe < kToeEnd) return ShoeRegion::Toe;
  if (from_toe < kVampEnd) return ShoeRegion::Vamp;
  if (from_toe < kQuartersEnd) return ShoeRegion::Quarters;
  return ShoeRegion::Heel;
}

void assign_regions(TriangleMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  mesh.regions.assign(mesh.triangles.size(), ShoeRegion::Sole);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    mesh.regions[t] = region_at(mesh.centroid(t), mesh.normal(t), lo, hi);
}

}  // namespace capek
