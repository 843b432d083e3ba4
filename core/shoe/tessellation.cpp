#include "shoe/tessellation.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "util/number_text.hpp"

namespace capek {
namespace {

// A centroid this close to another part's surface counts as touching it: the cut between two
// parts is then clean instead of leaving slivers of one part's skin just inside the other's.
constexpr double kSeamM = 0.0005;
// The stand plate's top is z = 0; the sole's underside lies on it and is never seen.
constexpr double kStandM = 0.0005;
// More than this is a mistake (an edge in millimetres), not a finer plan.
constexpr double kMaxTriangles = 4e6;

// A unit icosahedron's edge over its inradius: how much pushing a face's centre out onto the
// sphere stretches the subdivision there, where its triangles end up longest.
constexpr double kIcosahedronStretch = 1.0514622242382672 / 0.7946544722917661;

struct PartMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

int segments(double length, double edge) {
  return std::max(1, static_cast<int>(std::ceil(length / edge - 1e-9)));
}

// A box's six faces on one grid, so neighbouring faces share their edge vertices: the box alone is
// a closed, consistently oriented surface.
PartMesh tessellate_box(const ShoePrimitive& b, double edge) {
  PartMesh m;
  const Eigen::Vector3d& h = b.half_size_m;
  const std::array<int, 3> n = {segments(2 * h.x(), edge), segments(2 * h.y(), edge), segments(2 * h.z(), edge)};
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](const std::array<int, 3>& g) {
    const auto [it, added] = index.emplace(g, static_cast<int>(m.vertices.size()));
    if (added) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = b.centre_m[k] - h[k] + 2 * h[k] * g[k] / n[k];
      m.vertices.push_back(p);
    }
    return it->second;
  };
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      // e_u × e_v = e_a for the cyclic pair; the face at −a runs the other way round.
      int u = (a + 1) % 3, v = (a + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int i = 0; i < n[u]; ++i) {
        for (int j = 0; j < n[v]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[a] = side == 0 ? 0 : n[a];
            g[u] = i + di;
            g[v] = j + dj;
            return vertex(g);
          };
          const int p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          m.triangles.push_back({p00, p10, p11});
          m.triangles.push_back({p00, p11, p01});
        }
      }
    }
  }
  return m;
}

// A subdivided icosahedron pushed onto the unit sphere, then scaled to the semi-axes: triangles
// of nearly one size, unlike a UV sphere's crowded poles.
PartMesh tessellate_ellipsoid(const ShoePrimitive& e, double edge) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const std::array<Eigen::Vector3d, 12> corner = {
      Eigen::Vector3d(-1, phi, 0),  Eigen::Vector3d(1, phi, 0),   Eigen::Vector3d(-1, -phi, 0),
      Eigen::Vector3d(1, -phi, 0),  Eigen::Vector3d(0, -1, phi),  Eigen::Vector3d(0, 1, phi),
      Eigen::Vector3d(0, -1, -phi), Eigen::Vector3d(0, 1, -phi),  Eigen::Vector3d(phi, 0, -1),
      Eigen::Vector3d(phi, 0, 1),   Eigen::Vector3d(-phi, 0, -1), Eigen::Vector3d(-phi, 0, 1)};
  std::array<std::array<int, 3>, 20> face = {{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                              {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                              {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                              {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}}};
  for (auto& f : face) {  // outward whatever order the table lists them in
    const Eigen::Vector3d nrm = (corner[f[1]] - corner[f[0]]).cross(corner[f[2]] - corner[f[0]]);
    if (nrm.dot(corner[f[0]]) < 0) std::swap(f[1], f[2]);
  }
  // Scaling to the semi-axes shortens no edge by more than the longest axis lengthens it.
  const int n = segments(kIcosahedronStretch * e.half_size_m.maxCoeff(), edge);

  PartMesh m;
  // A point of the subdivision is named by the corners it is a weighted sum of, so the points on
  // an edge two faces share are made once: {corner, −1, −1} for a corner, {low, high, weight of
  // low} on an edge, {20 + face, i, j} inside a face.
  std::map<std::array<int, 3>, int> index;
  for (int fi = 0; fi < 20; ++fi) {
    const auto& f = face[fi];
    auto vertex = [&](int i, int j) {
      const std::array<int, 3> w = {n - i - j, i, j};
      std::array<int, 3> key;
      int nonzero = 0, first = -1, second = -1;
      for (int k = 0; k < 3; ++k) {
        if (w[k] == 0) continue;
        ++nonzero;
        (first < 0 ? first : second) = k;
      }
      if (nonzero == 1) {
        key = {f[first], -1, -1};
      } else if (nonzero == 2) {
        const bool ordered = f[first] < f[second];
        const int low = ordered ? first : second, high = ordered ? second : first;
        key = {f[low], f[high], w[low]};
      } else {
        key = {20 + fi, i, j};
      }
      const auto [it, added] = index.emplace(key, static_cast<int>(m.vertices.size()));
      if (added) {
        const Eigen::Vector3d s = (w[0] * corner[f[0]] + w[1] * corner[f[1]] + w[2] * corner[f[2]]).normalized();
        m.vertices.push_back(e.centre_m + e.half_size_m.cwiseProduct(s));
      }
      return it->second;
    };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        m.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
        if (i + j + 2 <= n) m.triangles.push_back({vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      }
    }
  }
  return m;
}

// The outward normal of `part`'s surface nearest to `p` (for a point near that surface).
Eigen::Vector3d outward(const ShoePrimitive& part, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - part.centre_m;
  if (part.type == ShoePrimitive::Type::Ellipsoid) {
    const Eigen::Vector3d g = d.cwiseQuotient(part.half_size_m.cwiseProduct(part.half_size_m));
    return g.norm() > 0 ? Eigen::Vector3d(g.normalized()) : Eigen::Vector3d::UnitZ();
  }
  int k = 0;
  (part.half_size_m - d.cwiseAbs()).minCoeff(&k);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out[k] = d[k] < 0 ? -1 : 1;
  return out;
}

// Is a triangle of part `i` with this centroid and normal hidden by part `j`?
bool hidden_by(const std::vector<ShoePrimitive>& parts, std::size_t i, std::size_t j, const Eigen::Vector3d& c,
               const Eigen::Vector3d& normal) {
  const double depth = primitive_depth(parts[j], c);
  if (depth > kSeamM) return true;
  if (depth < -kSeamM) return false;
  // On j's surface: facing the same way, the two parts share this piece of skin (a box's side
  // flush with another's) and the earlier part keeps it; otherwise it is the seam between them.
  if (normal.dot(outward(parts[j], c)) > 0.5) return j < i;
  return true;
}

void check(const std::vector<ShoePrimitive>& parts, double edge_m) {
  if (!(edge_m > 0) || !std::isfinite(edge_m))
    throw std::invalid_argument("tessellate_shoe: edge_m must be a positive length, got " + number_text(edge_m));
  double estimate = 0;
  for (const auto& p : parts) {
    if (!(p.half_size_m.minCoeff() > 0) || !p.half_size_m.allFinite() || !p.centre_m.allFinite())
      throw std::invalid_argument("tessellate_shoe: part '" + p.name +
                                  "' needs positive, finite sizes and a finite centre");
    estimate += 4 * primitive_area(p) / (edge_m * edge_m);
  }
  if (estimate > kMaxTriangles)
    throw std::invalid_argument("tessellate_shoe: edge_m " + number_text(edge_m) +
                                " m would make millions of triangles (is it in millimetres?)");
}

}  // namespace

double primitive_depth(const ShoePrimitive& part, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - part.centre_m;
  if (part.type == ShoePrimitive::Type::Box) return (part.half_size_m - d.cwiseAbs()).minCoeff();
  // f(p) = |q|² − 1 with q the point in semi-axis units; −f/|∇f| is the distance to the surface
  // to first order, and has the right sign everywhere.
  const Eigen::Vector3d a2 = part.half_size_m.cwiseProduct(part.half_size_m);
  const double f = d.cwiseProduct(d).cwiseQuotient(a2).sum() - 1;
  const double g = 2 * d.cwiseQuotient(a2).norm();
  return g > 0 ? -f / g : part.half_size_m.minCoeff();
}

double primitive_area(const ShoePrimitive& part) {
  const Eigen::Vector3d& h = part.half_size_m;
  if (part.type == ShoePrimitive::Type::Box) return 8 * (h.x() * h.y() + h.x() * h.z() + h.y() * h.z());
  constexpr double p = 1.6075;
  const double ap = std::pow(h.x(), p), bp = std::pow(h.y(), p), cp = std::pow(h.z(), p);
  return 4 * kPi * std::pow((ap * bp + ap * cp + bp * cp) / 3, 1 / p);
}

TriangleMesh tessellate_shoe(const std::vector<ShoePrimitive>& parts, double edge_m) {
  check(parts, edge_m);
  TriangleMesh out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PartMesh m = parts[i].type == ShoePrimitive::Type::Box ? tessellate_box(parts[i], edge_m)
                                                                 : tessellate_ellipsoid(parts[i], edge_m);
    // Only the vertices a kept triangle uses are copied, renumbered in order of first use.
    std::vector<int> remap(m.vertices.size(), -1);
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d& a = m.vertices[t[0]];
      const Eigen::Vector3d& b = m.vertices[t[1]];
      const Eigen::Vector3d& c = m.vertices[t[2]];
      const Eigen::Vector3d centroid = (a + b + c) / 3;
      if (centroid.z() < kStandM) continue;
      const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
      bool hidden = false;
      for (std::size_t j = 0; j < parts.size() && !hidden; ++j)
        hidden = j != i && hidden_by(parts, i, j, centroid, normal);
      if (hidden) continue;
      std::array<int, 3> kept;
      for (int k = 0; k < 3; ++k) {
        int& r = remap[t[k]];
        if (r < 0) {
          r = static_cast<int>(out.vertices.size());
          out.vertices.push_back(m.vertices[t[k]]);
        }
        kept[k] = r;
      }
      out.triangles.push_back(kept);
      out.regions.push_back(parts[i].region);
    }
  }
  return out;
}

}  // namespace capek
