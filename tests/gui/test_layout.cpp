// The console's layout as an operator sees it: no text cut short, in English and Czech, at the
// two window sizes of the lab's screens (1280×800, 1600×1000). Offscreen, on the real window.
#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QLegend>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStyleOptionButton>
#include <QStyle>
#include <QTabBar>
#include <QTextDocument>
#include <QToolButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "calibration_wizard.hpp"
#include "console_fixture.hpp"
#include "language.hpp"
#include "main_window.hpp"
#include "plot_frame.hpp"
#include "record/csv_sample_writer.hpp"
#include "replay_window.hpp"
#include "stop_banner.hpp"

using namespace capek;
using namespace capek::console;

namespace {

// Shown to the operator now: visible, inside the window, not behind another tab.
bool shown(const QWidget* w) {
  return w->isVisible() && !w->visibleRegion().isEmpty() && w->width() > 0 && w->height() > 0;
}

QString plain(QString text) {
  text.remove(QRegularExpression(QStringLiteral("&(?!&)")));  // mnemonics
  return text;
}

int widest_line(const QFontMetrics& fm, const QString& text) {
  int w = 0;
  for (const QString& line : text.split(QLatin1Char('\n'))) w = std::max(w, fm.horizontalAdvance(line));
  return w;
}

QString where(const QWidget* w) {
  QStringList path;
  for (const QWidget* p = w; p; p = p->parentWidget())
    if (!p->objectName().isEmpty()) path.prepend(p->objectName());
  return path.join(QLatin1Char('/')) + QStringLiteral(" (") + QString::fromLatin1(w->metaObject()->className()) +
         QLatin1Char(')');
}

// Every text in `root` that does not fit its widget, as "where: text (needs N px, has M)".
QStringList clipped(QWidget* root) {
  QStringList out;
  const auto report = [&](const QWidget* w, const QString& text, int need, int have) {
    if (need > have + 1)
      out << QStringLiteral("%1: '%2' needs %3 px, has %4").arg(where(w), text.left(60)).arg(need).arg(have);
  };
  for (QLabel* l : root->findChildren<QLabel*>()) {
    if (!shown(l) || l->text().isEmpty() || !l->pixmap(Qt::ReturnByValue).isNull()) continue;
    const QRect r = l->contentsRect();
    const int indent = l->indent() > 0 ? l->indent() : 0;
    if (Qt::mightBeRichText(l->text()) && l->textFormat() != Qt::PlainText) {
      QTextDocument doc;
      doc.setDefaultFont(l->font());
      doc.setDocumentMargin(0);
      doc.setHtml(l->text());
      if (l->wordWrap()) {
        doc.setTextWidth(r.width());
        report(l, l->text(), static_cast<int>(doc.size().height()), r.height());
      } else {
        report(l, l->text(), static_cast<int>(doc.idealWidth()), r.width());
      }
    } else if (l->wordWrap()) {
      // A wrapping label needs the height its text takes at its width.
      report(l, l->text(), l->heightForWidth(l->width()) - l->frameWidth() * 2, r.height() + 2);
    } else {
      report(l, l->text(), widest_line(l->fontMetrics(), l->text()) + indent, r.width());
    }
  }
  for (QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
    if (!shown(b) || b->text().isEmpty()) continue;
    if (qobject_cast<QToolButton*>(b) && qobject_cast<QTabBar*>(b->parentWidget())) continue;  // tab scrollers
    const QString text = plain(b->text());
    // The room the style gives the text (its contents rectangle), less the icon's.
    QStyleOptionButton opt;
    opt.initFrom(b);
    opt.text = b->text();
    opt.icon = b->icon();
    opt.iconSize = b->iconSize();
    QStyle::SubElement contents = QStyle::SE_PushButtonContents;
    if (qobject_cast<QCheckBox*>(b)) contents = QStyle::SE_CheckBoxContents;
    if (b->inherits("QRadioButton")) contents = QStyle::SE_RadioButtonContents;
    int have = qobject_cast<QToolButton*>(b) ? b->width() - 4 : b->style()->subElementRect(contents, &opt, b).width();
    if (!b->icon().isNull()) have -= b->iconSize().width() + 4;
    report(b, text, widest_line(b->fontMetrics(), text), have);
  }
  for (QGroupBox* g : root->findChildren<QGroupBox*>()) {
    if (!shown(g) || g->title().isEmpty()) continue;
    report(g, g->title(), g->fontMetrics().horizontalAdvance(plain(g->title())) + 16, g->width());
  }
  for (QTabBar* t : root->findChildren<QTabBar*>()) {
    if (!shown(t)) continue;
    // A tab squeezed below its text is drawn elided ("Stiffness a…").
    const int pad = 0;
    for (int i = 0; i < t->count(); ++i)
      report(t, t->tabText(i), t->fontMetrics().horizontalAdvance(plain(t->tabText(i))) + pad, t->tabRect(i).width());
  }
  // Qt Charts elides its own title and legend on one line ("x_…"), out of the label walk's sight:
  // the plots' titles and legends are labels above them (plot_frame.hpp), and each chart gets at
  // least the height its tick labels and axis title take.
  for (QtCharts::QChartView* v : root->findChildren<QtCharts::QChartView*>()) {
    if (!shown(v)) continue;
    if (!v->chart()->title().isEmpty()) report(v, v->chart()->title(), 1, -1);
    if (v->chart()->legend()->isVisible()) report(v, QStringLiteral("(the chart's own legend)"), 1, -1);
    report(v, QStringLiteral("(the chart's height)"), v->minimumHeight(), v->height());
  }
  // A panel wider than its dock scrolls sideways: part of it is out of view.
  for (QScrollArea* s : root->findChildren<QScrollArea*>()) {
    if (!shown(s) || !s->widget() || !qobject_cast<QDockWidget*>(s->parentWidget())) continue;
    report(s, QStringLiteral("(the panel's width)"), s->widget()->minimumSizeHint().width(), s->viewport()->width());
    if (qEnvironmentVariableIsSet("CAPEK_LAYOUT_WHY") && s->widget()->minimumSizeHint().width() > s->viewport()->width())
      for (QWidget* c : s->widget()->findChildren<QWidget*>())
        if (c->minimumSizeHint().width() > 250)
          qWarning().noquote() << "  wide:" << where(c) << c->minimumSizeHint().width()
                               << (qobject_cast<QLabel*>(c) ? qobject_cast<QLabel*>(c)->text().left(50) : QString());
  }
  return out;
}

}  // namespace

class LayoutTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { QSettings().clear(); }

  void noTextIsCutShort_data() {
    QTest::addColumn<QString>("language");
    QTest::addColumn<QSize>("size");
    for (const char* l : {"en", "cs"})
      for (const QSize s : {QSize(1280, 800), QSize(1600, 1000)})
        QTest::addRow("%s-%dx%d", l, s.width(), s.height()) << QString::fromLatin1(l) << s;
  }
  void noTextIsCutShort() {
    QFETCH(QString, language);
    QFETCH(QSize, size);
    Console c;
    QVERIFY(c.started);
    c.window->setLanguage(language);
    c.window->resize(size);
    QTest::qWait(300);  // a few updates: every live label has its text
    // The docks' widths leave the window the size asked for (their minimums add up to less).
    QCOMPARE(c.window->size(), size);
    QStringList problems;
    // Each tab of each dock group in turn: the panels behind a tab are checked when raised.
    const auto tabs = c.window->findChildren<QTabBar*>();
    for (QTabBar* t : tabs) {
      if (!shown(t)) continue;
      for (int i = 0; i < t->count(); ++i) {
        t->setCurrentIndex(i);
        QTest::qWait(60);
        problems << clipped(c.window.get());
      }
    }
    problems << clipped(c.window.get());
    problems.removeDuplicates();
    if (!problems.isEmpty()) qWarning().noquote() << problems.join(QLatin1Char('\n'));
    QCOMPARE(problems.size(), 0);
  }

  // A plot whose title wraps to three lines in a narrow column still gives its chart the height
  // the chart needs: the splitter that stacks the plots sees the wrapped title's height.
  void aWrappedPlotTitleDoesNotSqueezeItsChart() {
    QScrollArea area;
    area.setWidgetResizable(true);
    auto* splitter = new QSplitter(Qt::Vertical);
    QtCharts::QChartView* views[2];
    for (auto*& v : views) {
      v = new QtCharts::QChartView(new QtCharts::QChart);
      v->setMinimumHeight(160);
      auto* f = new capek::console::PlotFrame(v, splitter);
      f->setTitle(QStringLiteral("Síly a momenty na přírubě (kompenzace nástroje) [N, N·m]"));
      f->setLegend({{QStringLiteral("x_d,x"), Qt::red}, {QStringLiteral("p−r x"), Qt::blue}});
      splitter->addWidget(f);
    }
    area.setWidget(splitter);
    area.resize(160, 300);  // narrower than the title: it wraps; shorter than the plots: they scroll
    area.show();
    QTest::qWait(100);
    const QStringList problems = clipped(&area);
    if (!problems.isEmpty()) qWarning().noquote() << problems.join(QLatin1Char('\n'));
    QCOMPARE(problems.size(), 0);
    for (auto* v : views) QVERIFY2(v->height() >= 160, qPrintable(QString::number(v->height())));
  }

  // The replay window too, with a recording in it, at both sizes and in both languages.
  void theReplayWindowFitsItsText_data() { noTextIsCutShort_data(); }
  void theReplayWindowFitsItsText() {
    QFETCH(QString, language);
    QFETCH(QSize, size);
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("samples.csv"));
    {
      capek::CsvSampleWriter w(csv.toStdString(), true);
      for (int i = 0; i < 3000; ++i) {
        capek::Sample s;
        s.t_s = i * 1e-3;
        s.q_rad[1] = 0.3 * std::sin(s.t_s);
        s.qc_rad = s.q_rad;
        w.write(s);
      }
      QVERIFY(w.close());
    }
    Console c;
    QVERIFY(c.started);
    c.window->setLanguage(language);
    capek::console::ReplayWindow* r = c.window->openRecording(csv);
    QSignalSpy opened(r, &capek::console::ReplayWindow::opened);
    QVERIFY(opened.wait(30000));
    r->resize(size);
    QTest::qWait(200);
    QCOMPARE(r->size(), size);
    const QStringList problems = clipped(r);
    if (!problems.isEmpty()) qWarning().noquote() << problems.join(QLatin1Char('\n'));
    QCOMPARE(problems.size(), 0);
    r->close();
  }

  void theCalibrationWizardFitsItsText_data() {
    QTest::addColumn<QString>("language");
    QTest::addRow("en") << QStringLiteral("en");
    QTest::addRow("cs") << QStringLiteral("cs");
  }
  void theCalibrationWizardFitsItsText() {
    QFETCH(QString, language);
    Console c;
    QVERIFY(c.started);
    c.window->setLanguage(language);
    c.window->resize(1280, 800);
    CalibrationWizard* w = c.window->openCalibrationWizard();
    QTest::qWait(200);
    const QStringList problems = clipped(w);
    if (!problems.isEmpty()) qWarning().noquote() << problems.join(QLatin1Char('\n'));
    QCOMPARE(problems.size(), 0);
    // It does not cover the stop banner: the banner stays in view while it is open.
    const QRect banner(c.window->stopBanner()->mapToGlobal(QPoint(0, 0)), c.window->stopBanner()->size());
    QVERIFY2(!banner.intersects(w->frameGeometry()),
             qPrintable(QStringLiteral("banner %1,%2 %3x%4; wizard %5,%6 %7x%8")
                            .arg(banner.x()).arg(banner.y()).arg(banner.width()).arg(banner.height())
                            .arg(w->frameGeometry().x()).arg(w->frameGeometry().y())
                            .arg(w->frameGeometry().width()).arg(w->frameGeometry().height())));
  }
};

QTEST_MAIN(LayoutTest)
#include "test_layout.moc"
