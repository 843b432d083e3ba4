#pragma once
#include <QLocale>
#include <QString>

namespace capek::console {

// Czech or English at run time: installs the embedded :/i18n/capek_<code>.qm; every widget
// retranslates itself on the LanguageChange event that follows.
class Language {
 public:
  static bool set(const QString& code);  // "en" or "cs"; false (nothing changes) otherwise
  static QString current();
  // The current language's number format ("1,3" in Czech), without digit grouping (figures in
  // panels read like the settings typed in). Files (CSV, JSON) never use it: they keep '.'.
  static QLocale locale();
};

}  // namespace capek::console
