#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "shoe/mesh_problems.hpp"
#include "shoe/shoe_shape.hpp"

namespace capek {

// A scanned shoe from a PLY (ascii, binary little or big endian) or STL (ascii or binary) file.
// Coordinates are taken as metres times `scale` (0.001 for a scan in millimetres); regions are
// left empty (assign_regions tags them). A file that cannot be read, does not parse or gives a
// mesh with problems (mesh_problems) yields nothing and `*error` says what is wrong, naming the
// file and, for text formats, the line: "scan.ply:12: face 3 has index 9 but there are 8 vertices".
std::optional<TriangleMesh> load_mesh_file(const std::string& path, std::string* error, double scale = 1);
// The same for bytes in memory; `label` names them in messages (the file's path).
std::optional<TriangleMesh> load_mesh_bytes(std::string_view bytes, const std::string& label, std::string* error,
                                            double scale = 1);

}  // namespace capek
