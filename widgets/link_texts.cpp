// The FRI link's description (core/fri/fri_link.hpp: LinkDescription) in the operator's words: the
// core words it in English for logs, files and the command line; the addresses and the version
// are shown as they are.
#include "fri/fri_link.hpp"
#include "texts.hpp"

namespace capek::console {

QString Texts::fri_link(const fri::LinkDescription& d) {
  const QString version = QString::fromStdString(d.version);
  const QString client = d.version.empty()          ? tr("KUKA FRI client (version to be detected)")
                         : !d.detected_from.empty() ? tr("KUKA FRI %1 client (detected from %2)")
                                                          .arg(version, QString::fromStdString(d.detected_from))
                                                    : tr("KUKA FRI %1 client").arg(version);
  QString text = tr("%1 on port %2").arg(client).arg(d.port);
  if (!d.controller.empty()) {
    const QString controller = QString::fromStdString(d.controller);
    text += d.no_session_yet ? tr(", controller %1 (no session yet)").arg(controller)
                             : tr(", controller %1").arg(controller);
  }
  return text;
}

// The core's phrase (fri::phrase(LinkRefusals)), as the link's silence reason carries it too.
QString Texts::fri_refusals(const fri::LinkRefusals& r) {
  return phrase(fri::phrase(r));
}

}  // namespace capek::console
