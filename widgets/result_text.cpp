#include "result_text.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <fstream>
#include <functional>
#include <sstream>

#include "util/json_value.hpp"

namespace capek::console {
// The texts keep the facade's translation context, where they were first translated (written out
// in full at each call, so lupdate finds them).
QString experiment_summary(const ExperimentOutcome& r, const std::string& out_dir) {
  QString summary;
  if (r.refused) {
    summary = QCoreApplication::translate("capek::console::ControllerFacade", "Refused: %1")
                  .arg(QString::fromStdString(r.reason));
  } else {
    summary = r.completed ? QCoreApplication::translate("capek::console::ControllerFacade", "Completed.")
                          : QCoreApplication::translate("capek::console::ControllerFacade", "Aborted: %1")
                                .arg(QString::fromStdString(r.reason));
    summary +=
        QStringLiteral("\n") + QCoreApplication::translate("capek::console::ControllerFacade", "%1 samples, %2 drops")
                                   .arg(r.samples)
                                   .arg(r.drops);
    // The key metrics as the runner wrote them (summary.json), flattened: "pose.P1.rise_time_s: 0.05".
    std::ifstream f(out_dir + "/summary.json");
    std::stringstream text;
    text << f.rdbuf();
    const auto doc = JsonValue::parse(text.str());
    QStringList lines;
    std::function<void(const std::string&, const JsonValue&)> add = [&](const std::string& key, const JsonValue& v) {
      if (lines.size() >= 14) return;
      if (v.is_object()) {
        for (const auto& [k, child] : v.as_object()) add(key.empty() ? k : key + "." + k, child);
      } else if (v.is_array()) {
        // Per pose, axis or case: labelled by its "pose" where it has one, else numbered.
        for (std::size_t i = 0; i < v.size(); ++i) {
          std::string label = std::to_string(i + 1);
          if (const JsonValue* n = v[i].find("pose"); n && n->is_string()) label = n->as_string();
          add(key + "." + label, v[i]);
        }
      } else if (v.is_number()) {
        lines << QStringLiteral("%1: %2").arg(QString::fromStdString(key)).arg(v.as_number(), 0, 'g', 4);
      }
    };
    if (doc && doc->is_object())
      for (const auto& [k, v] : doc->as_object())
        if (k == "metrics") add({}, v);
    if (!lines.isEmpty()) summary += QStringLiteral("\n") + lines.join(QLatin1Char('\n'));
  }
  return summary;
}

}  // namespace capek::console
