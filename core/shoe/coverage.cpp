#include "shoe/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "util/number_text.hpp"

namespace capek {
namespace {

// A bucket a few cells wide, with no more than this many along an axis (a big mesh with tiny
// cells would otherwise make millions of empty buckets).
constexpr double kCellsPerBucket = 2;
constexpr int kMaxBucketsPerAxis = 64;
constexpr double kMaxCells = 5e6;

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& start, const Eigen::Vector3d& axis,
                           double length, Eigen::Vector3d* closest = nullptr) {
  const double s = std::clamp((p - start).dot(axis), 0.0, length);
  const Eigen::Vector3d q = start + s * axis;
  if (closest) *closest = q;
  return (q - p).norm();
}

struct Corners {
  Eigen::Vector3d a, b, c;
};

}  // namespace

CoverageGrid::CoverageGrid(const TriangleMesh& mesh, double cell_m) {
  if (!(cell_m > 0) || !std::isfinite(cell_m))
    throw std::invalid_argument("CoverageGrid: cell_m must be a positive length, got " + number_text(cell_m));
  if (mesh.regions.size() != mesh.triangles.size())
    throw std::invalid_argument("CoverageGrid: the mesh has " + std::to_string(mesh.regions.size()) + " regions for " +
                                std::to_string(mesh.triangles.size()) + " triangles (assign_regions first)");
  double estimate = 0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    if (mesh.regions[t] != ShoeRegion::Sole) estimate += 4 * mesh.area(t) / (cell_m * cell_m);
  if (estimate > kMaxCells)
    throw std::invalid_argument("CoverageGrid: cells of " + number_text(cell_m) +
                                " m would be millions on this mesh (is it in millimetres?)");

  std::vector<Corners> stack;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    if (mesh.regions[t] == ShoeRegion::Sole || !(mesh.area(t) > 0)) continue;
    const Eigen::Vector3d normal = mesh.normal(t);
    const auto& f = mesh.triangles[t];
    stack.push_back({mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]});
    // Halving across the longest edge keeps the pieces' shapes within a few similar classes,
    // so a long sliver becomes a row of cells rather than many needles.
    while (!stack.empty()) {
      const Corners k = stack.back();
      stack.pop_back();
      const double ab = (k.b - k.a).squaredNorm(), bc = (k.c - k.b).squaredNorm(), ca = (k.a - k.c).squaredNorm();
      const double longest = std::max({ab, bc, ca});
      if (longest <= cell_m * cell_m) {
        const double area = 0.5 * (k.b - k.a).cross(k.c - k.a).norm();
        cells_.push_back({(k.a + k.b + k.c) / 3, normal, area, mesh.regions[t]});
        continue;
      }
      // Split so both halves keep the original winding (and so the outward side).
      if (longest == ab) {
        const Eigen::Vector3d m = (k.a + k.b) / 2;
        stack.push_back({k.a, m, k.c});
        stack.push_back({m, k.b, k.c});
      } else if (longest == bc) {
        const Eigen::Vector3d m = (k.b + k.c) / 2;
        stack.push_back({k.a, k.b, m});
        stack.push_back({k.a, m, k.c});
      } else {
        const Eigen::Vector3d m = (k.c + k.a) / 2;
        stack.push_back({k.a, k.b, m});
        stack.push_back({m, k.b, k.c});
      }
    }
  }
  for (const auto& c : cells_) area_[static_cast<int>(c.region)] += c.area_m2;
  brushed_.assign(cells_.size(), 0);
  build_buckets(cell_m);
}

void CoverageGrid::build_buckets(double cell_m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if (!cells_.empty()) {
    lo = hi = cells_.front().centroid;
    for (const auto& c : cells_) {
      lo = lo.cwiseMin(c.centroid);
      hi = hi.cwiseMax(c.centroid);
    }
  }
  origin_ = lo;
  bucket_m_ = std::max(kCellsPerBucket * cell_m, (hi - lo).maxCoeff() / kMaxBucketsPerAxis);
  for (int k = 0; k < 3; ++k) dims_[k] = 1 + static_cast<int>((hi[k] - lo[k]) / bucket_m_);
  auto bucket_of = [&](const Eigen::Vector3d& p) {
    std::array<int, 3> b;
    for (int k = 0; k < 3; ++k) b[k] = std::clamp(static_cast<int>((p[k] - origin_[k]) / bucket_m_), 0, dims_[k] - 1);
    return (b[2] * dims_[1] + b[1]) * dims_[0] + b[0];
  };
  const int buckets = dims_[0] * dims_[1] * dims_[2];
  std::vector<int> of(cells_.size());
  bucket_start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    of[i] = bucket_of(cells_[i].centroid);
    ++bucket_start_[of[i] + 1];
  }
  std::partial_sum(bucket_start_.begin(), bucket_start_.end(), bucket_start_.begin());
  std::vector<int> next(bucket_start_.begin(), bucket_start_.end() - 1);
  std::vector<Cell> sorted(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) sorted[next[of[i]]++] = cells_[i];
  cells_ = std::move(sorted);
}

int CoverageGrid::mark_roller(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis_unit, double half_length_m,
                              double radius_m, double tolerance_m) {
  const double reach = radius_m + tolerance_m;
  if (!(reach >= 0) || cells_.empty()) return 0;
  // A zero axis leaves a ball around the centre; the length is the segment's, never negative.
  const double norm = axis_unit.norm();
  const Eigen::Vector3d axis = norm > 0 ? Eigen::Vector3d(axis_unit / norm) : Eigen::Vector3d::Zero();
  const double length = norm > 0 ? 2 * std::max(half_length_m, 0.0) : 0;
  const Eigen::Vector3d start = centre - 0.5 * length * axis;
  const Eigen::Vector3d end = centre + 0.5 * length * axis;
  if (!start.allFinite() || !end.allFinite() || !std::isfinite(reach)) return 0;

  std::array<int, 3> from{}, to{};
  for (int k = 0; k < 3; ++k) {
    const double lo = (std::min(start[k], end[k]) - reach - origin_[k]) / bucket_m_;
    const double hi = (std::max(start[k], end[k]) + reach - origin_[k]) / bucket_m_;
    if (hi < 0 || lo >= dims_[k]) return 0;
    from[k] = static_cast<int>(std::max(0.0, std::floor(lo)));
    to[k] = static_cast<int>(std::min(dims_[k] - 1.0, std::floor(hi)));
  }
  // A bucket whose centre is farther than reach + its half-diagonal holds no cell in reach; the
  // margin is a whole diagonal, so rounding at a bucket's faces never loses a cell.
  const double bucket_reach = reach + bucket_m_ * std::sqrt(3.0);
  const double reach2 = reach * reach;
  int marked = 0;
  for (int z = from[2]; z <= to[2]; ++z) {
    for (int y = from[1]; y <= to[1]; ++y) {
      for (int x = from[0]; x <= to[0]; ++x) {
        const Eigen::Vector3d mid = origin_ + bucket_m_ * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        if (distance_to_segment(mid, start, axis, length) > bucket_reach) continue;
        const int b = (z * dims_[1] + y) * dims_[0] + x;
        for (int i = bucket_start_[b]; i < bucket_start_[b + 1]; ++i) {
          if (brushed_[i]) continue;
          const Cell& c = cells_[i];
          Eigen::Vector3d q;
          distance_to_segment(c.centroid, start, axis, length, &q);
          const Eigen::Vector3d to_axis = q - c.centroid;
          if (to_axis.squaredNorm() > reach2 || c.normal.dot(to_axis) <= 0) continue;
          brushed_[i] = 1;
          brushed_area_[static_cast<int>(c.region)] += c.area_m2;
          ++marked;
        }
      }
    }
  }
  return marked;
}

double CoverageGrid::area() const {
  return std::accumulate(area_.begin(), area_.end(), 0.0);
}

double CoverageGrid::area(ShoeRegion region) const {
  return area_[static_cast<int>(region)];
}

double CoverageGrid::brushed_area(ShoeRegion region) const {
  return brushed_area_[static_cast<int>(region)];
}

double CoverageGrid::fraction() const {
  const double a = area();
  return a > 0 ? std::accumulate(brushed_area_.begin(), brushed_area_.end(), 0.0) / a : 0;
}

double CoverageGrid::fraction(ShoeRegion region) const {
  const double a = area(region);
  return a > 0 ? brushed_area(region) / a : 0;
}

void CoverageGrid::clear() {
  std::fill(brushed_.begin(), brushed_.end(), 0);
  brushed_area_.fill(0);
}

}  // namespace capek
