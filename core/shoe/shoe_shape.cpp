#include "shoe/shoe_shape.hpp"

namespace capek {

const char* to_string(ShoeRegion r) {
  switch (r) {
    case ShoeRegion::Sole: return "sole";
    case ShoeRegion::Toe: return "toe";
    case ShoeRegion::Vamp: return "vamp";
    case ShoeRegion::Quarters: return "quarters";
    case ShoeRegion::Heel: return "heel";
  }
  return "?";
}

const std::vector<ShoePrimitive>& builtin_shoe_primitives() {
  using T = ShoePrimitive::Type;
  static const std::vector<ShoePrimitive> parts = {
      {"sole", T::Box, {0.14, 0.05, 0.012}, {0, 0, 0.012}, ShoeRegion::Sole},
      // Half-ellipsoids standing on the sole and a heel counter as high as the quarters
      // (resources/shoes/builtin.yaml says why).
      {"toe", T::Ellipsoid, {0.05, 0.045, 0.046}, {0.09, 0, 0.024}, ShoeRegion::Toe},
      {"vamp", T::Ellipsoid, {0.08, 0.048, 0.076}, {0.02, 0, 0.024}, ShoeRegion::Vamp},
      {"quarters", T::Box, {0.05, 0.05, 0.045}, {-0.07, 0, 0.057}, ShoeRegion::Quarters},
      {"heel", T::Box, {0.025, 0.048, 0.045}, {-0.115, 0, 0.057}, ShoeRegion::Heel},
  };
  return parts;
}

Eigen::Vector3d TriangleMesh::normal(int t) const {
  const auto& f = triangles[t];
  const Eigen::Vector3d n = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriangleMesh::area(int t) const {
  const auto& f = triangles[t];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

Eigen::Vector3d TriangleMesh::centroid(int t) const {
  const auto& f = triangles[t];
  return (vertices[f[0]] + vertices[f[1]] + vertices[f[2]]) / 3.0;
}

double TriangleMesh::total_area() const {
  double a = 0;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) a += area(t);
  return a;
}

}  // namespace capek
