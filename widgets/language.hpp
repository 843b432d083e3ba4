#pragma once
#include <QString>

namespace capek::console {

// Czech or English at run time: installs the embedded :/i18n/capek_<code>.qm; every widget
// retranslates itself on the LanguageChange event that follows.
class Language {
 public:
  static bool set(const QString& code);  // "en" or "cs"; false (nothing changes) otherwise
  static QString current();
};

}  // namespace capek::console
