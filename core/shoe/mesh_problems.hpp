#pragma once
#include <string>
#include <vector>

#include "shoe/shoe_shape.hpp"

namespace capek {

// What makes a mesh unfit to plan a cleaning on, one sentence each (empty when fit): no
// triangles, indices out of range, non-finite coordinates, more than 1 % degenerate triangles, edges shared by more
// than two triangles, neighbours wound opposite ways, and a size that is no shoe's in metres (outside 3 cm … 0.6 m,
// with the scale that would fix it; `scale_applied` is the one the mesh was loaded with, so the suggestion is the scale
// to write in place of it).
std::vector<std::string> mesh_problems(const TriangleMesh& mesh, double scale_applied = 1);

}  // namespace capek
