#include "mesh_bytes.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>

namespace capek::test {
namespace {

template <class T>
void put(std::string& out, T v, bool big_endian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  // The test machines are little-endian; big-endian output reverses each value's bytes.
  if (big_endian)
    for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(raw[k], raw[sizeof(T) - 1 - k]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

std::string header(const TriangleMesh& m, const char* format) {
  std::ostringstream s;
  s << "ply\nformat " << format << " 1.0\ncomment written by the capek tests\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  return s.str();
}

}  // namespace

TriangleMesh closed_box(const Eigen::Vector3d& h, const Eigen::Vector3d& c) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(c +
                         Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  // Corner i has x from bit 0, y from bit 1, z from bit 2; each face as two triangles, CCW from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // z−, z+
                 {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // y−, y+
                 {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // x−, x+
  return m;
}

std::string ply_ascii(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << header(m, "ascii");
  for (const auto& v : m.vertices) s << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

std::string ply_binary(const TriangleMesh& m, bool big_endian) {
  std::string out = header(m, big_endian ? "binary_big_endian" : "binary_little_endian");
  for (const auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) put(out, static_cast<float>(v[k]), big_endian);
  for (const auto& t : m.triangles) {
    put(out, std::uint8_t{3}, big_endian);
    for (int k = 0; k < 3; ++k) put(out, static_cast<std::int32_t>(t[k]), big_endian);
  }
  return out;
}

std::string stl_ascii(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(9);
  s << "solid test\n";
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const Eigen::Vector3d n = m.normal(t);
    s << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[m.triangles[t][k]];
      s << "      vertex " << static_cast<float>(v.x()) << ' ' << static_cast<float>(v.y()) << ' '
        << static_cast<float>(v.z()) << '\n';
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid test\n";
  return s.str();
}

std::string stl_binary(const TriangleMesh& m, const std::string& head) {
  std::string out = head.substr(0, 80);
  out.resize(80, ' ');
  put(out, static_cast<std::uint32_t>(m.triangles.size()), false);
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const Eigen::Vector3d n = m.normal(t);
    for (int k = 0; k < 3; ++k) put(out, static_cast<float>(n[k]), false);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) put(out, static_cast<float>(m.vertices[m.triangles[t][c]][k]), false);
    put(out, std::uint16_t{0}, false);
  }
  return out;
}

}  // namespace capek::test
