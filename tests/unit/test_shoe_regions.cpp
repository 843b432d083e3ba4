// Regions for a scanned shoe, by position alone: on the tessellated built-in shoe, where the
// primitives' tags are known, the rule must mostly agree with them.
#include <gtest/gtest.h>

#include "shoe/shoe_regions.hpp"
#include "shoe/tessellation.hpp"

namespace capek {
namespace {

TEST(ShoeRegions, PositionAloneMostlyRecoversTheBuiltinShoesTags) {
  const TriangleMesh tagged = tessellate_shoe(builtin_shoe_primitives());
  TriangleMesh scanned = tagged;
  scanned.regions.clear();
  assign_regions(scanned);
  ASSERT_EQ(scanned.regions.size(), tagged.triangles.size());
  int agree = 0;
  double agree_area = 0;
  int confusion[kShoeRegions][kShoeRegions] = {};
  for (std::size_t t = 0; t < tagged.triangles.size(); ++t) {
    ++confusion[static_cast<int>(tagged.regions[t])][static_cast<int>(scanned.regions[t])];
    if (tagged.regions[t] != scanned.regions[t]) continue;
    ++agree;
    agree_area += tagged.area(static_cast<int>(t));
  }
  const double share = static_cast<double>(agree) / static_cast<double>(tagged.triangles.size());
  std::printf("[ regions ] %d of %zu triangles (%.1f %%, %.1f %% of the area) get their primitive's region\n", agree,
              tagged.triangles.size(), 100 * share, 100 * agree_area / tagged.total_area());
  for (int a = 0; a < kShoeRegions; ++a) {
    std::printf("[ regions ] %-8s ->", to_string(static_cast<ShoeRegion>(a)));
    for (int b = 0; b < kShoeRegions; ++b)
      std::printf(" %s %d", to_string(static_cast<ShoeRegion>(b)), confusion[a][b]);
    std::printf("\n");
  }
  // Measured 77.6 %. The rule and the primitives disagree where they must: the built-in sole is
  // 23 % of the shoe's height, so its walls above the rule's 12 % count as upper; and the
  // quarters box reaches into the back 15 % that the rule calls heel.
  EXPECT_GE(share, 0.72);
  int upper = 0, upper_as_sole = 0;
  for (int r = 1; r < kShoeRegions; ++r) {
    int tagged_r = 0;
    for (int a = 0; a < kShoeRegions; ++a) tagged_r += confusion[r][a];
    upper += tagged_r;
    upper_as_sole += confusion[r][0];
    // Each upper part's triangles mostly keep its region (measured: 71 % of the quarters'; the
    // toe, vamp and heel 81 … 100 %).
    EXPECT_GE(static_cast<double>(confusion[r][r]) / tagged_r, 0.65) << to_string(static_cast<ShoeRegion>(r));
  }
  // The sole is never brushed: calling the upper sole would leave it dirty (measured 8 of 3747).
  EXPECT_LT(static_cast<double>(upper_as_sole) / upper, 0.01);
}

TEST(ShoeRegions, TheRuleIsTheDocumentedOne) {
  // A 1 m long, 0.5 m high box: boundaries at round numbers.
  const Eigen::Vector3d lo(-0.5, -0.1, 0), hi(0.5, 0.1, 0.5);
  const Eigen::Vector3d side(0, 1, 0);
  EXPECT_EQ(region_at({0.0, 0.1, 0.059}, side, lo, hi), ShoeRegion::Sole) << "below 12 % of the height";
  EXPECT_EQ(region_at({0.0, 0.0, 0.3}, Eigen::Vector3d(0, 0.3, -0.9).normalized(), lo, hi), ShoeRegion::Sole)
      << "facing down";
  EXPECT_EQ(region_at({0.0, 0.0, 0.3}, Eigen::Vector3d(0, 0.9, -0.4).normalized(), lo, hi), ShoeRegion::Vamp)
      << "n_z = -0.4 is not facing down";
  EXPECT_EQ(region_at({0.33, 0.1, 0.061}, side, lo, hi), ShoeRegion::Toe);
  EXPECT_EQ(region_at({0.31, 0.1, 0.3}, side, lo, hi), ShoeRegion::Vamp);
  EXPECT_EQ(region_at({-0.04, 0.1, 0.3}, side, lo, hi), ShoeRegion::Vamp);
  EXPECT_EQ(region_at({-0.06, 0.1, 0.3}, side, lo, hi), ShoeRegion::Quarters);
  EXPECT_EQ(region_at({-0.34, 0.1, 0.3}, side, lo, hi), ShoeRegion::Quarters);
  EXPECT_EQ(region_at({-0.36, 0.1, 0.3}, side, lo, hi), ShoeRegion::Heel);
  EXPECT_EQ(region_at({-0.5, 0.0, 0.4}, Eigen::Vector3d(-1, 0, 0), lo, hi), ShoeRegion::Heel);
}

}  // namespace
}  // namespace capek
