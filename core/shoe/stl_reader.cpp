// STL: a soup of triangles, each with its own copy of its corners. Corners with exactly the same
// coordinates become one vertex, so neighbouring triangles share edges (mesh_problems checks
// them) and the mesh is a surface rather than loose triangles.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include "shoe/mesh_formats.hpp"
#include "util/number_text.hpp"

namespace capek::mesh_format {
namespace {

struct ParseError {
  int line;
  std::string message;
};

class Welder {
 public:
  explicit Welder(TriangleMesh& mesh) : mesh_(mesh) {}
  int vertex(const Eigen::Vector3d& p) {
    const auto [it, added] =
        index_.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(mesh_.vertices.size()));
    if (added) mesh_.vertices.push_back(p);
    return it->second;
  }

 private:
  TriangleMesh& mesh_;
  std::map<std::array<double, 3>, int> index_;  // -0 and 0 compare equal: one vertex
};

std::string corner_text(const Eigen::Vector3d& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ", " + number_text(p.z()) + ")";
}

// Whitespace-separated words with the line each is on.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}
  std::optional<std::string_view> next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

TriangleMesh read_ascii(std::string_view text) {
  TriangleMesh mesh;
  Welder weld(mesh);
  Words w(text);
  int facets = 0;
  bool in_solid = false;
  auto expect = [&](std::string_view word, const char* context) {
    const auto t = w.next();
    if (!t)
      throw ParseError{0, "truncated data: the file ends inside facet " + std::to_string(facets) + " (expected '" +
                              std::string(word) + "')"};
    if (*t != word)
      throw ParseError{
          w.line(), std::string("expected '") + std::string(word) + "' " + context + ", got '" + std::string(*t) + "'"};
  };
  auto number = [&](const char* what) {
    const auto t = w.next();
    if (!t) throw ParseError{0, "truncated data: the file ends inside facet " + std::to_string(facets)};
    std::string_view s = *t;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size())
      throw ParseError{w.line(), std::string("expected a number for ") + what + ", got '" + std::string(*t) + "'"};
    return v;
  };
  for (;;) {
    const auto t = w.next();
    if (!t) break;
    if (!in_solid) {
      if (*t != "solid") throw ParseError{w.line(), "expected 'solid', got '" + std::string(*t) + "'"};
      w.skip_line();  // the solid's name, if any
      in_solid = true;
      continue;
    }
    if (*t == "endsolid") {
      w.skip_line();
      in_solid = false;
      continue;
    }
    if (*t != "facet") throw ParseError{w.line(), "expected 'facet' or 'endsolid', got '" + std::string(*t) + "'"};
    // The stored normal is ignored: the corners' order says which side is out, and exporters
    // often write zeros here.
    expect("normal", "after 'facet'");
    for (int k = 0; k < 3; ++k) number("the facet's normal");
    expect("outer", "before the facet's corners");
    expect("loop", "after 'outer'");
    std::vector<int> corners;
    for (;;) {
      const auto v = w.next();
      if (!v) throw ParseError{0, "truncated data: the file ends inside facet " + std::to_string(facets)};
      if (*v == "endloop") break;
      if (*v != "vertex") throw ParseError{w.line(), "expected 'vertex' or 'endloop', got '" + std::string(*v) + "'"};
      const int line = w.line();
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = number("a vertex coordinate");
      if (!p.allFinite())
        throw ParseError{line, "facet " + std::to_string(facets) + " has a non-finite corner " + corner_text(p)};
      corners.push_back(weld.vertex(p));
    }
    if (corners.size() < 3)
      throw ParseError{w.line(), "facet " + std::to_string(facets) + " has " + std::to_string(corners.size()) +
                                     " corners: a facet needs at least 3"};
    expect("endfacet", "after 'endloop'");
    for (std::size_t j = 1; j + 1 < corners.size(); ++j)
      mesh.triangles.push_back({corners[0], corners[j], corners[j + 1]});
    ++facets;
  }
  // A file cut between two facets still parses: only the missing endsolid gives it away.
  if (in_solid)
    throw ParseError{0, "truncated data: the file ends after " + std::to_string(facets) + " facets with no 'endsolid'"};
  if (mesh.triangles.empty()) throw ParseError{0, "no triangles: the solid has no facets"};
  return mesh;
}

TriangleMesh read_binary(std::string_view bytes) {
  // 80-byte header, uint32 count, then per triangle: normal and three corners as little-endian
  // float32 and a 16-bit attribute. The caller has checked the size matches the count.
  std::uint32_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(bytes[80 + k]);
  if (n == 0) throw ParseError{0, "no triangles: the binary STL's header says 0 triangles"};
  auto float_at = [&](std::size_t at) {
    std::uint32_t bits = 0;
    for (int k = 3; k >= 0; --k) bits = (bits << 8) | static_cast<unsigned char>(bytes[at + k]);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return static_cast<double>(f);
  };
  TriangleMesh mesh;
  Welder weld(mesh);
  mesh.triangles.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::size_t at = 84 + 50 * static_cast<std::size_t>(t) + 12;  // past the normal
    std::array<int, 3> tri;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d p(float_at(at + 12 * c), float_at(at + 12 * c + 4), float_at(at + 12 * c + 8));
      if (!p.allFinite())
        throw ParseError{0, "triangle " + std::to_string(t) + " (byte " + std::to_string(at + 12 * c) +
                                ") has a non-finite corner " + corner_text(p)};
      tri[c] = weld.vertex(p);
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

template <class F>
std::optional<TriangleMesh> guarded(F&& read, const std::string& label, std::string* error) {
  try {
    return read();
  } catch (const ParseError& e) {
    if (error) *error = located(label, e.line, e.message);
    return std::nullopt;
  }
}

}  // namespace

std::optional<TriangleMesh> read_stl_ascii(std::string_view bytes, const std::string& label, std::string* error) {
  return guarded([&] { return read_ascii(bytes); }, label, error);
}

std::optional<TriangleMesh> read_stl_binary(std::string_view bytes, const std::string& label, std::string* error) {
  return guarded([&] { return read_binary(bytes); }, label, error);
}

}  // namespace capek::mesh_format
