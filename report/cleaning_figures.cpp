#include "cleaning_figures.hpp"

#include <QGuiApplication>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "chart.hpp"
#include "record/csv_reader.hpp"
#include "report_plots.hpp"

namespace capek::report {
namespace {

// One orthographic view of the shoe frame: the cells facing the viewer (normal · towards > 0.2),
// drawn at (u, v) = (their coordinate along `right`, along `up`).
struct View {
  const char* title;
  Eigen::Vector3d towards, right, up;
};

}  // namespace

QImage coverage_map_image(const CoverageGrid& coverage, int width) {
  const View views[5] = {
      {"from above", {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {"left side (−y)", {0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {"right side (+y)", {0, 1, 0}, {-1, 0, 0}, {0, 0, 1}},
      {"toe (+x)", {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
      {"heel (−x)", {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
  };
  // The extent of the cells, for one scale across the views.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& c : coverage.cells()) {
    lo = lo.cwiseMin(c.centroid);
    hi = hi.cwiseMax(c.centroid);
  }
  const double span = std::max((hi - lo).maxCoeff(), 0.05);
  const int cell_w = width / 3, cell_h = static_cast<int>(cell_w * 0.75);
  QImage img(width, 2 * cell_h + 60, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  const double scale = (cell_w - 40) / span;
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  for (int k = 0; k < 5; ++k) {
    const View& v = views[k];
    const int ox = (k % 3) * cell_w, oy = (k / 3) * cell_h + 30;
    p.setPen(Qt::black);
    p.drawText(QRect(ox, oy, cell_w, 20), Qt::AlignHCenter, QString::fromUtf8(v.title));
    const QPointF centre(ox + cell_w / 2.0, oy + 20 + (cell_h - 20) / 2.0);
    // Far cells first, so the near ones cover them.
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(coverage.cells().size()); ++i)
      if (coverage.cells()[i].normal.dot(v.towards) > 0.2) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return coverage.cells()[a].centroid.dot(v.towards) < coverage.cells()[b].centroid.dot(v.towards);
    });
    p.setPen(Qt::NoPen);
    const double dot = std::max(2.0, 0.006 * scale);
    for (int i : order) {
      const auto& c = coverage.cells()[i];
      const Eigen::Vector3d d = c.centroid - mid;
      const QPointF at(centre.x() + d.dot(v.right) * scale, centre.y() - d.dot(v.up) * scale);
      p.setBrush(coverage.brushed(i) ? QColor(40, 160, 60) : QColor(210, 40, 40));
      p.drawRect(QRectF(at.x() - dot / 2, at.y() - dot / 2, dot, dot));
    }
  }
  // The legend and the figure.
  const int ox = 2 * cell_w + 20, oy = cell_h + 60;
  p.setPen(Qt::black);
  p.setBrush(QColor(40, 160, 60));
  p.drawRect(ox, oy, 14, 14);
  p.drawText(ox + 20, oy + 12, "brushed");
  p.setBrush(QColor(210, 40, 40));
  p.drawRect(ox, oy + 24, 14, 14);
  p.drawText(ox + 20, oy + 36, "not brushed");
  p.drawText(ox, oy + 70, QString("upper brushed: %1 %").arg(100 * coverage.fraction(), 0, 'f', 1));
  p.drawText(QRect(0, 4, width, 22), Qt::AlignHCenter, "Coverage of the upper (shoe frame)");
  return img;
}

std::vector<std::string> render_cleaning(const std::string& out_dir, const CoverageGrid& coverage, const Pose&,
                                         std::string* error) {
  const auto app = ensure_gui_application();
  std::vector<std::string> written;
  std::string problems;
  const CsvTable t = read_csv_file(out_dir + "/samples.csv");
  const auto* time = t.column("t_s");
  Chart chart;
  chart.title = "Normal force";
  chart.x_label = "t [s]";
  chart.y_label = "F [N]";
  ChartSeries s;
  if (const auto* truth = t.column("contact_n"); time && truth) {
    s.label = "contact_n (physics)";
    s.x = *time;
    s.y = *truth;
  } else if (const auto* fx = t.column("fcx_n"); time && fx) {
    const auto *fy = t.column("fcy_n"), *fz = t.column("fcz_n");
    s.label = "|f| (controller)";
    s.x = *time;
    for (std::size_t i = 0; i < fx->size(); ++i) s.y.push_back(std::hypot((*fx)[i], (*fy)[i], (*fz)[i]));
  }
  if (s.x.empty()) {
    problems += "normal_force.png: samples.csv has no force column; ";
  } else {
    chart.series.push_back(std::move(s));
    std::string e;
    if (save_chart_png(chart, out_dir + "/normal_force.png", &e))
      written.push_back("normal_force.png");
    else
      problems += "normal_force.png: " + e + "; ";
  }
  if (coverage_map_image(coverage).save(QString::fromStdString(out_dir + "/coverage_map.png")))
    written.push_back("coverage_map.png");
  else
    problems += "coverage_map.png: cannot be written; ";
  if (error && !problems.empty()) *error = problems.substr(0, problems.size() - 2);
  return written;
}

}  // namespace capek::report
