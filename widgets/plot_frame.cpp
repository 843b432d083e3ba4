#include "plot_frame.hpp"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLegend>
#include <QVBoxLayout>

namespace capek::console {

PlotFrame::PlotFrame(QtCharts::QChartView* view, QWidget* parent) : QWidget(parent), view_(view) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 2, 0, 0);
  layout->setSpacing(0);
  title_ = new QLabel(this);
  title_->setObjectName(QStringLiteral("plotTitle"));
  title_->setAlignment(Qt::AlignCenter);
  title_->setWordWrap(true);
  legend_ = new QLabel(this);
  legend_->setObjectName(QStringLiteral("plotLegend"));
  legend_->setAlignment(Qt::AlignCenter);
  legend_->setWordWrap(true);
  legend_->setTextFormat(Qt::RichText);
  // Both on the chart's white, so that frame and chart read as one plot (also in a PNG of it).
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, Qt::white);
  p.setColor(QPalette::WindowText, QColor(60, 60, 60));
  setPalette(p);
  layout->addWidget(title_);
  layout->addWidget(legend_);
  view->setParent(this);
  layout->addWidget(view, 1);
  view->chart()->setTitle(QString());
  view->chart()->legend()->hide();
  // Without a title or legend above the plot area, the top tick label (centred on its tick) needs
  // half a line of room, or it is cut in half at the chart's edge.
  QMargins m = view->chart()->margins();
  m.setTop(view->fontMetrics().height() / 2 + 2);
  view->chart()->setMargins(m);
}

void PlotFrame::setTitle(const QString& title) {
  // The unit in brackets stays whole on a wrapped title: "… [N, Nm]", never "[N," and "Nm]".
  QString t = title;
  for (int i = t.indexOf(QLatin1Char('[')); i >= 0 && i < t.size() && t[i] != QLatin1Char(']'); ++i)
    if (t[i] == QLatin1Char(' ')) t[i] = QChar(0x00A0);
  title_->setText(t);
  keep_minimum_height();
}

void PlotFrame::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  keep_minimum_height();
}

// A splitter sizes its plots by their minimum height and knows nothing of a wrapped label's
// height for its width: the frame's minimum is kept at what its labels take at its width now,
// so a title on two lines does not squeeze the chart under its axis title.
void PlotFrame::keep_minimum_height() {
  const int w = width();
  int h = view_->minimumHeight() + layout()->contentsMargins().top() + layout()->contentsMargins().bottom();
  if (!title_->isHidden()) h += title_->heightForWidth(w);
  if (!legend_->isHidden()) h += legend_->heightForWidth(w);
  if (h != minimumHeight()) setMinimumHeight(h);
}

QString PlotFrame::title() const {
  return title_->text().replace(QChar(0x00A0), QLatin1Char(' '));
}

void PlotFrame::setLegend(const QVector<LegendEntry>& entries) {
  // One entry never breaks inside (non-breaking spaces); the gap between entries is where a line may.
  QStringList parts;
  for (const LegendEntry& e : entries)
    parts << QStringLiteral("<span style=\"color:%1\">&#9632;</span>&nbsp;%2")
                 .arg(e.color.name(), e.name.toHtmlEscaped().replace(QLatin1Char(' '), QStringLiteral("&nbsp;")));
  legend_->setText(parts.join(QStringLiteral("&nbsp;&nbsp; ")));
  legend_->setVisible(!entries.isEmpty());
  keep_minimum_height();
}

}  // namespace capek::console
