// The FRI link's description (core/fri/fri_link.hpp: LinkDescription) in the operator's words: the
// core words it in English for logs, files and the command line; the addresses and the version
// are shown as they are.
#include "fri/fri_link.hpp"
#include "language.hpp"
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

}  // namespace capek::console

namespace capek::console {

// The same figures as fri::to_string(LinkRefusals), worded for the operator (in English as the
// core words it); the codec's reasons and the addresses as they are.
QString Texts::fri_refusals(const fri::LinkRefusals& r) {
  const auto count = [](std::uint64_t n) { return Language::locale().toString(qulonglong(n)); };
  // "1 datagram from A", "312 datagrams from A" (Czech counts them after a colon: no plural forms)
  const auto datagrams_from = [&](std::uint64_t n, const QString& from) {
    return n == 1 ? tr("1 datagram from %1").arg(from) : tr("%1 datagrams from %2").arg(count(n), from);
  };
  QStringList parts;
  if (r.datagrams > 0) {
    QString t = datagrams_from(r.datagrams, QString::fromStdString(r.from));
    if (r.several_ports) t += tr(" (and other ports)");
    const QString version =
        r.version.empty() ? tr("FRI 1.15 or 2.7") : QStringLiteral("FRI ") + QString::fromStdString(r.version);
    QStringList why;
    for (int k = 0; k < 2; ++k)
      if (const char* w = r.why[static_cast<std::size_t>(k)])
        why << (r.version.empty() ? QString::fromLatin1(k == 0 ? "1.15: " : "2.7: ") : QString()) + QString::fromUtf8(w);
    const QString reasons = why.isEmpty() ? QString() : QStringLiteral(" (") + why.join(QStringLiteral("; ")) + QLatin1Char(')');
    const auto part = [&](std::uint64_t n, const QString& all, const QString& some) {
      if (n == 0) return;
      t += QStringLiteral(", ") + (n == r.datagrams ? all : some.arg(count(n)));
    };
    part(r.undecodable, tr("none an %1 monitoring message").arg(version) + reasons,
         tr("%1 not an %2 monitoring message").arg(QStringLiteral("%1"), version) + reasons);
    part(r.ambiguous, tr("all decodable as both 1.15 and 2.7 (none taken)"),
         tr("%1 decodable as both 1.15 and 2.7 (not taken)"));
    part(r.no_connection, tr("all without connectionInfo"), tr("%1 without connectionInfo"));
    part(r.idle, tr("all IDLE (the controller's FRI session has not started)"), tr("%1 IDLE before a session"));
    if (r.other_version > 0) {
      const bool all = r.other_version == r.undecodable;
      QString other = r.other == "2.7" ? (all ? tr("they look like FRI 2.7 (length + CRC-32 framing)")
                                              : tr("%1 of them look like FRI 2.7 (length + CRC-32 framing)"))
                                       : (all ? tr("they decode as FRI 1.15 (bare protobuf, no framing)")
                                              : tr("%1 of them decode as FRI 1.15 (bare protobuf, no framing)"));
      if (!all) other = other.arg(count(r.other_version));
      if (r.suggest_other) other += tr(": try --fri %1 or --fri auto").arg(QString::fromStdString(r.other));
      t += QStringLiteral("; ") + other;
    }
    parts << t;
  }
  if (r.foreign > 0) {
    const QString expected = QString::fromStdString(r.expected);
    parts << datagrams_from(r.foreign, QString::fromStdString(r.foreign_from)) +
                 (r.foreign_in_session ? tr(" refused: not the session's controller %1").arg(expected)
                                       : tr(" refused: not the controller %1").arg(expected));
  }
  return parts.join(QStringLiteral("; "));
}

}  // namespace capek::console
