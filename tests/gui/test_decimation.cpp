// The plots' min/max decimation: spikes survive, the point count is bounded by the width, and
// few samples pass through untouched.
#include <QtTest>
#include <cmath>
#include <vector>

#include "decimation.hpp"

using capek::console::decimate_min_max;
using capek::console::PlotPoint;

class DecimationTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void oneSampleSpikeSurvives() {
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
    QVERIFY(n <= 600);
    QCOMPARE(n, out.size());
    bool high = false, low = false;
    for (const auto& p : out) {
      high = high || (p.y == 40.0 && p.t == t[3217]);
      low = low || (p.y == -25.0 && p.t == t[4100]);
    }
    QVERIFY(high);
    QVERIFY(low);
    for (std::size_t i = 1; i < out.size(); ++i) QVERIFY(out[i].t >= out[i - 1].t);
  }

  void everyColumnKeepsItsExtremes() {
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
    QCOMPARE(highs, 100);
    QCOMPARE(lows, 100);
  }

  void noiseWithinAPixelIsOnePointPerColumnButSpikesStay() {
    std::vector<double> t(6000);
    std::vector<float> y(6000);
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = 0.01 * static_cast<double>(i);
      y[i] = static_cast<float>(0.01 * std::sin(7.0 * static_cast<double>(i)));  // ±0.01 noise
    }
    y[999] = 3.0f;
    std::vector<PlotPoint> out;
    const std::size_t n = decimate_min_max(t, y, 0.0, 60.0, 300, out, 0.05);
    QVERIFY(n <= 301);  // one per column, the spike's column two
    bool spike = false;
    for (const auto& p : out) spike = spike || p.y == 3.0;
    QVERIFY(spike);
    QVERIFY(decimate_min_max(t, y, 0.0, 60.0, 300, out, 0.0) > 590);  // without it: min and max
  }

  void fewSamplesPassThrough() {
    const std::vector<double> t{0, 1, 2, 3, 4};
    const std::vector<float> y{5, 4, 3, 2, 1};
    std::vector<PlotPoint> out;
    QCOMPARE(decimate_min_max(t, y, 1.0, 3.0, 10, out), std::size_t{3});
    QCOMPARE(out.front().t, 1.0);
    QCOMPARE(out.back().y, 2.0);
  }

  void emptyAndDegenerateRanges() {
    std::vector<PlotPoint> out{{1, 1}};
    QCOMPARE(decimate_min_max({}, {}, 0.0, 1.0, 10, out), std::size_t{0});
    QVERIFY(out.empty());
    const std::vector<double> t{0, 1};
    const std::vector<float> y{0, 1};
    QCOMPARE(decimate_min_max(t, y, 1.0, 1.0, 10, out), std::size_t{0});
    QCOMPARE(decimate_min_max(t, y, 5.0, 6.0, 10, out), std::size_t{0});
    QCOMPARE(decimate_min_max(t, y, 0.0, 1.0, 0, out), std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(DecimationTest)
#include "test_decimation.moc"
