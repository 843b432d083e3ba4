#include "replay_info.hpp"

#include <QCoreApplication>
#include <QFileInfo>

#include "language.hpp"
#include "safety/supervisor.hpp"
#include "texts.hpp"
#include "util/json.hpp"

namespace capek::console {
namespace {

QString row(const QString& key, const QString& value) {
  return QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(key.toHtmlEscaped(), value.toHtmlEscaped());
}

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

// A fault code's text as the file has it, or, in another language than the file's English, the
// console's words for it when the file's table is this program's (the same code, the same text):
// a recording of another version keeps its own words.
QString fault_text(std::uint16_t code, const std::string& text) {
  static const auto ours = fault_code_table();
  const auto it = ours.find(code);
  if (Language::current() == QLatin1String("en") || it == ours.end() || it->second != text) return q(text);
  const auto r = static_cast<StopReason>(code);
  return QString::fromLatin1(code_name(r)) + QStringLiteral(": ") + Texts::reason(r);
}

}  // namespace

QString ReplayInfo::fault(const LoadedRecording& r, unsigned code) {
  if (r.meta) {
    const auto it = r.meta->fault_codes.find(static_cast<std::uint16_t>(code));
    if (it != r.meta->fault_codes.end())
      return QStringLiteral("%1: %2").arg(code).arg(fault_text(static_cast<std::uint16_t>(code), it->second));
  }
  return QString::number(code);
}

QString ReplayInfo::html(const LoadedRecording& r) {
  QString h;
  h += QStringLiteral("<h3>%1</h3><table>").arg(tr("File").toHtmlEscaped());
  h += row(tr("CSV"), r.files.csv);
  h += row(tr("Rows"), QString::number(r.rec.rows()));
  h += row(tr("Time"), tr("%1 s to %2 s").arg(Language::locale().toString(r.rec.first_time(), 'f', 3), Language::locale().toString(r.rec.last_time(), 'f', 3)));
  h += row(tr("Columns"), QString::number(r.rec.file_columns.size()));
  h += QStringLiteral("</table>");
  h += QStringLiteral("<h3>%1</h3>").arg(tr("meta.json").toHtmlEscaped());
  if (!r.meta) {
    h += QStringLiteral("<p style='color:#a00'>%1</p>").arg(r.meta_error.toHtmlEscaped());
    return h;
  }
  const RunMeta& m = *r.meta;
  if (!r.meta_warning.isEmpty()) h += QStringLiteral("<p style='color:#a60'>%1</p>").arg(r.meta_warning.toHtmlEscaped());
  h += QStringLiteral("<table>");
  h += row(tr("Program"), q(m.program_name + " " + m.program_version));
  h += row(tr("Started (UTC)"), q(m.start_time_utc));
  QStringList args;
  for (const auto& a : m.command_line) args << q(a);
  if (!args.isEmpty()) h += row(tr("Command line"), args.join(QLatin1Char(' ')));
  h += row(tr("Period"), tr("%1 ms").arg(Language::locale().toString(1e3 * m.period_s)));
  h += row(tr("Robot"), q(m.robot));
  h += row(tr("Tool"), q(m.tool));
  h += row(tr("Controller mode"), m.controller_mode.empty() ? tr("none") : q(m.controller_mode));
  if (m.random_seed) h += row(tr("Random seed"), QString::number(*m.random_seed));
  h += QStringLiteral("</table>");
  if (!m.parameters.empty()) {
    h += QStringLiteral("<h4>%1</h4><table>").arg(tr("Parameters").toHtmlEscaped());
    for (const auto& p : m.parameters) {
      const QString v = std::holds_alternative<double>(p.value) ? Language::locale().toString(std::get<double>(p.value), 'g', 12)
                                                                : q(std::get<std::string>(p.value));
      h += row(q(p.key), v);
    }
    h += QStringLiteral("</table>");
  }
  if (!m.fault_codes.empty()) {
    h += QStringLiteral("<h4>%1</h4><table>").arg(tr("Fault codes").toHtmlEscaped());
    for (const auto& [code, text] : m.fault_codes) h += row(QString::number(code), fault_text(code, text));
    h += QStringLiteral("</table>");
  }
  if (!m.settings.is_null()) {
    h += QStringLiteral("<h4>%1</h4><pre>%2</pre>")
             .arg(tr("Settings").toHtmlEscaped(), q(m.settings.dump(2)).toHtmlEscaped());
  }
  return h;
}

}  // namespace capek::console
