#include "result_text.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <functional>

#include "texts.hpp"
#include "util/json.hpp"

namespace capek::console {

// The texts keep the facade's translation context, where they were first translated (written out
// in full at each call, so lupdate finds them).
QString experiment_summary_text(const ExperimentOutcome& r) {
  if (r.refused)
    return QCoreApplication::translate("capek::console::ControllerFacade", "Refused: %1")
        .arg(Texts::activity_note(r.why));
  QString summary = r.completed ? QCoreApplication::translate("capek::console::ControllerFacade", "Completed.")
                                : QCoreApplication::translate("capek::console::ControllerFacade", "Aborted: %1")
                                      .arg(Texts::activity_note(r.why));
  summary +=
      QStringLiteral("\n") + QCoreApplication::translate("capek::console::ControllerFacade", "%1 samples, %2 drops")
                                 .arg(r.samples)
                                 .arg(r.drops);
  // The key metrics as the runner returned them (summary.json's "metrics", as data: never read
  // back from the file), flattened in the procedure's order: "poses.P1.rise_time_s: 0.05".
  using Json = nlohmann::ordered_json;
  QStringList lines;
  std::function<void(const std::string&, const Json&)> add = [&](const std::string& key, const Json& v) {
    if (lines.size() >= 14) return;
    if (v.is_object()) {
      for (const auto& [k, child] : v.items()) add(key.empty() ? k : key + "." + k, child);
    } else if (v.is_array()) {
      // Per pose, axis or case: labelled by its "pose" where it has one, else numbered.
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::string label = std::to_string(i + 1);
        if (const auto n = v[i].find("pose"); n != v[i].end() && n->is_string()) label = n->get<std::string>();
        add(key + "." + label, v[i]);
      }
    } else if (v.is_number()) {
      lines << QStringLiteral("%1: %2").arg(QString::fromStdString(key)).arg(v.get<double>(), 0, 'g', 4);
    }
  };
  add({}, r.metrics);
  if (!lines.isEmpty()) summary += QStringLiteral("\n") + lines.join(QLatin1Char('\n'));
  return summary;
}

}  // namespace capek::console
