// A configuration file's errors (core/config/config_error.hpp) in the operator's language: where,
// as the core writes it (the file, line:column, the key path are the file's own words), then the
// message, a phrase of the core, translated (Texts::phrase).
#include "texts.hpp"

namespace capek::console {

QString Texts::config_error(const ConfigError& e) {
  ConfigError where = e;
  where.message = Phrase();
  // The core's to_string() with an empty message ends in ": ", so the layout is the core's own.
  return QString::fromStdString(where.to_string()) + phrase(e.message);
}

QString Texts::config_errors(const std::vector<ConfigError>& errors) {
  QStringList lines;
  for (const ConfigError& e : errors) lines << config_error(e);
  return lines.join(QLatin1Char('\n'));
}

}  // namespace capek::console
