// Under a real X server (xvfb-run): the main window, captured as the --screenshot option does,
// has live plots and a drawn arm — not blank regions.
#include <QImage>
#include <QOpenGLWidget>
#include <QScreen>
#include <QtTest>
#include <cmath>
#include <set>

#include "arm_view.hpp"
#include "console_fixture.hpp"
#include "plot_panel.hpp"

namespace {

struct RegionStats {
  double stddev = 0;
  std::size_t colours = 0;
  std::size_t arm_orange = 0;  // the arm's KUKA orange, lit or in shade
  std::size_t series = 0;      // the first plot colours: fx/τ1 red, fy/τ2 green, fz/τ3 blue
};

bool near(QRgb c, int r, int g, int b) {
  return std::abs(qRed(c) - r) < 30 && std::abs(qGreen(c) - g) < 30 && std::abs(qBlue(c) - b) < 30;
}

RegionStats stats(const QImage& img, const QRect& r) {
  double sum = 0, sum2 = 0;
  std::set<QRgb> colours;
  std::size_t n = 0, orange = 0, series = 0;
  for (int y = r.top(); y <= r.bottom(); y += 2)
    for (int x = r.left(); x <= r.right(); x += 2) {
      const QRgb c = img.pixel(x, y);
      const double g = qGray(c);
      sum += g;
      sum2 += g * g;
      if (colours.size() < 10000) colours.insert(c);
      if (qRed(c) > 150 && qRed(c) - qBlue(c) > 110 && qGreen(c) > qBlue(c)) ++orange;
      if (near(c, 214, 39, 40) || near(c, 44, 160, 44) || near(c, 31, 119, 180)) ++series;
      ++n;
    }
  const double mean = sum / static_cast<double>(n);
  return {std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)), colours.size(), orange, series};
}

}  // namespace

class ScreenshotTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    use_test_settings();
    QSettings().clear();
  }

  // The window never opens larger than its screen (the default 1600×1000, or a layout kept from a
  // bigger one): run once on a 1280×800 screen (CAPEK_TEST_SCREEN says so), where it must shrink.
  void theWindowNeverOpensLargerThanItsScreen() {
    QSettings().clear();
    Console c;
    QVERIFY(c.started);
    QVERIFY(c.window->screen());
    const QSize room = c.window->screen()->availableGeometry().size();
    const QString expected = qEnvironmentVariable("CAPEK_TEST_SCREEN");
    if (!expected.isEmpty())
      QCOMPARE(QStringLiteral("%1x%2").arg(room.width()).arg(room.height()), expected);
    QVERIFY2(c.window->width() <= room.width() && c.window->height() <= room.height(),
             qPrintable(QStringLiteral("window %1x%2 on a screen of %3x%4")
                            .arg(c.window->width()).arg(c.window->height()).arg(room.width()).arg(room.height())));
  }

  void mainWindowWithPlotsAndArmIsNotBlank() {
    Console c;
    QVERIFY(c.started);
    c.window->resize(1600, 1000);
    // Two seconds of data in the plots.
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->history().size() >= 200, 20000);
    QTRY_VERIFY(c.window->plotPanel()->pointsShown(capek::console::kTau2) > 50);
    QTest::qWait(200);
    const QImage img = c.window->grab().toImage();
    QVERIFY(!img.isNull());
    const QWidget* plots = c.window->plotPanel()->chartArea();
    const QWidget* arm = c.window->armView();
    QVERIFY(arm->isVisible());
    const QRect plot_rect(plots->mapTo(c.window.get(), QPoint(0, 0)), plots->size());
    const QRect arm_rect(arm->mapTo(c.window.get(), QPoint(0, 0)), arm->size());
    const qreal dpr = img.devicePixelRatio();
    auto scaled = [dpr](const QRect& r) {
      return QRect(QPoint(int(r.x() * dpr), int(r.y() * dpr)), QSize(int(r.width() * dpr), int(r.height() * dpr)));
    };
    const RegionStats p = stats(img, scaled(plot_rect) & img.rect());
    const RegionStats a = stats(img, scaled(arm_rect) & img.rect());
    qInfo("plots: stddev %.1f, %zu colours, %zu series pixels; 3D view: stddev %.1f, %zu colours, %zu arm pixels",
          p.stddev, p.colours, p.series, a.stddev, a.colours, a.arm_orange);
    img.save(QDir::temp().filePath(QStringLiteral("capek-console-screenshot-test.png")));
    // A blank or uniformly filled region has a deviation near 0 and one or two colours; the plots
    // have axes, grid and seven coloured series; the 3D view a shaded arm, the shoe and the floor.
    QVERIFY2(p.stddev > 8 && p.colours >= 8, "the plot region is blank");
    QVERIFY2(p.series >= 100, "no plotted series in the plot region");
    QVERIFY2(a.stddev > 8 && a.colours >= 20, "the 3D view is blank");
    QVERIFY2(a.arm_orange >= 200, "no arm in the 3D view");
  }
};

QTEST_MAIN(ScreenshotTest)
#include "test_screenshot.moc"
