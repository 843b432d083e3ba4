#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "shoe/shoe_shape.hpp"

// The parsers behind load_mesh_bytes, one per format; each sets *error to "label[:line]: what"
// and returns nothing on bad input. Coordinates as the file has them (no scale, no checks of
// the mesh as a whole).
namespace capek::mesh_format {

std::optional<TriangleMesh> read_ply(std::string_view bytes, const std::string& label, std::string* error);
std::optional<TriangleMesh> read_stl_ascii(std::string_view bytes, const std::string& label, std::string* error);
std::optional<TriangleMesh> read_stl_binary(std::string_view bytes, const std::string& label, std::string* error);

// "label:line: message", or "label: message" for line 0.
std::string located(const std::string& label, int line, const std::string& message);

}  // namespace capek::mesh_format
