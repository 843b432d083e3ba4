#pragma once
#include <array>
#include <vector>

#include "shoe/shoe_shape.hpp"

namespace capek {

// Which parts of a shoe's upper the brush has touched: the mesh's non-sole triangles cut into
// small cells, each marked once the roller has passed over it. Lengths in metres, all in the
// mesh's frame (the caller transforms the roller into it).
class CoverageGrid {
 public:
  struct Cell {
    Eigen::Vector3d centroid;
    Eigen::Vector3d normal;  // unit, outward (the triangle's it was cut from)
    double area_m2 = 0;
    ShoeRegion region = ShoeRegion::Vamp;
  };

  // Each non-sole triangle is halved across its longest edge until no edge is longer than
  // `cell_m`. Throws std::invalid_argument when the mesh has no regions (assign_regions first)
  // or `cell_m` is not a positive length fit for the mesh.
  explicit CoverageGrid(const TriangleMesh& mesh, double cell_m = 0.005);

  // Marks the cells a roller brushes: within radius + tolerance of its axis segment (centre ±
  // half_length along axis_unit) and facing the axis, so the far side of a thin part stays
  // unbrushed. Returns how many cells this call marked. Touches only the cells near the roller
  // and allocates nothing: it runs in the control cycle.
  int mark_roller(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis_unit, double half_length_m,
                  double radius_m, double tolerance_m);

  double fraction() const;  // brushed area / area, 0 for no area
  double fraction(ShoeRegion region) const;
  double area() const;                   // m², the whole upper
  double area(ShoeRegion region) const;  // m², 0 for the sole
  double brushed_area(ShoeRegion region) const;
  const std::vector<Cell>& cells() const { return cells_; }
  bool brushed(int cell) const { return brushed_[cell] != 0; }
  void clear();

 private:
  void build_buckets(double cell_m);

  std::vector<Cell> cells_;  // ordered by bucket, so a bucket's cells are one run
  std::vector<unsigned char> brushed_;
  std::array<double, kShoeRegions> area_{}, brushed_area_{};
  // A uniform grid of buckets over the cells' bounding box; bucket b holds the cells
  // [bucket_start_[b], bucket_start_[b + 1]).
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double bucket_m_ = 1;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<int> bucket_start_;
};

}  // namespace capek
