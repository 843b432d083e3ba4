#pragma once
#include <array>
#include <string>
#include <vector>

#include "model/types.hpp"

namespace capek {

// The parts of a shoe a plan and its coverage are counted by. The sole is never brushed.
enum class ShoeRegion { Sole, Toe, Vamp, Quarters, Heel };
inline constexpr int kShoeRegions = 5;
const char* to_string(ShoeRegion r);  // "sole", "toe", "vamp", "quarters", "heel"

// A convex primitive of a shoe as the simulated cell builds it (MuJoCo collides meshes as their
// convex hull, so the simulated shoe stays primitives): pose and size in the shoe's frame
// (origin at the sole's centre on the stand, x towards the toe, z up).
struct ShoePrimitive {
  enum class Type { Box, Ellipsoid };
  std::string name;                                       // "toe"; the cell's geom is "shoe_" + name
  Type type = Type::Box;
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();  // box half-extents / ellipsoid semi-axes
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();     // in the shoe frame, axes along the shoe's
  ShoeRegion region = ShoeRegion::Vamp;
};

// The stand's plate the sole stands on, a box in the shoe frame (its top at z = 0), 2 cm wider than
// the built-in sole all round: the simulated cell builds it, the plan keeps the arm clear of it, and a
// touch that locates the shoe may meet it.
struct StandPlate {
  Eigen::Vector3d half_size_m{0.16, 0.07, 0.005};
  Eigen::Vector3d centre_m{0, 0, -0.005};
};
inline const StandPlate kStandPlate;

// The built-in shoe, about 28 cm long: sole, toe, vamp, quarters and heel, as
// resources/shoes/builtin.yaml holds them (the simulated cell's shoe unless told otherwise).
const std::vector<ShoePrimitive>& builtin_shoe_primitives();

// A triangle mesh in the shoe frame, each triangle with its region. Counter-clockwise seen from
// outside (the normal points out of the shoe).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<ShoeRegion> regions;  // one per triangle (empty until assigned)

  Eigen::Vector3d normal(int triangle) const;  // unit, outward
  double area(int triangle) const;
  Eigen::Vector3d centroid(int triangle) const;
  double total_area() const;
};

}  // namespace capek
