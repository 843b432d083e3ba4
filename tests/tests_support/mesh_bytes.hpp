#pragma once
#include <string>

#include "shoe/shoe_shape.hpp"

// Meshes written out as the scanners' file formats, so the loader's tests build every file they
// read (and every broken one) in the test itself.
namespace capek::test {

// A closed box of half-extents h centred at c: 8 vertices, 12 triangles wound outwards.
TriangleMesh closed_box(const Eigen::Vector3d& h, const Eigen::Vector3d& c);

std::string ply_ascii(const TriangleMesh& m);
std::string ply_binary(const TriangleMesh& m, bool big_endian);  // float x y z, uchar/int lists
std::string stl_ascii(const TriangleMesh& m);
// The 80-byte header starts with `header` (binary files starting "solid" exist in the wild).
std::string stl_binary(const TriangleMesh& m, const std::string& header = "capek test");

}  // namespace capek::test
