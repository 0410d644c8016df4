// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_chart.h"

#include <qcustomplot.h>

#include <QEvent>
#include <QFontMetrics>
#include <QLocale>
#include <QPicture>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "widgets/canvas/overlay_painter.h"

namespace bd {

namespace {

constexpr double kBarWidth = 0.7;

// A rect of horizontal bars: the planners down the left axis (first at the top), the values
// along the bottom. Only the first rect names the planners; the second shares its rows.
QCPAxisRect* addRect(QCustomPlot* plot, int column, const QString& title, const QString& unit) {
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(1, column, rect);
  rect->axis(QCPAxis::atBottom)->setLabel(unit);
  QCPAxis* keys = rect->axis(QCPAxis::atLeft);
  keys->setRangeReversed(true);
  keys->grid()->setVisible(false);
  keys->setSubTicks(false);
  keys->setTickLength(0, 3);
  keys->setTickLabels(column == 0);
  QFont font = plot->font();
  font.setBold(true);
  plot->plotLayout()->addElement(0, column, new QCPTextElement(plot, title, font));
  return rect;
}

QSharedPointer<QCPAxisTickerText> labelTicker(const std::vector<CompareRow>& rows) {
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    QString label = compareEntryLabel(rows[i].entry);
    if (!rows[i].ok())
      label += QStringLiteral(" (%1)").arg(compareStatusText(rows[i].result().status));
    ticker->addTick(static_cast<double>(i + 1), label);
  }
  return ticker;
}

QCPBars* addBar(QCPAxisRect* rect, double key, double value, const CompareRow& row, double base,
                bool stale) {
  const QColor colour = stale ? staleOverlayColour(row.colour) : row.colour;
  auto* bars = new QCPBars(rect->axis(QCPAxis::atLeft), rect->axis(QCPAxis::atBottom));
  bars->setWidth(kBarWidth);
  bars->setBaseValue(base);
  bars->setPen(QPen(colour.darker(130)));
  bars->setBrush(colour);
  bars->addData(key, value);
  bars->setName(compareEntryLabel(row.entry));
  return bars;
}

// The fastest and the slowest timed run as a whisker on the median's bar.
void addRange(QCPBars* bar, const CompareRow& row) {
  auto* range = new QCPErrorBars(bar->keyAxis(), bar->valueAxis());
  range->setDataPlottable(bar);
  range->setData(QVector<double>{row.timeMs() - row.minMs()},
                 QVector<double>{row.maxMs() - row.timeMs()});
  range->setPen(QPen(QColor(40, 40, 40), 1.2));
  range->setWhiskerWidth(6);
  range->removeFromLegend();
}

}  // namespace

CompareChart::CompareChart(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_plot);
  m_plot->setObjectName(QStringLiteral("compareChartPlot"));
  m_plot->setLayoutDirection(Qt::LeftToRight);  // values to the right in every language
  connect(m_plot, &QCustomPlot::afterLayout, this, &CompareChart::fitLengthTicks);
  rebuild();
}

void CompareChart::fitLengthTicks() {
  QCPAxisRect* rect = m_plot->axisRectCount() > 0 ? m_plot->axisRect(0) : nullptr;
  if (!rect || rect->width() <= 0)
    return;
  QCPAxis* axis = rect->axis(QCPAxis::atBottom);
  const QFontMetrics metrics(axis->tickLabelFont());
  // The widest label and a gap of two digits on each side of it.
  const QString widest = QLocale().toString(std::ceil(axis->range().upper), 'f', 0);
  const int perLabel = metrics.horizontalAdvance(widest) + 4 * metrics.horizontalAdvance('0');
  axis->ticker()->setTickCount(std::clamp(rect->width() / std::max(1, perLabel), 1, 4));
}

void CompareChart::setRows(const std::vector<CompareRow>& rows) {
  m_rows = rows;
  rebuild();
}

void CompareChart::setStale(bool stale) {
  if (stale == m_stale)
    return;
  m_stale = stale;
  rebuild();
}

void CompareChart::rebuild() {
  m_plot->clearPlottables();
  m_plot->plotLayout()->clear();
  QCPAxisRect* length = addRect(m_plot, 0, tr("Path length"), tr("Length (px)"));
  QCPAxisRect* time = addRect(m_plot, 1, tr("Planning time"), tr("Time (ms, log scale)"));
  QCPAxis* timeAxis = time->axis(QCPAxis::atBottom);
  timeAxis->setScaleType(QCPAxis::stLogarithmic);
  auto logTicker = QSharedPointer<QCPAxisTickerLog>::create();
  logTicker->setTickCount(3);  // a narrow column: every other decade when they crowd
  timeAxis->setTicker(logTicker);
  timeAxis->setNumberFormat(QStringLiteral("gb"));
  const double n = static_cast<double>(m_rows.size());
  double longest = 1.0, slowest = 1.0, fastest = 1.0;
  for (const CompareRow& row : m_rows) {
    if (row.ok())
      longest = std::max(longest, row.metrics.lengthPx);
    slowest = std::max(slowest, row.timeMs());
  }
  fastest = slowest;
  for (const CompareRow& row : m_rows)
    if (row.timeMs() > 0)
      fastest = std::min(fastest, row.timeMs());
  // Log bars start a decade below the fastest plan, so the fastest still shows a bar.
  const double base = std::pow(10.0, std::floor(std::log10(fastest)) - 1.0);
  for (std::size_t i = 0; i < m_rows.size(); ++i) {
    const CompareRow& row = m_rows[i];
    const double key = static_cast<double>(i + 1);
    if (row.ok())
      addBar(length, key, row.metrics.lengthPx, row, 0.0, m_stale);
    if (row.timeMs() > 0) {  // a planner that refused at once has no time to show
      QCPBars* bar = addBar(time, key, row.timeMs(), row, base, m_stale);
      if (row.runs() > 1)
        addRange(bar, row);
    }
  }
  // The first column also holds the planners' names.
  m_plot->plotLayout()->setColumnStretchFactor(0, 1.6);
  m_plot->plotLayout()->setColumnStretchFactor(1, 1.0);
  for (QCPAxisRect* rect : {length, time}) {
    rect->axis(QCPAxis::atLeft)->setTicker(labelTicker(m_rows));
    rect->axis(QCPAxis::atLeft)->setRange(0.3, std::max(1.0, n) + 0.7);
  }
  length->axis(QCPAxis::atBottom)->setRange(0.0, longest * 1.1);
  length->axis(QCPAxis::atBottom)->ticker()->setTickCount(4);
  timeAxis->setRange(base, std::max(slowest * 2.0, base * 10.0));
  m_plot->replot();
}

std::vector<CompareChart::Bar> CompareChart::bars() const {
  std::vector<Bar> result(m_rows.size());
  QCPAxisRect* lengthRect = m_plot->axisRectCount() > 0 ? m_plot->axisRect(0) : nullptr;
  for (int i = 0; i < m_plot->plottableCount(); ++i) {
    auto* bars = qobject_cast<QCPBars*>(m_plot->plottable(i));
    if (!bars || bars->data()->isEmpty())
      continue;
    const QCPBarsData& d = *bars->data()->constBegin();
    const auto index = static_cast<std::size_t>(std::lround(d.key) - 1);
    if (index >= result.size())
      continue;
    Bar& bar = result[index];
    bar.colour = bars->brush().color();
    bar.label = bars->keyAxis()->ticker().dynamicCast<QCPAxisTickerText>()->ticks().value(d.key);
    if (bars->keyAxis()->axisRect() == lengthRect)
      bar.lengthPx = d.value;
    else
      bar.timeMs = d.value;
  }
  return result;
}

void CompareChart::paint(QPainter& painter, const QRectF& target) const {
  const int w = std::max(1, static_cast<int>(std::lround(target.width())));
  const int h = std::max(1, static_cast<int>(std::lround(target.height())));
  QPicture picture;
  {
    QCPPainter recorder(&picture);
    m_plot->toPainter(&recorder, w, h);
  }
  painter.save();
  painter.translate(target.topLeft());
  painter.scale(target.width() / w, target.height() / h);
  painter.drawPicture(0, 0, picture);
  painter.restore();
}

void CompareChart::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    rebuild();
  QWidget::changeEvent(event);
}

}  // namespace bd
