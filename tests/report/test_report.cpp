// The report's PNG plots (report/): the renderer on synthetic data, the spec resolution from a
// samples table, and `capek experiment … --out DIR` as a user runs it, checked by decoding its PNGs.
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QImage>
#include <cmath>
#include <filesystem>
#include <regex>

#include <unistd.h>

#include "chart.hpp"
#include "process.hpp"
#include "report_plots.hpp"
#include "util/text_file.hpp"

namespace capek::report {
namespace {

// Pixels within `tolerance` of `c` (antialiased lines keep their colour at their core) in `r`.
int count_near(const QImage& image, const QColor& c, const QRect& r, int tolerance = 60) {
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) + std::abs(p.blue() - c.blue()) < tolerance)
        ++n;
    }
  return n;
}

int count_dark(const QImage& image, const QRect& r) {
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) n += qGray(image.pixel(x, y)) < 128;
  return n;
}

Chart flat_with_spike(std::size_t n, std::size_t spike_at) {
  Chart c;
  c.title = "spike";
  c.x_label = "t [s]";
  c.y_label = "f [N]";
  ChartSeries s;
  s.label = "f_x";
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i) / n);
    s.y.push_back(i == spike_at ? 1.0 : 0.0);
  }
  c.series.push_back(s);
  return c;
}

TEST(ReportChart, OneSampleSpikeSurvivesDecimation) {
  const auto app = ensure_gui_application();
  // 200 000 samples over ~1000 pixel columns: a stride would keep one sample in 200.
  QRect area;
  const QImage with = render_chart(flat_with_spike(200000, 123457), &area);
  const QImage without = render_chart(flat_with_spike(200000, 200001), nullptr);
  ASSERT_EQ(with.size(), QSize(1200, 700));
  ASSERT_GT(area.width(), 600);
  // The top fifth of the plot: only the spike reaches it (y spans 0…1 plus padding).
  const QRect top(area.left() + 2, area.top() + 2, area.width() - 4, area.height() / 5);
  EXPECT_GT(count_near(with, series_color(0), top), 10);
  EXPECT_EQ(count_near(without, series_color(0), top), 0);
  // The flat line is drawn along the bottom in both.
  const QRect bottom(area.left() + 2, area.bottom() - area.height() / 5, area.width() - 4, area.height() / 5 - 2);
  EXPECT_GT(count_near(with, series_color(0), bottom), area.width() / 2);
}

TEST(ReportChart, AxisLabelsTicksTitleAndLegendAreDrawn) {
  const auto app = ensure_gui_application();
  Chart labelled = flat_with_spike(100, 50);
  Chart bare = labelled;
  bare.x_label = bare.y_label = bare.title = "";
  QRect area;
  const QImage a = render_chart(labelled, &area), b = render_chart(bare, nullptr);
  const QRect x_label(area.left(), area.bottom() + 34, area.width(), a.height() - area.bottom() - 36);
  const QRect y_label(0, area.top(), 30, area.height());
  const QRect title(0, 0, a.width(), area.top() - 4);
  EXPECT_GT(count_dark(a, x_label), 30);
  EXPECT_EQ(count_dark(b, x_label), 0);
  EXPECT_GT(count_dark(a, y_label), 30);
  EXPECT_EQ(count_dark(b, y_label), 0);
  EXPECT_GT(count_dark(a, title), 50);
  EXPECT_EQ(count_dark(b, title), 0);
  // Tick labels left of and below the plot, in both.
  EXPECT_GT(count_dark(b, QRect(34, area.top(), area.left() - 44, area.height())), 50);
  EXPECT_GT(count_dark(b, QRect(area.left(), area.bottom() + 6, area.width(), 24)), 50);
  // The legend right of the plot: its line sample in the series' colour.
  EXPECT_GT(count_near(a, series_color(0), QRect(area.right() + 2, area.top(), a.width() - area.right() - 3, 60)), 20);
}

TEST(ReportChart, ReferenceLineAndMarkersDrawn) {
  const auto app = ensure_gui_application();
  Chart c;
  c.title = "error vs |x_d|";
  ChartSeries s;
  s.label = "along x";
  s.markers = true;
  s.x = {1, 2, 5};
  s.y = {0.01, 0.03, 0.2};
  c.series.push_back(s);
  c.references.push_back({"thesis: 0.1 mm", 0.1, false});
  QRect area;
  const QImage img = render_chart(c, &area);
  // y spans 0.01…0.2 padded by 6 %: 0.1 lies at this row.
  const double lo = 0.01 - 0.06 * 0.19, hi = 0.2 + 0.06 * 0.19;
  const int row = static_cast<int>(std::lround(area.bottom() - (0.1 - lo) / (hi - lo) * area.height()));
  EXPECT_GT(count_dark(img, QRect(area.left() + 2, row - 1, area.width() - 4, 3)), area.width() / 4);
}

TEST(ReportResolve, ColumnsWindowOriginScaleAndDifference) {
  const CsvTable t = read_csv_text("t_s,px_m,rx_m\n0,1,0.5\n0.01,2,0.5\n0.02,3,0.5\n0.03,4,0.5\n");
  ASSERT_TRUE(t.ok()) << t.error;
  PlotSpec spec;
  spec.file = "a.png";
  PlotSeries s = column_series("d", "px_m", 0.01, 0.03, 1000);  // [t0, t1)
  s.y_minus = "rx_m";
  s.x_origin = 0.01;
  s.y_origin = 1;
  spec.series = {s};
  Chart c;
  std::string error;
  ASSERT_TRUE(resolve_plot(spec, t, c, &error)) << error;
  ASSERT_EQ(c.series.size(), 1u);
  ASSERT_EQ(c.series[0].x.size(), 2u);
  EXPECT_NEAR(c.series[0].x[1], 0.01, 1e-12);
  EXPECT_NEAR(c.series[0].y[0], 500, 1e-9);   // (2 − 0.5 − 1) · 1000
  EXPECT_NEAR(c.series[0].y[1], 1500, 1e-9);  // (3 − 0.5 − 1) · 1000
  spec.series[0].y_minus = "ry_m";
  EXPECT_FALSE(resolve_plot(spec, t, c, &error));
  EXPECT_NE(error.find("'ry_m'"), std::string::npos) << error;
}

TEST(ReportResolve, SpectrumPeaksAtTheSineFrequency) {
  std::string text = "t_s,fx_n\n";
  for (int i = 0; i < 700; ++i) {
    const double t = i * 0.01;
    text += std::to_string(t) + "," + std::to_string(2.0 + 0.5 * std::sin(2 * M_PI * 24.6 * t)) + "\n";
  }
  const CsvTable t = read_csv_text(text);
  ASSERT_TRUE(t.ok()) << t.error;
  PlotSpec spec;
  spec.kind = PlotSpec::Kind::Spectrum;
  spec.series = {column_series("f_x", "fx_n", 0, 10)};
  Chart c;
  std::string error;
  ASSERT_TRUE(resolve_plot(spec, t, c, &error)) << error;
  const auto& s = c.series.at(0);
  ASSERT_FALSE(s.y.empty());
  const auto k = std::max_element(s.y.begin(), s.y.end()) - s.y.begin();
  EXPECT_NEAR(s.x[k], 24.6, 0.2);
  EXPECT_NEAR(s.y[k], 0.5, 0.1);  // the amplitude, scalloping aside
  EXPECT_LE(s.x.back(), 50.0 + 1e-9);
}

// The user's path: the CLI runs an experiment and writes its plots, linked from report.md.
TEST(ReportCli, JointStepWritesEveryLinkedPngDecodableAndNotBlank) {
  const std::string out =
      (std::filesystem::temp_directory_path() / ("capek_report_js_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(out);
  const auto r = testing::run_process(CAPEK_EXE, {"experiment", "joint-step", "--param", "record_s=0.6", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("plots"), std::string::npos) << r.err;
  const std::string report = read_text_file(out + "/report.md").value_or("");
  std::vector<std::string> files;
  const std::regex link(R"(!\[[^\]]+\]\(([^)]+\.png)\))");
  for (auto it = std::sregex_iterator(report.begin(), report.end(), link); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  // One per pose, and the poses compared.
  EXPECT_EQ(files, (std::vector<std::string>{"joint_step_P1.png", "joint_step_P2.png", "joint_step_poses.png"}))
      << report;
  const auto app = ensure_gui_application();
  for (const auto& f : files) {
    QImage img;
    ASSERT_TRUE(img.load(QString::fromStdString(out + "/" + f))) << f;
    EXPECT_EQ(img.size(), QSize(1200, 700)) << f;
    // Inside the plot area (left of any legend): lines of the series' colours, not a blank frame. Where
    // two curves coincide the later covers the earlier, so each is only required to show somewhere.
    const QRect inside(100, 60, 600, 560);
    const int first = count_near(img, series_color(0), inside), second = count_near(img, series_color(1), inside);
    EXPECT_GT(first, 30) << f;
    EXPECT_GT(second, 30) << f;
    EXPECT_GT(first + second, 600) << f;
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace capek::report
