#include "language.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <QWidget>
#include <memory>

// The .qm files live in a static library: this reference keeps the linker from dropping them.
static void init_translation_resources() {
  Q_INIT_RESOURCE(capek_translations);
}

namespace capek::console {
namespace {
std::unique_ptr<QTranslator>& translator() {
  static std::unique_ptr<QTranslator> t;
  return t;
}
// Qt's own texts (the file dialog's buttons, a message box's Yes/No) from Debian's
// qttranslations5-l10n; without that package they stay English and nothing else changes.
std::unique_ptr<QTranslator>& qt_translator() {
  static std::unique_ptr<QTranslator> t;
  return t;
}
QString& code() {
  static QString c = QStringLiteral("en");
  return c;
}
}  // namespace

bool Language::set(const QString& c) {
  if (c != QLatin1String("en") && c != QLatin1String("cs")) return false;
  static const bool resources = (init_translation_resources(), true);
  (void)resources;
  auto next = std::make_unique<QTranslator>();
  if (!next->load(QStringLiteral(":/i18n/capek_%1.qm").arg(c))) return false;
  // The code first: the widgets' retranslate() on the LanguageChange below formats numbers in it.
  code() = c;
  // Spin boxes show and take numbers in their widget's locale: the language's ("10,0" in Czech), in
  // every window open now (a window's children follow it) and in those opened later (the default).
  // Files are never written through it: QString's own number conversions stay in the C locale.
  QLocale::setDefault(locale());
  for (QWidget* w : QApplication::topLevelWidgets()) w->setLocale(locale());
  auto qt = std::make_unique<QTranslator>();
  const bool qt_loaded = c != QLatin1String("en") &&
                         qt->load(QStringLiteral("qtbase_%1").arg(c), QLibraryInfo::location(QLibraryInfo::TranslationsPath));
  if (translator()) QCoreApplication::removeTranslator(translator().get());
  if (qt_translator()) QCoreApplication::removeTranslator(qt_translator().get());
  qt_translator() = qt_loaded ? std::move(qt) : nullptr;
  if (qt_translator()) QCoreApplication::installTranslator(qt_translator().get());
  translator() = std::move(next);
  QCoreApplication::installTranslator(translator().get());
  // installTranslator() posts the LanguageChange events; deliver them now, so every label has
  // changed when this returns (and the application-level event reaches each widget).
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
  return true;
}

QString Language::current() {
  return code();
}

QLocale Language::locale() {
  QLocale l = code() == QLatin1String("cs") ? QLocale(QLocale::Czech, QLocale::CzechRepublic)
                                            : QLocale(QLocale::English, QLocale::UnitedStates);
  l.setNumberOptions(QLocale::OmitGroupSeparator);
  return l;
}

}  // namespace capek::console
