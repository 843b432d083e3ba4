// The shoe's surface as the plan and the coverage see it: each primitive's area as geometry
// says, the parts' hidden skin gone, every triangle tagged with its part's region.
#include <gtest/gtest.h>

#include <cmath>

#include "shoe/tessellation.hpp"

namespace capek {
namespace {

using T = ShoePrimitive::Type;

// Lifted off the stand, so nothing is cut at z = 0.
ShoePrimitive part(T type, Eigen::Vector3d half, Eigen::Vector3d centre, ShoeRegion region = ShoeRegion::Vamp) {
  return {"p", type, half, centre, region};
}

double longest_edge(const TriangleMesh& m) {
  double longest = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, (m.vertices[t[k]] - m.vertices[t[(k + 1) % 3]]).norm());
  return longest;
}

double mean_edge(const TriangleMesh& m) {
  double sum = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) sum += (m.vertices[t[k]] - m.vertices[t[(k + 1) % 3]]).norm();
  return sum / (3.0 * static_cast<double>(m.triangles.size()));
}

TEST(ShoeTessellation, EllipsoidAreaMatchesThomsensApproximation) {
  const std::vector<Eigen::Vector3d> axes = {
      {0.05, 0.05, 0.05}, {0.05, 0.045, 0.035}, {0.08, 0.048, 0.05}, {0.12, 0.03, 0.02}, {0.02, 0.02, 0.06}};
  for (const auto& a : axes) {
    const ShoePrimitive e = part(T::Ellipsoid, a, {0.01, -0.02, 0.3});
    const TriangleMesh m = tessellate_shoe({e});
    const double expected = primitive_area(e);
    SCOPED_TRACE(testing::Message() << "semi-axes " << a.transpose() << ": " << m.triangles.size() << " triangles");
    EXPECT_NEAR(m.total_area(), expected, 0.02 * expected);
    EXPECT_LE(longest_edge(m), 0.008 * 1.02) << "no triangle much longer than edge_m";
    EXPECT_GE(mean_edge(m), 0.008 * 0.5) << "nor needlessly fine";
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
      ASSERT_GT(m.normal(t).dot(m.centroid(t) - e.centre_m), 0) << "triangle " << t << " faces inwards";
  }
  // The sphere has an exact area: Thomsen's formula and the tessellation both meet it.
  const ShoePrimitive s = part(T::Ellipsoid, {0.05, 0.05, 0.05}, {0, 0, 0.3});
  EXPECT_NEAR(primitive_area(s), 4 * kPi * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(tessellate_shoe({s}).total_area(), 4 * kPi * 0.05 * 0.05, 0.01 * 4 * kPi * 0.05 * 0.05);
}

TEST(ShoeTessellation, BoxAreaIsExactAndTheStandHidesItsUnderside) {
  const ShoePrimitive floating = part(T::Box, {0.1, 0.03, 0.021}, {0.02, 0, 0.2});
  const TriangleMesh m = tessellate_shoe({floating}, 0.008);
  EXPECT_NEAR(m.total_area(), primitive_area(floating), 0.005 * primitive_area(floating));
  EXPECT_NEAR(primitive_area(floating), 8 * (0.1 * 0.03 + 0.1 * 0.021 + 0.03 * 0.021), 1e-15);
  EXPECT_LE(longest_edge(m), 0.008 * std::sqrt(2.0) + 1e-12) << "a grid of squares no wider than edge_m, halved";
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const Eigen::Vector3d n = m.normal(t), d = m.centroid(t) - floating.centre_m;
    ASSERT_NEAR(n.cwiseAbs().maxCoeff(), 1, 1e-12) << "box triangles lie in the faces";
    ASSERT_GT(n.dot(d), 0) << "triangle " << t << " faces inwards";
  }

  // Standing on the plate (bottom at z = 0): the underside is gone, the rest stays.
  const ShoePrimitive standing = part(T::Box, {0.1, 0.03, 0.021}, {0, 0, 0.021});
  const double without_bottom = primitive_area(standing) - 4 * 0.1 * 0.03;
  EXPECT_NEAR(tessellate_shoe({standing}).total_area(), without_bottom, 0.005 * without_bottom);
}

TEST(ShoeTessellation, OverlappingPartsLoseTheHiddenArea) {
  // Two 10 cm cubes, the second shifted by half a cube: their union is a 15 × 10 × 10 cm box.
  const ShoePrimitive a = part(T::Box, {0.05, 0.05, 0.05}, {0, 0, 0.2}, ShoeRegion::Quarters);
  const ShoePrimitive b = part(T::Box, {0.05, 0.05, 0.05}, {0.05, 0, 0.2}, ShoeRegion::Heel);
  const TriangleMesh both = tessellate_shoe({a, b}, 0.01);
  const double union_area = 2 * (0.15 * 0.1 + 0.15 * 0.1 + 0.1 * 0.1);
  EXPECT_NEAR(both.total_area(), union_area, 0.005 * union_area)
      << "the separate cubes would make " << 2 * primitive_area(a);

  // A 4 cm ball half sunk into a slab's top: the slab loses a disc, the ball its lower half.
  const ShoePrimitive slab = part(T::Box, {0.1, 0.1, 0.02}, {0, 0, 0.1}, ShoeRegion::Sole);
  const ShoePrimitive ball = part(T::Ellipsoid, {0.04, 0.04, 0.04}, {0, 0, 0.12}, ShoeRegion::Toe);
  const TriangleMesh m = tessellate_shoe({slab, ball}, 0.005);
  // The slab keeps nothing within the seam margin (0.5 mm) of the ball either.
  const double disc = kPi * 0.0405 * 0.0405, half_ball = 2 * kPi * 0.04 * 0.04;
  EXPECT_NEAR(m.total_area(), primitive_area(slab) - disc + half_ball, 0.02 * (primitive_area(slab) + half_ball));
  double toe = 0, sole = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    (m.regions[t] == ShoeRegion::Toe ? toe : sole) += m.area(t);
  EXPECT_NEAR(toe, half_ball, 0.03 * half_ball);
  EXPECT_NEAR(sole, primitive_area(slab) - disc, 0.02 * disc);
}

TEST(ShoeTessellation, FlushFacesAreKeptOnce) {
  // Two boxes sharing the plane y = 0.05 (as the built-in sole and quarters do): that strip of
  // skin is outside both, so it must be there, and only once.
  const ShoePrimitive low = part(T::Box, {0.1, 0.05, 0.02}, {0, 0, 0.1});
  const ShoePrimitive high = part(T::Box, {0.05, 0.05, 0.04}, {0, 0, 0.14});
  const TriangleMesh m = tessellate_shoe({low, high}, 0.01);
  // The union: the low box, plus the high one's sides and top above z = 0.12 (its bottom hidden).
  const double expected = primitive_area(low) - 0.1 * 0.1 + (2 * 0.1 * 0.06 + 2 * 0.1 * 0.06 + 0.1 * 0.1);
  EXPECT_NEAR(m.total_area(), expected, 0.005 * expected);
}

TEST(ShoeTessellation, EachTriangleCarriesItsPartsRegion) {
  const auto& parts = builtin_shoe_primitives();
  const TriangleMesh m = tessellate_shoe(parts);
  ASSERT_EQ(m.regions.size(), m.triangles.size());
  int seen[kShoeRegions] = {};
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    // The triangle lies on (within a chord's sag of) the surface of a part of its region.
    bool on_its_part = false;
    for (const auto& p : parts)
      on_its_part = on_its_part || (p.region == m.regions[t] && std::abs(primitive_depth(p, m.centroid(t))) < 0.001);
    ASSERT_TRUE(on_its_part) << "triangle " << t << " tagged " << to_string(m.regions[t]);
    ASSERT_GE(m.centroid(t).z(), 0.0005) << "nothing on the stand plate";
    ++seen[static_cast<int>(m.regions[t])];
  }
  for (int r = 0; r < kShoeRegions; ++r) EXPECT_GT(seen[r], 0) << to_string(static_cast<ShoeRegion>(r));
}

TEST(ShoeTessellation, BuiltinShoesUpperAreaIsPlausible) {
  const auto& parts = builtin_shoe_primitives();
  const TriangleMesh m = tessellate_shoe(parts);
  double region_area[kShoeRegions] = {};
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    region_area[static_cast<int>(m.regions[t])] += m.area(t);
  double upper = 0, parts_area = 0;
  for (int r = 1; r < kShoeRegions; ++r) upper += region_area[r];
  for (const auto& p : parts)
    if (p.region != ShoeRegion::Sole) parts_area += primitive_area(p);

  // Bounds from the primitives alone. Above: the union's skin is part of its parts' skins.
  // Below: every vertical line through the upper's footprint leaves the shoe through its top,
  // so the upper is at least that footprint (counted on a 1 mm grid).
  double footprint = 0;
  for (double x = -0.15; x < 0.15; x += 0.001)
    for (double y = -0.06; y < 0.06; y += 0.001) {
      bool covered = false;
      for (const auto& p : parts) {
        if (p.region == ShoeRegion::Sole) continue;
        const Eigen::Vector3d d =
            (Eigen::Vector3d(x + 0.0005, y + 0.0005, p.centre_m.z()) - p.centre_m).cwiseQuotient(p.half_size_m);
        covered = covered || (p.type == T::Box ? d.head<2>().cwiseAbs().maxCoeff() <= 1 : d.head<2>().norm() <= 1);
      }
      footprint += covered ? 1e-6 : 0;
    }
  std::printf(
      "[ built-in shoe ] %zu triangles; upper %.4f m² (toe %.4f, vamp %.4f, quarters %.4f, heel %.4f), "
      "sole region %.4f m²; bounds: footprint %.4f, parts %.4f\n",
      m.triangles.size(), upper, region_area[1], region_area[2], region_area[3], region_area[4], region_area[0],
      footprint, parts_area);
  EXPECT_GT(upper, footprint);
  EXPECT_LT(upper, parts_area);
  for (int r = 1; r < kShoeRegions; ++r) EXPECT_GT(region_area[r], 0.002) << to_string(static_cast<ShoeRegion>(r));
}

TEST(ShoeTessellation, RefusesSizesThatMakeNoSurface) {
  EXPECT_THROW(tessellate_shoe(builtin_shoe_primitives(), 0), std::invalid_argument);
  EXPECT_THROW(tessellate_shoe(builtin_shoe_primitives(), 1e-6), std::invalid_argument) << "billions of triangles";
  EXPECT_THROW(tessellate_shoe({part(T::Box, {0.1, 0, 0.1}, {0, 0, 0.2})}), std::invalid_argument);
  EXPECT_TRUE(tessellate_shoe({}).triangles.empty());
}

}  // namespace
}  // namespace capek
