// File → Open recording (issue 16) offscreen: a real experiment output replayed beside the live
// console, cut-off and foreign files, the export of the visible range, a second recording over the first.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "arm_view.hpp"
#include "console_fixture.hpp"
#include "language.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "replay_plots.hpp"
#include "replay_window.hpp"

using namespace capek;
using namespace capek::console;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// "q3_rad", appended (GCC 12 warns falsely on "literal" + std::string at -O3).
std::string column(const char* prefix, int i, const char* unit) {
  std::string s(prefix);
  s += std::to_string(i);
  s += unit;
  return s;
}

// A record of `rows` cycles at 1 kHz as the recorder writes it; brush on from `brush_on_s`.
void write_record(const QString& path, int rows, double brush_on_s) {
  CsvSampleWriter w(path.toStdString(), true);
  for (int i = 0; i < rows; ++i) {
    Sample s;
    s.t_s = i * 1e-3;
    for (int j = 0; j < 7; ++j) s.q_rad[j] = 0.1 * (j + 1) + 0.3 * std::sin(s.t_s + j);
    s.qc_rad = s.q_rad;
    s.wrench_ctrl[2] = -5 + std::sin(10 * s.t_s);
    s.brush_on = s.t_s >= brush_on_s;
    s.fault = i == rows - 1 ? 3 : 0;
    w.write(s);
  }
  QVERIFY(w.close());
}

void write_file(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

ReplayWindow* open_and_wait(MainWindow& w, const QString& path, bool* ok) {
  ReplayWindow* r = w.openRecording(path);
  QSignalSpy spy(r, &ReplayWindow::opened);
  if (!spy.wait(60000)) return nullptr;
  *ok = spy.front().front().toBool();
  return r;
}

}  // namespace

class ReplayTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }

  // `capek experiment joint-step` writes samples.csv, meta.json, report.md and PNGs; the console
  // replays them while its own loop keeps running.
  void replaysAnExperimentOutput() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("run"));
    QProcess cli;
    cli.start(QStringLiteral(CAPEK_EXE), {QStringLiteral("experiment"), QStringLiteral("joint-step"),
                                          QStringLiteral("--param"), QStringLiteral("poses=P1"),
                                          QStringLiteral("--out"), out});
    QVERIFY(cli.waitForFinished(180000));
    QCOMPARE(cli.exitCode(), 0);

    Console c;
    QVERIFY(c.started);
    const double live_before = c.facade->status().time_s;
    bool ok = false;
    ReplayWindow* r = open_and_wait(*c.window, out, &ok);
    QVERIFY(r);
    QVERIFY2(ok, qPrintable(r->message()));
    QVERIFY2(r->message().isEmpty(), qPrintable(r->message()));
    QTRY_VERIFY(c.facade->status().time_s > live_before);  // the live loop kept running

    const CsvTable table = read_csv_file(QDir(out).filePath(QStringLiteral("samples.csv")).toStdString());
    QVERIFY2(table.ok(), table.error.c_str());
    QCOMPARE(r->recording()->rec.rows(), table.rows());
    const auto& t = *table.column("t_s");
    const std::size_t row = table.rows() / 2;
    r->setCursorTime(t[row]);
    // The plots and the 3D view at the cursor show that row's recorded values.
    for (int j = 0; j < 7; ++j) {
      const double q = (*table.column(column("q", j + 1, "_rad")))[row];
      QVERIFY2(std::abs(r->plots()->valueAtCursor(kQ1 + j) - kDeg * q) < 1e-4,
               qPrintable(QStringLiteral("q%1: %2 vs %3").arg(j + 1).arg(r->plots()->valueAtCursor(kQ1 + j)).arg(kDeg * q)));
      QVERIFY(std::abs(r->armView()->shownJoints()[j] - q) < 1e-6);
    }
    QVERIFY(std::abs(r->plots()->valueAtCursor(kTau1) - (*table.column("tau_ext1_nm"))[row]) < 1e-4);
    QVERIFY(r->stateText().contains(QStringLiteral("row %1").arg(row + 2)));
    // The curve is drawn, and its vertex nearest the cursor is the recorded joint there.
    const QPolygonF q1 = r->plots()->drawnPoints(kQ1);
    QVERIFY(q1.size() > 10);
    const double x = r->plots()->cursorX(kQ1);
    QVERIFY(x > q1.first().x() && x < q1.last().x());
    // The 3D view's ghost is the commanded arm of the row: found where a step leads the measured one.
    std::size_t lead = 0;
    double most = 0;
    for (std::size_t i = 0; i < table.rows(); ++i) {
      double d = 0;
      for (int j = 0; j < 7; ++j)
        d = std::max(d, std::abs((*table.column(column("qc", j + 1, "_rad")))[i] - (*table.column(column("q", j + 1, "_rad")))[i]));
      if (d > most) most = d, lead = i;
    }
    QVERIFY2(most > 1e-3, qPrintable(QString::number(most)));
    r->setCursorTime(t[lead]);
    for (int j = 0; j < 7; ++j)
      QVERIFY(std::abs(r->armView()->shownCommandedJoints()[j] - (*table.column(column("qc", j + 1, "_rad")))[lead]) < 1e-6);
    // Another cursor moves the 3D view with it; the live view keeps following the loop.
    r->setCursorTime(t[row / 4]);
    QVERIFY(std::abs(r->armView()->shownJoints()[0] - (*table.column("q1_rad"))[row / 4]) < 1e-6);

    const QString info = r->infoText();
    for (const char* expected : {"joint-step", "Tool", "Controller mode", "Fault codes", "poses", "P1", "Settings"})
      QVERIFY2(info.contains(QString::fromUtf8(expected)), qPrintable(info));
    // The fault codes as the file words them in English; in Czech the console's words for them.
    QVERIFY2(info.contains(QStringLiteral("software_stop: The operator pressed the software Stop.")), qPrintable(info));
    c.window->setLanguage(QStringLiteral("cs"));
    const QString czech_info = r->infoText();
    c.window->setLanguage(QStringLiteral("en"));
    QVERIFY2(czech_info.contains(QStringLiteral("software_stop: softwarové zastavení (konzole)")), qPrintable(czech_info));
    QVERIFY2(!czech_info.contains(QStringLiteral("The operator pressed")), qPrintable(czech_info));
    QVERIFY(r->reportTabs()->count() >= 2);  // report.md and the PNGs
    QCOMPARE(r->reportTabs()->tabText(0), QStringLiteral("report.md"));

    // Play at ×10: half a second of wall time is five recorded seconds (clamped to the end).
    r->setCursorTime(t.front());
    r->setSpeed(10);
    r->setPlaying(true);
    r->advance(0.5);
    QVERIFY(std::abs(r->cursorTime() - std::min(t.front() + 5, t.back())) < 1e-9);
    r->setPlaying(false);

    // Export: exactly the rows in the visible range, the header unchanged; a PNG of the plots.
    r->setWindowSeconds(10);
    r->setCursorTime(0.5 * (t.front() + t.back()));
    const double t0 = r->rangeStart(), t1 = r->rangeEnd();
    QVERIFY(t1 > t0);
    const QString cut = dir.filePath(QStringLiteral("cut.csv"));
    QString error;
    std::size_t rows = 0;
    QVERIFY2(r->exportCsv(cut, &error, &rows), qPrintable(error));
    const CsvTable got = read_csv_file(cut.toStdString());
    QVERIFY2(got.ok(), got.error.c_str());
    QCOMPARE(got.names, table.names);
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < table.rows(); ++i)
      if (t[i] >= t0 && t[i] <= t1) expected.push_back(i);
    QCOMPARE(got.rows(), expected.size());
    QCOMPARE(rows, expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
      for (std::size_t c2 = 0; c2 < table.names.size(); ++c2)
        QCOMPARE(got.columns[c2][k], table.columns[c2][expected[k]]);
    const QString png = dir.filePath(QStringLiteral("plots.png"));
    QVERIFY2(r->exportPng(png, &error), qPrintable(error));
    QVERIFY(!QImage(png).isNull());

    // The cut over the whole: at t = 0 both keep their own times, so the overlay lies on the first.
    QSignalSpy overlaid(r, &ReplayWindow::overlayOpened);
    r->openOverlay(cut);
    QVERIFY(overlaid.wait(30000));
    QVERIFY(overlaid.front().front().toBool());
    QVERIFY(r->plots()->hasOverlay());
    QCOMPARE(r->plots()->overlayOffset(), 0.0);
    QVERIFY(r->plots()->drawnPoints(kQ1, true).size() > 10);
    r->close();
  }

  // A second recording aligned on a mark: brush on at 0.4 s in the first, 1.1 s in the second.
  void aSecondRecordingAlignsOnAMark() {
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.csv")), b = dir.filePath(QStringLiteral("b.csv"));
    write_record(a, 2000, 0.4);
    write_record(b, 3000, 1.1);
    Console c;
    bool ok = false;
    ReplayWindow* r = open_and_wait(*c.window, a, &ok);
    QVERIFY(r && ok);
    QVERIFY(r->message().contains(QStringLiteral("meta.json")));  // none beside these: said, not fatal
    QSignalSpy overlaid(r, &ReplayWindow::overlayOpened);
    r->openOverlay(b);
    QVERIFY(overlaid.wait(30000));
    QCOMPARE(r->plots()->overlayOffset(), 0.0);
    r->setAlignment(ReplayWindow::Align::kBrushOn);
    QVERIFY(std::abs(r->plots()->overlayOffset() - (0.4 - 1.1)) < 1e-9);
    r->setAlignment(ReplayWindow::Align::kFault);  // the last row of each
    QVERIFY(std::abs(r->plots()->overlayOffset() - (1.999 - 2.999)) < 1e-9);
    QVERIFY(r->plots()->drawnPoints(kFz, true).size() > 10);
    r->close();
  }

  // A file cut off mid-row by a crash opens up to its last whole line, and says where it stopped;
  // a line broken in the middle keeps the rows before it, with the line and column.
  void aCutOffOrDamagedFileKeepsTheRowsBefore() {
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("whole.csv"));
    write_record(whole, 500, 0.1);
    QFile f(whole);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QByteArray bytes = f.readAll();
    f.close();
    const QString cut = dir.filePath(QStringLiteral("cut.csv"));
    write_file(cut, bytes.left(bytes.size() - 40));  // inside row 500 (line 501)
    Console c;
    bool ok = false;
    ReplayWindow* r = open_and_wait(*c.window, cut, &ok);
    QVERIFY(r && ok);
    QCOMPARE(r->recording()->rec.rows(), std::size_t{499});
    QVERIFY2(r->message().contains(QStringLiteral("cut.csv:501:")) && r->message().contains(QStringLiteral("cut off")),
             qPrintable(r->message()));
    r->close();

    QList<QByteArray> lines = bytes.split('\n');
    lines[100] = lines[100].replace(',', ";");  // line 101: one field with a ';' in it
    const QString damaged = dir.filePath(QStringLiteral("damaged.csv"));
    write_file(damaged, lines.join('\n'));
    r = open_and_wait(*c.window, damaged, &ok);
    QVERIFY(r && ok);
    QCOMPARE(r->recording()->rec.rows(), std::size_t{99});
    QVERIFY2(r->message().contains(QStringLiteral("(99 rows kept)")) &&
                 r->message().contains(QStringLiteral("damaged.csv:101:1: ")),
             qPrintable(r->message()));

    // In Czech the open replay says it again in Czech, the file's place verbatim, and its numbers
    // have a decimal comma; back in English, as before.
    r->setSpeed(0.5);
    r->setCursorTime(0.05);
    c.window->setLanguage(QStringLiteral("cs"));
    QVERIFY2(r->message().contains(QStringLiteral("Otevřeno po poslední dobrý řádek (ponecháno řádků: 99)")) &&
                 r->message().contains(QStringLiteral("damaged.csv:101:1: ")),
             qPrintable(r->message()));
    QVERIFY2(r->timeText().contains(QStringLiteral("0,050 s")), qPrintable(r->timeText()));
    QCOMPARE(r->speedText(), QStringLiteral("×0,5"));
    QVERIFY2(r->infoText().contains(QStringLiteral("0,000 s")), qPrintable(r->infoText()));
    c.window->setLanguage(QStringLiteral("en"));
    QVERIFY2(r->message().contains(QStringLiteral("(99 rows kept)")), qPrintable(r->message()));
    QVERIFY2(r->timeText().contains(QStringLiteral("0.050 s")), qPrintable(r->timeText()));
    QCOMPARE(r->speedText(), QStringLiteral("×0.5"));
    r->close();
  }

  // Never a crash: foreign, empty, binary, header-only files are refused with line and column;
  // a bad meta.json is named with its line and column and the record still shows.
  void foreignAndBrokenFilesAreRefused() {
    QTemporaryDir dir;
    struct Case {
      const char* name;
      QByteArray bytes;
      const char* expected;
    } cases[] = {
        {"foreign.csv", "date,price\n2024-01-02,3\n", "foreign.csv:1:1: no t_s column"},
        {"empty.csv", "", "empty.csv:1:1: no header line"},
        {"binary.csv", QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\xff\xfe", 18), "binary.csv:"},
        {"header.csv", "t_s,q1_rad\n", "has no rows"},
        {"text.csv", "t_s,q1_rad\nhello,world\n", "text.csv:2:1: not a number: 'hello'"},
    };
    Console c;
    for (const Case& k : cases) {
      const QString path = dir.filePath(QString::fromLatin1(k.name));
      write_file(path, k.bytes);
      bool ok = true;
      ReplayWindow* r = open_and_wait(*c.window, path, &ok);
      QVERIFY(r);
      QVERIFY2(!ok, k.name);
      QVERIFY2(r->message().startsWith(QStringLiteral("Not opened: ")) &&
                   r->message().contains(QString::fromLatin1(k.expected)),
               qPrintable(r->message()));
      r->setCursorTime(1);  // nothing to show, nothing to break
      r->advance(1);
      QString error;
      QVERIFY(!r->exportCsv(dir.filePath(QStringLiteral("x.csv")), &error));
      r->close();
    }
    bool ok = false;
    ReplayWindow* r = open_and_wait(*c.window, dir.filePath(QStringLiteral("nowhere")), &ok);
    QVERIFY(r && !ok);
    QVERIFY(r->message().contains(QStringLiteral("no such file or folder")));
    r->close();

    const QString folder = dir.filePath(QStringLiteral("run"));
    QVERIFY(QDir().mkpath(folder));
    write_record(QDir(folder).filePath(QStringLiteral("samples.csv")), 100, 0);
    write_file(QDir(folder).filePath(QStringLiteral("meta.json")), "{\"tool\": \"brush\",\n \"robot\": }\n");
    r = open_and_wait(*c.window, folder, &ok);
    QVERIFY(r && ok);
    QVERIFY2(r->message().contains(QStringLiteral("meta.json:2:")), qPrintable(r->message()));
    QVERIFY(r->infoText().contains(QStringLiteral("meta.json:2:")));
    r->close();
  }
};

QTEST_MAIN(ReplayTest)
#include "test_replay.moc"
