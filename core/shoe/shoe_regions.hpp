#pragma once
#include "shoe/shoe_shape.hpp"

namespace capek {

// Tags a scanned mesh's triangles (which carry no primitive's region) by where they lie in the
// shoe frame: the sole is the bottom 12 % of the height and whatever faces down (n_z < −0.5);
// the rest by position along the length (x, from the bounding box): the front 18 % is the toe,
// the vamp reaches 55 % from the front, the quarters 85 %, and the back 15 % is the heel.
// Replaces any regions the mesh had.
void assign_regions(TriangleMesh& mesh);

// The same rule for one point with its outward normal, given the mesh's bounding box.
ShoeRegion region_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, const Eigen::Vector3d& box_min,
                     const Eigen::Vector3d& box_max);

}  // namespace capek
