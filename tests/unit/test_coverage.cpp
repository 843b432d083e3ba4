// The coverage a brushing reaches: the cells a roller passes over, the strip it leaves on a flat
// sheet, nothing on the far side of a thin part, and the same answer as checking every cell.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "allocation_counter.hpp"
#include "shoe/coverage.hpp"
#include "shoe/tessellation.hpp"

namespace capek {
namespace {

// A flat square in the plane z = 0, side 2·half, facing up, as two triangles of `region`.
TriangleMesh square(double half, ShoeRegion region, double x0 = 0) {
  TriangleMesh m;
  m.vertices = {{x0 - half, -half, 0}, {x0 + half, -half, 0}, {x0 + half, half, 0}, {x0 - half, half, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.regions = {region, region};
  return m;
}

void append(TriangleMesh& to, const TriangleMesh& m) {
  const int base = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), m.vertices.begin(), m.vertices.end());
  for (const auto& t : m.triangles) to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  to.regions.insert(to.regions.end(), m.regions.begin(), m.regions.end());
}

TEST(CoverageGrid, CellsTileTheUpperAndNoMore) {
  TriangleMesh m = square(0.05, ShoeRegion::Vamp);
  append(m, square(0.05, ShoeRegion::Sole, 0.2));
  const CoverageGrid g(m, 0.005);
  double area = 0;
  for (const auto& c : g.cells()) {
    area += c.area_m2;
    ASSERT_NE(c.region, ShoeRegion::Sole);
    ASSERT_NEAR(c.normal.z(), 1, 1e-12);
    ASSERT_LE(c.centroid.x(), 0.05) << "nothing from the sole's square";
  }
  EXPECT_NEAR(area, 0.01, 1e-12);
  EXPECT_NEAR(g.area(), 0.01, 1e-12);
  EXPECT_NEAR(g.area(ShoeRegion::Vamp), 0.01, 1e-12);
  EXPECT_EQ(g.area(ShoeRegion::Sole), 0);
  // Halving until no edge exceeds 5 mm: a 0.1 m square's halves (legs 0.1, hypotenuse 0.141)
  // end as right triangles of legs 0.1/2^5 = 3.1 mm after ten halvings: 2·2^10 cells.
  EXPECT_EQ(g.cells().size(), 2048u);
  EXPECT_EQ(g.fraction(), 0);
}

TEST(CoverageGrid, ARollerLyingOnASheetBrushesItsStrip) {
  CoverageGrid g(square(0.05, ShoeRegion::Vamp), 0.002);
  // Axis along y at x = 0.01, its bristles touching the sheet; longer than the sheet.
  const double r = 0.04, tol = 0.002;
  const int marked = g.mark_roller({0.01, 0, r}, {0, 1, 0}, 0.1, r, tol);
  const double half_width = std::sqrt((r + tol) * (r + tol) - r * r);  // 12.8 mm
  int expected = 0;
  for (int i = 0; i < static_cast<int>(g.cells().size()); ++i) {
    const auto& c = g.cells()[i];
    const bool in_strip = std::abs(c.centroid.x() - 0.01) <= half_width;
    expected += in_strip;
    ASSERT_EQ(g.brushed(i), in_strip) << "cell at x = " << c.centroid.x();
  }
  ASSERT_GT(expected, 0);
  EXPECT_EQ(marked, expected);
  EXPECT_NEAR(g.fraction(), 2 * half_width * 0.1 / 0.01, 0.03 * 2 * half_width * 0.1 / 0.01);
  EXPECT_EQ(g.mark_roller({0.01, 0, r}, {0, 1, 0}, 0.1, r, tol), 0) << "marked cells are not counted again";

  // A short roller across the middle leaves a strip with rounded ends, not the whole length.
  g.clear();
  EXPECT_EQ(g.fraction(), 0);
  g.mark_roller({0.0, 0, r}, {0, 1, 0}, 0.01, r, tol);
  for (int i = 0; i < static_cast<int>(g.cells().size()); ++i) {
    const Eigen::Vector3d c = g.cells()[i].centroid;
    const double dy = std::max(0.0, std::abs(c.y()) - 0.01);
    ASSERT_EQ(g.brushed(i), c.x() * c.x() + dy * dy + r * r <= (r + tol) * (r + tol)) << c.transpose();
  }
  // Lifted 3 mm above the reach, it touches nothing.
  g.clear();
  EXPECT_EQ(g.mark_roller({0.0, 0, r + tol + 0.003}, {0, 1, 0}, 0.1, r, tol), 0);
}

TEST(CoverageGrid, TheFarSideOfAThinPartIsNotBrushed) {
  // A 4 mm slab: its underside lies within the roller's reach but faces away from the axis.
  const ShoePrimitive slab{"slab", ShoePrimitive::Type::Box, {0.05, 0.05, 0.002}, {0, 0, 0.1}, ShoeRegion::Vamp};
  CoverageGrid g(tessellate_shoe({slab}, 0.005), 0.005);
  const double r = 0.04, tol = 0.01;
  g.mark_roller({0, 0, 0.102 + r}, {0, 1, 0}, 0.1, r, tol);
  int top = 0, bottom_in_reach = 0;
  for (int i = 0; i < static_cast<int>(g.cells().size()); ++i) {
    const auto& c = g.cells()[i];
    if (c.normal.z() > 0.5 && g.brushed(i)) ++top;
    if (c.normal.z() < -0.5) {
      const Eigen::Vector3d to_axis(0, 0, 0.102 + r - c.centroid.z());
      if (std::hypot(c.centroid.x(), to_axis.z()) <= r + tol) ++bottom_in_reach;
      ASSERT_FALSE(g.brushed(i)) << "an underside cell at " << c.centroid.transpose();
    }
  }
  EXPECT_GT(top, 0);
  EXPECT_GT(bottom_in_reach, 0) << "the test must put underside cells within reach";
}

TEST(CoverageGrid, FractionsAreCountedPerRegion) {
  TriangleMesh m = square(0.05, ShoeRegion::Toe, 0.1);
  append(m, square(0.05, ShoeRegion::Heel, -0.1));
  TriangleMesh heel_big = square(0.05, ShoeRegion::Heel, -0.3);
  append(m, heel_big);
  CoverageGrid g(m, 0.005);
  EXPECT_NEAR(g.area(ShoeRegion::Toe), 0.01, 1e-12);
  EXPECT_NEAR(g.area(ShoeRegion::Heel), 0.02, 1e-12);
  // A roller lying across the toe's square: a strip of about a quarter of it.
  g.mark_roller({0.1, 0, 0.04}, {0, 1, 0}, 0.1, 0.04, 0.002);
  EXPECT_NEAR(g.fraction(ShoeRegion::Toe), 0.256, 0.04);
  EXPECT_EQ(g.fraction(ShoeRegion::Heel), 0);
  EXPECT_EQ(g.fraction(ShoeRegion::Vamp), 0) << "no area, no fraction";
  EXPECT_NEAR(g.fraction(), g.brushed_area(ShoeRegion::Toe) / 0.03, 1e-12);
  // The whole heel's squares, one pass each: reach 6 cm from 3 cm above covers ±5 cm.
  g.mark_roller({-0.1, 0, 0.03}, {0, 1, 0}, 0.1, 0.03, 0.03);
  g.mark_roller({-0.3, 0, 0.03}, {0, 1, 0}, 0.1, 0.03, 0.03);
  EXPECT_NEAR(g.fraction(ShoeRegion::Heel), 1, 1e-12);
  EXPECT_NEAR(g.fraction(), (g.brushed_area(ShoeRegion::Toe) + 0.02) / 0.03, 1e-12);
}

// The brute-force rule, cell by cell, with no acceleration.
bool reached(const CoverageGrid::Cell& c, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double half,
             double reach) {
  const double s = std::clamp((c.centroid - centre).dot(axis), -half, half);
  const Eigen::Vector3d to_axis = centre + s * axis - c.centroid;
  return to_axis.norm() <= reach && c.normal.dot(to_axis) > 0;
}

TEST(CoverageGrid, BucketsFindExactlyTheCellsEveryCellCheckFinds) {
  const TriangleMesh shoe = tessellate_shoe(builtin_shoe_primitives());
  CoverageGrid g(shoe);
  std::printf("[ coverage ] built-in shoe: %zu cells of at most 5 mm, upper %.4f m²\n", g.cells().size(), g.area());
  EXPECT_GT(g.cells().size(), 2000u);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<char> expected(g.cells().size(), 0);
  long allocations = 0;
  double seconds = 0;
  int calls = 0, total = 0;
  for (int pass = 0; pass < 400; ++pass) {
    const Eigen::Vector3d centre(0.2 * u(rng), 0.09 * u(rng), 0.06 + 0.08 * u(rng));
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double half = 0.05, radius = 0.02 + 0.02 * std::abs(u(rng)), tol = 0.003;
    int fresh = 0;
    for (std::size_t i = 0; i < g.cells().size(); ++i)
      if (!expected[i] && reached(g.cells()[i], centre, axis, half, radius + tol)) {
        expected[i] = 1;
        ++fresh;
      }
    const long before = test::allocation_count();
    const auto t0 = std::chrono::steady_clock::now();
    const int marked = g.mark_roller(centre, axis, half, radius, tol);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    allocations += test::allocation_count() - before;
    ++calls;
    total += marked;
    ASSERT_EQ(marked, fresh) << "pass " << pass;
    if (pass % 40 == 39) {  // start again now and then, so later passes find fresh cells too
      g.clear();
      std::fill(expected.begin(), expected.end(), 0);
    }
  }
  for (std::size_t i = 0; i < g.cells().size(); ++i) ASSERT_EQ(g.brushed(static_cast<int>(i)), expected[i] != 0) << i;
  EXPECT_GT(total, 1000) << "the passes must brush something";
  EXPECT_EQ(allocations, 0) << "mark_roller runs in the control cycle";
  std::printf("[ coverage ] mark_roller: %.1f µs a call on average\n", 1e6 * seconds / calls);
}

TEST(CoverageGrid, RefusesAMeshWithoutRegionsOrASillyCellSize) {
  TriangleMesh m = square(0.05, ShoeRegion::Vamp);
  m.regions.clear();
  EXPECT_THROW((void)CoverageGrid(m), std::invalid_argument);
  EXPECT_THROW((void)CoverageGrid(square(0.05, ShoeRegion::Vamp), 0), std::invalid_argument);
  EXPECT_THROW((void)CoverageGrid(square(0.05, ShoeRegion::Vamp), 1e-6), std::invalid_argument);
  CoverageGrid empty(TriangleMesh{});
  EXPECT_EQ(empty.mark_roller({0, 0, 0}, {0, 1, 0}, 0.05, 0.04, 0.002), 0);
  EXPECT_EQ(empty.fraction(), 0);
}

}  // namespace
}  // namespace capek
