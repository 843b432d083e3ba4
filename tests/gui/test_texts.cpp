// Issue 16, "say it plainly, in both languages", offscreen on the real facade and simulated cell:
// every stop cause in words (and only the ones present now), the Acknowledge refusal likewise;
// no visible text left in English when the console is in Czech; numbers in the language's format
// and round plot ticks.
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTabBar>
#include <QWizard>
#include <QWizardPage>
#include <QTextDocument>
#include <QtTest>
#include <map>

#include "calibration_wizard.hpp"
#include "check_dialog.hpp"
#include "confirmation.hpp"
#include "console_fixture.hpp"
#include "experiments_panel.hpp"
#include "language.hpp"
#include "plot_panel.hpp"
#include "safety_panel.hpp"
#include "stop_banner.hpp"
#include "texts.hpp"

using namespace capek;
using namespace capek::console;

namespace {

QCheckBox* input(const Console& c, const char* name) {
  return c.window->findChild<QCheckBox*>(QString::fromLatin1(name));
}

QString detail(const Console& c) {
  return c.window->stopBanner()->findChild<QLabel*>(QStringLiteral("stopDetail"))->text();
}

// Texts that are the same in both languages by nature: units, names, symbols.
bool allowed(const QString& raw) {
  QString t = raw.trimmed();
  if (Qt::mightBeRichText(t)) {
    QTextDocument doc;
    doc.setHtml(t);
    t = doc.toPlainText().replace(QChar(0x00A0), QLatin1Char(' ')).trimmed();
  }
  // A plot's legend, "■ fx   ■ fy …": each of its names allowed.
  if (t.contains(QChar(0x25A0))) {
    for (const QString& part : t.split(QChar(0x25A0), Qt::SkipEmptyParts))
      if (!allowed(part)) return false;
    return true;
  }
  if (!t.contains(QRegularExpression(QStringLiteral("[A-Za-zÀ-ž]")))) return true;  // figures, symbols
  static const QSet<QString> names = {
      // The product, the robot and its parts, protocols, the languages' own names.
      QStringLiteral("FRI"), QStringLiteral("smartPAD"), QStringLiteral("KUKA"), QStringLiteral("English"),
      QStringLiteral("Čeština"), QStringLiteral("OK"),
      // Words Czech writes as English does.
      QStringLiteral("Experiment"),
      // Units and symbols of the plots' and fields' labels.
      QStringLiteral("N"), QStringLiteral("Nm"), QStringLiteral("N m"), QStringLiteral("mm"), QStringLiteral("s"),
      QStringLiteral("ms"), QStringLiteral("Hz"), QStringLiteral("kg"), QStringLiteral("rad"), QStringLiteral("µs"),
      QStringLiteral("N/m"), QStringLiteral("τ_ext"), QStringLiteral("τ_ext ▾"),
      // Axis and channel names (the sample columns' names), named poses, joints.
      QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  if (names.contains(t)) return true;
  // Channel names (f_x, τ_ext1, q1, x_d z …), poses P1–P5, joints A1–A7, the link's own report.
  static const QRegularExpression symbol(
      QStringLiteral("^([fm]_?[xyz]|τ_?e?x?t?\\d|q\\d|x_d,[xyz]|p−r [xyz]|d[xyz] \\[mm\\]|P\\d|A\\d|"
                     "\\d+ (s|ms|mm|N|Hz|%|°|µs))$"));
  return symbol.match(t).hasMatch();
}

// Every text a person sees in `root`'s widget tree, keyed by where it is (stable across a language
// switch: the path of class names, object names and sibling indexes, and the property).
void collect(QObject* o, const QString& path, std::map<QString, QString>& out) {
  auto put = [&](const QString& what, const QString& text) {
    if (!text.trimmed().isEmpty()) out[path + QLatin1Char('.') + what] = text;
  };
  if (auto* w = qobject_cast<QWidget*>(o)) {
    put(QStringLiteral("toolTip"), w->toolTip());
    if (w->isWindow()) put(QStringLiteral("windowTitle"), w->windowTitle());
  }
  if (auto* l = qobject_cast<QLabel*>(o)) put(QStringLiteral("text"), l->text());
  if (auto* b = qobject_cast<QAbstractButton*>(o)) put(QStringLiteral("text"), b->text());
  if (auto* g = qobject_cast<QGroupBox*>(o)) put(QStringLiteral("title"), g->title());
  if (auto* d = qobject_cast<QDockWidget*>(o)) put(QStringLiteral("windowTitle"), d->windowTitle());
  if (auto* m = qobject_cast<QMenu*>(o)) put(QStringLiteral("title"), m->title());
  if (auto* e = qobject_cast<QLineEdit*>(o)) put(QStringLiteral("placeholder"), e->placeholderText());
  if (auto* p = qobject_cast<QWizardPage*>(o)) {
    put(QStringLiteral("title"), p->title());
    put(QStringLiteral("subTitle"), p->subTitle());
  }
  if (auto* t = qobject_cast<QTabBar*>(o))
    for (int i = 0; i < t->count(); ++i) {
      put(QStringLiteral("tab%1").arg(i), t->tabText(i));
      put(QStringLiteral("tabTip%1").arg(i), t->tabToolTip(i));
    }
  if (auto* c = qobject_cast<QComboBox*>(o))
    for (int i = 0; i < c->count(); ++i) put(QStringLiteral("item%1").arg(i), c->itemText(i));
  if (auto* v = qobject_cast<QAbstractItemView*>(o); v && v->model())
    for (int i = 0; i < v->model()->columnCount(); ++i)
      put(QStringLiteral("header%1").arg(i), v->model()->headerData(i, Qt::Horizontal).toString());
  if (auto* w = qobject_cast<QWidget*>(o))
    for (QAction* a : w->actions()) {
      put(QStringLiteral("action:") + a->objectName() + a->text() + QStringLiteral(".text"), a->text());
      if (a->toolTip() != QString(a->text()).remove(QLatin1Char('&')))  // Qt's default: the text
        put(QStringLiteral("action:") + a->objectName() + a->text() + QStringLiteral(".toolTip"), a->toolTip());
    }
  const QObjectList kids = o->children();
  for (int i = 0; i < kids.size(); ++i) {
    QObject* k = kids[i];
    if (!k->isWidgetType()) continue;
    collect(k, path + QLatin1Char('/') + QString::fromLatin1(k->metaObject()->className()) + QLatin1Char('#') +
                   k->objectName() + QLatin1Char('[') + QString::number(i) + QLatin1Char(']'),
            out);
  }
}

// Action keys hold the English text: map them by position instead, so both languages compare.
std::map<QString, QString> by_position(const std::map<QString, QString>& in) {
  std::map<QString, QString> out;
  std::map<QString, int> seen;
  for (const auto& [key, text] : in) {
    const int at = key.indexOf(QStringLiteral(".action:"));
    if (at < 0) {
      out[key] = text;
      continue;
    }
    const QString base = key.left(at) + (key.endsWith(QStringLiteral(".toolTip")) ? QStringLiteral(".tip")
                                                                                  : QStringLiteral(".text"));
    out[base + QString::number(seen[base]++)] = text;
  }
  return out;
}

struct Snapshot {
  std::map<QString, QString> texts;
};

// The main window, the calibration wizard, the check dialog and every experiment's form.
Snapshot snapshot(Console& c) {
  Snapshot s;
  std::map<QString, QString> raw;
  collect(c.window.get(), QStringLiteral("main"), raw);
  ExperimentsPanel* ex = c.window->experimentsPanel();
  auto* choice = ex->findChild<QComboBox*>(QStringLiteral("experimentChoice"));
  const int was = choice->currentIndex();
  for (int i = 0; i < choice->count(); ++i) {
    choice->setCurrentIndex(i);
    collect(ex, QStringLiteral("experiment%1").arg(i), raw);
  }
  choice->setCurrentIndex(was);
  s.texts = by_position(raw);
  return s;
}

// The English and the Czech text of each place, those identical and not on the allow-list.
QStringList untranslated(const Snapshot& en, const Snapshot& cs) {
  QStringList same;
  for (const auto& [key, text] : en.texts) {
    const auto it = cs.texts.find(key);
    if (it == cs.texts.end() || it->second != text || allowed(text)) continue;
    same << QStringLiteral("%1 = \"%2\"").arg(key, text);
  }
  return same;
}

}  // namespace

class TextsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { use_test_settings(); }
  void init() { fresh_test_state(); }

  // Two hardware e-stops: both named in words, in English and in Czech; one released, it is gone
  // from the text at once (the latch still says what stopped it); Acknowledge refused names the one
  // still pressed.
  void everyCauseInWordsAndOnlyThePresentOnes() {
    Console c;
    wait_controller_time(*c.facade, 0.3);
    SafetyPanel* panel = c.window->safetyPanel();
    input(c, "simSmartPad")->click();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().reason == StopReason::EStopSmartPad, 5000);
    input(c, "simExternalA")->click();
    QTRY_VERIFY_WITH_TIMEOUT(detail(c).contains(QStringLiteral("external channel A open")), 5000);
    QVERIFY2(detail(c).contains(QStringLiteral("Present now: smartPAD e-stop pressed; external channel A open")),
             qPrintable(detail(c)));
    QVERIFY2(!detail(c).contains(QStringLiteral("more")), qPrintable(detail(c)));
    QVERIFY2(panel->presentText().contains(QStringLiteral("external channel A open")), qPrintable(panel->presentText()));
    QVERIFY2(panel->reasonText().contains(QStringLiteral("smartPAD e-stop pressed")), qPrintable(panel->reasonText()));

    c.window->setLanguage(QStringLiteral("cs"));
    QTRY_VERIFY2(detail(c).contains(QStringLiteral("nouzové zastavení smartPADu stisknuto")), qPrintable(detail(c)));
    QVERIFY2(detail(c).contains(QStringLiteral("externí kanál A rozpojen")), qPrintable(detail(c)));
    QVERIFY2(panel->reasonText().contains(QStringLiteral("nouzové zastavení smartPADu")), qPrintable(panel->reasonText()));
    c.window->setLanguage(QStringLiteral("en"));

    input(c, "simExternalA")->click();  // released: gone from what holds now, the latch stays
    QTRY_VERIFY_WITH_TIMEOUT(!detail(c).contains(QStringLiteral("channel A")), 5000);
    QVERIFY2(!panel->presentText().contains(QStringLiteral("channel A")), qPrintable(panel->presentText()));
    QVERIFY(c.facade->stopped());

    auto* ack = c.window->stopBanner()->findChild<QPushButton*>(QStringLiteral("acknowledge"));
    ack->click();
    QTRY_VERIFY_WITH_TIMEOUT(detail(c).contains(QStringLiteral("Acknowledge refused: smartPAD e-stop pressed")), 5000);
    QVERIFY2(!detail(c).contains(QStringLiteral("channel A")), qPrintable(detail(c)));
    QVERIFY(c.facade->stopped());
    c.window->setLanguage(QStringLiteral("cs"));
    QTRY_VERIFY2(detail(c).contains(QStringLiteral("Potvrzení odmítnuto: nouzové zastavení smartPADu stisknuto")),
                 qPrintable(detail(c)));
    c.window->setLanguage(QStringLiteral("en"));

    // Released: no e-stop holds any more (the simulated cabinet's own stop does, until Acknowledge
    // resets it); the latch still names what stopped the arm; the old refusal is gone.
    input(c, "simSmartPad")->click();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->status().present.has(StopReason::EStopSmartPad), 5000);
    QTRY_VERIFY2(detail(c).split(QLatin1Char('\n')).first().indexOf(QStringLiteral("smartPAD")) < 0, qPrintable(detail(c)));
    QVERIFY2(detail(c).contains(QStringLiteral(": smartPAD e-stop pressed")), qPrintable(detail(c)));  // the latch
    QVERIFY2(!detail(c).contains(QStringLiteral("Acknowledge refused")), qPrintable(detail(c)));
    // Pressed again: the same cause, but no Acknowledge was refused since; the next one is.
    input(c, "simSmartPad")->click();
    QTRY_VERIFY_WITH_TIMEOUT(c.facade->status().present.has(StopReason::EStopSmartPad), 5000);
    QTRY_VERIFY2(detail(c).contains(QStringLiteral("Present now: smartPAD e-stop pressed")), qPrintable(detail(c)));
    QVERIFY2(!detail(c).contains(QStringLiteral("Acknowledge refused")), qPrintable(detail(c)));
    ack->click();
    QTRY_VERIFY_WITH_TIMEOUT(detail(c).contains(QStringLiteral("Acknowledge refused: smartPAD e-stop pressed")), 5000);
    input(c, "simSmartPad")->click();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->status().present.has(StopReason::EStopSmartPad), 5000);
    ack->click();
    QTRY_VERIFY_WITH_TIMEOUT(!c.facade->stopped(), 5000);
  }

  // In Czech no text of the main window, the calibration wizard, the check dialog or an experiment's
  // form is its English source, but for names and units.
  void nothingVisibleStaysEnglishInCzech() {
    Console c;
    wait_controller_time(*c.facade, 0.3);
    CalibrationWizard* wizard = c.window->openCalibrationWizard();
    CheckDialog* check = c.window->openCheckDialog();
    QVERIFY(wizard && check);
    auto take = [&] {
      Snapshot s = snapshot(c);
      std::map<QString, QString> more;
      collect(wizard, QStringLiteral("wizard"), more);
      collect(check, QStringLiteral("check"), more);
      for (auto& [k, v] : by_position(more)) s.texts[k] = v;
      return s;
    };
    const Snapshot en = take();
    c.window->setLanguage(QStringLiteral("cs"));
    const Snapshot cs = take();
    c.window->setLanguage(QStringLiteral("en"));
    const QStringList same = untranslated(en, cs);
    for (const QString& s : same) qWarning("still English in Czech: %s", qPrintable(s));
    qInfo("%d texts compared, %d the same in Czech", static_cast<int>(en.texts.size()), static_cast<int>(same.size()));
    QVERIFY(en.texts.size() > 300);
    QCOMPARE(same.size(), 0);
  }

  // Czech writes a decimal comma; the plots' ticks are round numbers without exponents.
  void numbersInTheLanguageAndRoundTicks() {
    Language::set(QStringLiteral("cs"));
    QCOMPARE(Texts::number(1.25, 1), QStringLiteral("1,3"));  // half away from zero, as the panels show it
    QVERIFY2(Texts::about_duration(78).contains(QStringLiteral("1 min 18 s")), qPrintable(Texts::about_duration(78)));
    Language::set(QStringLiteral("en"));
    QCOMPARE(Texts::number(1.25, 1), QStringLiteral("1.3"));

    Console c;
    wait_controller_time(*c.facade, 1.0);
    PlotPanel* plots = c.window->plotPanel();
    const QRegularExpression exponent(QStringLiteral("[eE][+-]?\\d"));
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("cs")}) {
      c.window->setLanguage(language);
      const auto redraws = plots->redraws();
      QTRY_VERIFY(plots->redraws() > redraws + 2);
      for (int chart = 0; chart < 4; ++chart) {
        const QStringList labels = plots->valueAxisLabels(chart);
        QVERIFY(labels.size() >= 3);
        for (const QString& l : labels) {
          QVERIFY2(!exponent.match(l).hasMatch(), qPrintable(labels.join(QLatin1Char(' '))));
          QVERIFY2(l != QStringLiteral("-0"), qPrintable(labels.join(QLatin1Char(' '))));
          if (language == QLatin1String("cs")) QVERIFY2(!l.contains(QLatin1Char('.')), qPrintable(l));
        }
      }
    }
    c.window->setLanguage(QStringLiteral("en"));
  }
};

QTEST_MAIN(TextsTest)
#include "test_texts.moc"
