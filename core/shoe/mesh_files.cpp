#include "shoe/mesh_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "shoe/mesh_formats.hpp"
#include "util/number_text.hpp"
#include "util/text_file.hpp"

namespace capek {
namespace {

bool starts_with_line(std::string_view bytes, std::string_view word) {
  if (bytes.substr(0, word.size()) != word) return false;
  return bytes.size() == word.size() || bytes[word.size()] == '\n' || bytes[word.size()] == '\r';
}

bool ends_with_stl(const std::string& label) {
  if (label.size() < 4) return false;
  std::string ext = label.substr(label.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".stl";
}

std::uint32_t binary_stl_count(std::string_view bytes) {
  std::uint32_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(bytes[80 + k]);
  return n;
}

// A binary STL is exactly 84 + 50·n bytes for the n its header gives; "solid" at the start
// proves nothing (many exporters write it into the binary header too).
bool is_binary_stl(std::string_view bytes) {
  return bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::uint64_t>(binary_stl_count(bytes));
}

std::optional<TriangleMesh> parse(std::string_view bytes, const std::string& label, std::string* error) {
  using namespace mesh_format;
  if (bytes.empty()) {
    *error = located(label, 0, "empty file");
    return std::nullopt;
  }
  if (starts_with_line(bytes, "ply")) return read_ply(bytes, label, error);
  if (is_binary_stl(bytes)) return read_stl_binary(bytes, label, error);
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool solid = first != std::string_view::npos && bytes.substr(first, 5) == "solid";
  const bool text = bytes.find('\0') == std::string_view::npos;
  if (solid && text) return read_stl_ascii(bytes, label, error);
  if (solid || ends_with_stl(label)) {
    // Binary (or named .stl) but the size does not fit the header's count: cut short or padded.
    if (bytes.size() < 84)
      *error = located(
          label, 0,
          "truncated data: " + std::to_string(bytes.size()) + " bytes is shorter than a binary STL's 84-byte header");
    else
      *error = located(label, 0,
                       "truncated data: the binary STL's header says " + std::to_string(binary_stl_count(bytes)) +
                           " triangles, which take 84 + 50 × " + std::to_string(binary_stl_count(bytes)) +
                           " bytes, but the file has " + std::to_string(bytes.size()));
    return std::nullopt;
  }
  *error = located(label, 0,
                   "unknown format: neither PLY (its first line is 'ply') nor STL (ascii starts with 'solid'; a binary "
                   "one is 84 + 50 bytes per triangle)");
  return std::nullopt;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
  return s;
}

}  // namespace

namespace mesh_format {
std::string located(const std::string& label, int line, const std::string& message) {
  return line > 0 ? label + ":" + std::to_string(line) + ": " + message : label + ": " + message;
}
}  // namespace mesh_format

std::optional<TriangleMesh> load_mesh_bytes(std::string_view bytes, const std::string& label, std::string* error,
                                            double scale) {
  std::string ignored;
  if (!error) error = &ignored;
  if (!(scale > 0) || !std::isfinite(scale)) {
    *error = label + ": scale must be a positive number, got " + number_text(scale);
    return std::nullopt;
  }
  auto mesh = parse(bytes, label, error);
  if (!mesh) return std::nullopt;
  for (auto& v : mesh->vertices) v *= scale;
  const auto problems = mesh_problems(*mesh, scale);
  if (!problems.empty()) {
    *error = label + ": not usable as a shoe: " + joined(problems);
    return std::nullopt;
  }
  return mesh;
}

std::optional<TriangleMesh> load_mesh_file(const std::string& path, std::string* error, double scale) {
  std::string ignored;
  if (!error) error = &ignored;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *error = path + ": file not found";
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    *error = path + ": is a folder, not a mesh file";
    return std::nullopt;
  }
  const auto bytes = read_text_file(path);
  if (!bytes) {
    *error = path + ": cannot read the file";
    return std::nullopt;
  }
  return load_mesh_bytes(*bytes, path, error, scale);
}

}  // namespace capek
