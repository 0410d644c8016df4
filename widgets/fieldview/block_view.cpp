// SPDX-License-Identifier: MIT
#include "widgets/fieldview/block_view.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "widgets/common/text_numbers.h"
#include "widgets/export/figure_export.h"
#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/view_export.h"
#include "widgets/marker_style.h"

namespace bd {

namespace {

constexpr double kDescentLine = 20.0;  // the descent's sentence above the legend's rows
constexpr double kLegendRow = 18.0;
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

// A value in the sentences (explanations, tooltips, the descent line), in the language's digits
// as the step texts have them; the grid's own labels are the figure's, as drawn (formatValue).
QString sentenceValue(double v) {
  if (!std::isfinite(v))
    return QStringLiteral("-");
  if (std::abs(v) >= 1e5)
    return textLocale().toString(v, 'g', 3);
  return textValue(v);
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
  const QString count = steps == 1 ? tr("1 step") : tr("%1 steps").arg(textNumber(steps));
  const QString from = textNumber(m_layout.blockOf(m_descent.front()));
  const QString to = textNumber(m_layout.blockOf(m_descent.back()));
  if (descentTrapped())
    return tr("Steepest descent from block %1: trapped in block %2 after %3").arg(from, to, count);
  return tr("Steepest descent from block %1: reaches the goal's block %2 in %3")
      .arg(from, to, count);
}

QRectF BlockView::gridArea() const {
  const double cell = cellSize();
  const double w = cell * m_layout.widthPx / std::max(1, m_layout.blockSize);
  const double h = cell * m_layout.heightPx / std::max(1, m_layout.blockSize);
  const double x = (width() - w) / 2.0;
  const double y = kMargin + (height() - legendHeight() - 2 * kMargin - h) / 2.0;
  return {x, y, w, h};
}

double BlockView::cellSize() const {
  if (m_layout.count() == 0 || m_layout.blockSize <= 0)
    return 0.0;
  // Edge blocks may be partial: measure in block units of the full map.
  const double colsExact = static_cast<double>(m_layout.widthPx) / m_layout.blockSize;
  const double rowsExact = static_cast<double>(m_layout.heightPx) / m_layout.blockSize;
  const double w = std::max(1.0, width() - 2 * kMargin);
  const double h = std::max(1.0, height() - legendHeight() - 2 * kMargin);
  // No floor of a whole pixel: 400 rows of blocks (the warehouse) in a 300 px view stay inside it
  // at 0.75 px a block instead of running off its top and bottom (#26: the top was clipped).
  return std::max(0.01, std::min(w / colsExact, h / rowsExact));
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
  QString text = id == block ? tr("Block %1: %2").arg(textNumber(block), sentenceValue(value))
                             : tr("Block %1, part %2: %3")
                                   .arg(textNumber(block), textNumber(id), sentenceValue(value));
  auto enterable = [&](int n) { return m_layout.isPassable(n) || n == m_layout.goalBlock; };
  const std::vector<int> neighbours = m_layout.neighboursOf(id);
  QStringList listed;
  int lowest = 0;  // the lowest enterable neighbour
  int enterableCount = 0;
  for (int n : neighbours) {
    const double v = m_values[n - 1];
    QString entry =
        m_layout.blockOf(n) == n
            ? tr("%1 (%2)").arg(textNumber(n), sentenceValue(v))
            : tr("%1, part of %2 (%3)")
                  .arg(textNumber(n), textNumber(m_layout.blockOf(n)), sentenceValue(v));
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
    verdict =
        tr("Not a local minimum: neighbour %1 is lower (%2 < %3).")
            .arg(textNumber(lowest), sentenceValue(m_values[lowest - 1]), sentenceValue(value));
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
          rows * cell + static_cast<int>(kDescentLine + 2 * kLegendRow + 4 + 2 * kMargin)};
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
  // Bottom to top: what the values sit on, the lines and markers, the values (haloed, so the
  // lines never cover them, #26), the outlines at the blocks' edges, the legend.
  const double cell = cellSize();
  paintBlocks(p, cell);
  paintLines(p, cell);
  if (cell >= kMinLabelledCell)
    paintLabels(p, cell);
  paintOutlines(p, cell);
  paintLegend(p);
}

void BlockView::paintBlocks(QPainter& p, double cell) const {
  // Below a few pixels a block's outline would hide its colour (a 4000 x 4000 map): no outlines.
  const QPen gridPen = cell >= 6.0 ? QPen(QColor(0x9a, 0x9a, 0xa6), 1.0) : QPen(Qt::NoPen);
  // The blocks with a pocket the fill cannot reach (hatched), found from the unreachable nodes:
  // asking each block for its parts scans every part node (the warehouse's Blocks view spent 13 %
  // of an exported frame there).
  std::vector<char> hatched(static_cast<std::size_t>(m_layout.count()) + 1, 0);
  for (int node : m_unreachable)
    if (m_layout.containsNode(node))
      hatched[static_cast<std::size_t>(m_layout.blockOf(node))] = 1;
  for (int id = 1; id <= m_layout.count(); ++id) {
    const QRectF r = blockRect(id);
    p.setPen(gridPen);
    p.setBrush(fillFor(id));
    p.drawRect(r);
    if (hatched[static_cast<std::size_t>(id)]) {
      p.setPen(Qt::NoPen);
      p.setBrush(QBrush(palette::impassable(), Qt::BDiagPattern));
      p.drawRect(r);
    }
  }
}

// The path, the descent and the start and goal: thin and translucent, under the values.
void BlockView::paintLines(QPainter& p, double cell) const {
  p.setBrush(Qt::NoBrush);
  if (m_path.size() >= 2) {
    QPolygonF line;
    for (const Point2& q : m_path)
      line << toWidget(q);
    p.setPen(QPen(QColor(255, 255, 255, 140), std::max(3.0, cell * 0.06), Qt::SolidLine,
                  Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(
        QPen(pathInk(), std::max(2.0, cell * 0.035), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
  }
  if (!m_descent.empty()) {
    QPolygonF line;
    for (int id : m_descent)  // through each node's own pixels (a cut block's part)
      line << toWidget(m_layout.centreOf(id));
    p.setPen(QPen(QColor(255, 255, 255, 120), std::max(3.0, cell * 0.07), Qt::SolidLine,
                  Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(descentInk(), std::max(1.5, cell * 0.035), Qt::SolidLine, Qt::RoundCap,
                  Qt::RoundJoin));
    p.drawPolyline(line);
    p.setBrush(descentInk());
    const double dot = std::max(2.5, cell * 0.05);
    p.drawEllipse(line.front(), dot, dot);
    if (descentTrapped()) {
      const QPointF c = line.back();
      const double r = std::max(4.0, cell * 0.14);
      p.setPen(QPen(palette::minimum(), std::max(2.5, cell * 0.06), Qt::SolidLine, Qt::RoundCap));
      p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
      p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
    }
  }
  const double radius = std::clamp(cell * 0.14, 5.0, 10.0);
  if (m_start.x >= 0 && m_start.y >= 0)
    markers::paintMarker(p, markers::Marker::Start, toWidget(m_start), radius);
  if (m_goal.x >= 0 && m_goal.y >= 0)
    markers::paintMarker(p, markers::Marker::Goal, toWidget(m_goal), radius);
}

// Each block's id (blue) and value (red), with a white halo that keeps them legible over the
// lines and markers.
void BlockView::paintLabels(QPainter& p, double cell) const {
  QFont idFont = font();
  idFont.setPixelSize(std::max(8, static_cast<int>(cell * 0.27)));
  idFont.setBold(true);
  QFont valueFont = font();
  valueFont.setPixelSize(std::max(8, static_cast<int>(cell * 0.25)));
  // The halo is the text drawn white around it, so an SVG export keeps the labels as text.
  const double h = std::max(1.0, cell * 0.025);
  const QPointF around[] = {{-h, 0}, {h, 0}, {0, -h}, {0, h}, {-h, -h}, {h, h}, {-h, h}, {h, -h}};
  auto haloText = [&](const QRectF& box, const QFont& f, QColor colour, const QString& text) {
    p.setFont(f);
    p.setPen(QColor(255, 255, 255, 235));
    for (const QPointF& d : around)
      p.drawText(box.translated(d), Qt::AlignCenter, text);
    p.setPen(colour);
    p.drawText(box, Qt::AlignCenter, text);
  };
  for (int id = 1; id <= m_layout.count(); ++id) {
    const QRectF r = blockRect(id);
    const QRectF top(r.x(), r.y() + r.height() * 0.08, r.width(), r.height() * 0.44);
    const QRectF bottom(r.x(), r.y() + r.height() * 0.50, r.width(), r.height() * 0.42);
    haloText(top, idFont, palette::idText(), QString::number(id));
    // A block cut by a wall shows the value of each of its parts (they are separate nodes).
    const std::vector<int> parts = m_layout.partsOf(id);
    QStringList values;
    for (int part : parts)
      values << formatValue(m_values[part - 1]);
    QFont partsFont = valueFont;
    if (parts.size() > 1)
      partsFont.setPixelSize(std::max(7, static_cast<int>(cell * 0.5 / (parts.size() + 1))));
    haloText(bottom, partsFont, palette::valueText(), values.join(QStringLiteral("|")));
  }
}

void BlockView::paintOutlines(QPainter& p, double cell) const {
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
    // The goal's red is the minima's: its outline is dash-dotted, so the two never read alike.
    p.setPen(QPen(palette::goal(), std::max(2.0, cell * 0.06), Qt::DashDotLine));
    p.drawRect(blockRect(m_layout.goalBlock).adjusted(inset, inset, -inset, -inset));
  }
  for (int id : m_selected ? m_layout.neighboursOf(m_selected) : std::vector<int>{}) {
    p.setPen(QPen(palette::selected(), std::max(1.5, cell * 0.05), Qt::DotLine));
    p.drawRect(blockRect(id).adjusted(inset, inset, -inset, -inset));
  }
  if (m_selected) {
    p.setPen(QPen(palette::selected(), std::max(2.5, cell * 0.08)));
    p.drawRect(blockRect(m_selected));
  }
}

QColor BlockView::pathInk() {
  return markers::pathColour();  // thin, on a translucent casing, under the haloed values
}

QColor BlockView::descentInk() {
  return QColor(0x10, 0x18, 0x3a, 160);
}

QFont BlockView::legendFont() const {
  QFont f = font();
  f.setPixelSize(12);
  return f;
}

// The legend's entries for what is drawn now, in reading order.
std::vector<BlockView::LegendEntry> BlockView::legendEntries() const {
  using K = LegendEntry::Kind;
  std::vector<LegendEntry> out;
  out.push_back({K::Text, palette::idText(), Qt::SolidLine, tr("id")});
  out.push_back({K::Text, palette::valueText(), Qt::SolidLine, tr("value")});
  out.push_back({K::Outline, palette::minimum(), Qt::SolidLine, tr("local minimum")});
  out.push_back({K::Outline, palette::goal(), Qt::DashDotLine, tr("the goal's block")});
  out.push_back(
      {K::Outline, palette::raised(), Qt::SolidLine,
       m_highlightIsDescent ? tr("the descent's next block") : tr("raised at this step")});
  out.push_back({K::Outline, palette::neighbour(), Qt::DashLine, tr("its neighbours")});
  out.push_back({K::Filled, palette::impassable(), Qt::SolidLine, tr("impassable")});
  if (!m_unreachable.empty())
    out.push_back({K::Hatched, palette::impassable(), Qt::SolidLine, tr("no route to the goal")});
  if (!m_descent.empty())
    out.push_back({K::Line, descentInk(), Qt::SolidLine, tr("steepest block descent")});
  if (m_path.size() >= 2)
    out.push_back({K::Line, pathInk(), Qt::SolidLine, tr("planned path")});
  return out;
}

// Lays the legend out in rows that fit `width`; returns each entry's top left (relative to the
// legend's) and the legend's height through `height`.
std::vector<QPointF> BlockView::legendLayout(double width, double* height) const {
  const QFontMetricsF fm(legendFont());
  std::vector<QPointF> at;
  double x = 0.0, y = kDescentLine;
  for (const LegendEntry& e : legendEntries()) {
    const double w =
        (e.kind == LegendEntry::Kind::Text ? 0.0 : 19.0) + fm.horizontalAdvance(e.text) + 14.0;
    if (x > 0.0 && x + w > width) {
      x = 0.0;
      y += kLegendRow;
    }
    at.emplace_back(x, y);
    x += w;
  }
  *height = y + kLegendRow + 4.0;
  return at;
}

QStringList BlockView::legendTexts() const {
  QStringList out;
  for (const LegendEntry& e : legendEntries())
    out << e.text;
  return out;
}

double BlockView::legendHeight() const {
  // Asked for by every blockRect(): measured again only when what it lists or the width changes.
  const LegendKey key{width(),
                      m_descent.empty(),
                      m_path.size() >= 2,
                      m_unreachable.empty(),
                      m_highlightIsDescent,
                      m_legendGeneration};
  if (!(key == m_legendKey)) {
    legendLayout(std::max(1.0, width() - 2 * kMargin), &m_legendHeight);
    m_legendKey = key;
  }
  return m_legendHeight;
}

void BlockView::paintLegend(QPainter& p) const {
  p.setFont(legendFont());
  double h = 0.0;
  const std::vector<QPointF> at = legendLayout(std::max(1.0, width() - 2 * kMargin), &h);
  const QPointF origin(kMargin, height() - h);
  if (!m_descent.empty()) {
    p.setPen(descentTrapped() ? palette::minimum() : palette::reached());
    p.drawText(origin + QPointF(0, 12), descentText());
  }
  const std::vector<LegendEntry> entries = legendEntries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const QPointF o = origin + at[i];
    if (e.kind == LegendEntry::Kind::Text) {
      p.setPen(e.colour);
      p.drawText(o + QPointF(0, 12), e.text);
      continue;
    }
    const QRectF swatch(o.x(), o.y() + 2, 14, 12);
    p.setBrush(Qt::NoBrush);
    switch (e.kind) {
      case LegendEntry::Kind::Line:
        p.setPen(QPen(e.colour, 2.5, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(swatch.left(), swatch.center().y()),
                   QPointF(swatch.right(), swatch.center().y()));
        break;
      case LegendEntry::Kind::Filled:
        p.setPen(QPen(e.colour, 2.0));
        p.setBrush(e.colour);
        p.drawRect(swatch);
        break;
      case LegendEntry::Kind::Hatched:
        p.setPen(QPen(e.colour, 1.0));
        p.setBrush(QBrush(e.colour, Qt::BDiagPattern));
        p.drawRect(swatch);
        break;
      default:
        p.setPen(QPen(e.colour, 2.0, e.style));
        p.drawRect(swatch);
        break;
    }
    p.setPen(palette().color(QPalette::Text));
    p.drawText(o + QPointF(19, 12), e.text);
  }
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
        values << tr("node %1: %2").arg(textNumber(part), sentenceValue(m_values[part - 1]));
      text +=
          QLatin1Char('\n') + tr("Block %1 is cut by a wall into %2 parts: %3")
                                  .arg(textNumber(id), textNumber(static_cast<int>(parts.size())),
                                       values.join(QStringLiteral(", ")));
    }
    QToolTip::showText(help->globalPos(), text, this);
    return true;
  }
  return QWidget::event(event);
}

void BlockView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    ++m_legendGeneration;  // the legend's texts, measured again
    update();              // its texts are drawn at paint time
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
