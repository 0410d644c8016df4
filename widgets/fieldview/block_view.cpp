// SPDX-License-Identifier: MIT
#include "widgets/fieldview/block_view.h"

#include <QEvent>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "widgets/export/figure_export.h"
#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/view_export.h"
#include "widgets/marker_style.h"

namespace bd {

namespace {

constexpr double kLegendHeight = 42.0;  // the descent line and the legend
constexpr double kMargin = 6.0;
constexpr double kMinLabelledCell = 30.0;  // below this the labels would overlap: tooltips only

QColor mix(QColor a, QColor b, double t) {
  return QColor::fromRgbF(a.redF() + (b.redF() - a.redF()) * t,
                          a.greenF() + (b.greenF() - a.greenF()) * t,
                          a.blueF() + (b.blueF() - a.blueF()) * t);
}

QColor gradientAt(double t) {
  const auto stops = palette::fieldStops();
  t = std::clamp(t, 0.0, 1.0);
  for (std::size_t i = 1; i < stops.size(); ++i) {
    if (t <= stops[i].first) {
      const double u = (t - stops[i - 1].first) / (stops[i].first - stops[i - 1].first);
      return mix(stops[i - 1].second, stops[i].second, u);
    }
  }
  return stops.back().second;
}

QString formatValue(double v) {
  if (!std::isfinite(v))
    return QStringLiteral("-");
  if (std::abs(v) >= 1e5)
    return QString::number(v, 'g', 3);
  return QString::number(v, 'f', 1);
}

}  // namespace

BlockView::BlockView(QWidget* parent) : QWidget(parent) {
  installExportMenu(this, QStringLiteral("blocks"),
                    [this](const QString& file) { return exportFigure(file); });
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent, false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void BlockView::setBlockLayout(const BlockLayout& layout) {
  m_layout = layout;
  m_values.assign(layout.nodeCount(), 0.0);
  m_minima.clear();
  m_unreachable.clear();
  m_highlight = 0;
  m_neighbours.clear();
  m_descentStart = 0;
  m_descent.clear();
  m_selected = 0;
  m_low = std::numeric_limits<double>::infinity();
  m_high = -std::numeric_limits<double>::infinity();
  updateGeometry();
  update();
}

void BlockView::setValues(const std::vector<double>& values) {
  m_values = values;
  m_values.resize(m_layout.nodeCount(), 0.0);
  m_minima = bd::localMinima(m_layout, m_values);
  m_descent = greedyDescent(m_layout, m_values, m_descentStart);
  // The colour range only widens while stepping, so a block keeps its colour when nothing
  // happens to it.
  for (int id = 1; id <= m_layout.nodeCount(); ++id) {
    if (!m_layout.isPassable(id) || !std::isfinite(m_values[id - 1]))
      continue;
    m_low = std::min(m_low, m_values[id - 1]);
    m_high = std::max(m_high, m_values[id - 1]);
  }
  update();
}

void BlockView::setUnreachable(const std::vector<int>& nodes) {
  m_unreachable = nodes;
  std::sort(m_unreachable.begin(), m_unreachable.end());
  update();
}

std::vector<int> BlockView::outlinedMinima() const {
  std::vector<int> out;
  for (int id : m_minima)
    if (!std::binary_search(m_unreachable.begin(), m_unreachable.end(), id))
      out.push_back(id);
  return out;
}

void BlockView::setHighlight(int block, const std::vector<int>& neighbours) {
  m_highlight = m_layout.containsNode(block) ? block : 0;
  m_neighbours = neighbours;
  update();
}

void BlockView::setDescentStart(int block) {
  m_descentStart = m_layout.containsNode(block) ? block : 0;
  m_descent = greedyDescent(m_layout, m_values, m_descentStart);
  update();
}

bool BlockView::descentTrapped() const {
  return !m_descent.empty() && m_descent.back() != m_layout.goalBlock;
}

QString BlockView::descentText() const {
  if (m_descent.empty())
    return {};
  const int steps = static_cast<int>(m_descent.size()) - 1;
  const QString count = steps == 1 ? tr("1 step") : tr("%1 steps").arg(steps);
  if (descentTrapped()) {
    return tr("Steepest descent from block %1: trapped in block %2 after %3")
        .arg(m_layout.blockOf(m_descent.front()))
        .arg(m_layout.blockOf(m_descent.back()))
        .arg(count);
  }
  return tr("Steepest descent from block %1: reaches the goal's block %2 in %3")
      .arg(m_layout.blockOf(m_descent.front()))
      .arg(m_layout.blockOf(m_descent.back()))
      .arg(count);
}

QRectF BlockView::gridArea() const {
  const double cell = cellSize();
  const double w = cell * m_layout.widthPx / std::max(1, m_layout.blockSize);
  const double h = cell * m_layout.heightPx / std::max(1, m_layout.blockSize);
  const double x = (width() - w) / 2.0;
  const double y = kMargin + (height() - kLegendHeight - 2 * kMargin - h) / 2.0;
  return {x, y, w, h};
}

double BlockView::cellSize() const {
  if (m_layout.count() == 0 || m_layout.blockSize <= 0)
    return 0.0;
  // Edge blocks may be partial: measure in block units of the full map.
  const double colsExact = static_cast<double>(m_layout.widthPx) / m_layout.blockSize;
  const double rowsExact = static_cast<double>(m_layout.heightPx) / m_layout.blockSize;
  const double w = std::max(1.0, width() - 2 * kMargin);
  const double h = std::max(1.0, height() - kLegendHeight - 2 * kMargin);
  return std::max(1.0, std::min(w / colsExact, h / rowsExact));
}

QRectF BlockView::blockRect(int id) const {
  if (!m_layout.containsNode(id))
    return {};
  const QRectF area = gridArea();
  const double scale = cellSize() / m_layout.blockSize;
  const BlockGrid::Rect r = m_layout.rect(id);
  return {area.x() + r.x0 * scale, area.y() + r.y0 * scale, (r.x1 - r.x0) * scale,
          (r.y1 - r.y0) * scale};
}

QString BlockView::exportFigure(const QString& file) {
  if (size().isEmpty() || !isVisible())
    resize(sizeHint());  // a hidden tab was never laid out
  return exportWidgetFigure(*this, file, tr("Blocks"));
}

void BlockView::setMarkers(Point2 start, Point2 goal, const Path& path) {
  m_start = start;
  m_goal = goal;
  m_path = path;
  update();
}

QPointF BlockView::toWidget(Point2 p) const {
  const QRectF area = gridArea();
  const double scale = cellSize() / std::max(1, m_layout.blockSize);
  return {area.x() + p.x * scale, area.y() + p.y * scale};
}

int BlockView::nodeAtPosition(QPointF position) const {
  const QRectF area = gridArea();
  if (m_layout.count() == 0 || !area.contains(position))
    return 0;
  const double scale = cellSize() / m_layout.blockSize;
  return m_layout.nodeAt({(position.x() - area.x()) / scale, (position.y() - area.y()) / scale});
}

QString BlockView::explanation(int id) const {
  if (!m_layout.containsNode(id) || m_values.size() < static_cast<std::size_t>(id))
    return {};
  const double value = m_values[id - 1];
  const int block = m_layout.blockOf(id);
  QString text = id == block
                     ? tr("Block %1: %2").arg(block).arg(formatValue(value))
                     : tr("Block %1, part %2: %3").arg(block).arg(id).arg(formatValue(value));
  auto enterable = [&](int n) { return m_layout.isPassable(n) || n == m_layout.goalBlock; };
  const std::vector<int> neighbours = m_layout.neighboursOf(id);
  QStringList listed;
  int lowest = 0;  // the lowest enterable neighbour
  int enterableCount = 0;
  for (int n : neighbours) {
    const double v = m_values[n - 1];
    QString entry =
        m_layout.blockOf(n) == n
            ? tr("%1 (%2)").arg(n).arg(formatValue(v))
            : tr("%1, part of %2 (%3)").arg(n).arg(m_layout.blockOf(n)).arg(formatValue(v));
    if (!enterable(n)) {
      entry += tr(" impassable");
    } else {
      ++enterableCount;
      if (!lowest || v < m_values[lowest - 1])
        lowest = n;
    }
    listed << entry;
  }
  text += QLatin1Char('\n') + (listed.isEmpty()
                                   ? tr("No neighbours.")
                                   : tr("Neighbours: %1.").arg(listed.join(QStringLiteral(", "))));
  QString verdict;
  if (id == m_layout.goalBlock) {
    verdict = tr("Not a local minimum: it is the goal's block.");
  } else if (!m_layout.isPassable(id)) {
    verdict = tr("Not a local minimum: it is impassable.");
  } else if (lowest && m_values[lowest - 1] < value) {
    verdict = tr("Not a local minimum: neighbour %1 is lower (%2 < %3).")
                  .arg(lowest)
                  .arg(formatValue(m_values[lowest - 1]))
                  .arg(formatValue(value));
  } else {
    verdict = enterableCount == 0
                  ? tr("A local minimum: it has no enterable neighbour.")
                  : tr("A local minimum: none of its %n enterable neighbour(s) is lower.", "",
                       enterableCount);
  }
  text += QLatin1Char('\n') + verdict;
  if (m_highlight == id)
    text += QLatin1Char('\n') + tr("Raised at this step.");
  return text;
}

int BlockView::blockAtPosition(QPointF position) const {
  const QRectF area = gridArea();
  if (m_layout.count() == 0 || !area.contains(position))
    return 0;
  const double scale = cellSize() / m_layout.blockSize;
  return m_layout.blockAt({(position.x() - area.x()) / scale, (position.y() - area.y()) / scale});
}

QSize BlockView::sizeHint() const {
  const int cols = std::max(1, m_layout.cols);
  const int rows = std::max(1, m_layout.rows);
  const int cell = std::clamp(700 / std::max(cols, rows), 8, 56);
  return {cols * cell + 2 * static_cast<int>(kMargin),
          rows * cell + static_cast<int>(kLegendHeight + 2 * kMargin)};
}

QSize BlockView::minimumSizeHint() const {
  return {160, 160};
}

QColor BlockView::fillFor(int id) const {
  if (!m_layout.isPassable(id))
    return palette::impassable();
  const double v = m_values[id - 1];
  if (!(m_high > m_low) || !std::isfinite(v))
    return QColor(0xf4, 0xf4, 0xf8);
  // Log position, so a raised block at 1000 does not flatten the 40..100 of the free blocks; the
  // colour is a pale tint of the field's gradient so the blue and red labels stay readable.
  const double t = std::log1p(std::max(0.0, v - m_low)) / std::log1p(m_high - m_low);
  return mix(Qt::white, gradientAt(t), 0.36);
}

void BlockView::paintEvent(QPaintEvent* /*event*/) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.fillRect(rect(), palette().color(QPalette::Base));
  if (m_layout.count() == 0) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect(), Qt::AlignCenter, tr("No blocks yet: plan a map to see them."));
    return;
  }
  const double cell = cellSize();
  const bool labelled = cell >= kMinLabelledCell;
  QFont idFont = font();
  idFont.setPixelSize(std::max(8, static_cast<int>(cell * 0.27)));
  idFont.setBold(true);
  QFont valueFont = font();
  valueFont.setPixelSize(std::max(8, static_cast<int>(cell * 0.25)));

  // Below a few pixels a block's outline would hide its colour (a 4000 x 4000 map): no outlines.
  const QPen gridPen = cell >= 6.0 ? QPen(QColor(0x9a, 0x9a, 0xa6), 1.0) : QPen(Qt::NoPen);
  for (int id = 1; id <= m_layout.count(); ++id) {
    const QRectF r = blockRect(id);
    p.setPen(gridPen);
    p.setBrush(fillFor(id));
    p.drawRect(r);
    for (int part : m_layout.partsOf(id))  // a pocket the fill cannot reach: hatched
      if (std::binary_search(m_unreachable.begin(), m_unreachable.end(), part)) {
        p.setPen(Qt::NoPen);
        p.setBrush(QBrush(palette::impassable(), Qt::BDiagPattern));
        p.drawRect(r);
        break;
      }
    if (!labelled)
      continue;
    const QRectF top(r.x(), r.y() + r.height() * 0.08, r.width(), r.height() * 0.44);
    const QRectF bottom(r.x(), r.y() + r.height() * 0.50, r.width(), r.height() * 0.42);
    p.setFont(idFont);
    p.setPen(palette::idText());
    p.drawText(top, Qt::AlignCenter, QString::number(id));
    // A block cut by a wall shows the value of each of its parts (they are separate nodes).
    const std::vector<int> parts = m_layout.partsOf(id);
    QStringList values;
    for (int part : parts)
      values << formatValue(m_values[part - 1]);
    QFont partsFont = valueFont;
    if (parts.size() > 1)
      partsFont.setPixelSize(std::max(7, static_cast<int>(cell * 0.5 / (parts.size() + 1))));
    p.setFont(partsFont);
    p.setPen(palette::valueText());
    p.drawText(bottom, Qt::AlignCenter, values.join(QStringLiteral("|")));
  }

  const double inset = std::max(1.5, cell * 0.05);
  p.setBrush(Qt::NoBrush);
  for (int id : outlinedMinima()) {
    p.setPen(QPen(palette::minimum(), std::max(2.0, cell * 0.06)));
    // Inset twice as far as the other outlines, so a minimum that is also a neighbour shows both.
    p.drawRect(
        blockRect(id).adjusted(2 * inset + 1, 2 * inset + 1, -2 * inset - 1, -2 * inset - 1));
  }
  for (int id : m_neighbours) {
    if (!m_layout.containsNode(id))
      continue;
    p.setPen(QPen(palette::neighbour(), std::max(1.5, cell * 0.05), Qt::DashLine));
    p.drawRect(blockRect(id).adjusted(inset, inset, -inset, -inset));
  }
  if (m_highlight) {
    p.setPen(QPen(palette::raised(), std::max(2.5, cell * 0.09)));
    p.drawRect(
        blockRect(m_highlight).adjusted(inset * 0.5, inset * 0.5, -inset * 0.5, -inset * 0.5));
  }
  if (m_layout.contains(m_layout.goalBlock)) {
    const QRectF g = blockRect(m_layout.goalBlock);
    p.setPen(QPen(palette::goal(), std::max(2.0, cell * 0.06)));
    p.setBrush(Qt::NoBrush);
    p.drawRect(g.adjusted(inset, inset, -inset, -inset));
  }
  for (int id : m_selected ? m_layout.neighboursOf(m_selected) : std::vector<int>{}) {
    p.setPen(QPen(palette::selected(), std::max(1.5, cell * 0.05), Qt::DotLine));
    p.setBrush(Qt::NoBrush);
    p.drawRect(blockRect(id).adjusted(inset, inset, -inset, -inset));
  }
  if (m_selected) {
    p.setPen(QPen(palette::selected(), std::max(2.5, cell * 0.08)));
    p.drawRect(blockRect(m_selected));
  }

  if (!m_descent.empty()) {
    QPolygonF line;
    const QRectF area = gridArea();
    const double scale = cellSize() / m_layout.blockSize;
    for (int id : m_descent) {  // through each node's own pixels (a cut block's part)
      const Point2 c = m_layout.centreOf(id);
      line << QPointF(area.x() + c.x * scale, area.y() + c.y * scale);
    }
    const QColor ink(0x10, 0x18, 0x3a, 200);  // the labels stay legible under it
    p.setPen(QPen(QColor(255, 255, 255, 150), std::max(4.0, cell * 0.09), Qt::SolidLine,
                  Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(ink, std::max(2.0, cell * 0.045), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setBrush(ink);
    const double dot = std::max(2.5, cell * 0.06);
    p.drawEllipse(line.front(), dot, dot);
    if (descentTrapped()) {
      const QPointF c = line.back();
      const double r = std::max(4.0, cell * 0.14);
      p.setPen(QPen(palette::minimum(), std::max(2.5, cell * 0.07), Qt::SolidLine, Qt::RoundCap));
      p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
      p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
    }
  }

  paintOverlay(p, cell);

  // Legend.
  QFont legendFont = font();
  legendFont.setPixelSize(12);
  p.setFont(legendFont);
  const QFontMetricsF fm(legendFont);
  double x = kMargin;
  double y = height() - kLegendHeight + 4;
  if (!m_descent.empty()) {
    p.setPen(descentTrapped() ? palette::minimum() : palette::reached());
    p.drawText(QPointF(x, y + 12), descentText());
  }
  y += 20;
  auto entry = [&](QColor colour, Qt::PenStyle style, bool filled, const QString& text,
                   Qt::BrushStyle fill = Qt::SolidPattern) {
    const QRectF swatch(x, y + 2, 14, 12);
    p.setPen(QPen(colour, 2.0, style));
    p.setBrush(filled ? QBrush(colour, fill) : QBrush(Qt::NoBrush));
    p.drawRect(swatch);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QPointF(x + 19, y + 12), text);
    x += 19 + fm.horizontalAdvance(text) + 14;
  };
  p.setPen(palette::idText());
  p.drawText(QPointF(x, y + 12), tr("id"));
  x += fm.horizontalAdvance(tr("id")) + 6;
  p.setPen(palette::valueText());
  p.drawText(QPointF(x, y + 12), tr("value"));
  x += fm.horizontalAdvance(tr("value")) + 14;
  entry(palette::minimum(), Qt::SolidLine, false, tr("local minimum"));
  entry(palette::raised(), Qt::SolidLine, false,
        m_highlightIsDescent ? tr("the descent's next block") : tr("raised at this step"));
  entry(palette::neighbour(), Qt::DashLine, false, tr("its neighbours"));
  entry(palette::goal(), Qt::SolidLine, false, tr("goal"));
  entry(palette::impassable(), Qt::SolidLine, true, tr("impassable"));
  if (!m_unreachable.empty())
    entry(palette::impassable(), Qt::SolidLine, true, tr("no route to the goal"),
          Qt::BDiagPattern);
}

void BlockView::paintOverlay(QPainter& p, double cell) const {
  if (m_path.size() >= 2) {
    QPolygonF line;
    for (const Point2& q : m_path)
      line << toWidget(q);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(255, 255, 255, 200), std::max(4.0, cell * 0.08), Qt::SolidLine,
                  Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(markers::pathColour(), std::max(2.0, cell * 0.04), Qt::SolidLine, Qt::RoundCap,
                  Qt::RoundJoin));
    p.drawPolyline(line);
  }
  const double radius = std::clamp(cell * 0.16, 6.0, 11.0);
  if (m_start.x >= 0 && m_start.y >= 0)
    markers::paintMarker(p, markers::Marker::Start, toWidget(m_start), radius);
  if (m_goal.x >= 0 && m_goal.y >= 0)
    markers::paintMarker(p, markers::Marker::Goal, toWidget(m_goal), radius);
}

void BlockView::mousePressEvent(QMouseEvent* event) {
  const int node = nodeAtPosition(event->position());
  if (node && event->button() == Qt::LeftButton) {
    m_selected = node == m_selected ? 0 : node;  // a second click on it clears the selection
    update();
    emit blockClicked(m_layout.blockOf(node));
    if (m_selected) {
      const QString text = explanation(m_selected);
      QToolTip::showText(event->globalPosition().toPoint(), text, this);
      emit blockExplained(m_selected, text);
    }
  }
  QWidget::mousePressEvent(event);
}

bool BlockView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int id = blockAtPosition(help->pos());
    if (!id) {
      QToolTip::hideText();
      event->ignore();
      return true;
    }
    QString text = explanation(nodeAtPosition(help->pos()));
    const std::vector<int> parts = m_layout.partsOf(id);
    if (parts.size() > 1) {
      QStringList values;
      for (int part : parts)
        values << tr("node %1: %2").arg(part).arg(formatValue(m_values[part - 1]));
      text += QLatin1Char('\n') + tr("Block %1 is cut by a wall into %2 parts: %3")
                                      .arg(id)
                                      .arg(parts.size())
                                      .arg(values.join(QStringLiteral(", ")));
    }
    QToolTip::showText(help->globalPos(), text, this);
    return true;
  }
  return QWidget::event(event);
}

void BlockView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    update();  // its texts are drawn at paint time
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
