#include "shoe/mesh_problems.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "util/number_text.hpp"

namespace capek {
namespace {

// What a shoe in metres can measure across: a child's shoe to a boot with room to spare.
constexpr double kSmallestShoeM = 0.03;
constexpr double kLargestShoeM = 0.6;
constexpr double kTypicalShoeM = 0.3;
constexpr double kDegenerateShare = 0.01;

// Three significant digits, for sizes in messages.
std::string short_number(double v) {
  if (v == 0 || !std::isfinite(v)) return number_text(v);
  const int digits = 2 - static_cast<int>(std::floor(std::log10(std::abs(v))));
  const double p = std::pow(10.0, std::abs(digits));
  return number_text(digits >= 0 ? std::round(v * p) / p : std::round(v / p) * p);
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The size problem, with the power-of-ten scale that brings the mesh nearest a typical shoe.
std::string size_problem(const Eigen::Vector3d& extent, double scale_applied) {
  const double across = extent.maxCoeff();
  const double factor = std::pow(10.0, std::round(std::log10(kTypicalShoeM / across)));
  const std::string box =
      short_number(extent.x()) + " × " + short_number(extent.y()) + " × " + short_number(extent.z()) + " m";
  return std::string("its bounding box is ") + box + ", " + (across > kLargestShoeM ? "larger" : "smaller") +
         " than a shoe (" + short_number(kSmallestShoeM) + " … " + short_number(kLargestShoeM) +
         " m): are the units right? scale: " + short_number(scale_applied * factor) + " would make it " +
         short_number(across * factor) + " m long";
}

}  // namespace

std::vector<std::string> mesh_problems(const TriangleMesh& mesh, double scale_applied) {
  std::vector<std::string> out;
  if (mesh.triangles.empty() || mesh.vertices.empty()) return {"the mesh is empty (no triangles)"};
  const auto nv = static_cast<int>(mesh.vertices.size());
  std::size_t bad_index = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) bad_index += t[k] < 0 || t[k] >= nv;
  if (bad_index > 0)  // nothing else can be checked safely
    return {plural(bad_index, "triangle corner refers", "triangle corners refer") + " to no vertex (index out of " +
            "range)"};

  std::size_t non_finite = 0;
  for (const auto& v : mesh.vertices) non_finite += !v.allFinite();
  if (non_finite > 0) return {plural(non_finite, "vertex has", "vertices have") + " non-finite coordinates"};

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices[t[k]]);
      hi = hi.cwiseMax(mesh.vertices[t[k]]);
    }
  const Eigen::Vector3d extent = hi - lo;

  // Zero area up to rounding: relative to the mesh's own size, so millimetre and metre files
  // are judged alike.
  const double tiny = 1e-12 * extent.squaredNorm();
  std::size_t degenerate = 0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) degenerate += !(mesh.area(t) > tiny);
  if (static_cast<double>(degenerate) > kDegenerateShare * static_cast<double>(mesh.triangles.size()))
    out.push_back(std::to_string(degenerate) + " of " + std::to_string(mesh.triangles.size()) +
                  " triangles are degenerate (zero area), more than " + short_number(100 * kDegenerateShare) + " %");

  // Each edge once, keyed low→high, with how many triangles use it and how many run low→high.
  // On a well-oriented surface an edge two triangles share is run once each way.
  struct Use {
    int triangles = 0;
    int forward = 0;
  };
  std::unordered_map<std::uint64_t, Use> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles) {
    // A triangle with a repeated corner has no proper edges (it is counted as degenerate).
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const auto lo_v = static_cast<std::uint64_t>(std::min(a, b)), hi_v = static_cast<std::uint64_t>(std::max(a, b));
      Use& u = edges[(lo_v << 32) | hi_v];
      ++u.triangles;
      u.forward += a < b;
    }
  }
  std::size_t crowded = 0, flipped = 0;
  for (const auto& [key, u] : edges) {
    if (u.triangles > 2)
      ++crowded;
    else if (u.triangles == 2 && u.forward != 1)
      ++flipped;
  }
  if (crowded > 0)
    out.push_back(plural(crowded, "edge is", "edges are") +
                  " shared by more than 2 triangles (non-manifold: duplicated or stray faces)");
  if (flipped > 0)
    out.push_back(plural(flipped, "edge joins", "edges join") +
                  " triangles wound opposite ways (inconsistent orientation: some normals point inwards)");

  const double across = extent.maxCoeff();
  if (!(across > 0))
    out.push_back("all its vertices lie at one point");
  else if (across > kLargestShoeM || across < kSmallestShoeM)
    out.push_back(size_problem(extent, scale_applied));
  return out;
}

}  // namespace capek
