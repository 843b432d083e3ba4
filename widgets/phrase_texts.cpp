// The core's phrases (core/util/phrase.hpp) in the operator's language: the pattern is looked up in
// the translation catalogue under its context (lupdate finds it through CAPEK_PHRASE), filled with
// the same arguments, numbers in the language's format, nested phrases translated too. A pattern
// without a translation stays English; a verbatim phrase is shown as it is.
#include "language.hpp"
#include "texts.hpp"

namespace capek::console {
namespace {

QString argument(const Phrase::Arg& a) {
  switch (a.kind()) {
    case Phrase::Arg::Kind::Text: return QString::fromStdString(a.text());
    case Phrase::Arg::Kind::Phrase: return Texts::phrase(a.phrase());
    case Phrase::Arg::Kind::Number: return Language::locale().toString(a.value(), a.format(), a.precision());
  }
  return {};
}

}  // namespace

QString Texts::phrase(const Phrase& p) {
  if (p.verbatim()) return QString::fromStdString(p.verbatim_text());
  const QString pattern = QCoreApplication::translate(p.context(), p.pattern());
  std::vector<std::string> args;
  for (const auto& a : p.args()) args.push_back(argument(a).toStdString());
  return QString::fromStdString(fill_pattern(pattern.toStdString(), args));
}

}  // namespace capek::console
