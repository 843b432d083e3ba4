#pragma once
#include <vector>

#include "shoe/shoe_shape.hpp"

namespace capek {

// The outer surface of the union of `parts`, each triangle tagged with its primitive's region.
// Triangles are about `edge_m` long: no edge of an ellipsoid's is longer, and a box's faces are
// grids of squares no wider than edge_m, each halved into two triangles. Triangles hidden inside another part (or
// within half a millimetre of its surface) are dropped, as is whatever lies on the stand plate (z below half a
// millimetre). Where two parts meet the surface is cut, not stitched: the mesh is for planning and coverage, not for
// physics. Throws std::invalid_argument for a non-positive edge or size.
TriangleMesh tessellate_shoe(const std::vector<ShoePrimitive>& parts, double edge_m = 0.008);

// How deep `p` lies inside `part` in metres: positive inside, negative outside, about the distance
// to the surface near it (exact for a box's faces, first-order for an ellipsoid).
double primitive_depth(const ShoePrimitive& part, const Eigen::Vector3d& p);

// The surface area of one primitive: exact for a box, Knud Thomsen's approximation for an
// ellipsoid (within about 1.1 %).
double primitive_area(const ShoePrimitive& part);

}  // namespace capek
