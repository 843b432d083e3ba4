// The plots' min/max decimation (core/plot): spikes survive, the point count is bounded by the
// width — in every column, however the samples crowd — and few samples pass through untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "plot/decimation.hpp"

namespace capek {
namespace {

TEST(Decimation, OneSampleSpikeSurvives) {
  std::vector<double> t(6000);
  std::vector<float> y(6000);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 0.01 * static_cast<double>(i);
    y[i] = static_cast<float>(std::sin(t[i]));
  }
  y[3217] = 40.0f;  // one cycle's spike
  y[4100] = -25.0f;
  std::vector<PlotPoint> out;
  const std::size_t n = decimate_min_max(t, y, 0.0, 60.0, 300, out);
  EXPECT_LE(n, 600u);
  EXPECT_EQ(n, out.size());
  bool high = false, low = false;
  for (const auto& p : out) {
    high = high || (p.y == 40.0 && p.t == t[3217]);
    low = low || (p.y == -25.0 && p.t == t[4100]);
  }
  EXPECT_TRUE(high);
  EXPECT_TRUE(low);
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_GE(out[i].t, out[i - 1].t) << i;
}

TEST(Decimation, EveryColumnKeepsItsExtremes) {
  // A square wave faster than the columns: each column holds both levels, so both must appear.
  std::vector<double> t(4000);
  std::vector<float> y(4000);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 0.001 * static_cast<double>(i);
    y[i] = (i / 3) % 2 ? 1.0f : -1.0f;
  }
  std::vector<PlotPoint> out;
  decimate_min_max(t, y, 0.0, 4.0, 100, out);
  int highs = 0, lows = 0;
  for (const auto& p : out) (p.y > 0 ? highs : lows)++;
  EXPECT_EQ(highs, 100);
  EXPECT_EQ(lows, 100);
}

TEST(Decimation, NoiseWithinAPixelIsOnePointPerColumnButSpikesStay) {
  std::vector<double> t(6000);
  std::vector<float> y(6000);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 0.01 * static_cast<double>(i);
    y[i] = static_cast<float>(0.01 * std::sin(7.0 * static_cast<double>(i)));  // ±0.01 noise
  }
  y[999] = 3.0f;
  std::vector<PlotPoint> out;
  const std::size_t n = decimate_min_max(t, y, 0.0, 60.0, 300, out, 0.05);
  EXPECT_LE(n, 301u);  // one per column, the spike's column two
  bool spike = false;
  for (const auto& p : out) spike = spike || p.y == 3.0;
  EXPECT_TRUE(spike);
  EXPECT_GT(decimate_min_max(t, y, 0.0, 60.0, 300, out, 0.0), 590u);  // without it: min and max
}

TEST(Decimation, SamplesCrowdingPartOfTheWindowStillGiveAtMostTwoPerColumn) {
  // The console's first second in a 30 s window: 100 samples on the last 10 of 300 columns. Fewer
  // samples than columns in all, ten in each column they fill.
  std::vector<double> t(100);
  std::vector<float> y(100);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 29.0 + 0.01 * static_cast<double>(i);
    y[i] = static_cast<float>(std::sin(3.0 * static_cast<double>(i)));
  }
  y[42] = 5.0f;
  std::vector<PlotPoint> out;
  const std::size_t n = decimate_min_max(t, y, 0.0, 30.0, 300, out);
  EXPECT_EQ(n, 20u);  // the minimum and the maximum of each of the ten columns
  std::map<int, int> per_column;
  for (const auto& p : out) ++per_column[std::min(299, static_cast<int>(p.t * 10.0))];
  EXPECT_EQ(per_column.size(), 10u);
  for (const auto& [column, points] : per_column) EXPECT_LE(points, 2) << "column " << column;
  EXPECT_TRUE(std::any_of(out.begin(), out.end(), [](const PlotPoint& p) { return p.y == 5.0 && p.t == 29.42; }));
}

TEST(Decimation, FewSamplesPassThrough) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  const std::vector<float> y{5, 4, 3, 2, 1};
  std::vector<PlotPoint> out;
  EXPECT_EQ(decimate_min_max(t, y, 1.0, 3.0, 10, out), std::size_t{3});
  EXPECT_EQ(out.front().t, 1.0);
  EXPECT_EQ(out.back().y, 2.0);
}

TEST(Decimation, EmptyAndDegenerateRanges) {
  std::vector<PlotPoint> out{{1, 1}};
  EXPECT_EQ(decimate_min_max({}, {}, 0.0, 1.0, 10, out), std::size_t{0});
  EXPECT_TRUE(out.empty());
  const std::vector<double> t{0, 1};
  const std::vector<float> y{0, 1};
  EXPECT_EQ(decimate_min_max(t, y, 1.0, 1.0, 10, out), std::size_t{0});
  EXPECT_EQ(decimate_min_max(t, y, 5.0, 6.0, 10, out), std::size_t{0});
  EXPECT_EQ(decimate_min_max(t, y, 0.0, 1.0, 0, out), std::size_t{0});
}

}  // namespace
}  // namespace capek
