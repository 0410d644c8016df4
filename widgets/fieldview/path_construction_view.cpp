// SPDX-License-Identifier: MIT
#include "widgets/fieldview/path_construction_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>

#include "widgets/fieldview/field_palette.h"
#include "widgets/marker_style.h"

namespace bd {

namespace {

const QColor kDetour(235, 60, 150);
const QColor kChosen(20, 160, 120);
const QColor kWindow(245, 140, 20);
const QColor kExpanded(245, 140, 20, 90);
const QColor kSight(20, 20, 20);

// The polyline before the detours: start, the points chosen in the first `searches` blocks.
Path joinedSoFar(const ConstructionRecord& record, int searches) {
  Path path;
  if (record.joined.empty())
    return path;
  path.push_back(record.joined.front());
  const Path chosen = chosenPoints(record, searches);
  path.insert(path.end(), chosen.begin(), chosen.end());
  return path;
}

}  // namespace

PathConstructionState constructionStateAt(const ConstructionRecord& record,
                                          const ConstructionStep& step) {
  PathConstructionState s;
  const int allSearches = static_cast<int>(record.searches.size());
  switch (step.stage) {
    case ConstructionStage::Descent:
      break;
    case ConstructionStage::Search: {
      s.chosen = chosenPoints(record, step.item);
      s.path = joinedSoFar(record, step.item);
      const auto& rounds = record.searches[step.item].history.rounds;
      if (!rounds.empty())  // the block's best so far, joined on as a candidate
        s.path.push_back(rounds[std::min<std::size_t>(step.sub, rounds.size() - 1)].best);
      break;
    }
    case ConstructionStage::Detour: {
      s.chosen = chosenPoints(record, allSearches);
      const DetourRecord& d = record.detours[step.item];
      const bool last = step.sub + 1 >= static_cast<int>(d.windows.size());
      s.path = pathAfterDetours(record, last ? step.item + 1 : step.item);
      if (!d.windows.empty()) {
        const DetourWindow& w = d.windows[std::min<std::size_t>(step.sub, d.windows.size() - 1)];
        s.window = w.window;
        s.expanded = w.expanded;
      }
      if (last && !d.keptStraight)
        s.detour = d.detour;
      break;
    }
    case ConstructionStage::Shortcut:
      s.chosen = chosenPoints(record, allSearches);
      s.path = pathAfterShortcuts(record, step.item + 1);
      s.drop = record.shortcuts[step.item];
      break;
    case ConstructionStage::Taut:
      s.chosen = chosenPoints(record, allSearches);
      s.path = record.taut.after;
      s.slack = record.taut.before;
      break;
  }
  return s;
}

PathConstructionView::PathConstructionView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);             // the dock's splitter moves freely (#26)
  setLayoutDirection(Qt::LeftToRight);  // a map: x to the right in every language
}

void PathConstructionView::setMap(const Grid2D<std::uint8_t>& obstacles, Point2 start,
                                  Point2 goal) {
  m_width = obstacles.width();
  m_height = obstacles.height();
  m_obstacles = QImage(std::max(1, m_width), std::max(1, m_height), QImage::Format_RGB32);
  m_obstacles.fill(Qt::white);
  for (int y = 0; y < m_height; ++y) {
    auto* line = reinterpret_cast<QRgb*>(m_obstacles.scanLine(y));
    for (int x = 0; x < m_width; ++x)
      if (obstacles(x, y))
        line[x] = palette::obstacle().rgb();
  }
  m_start = start;
  m_goal = goal;
  update();
}

void PathConstructionView::setState(const PathConstructionState& state) {
  m_state = state;
  m_expanded = QImage();
  if (!state.expanded.empty() && m_width > 0 && m_height > 0) {
    m_expanded = QImage(m_width, m_height, QImage::Format_ARGB32_Premultiplied);
    m_expanded.fill(Qt::transparent);
    for (const Cell& c : state.expanded)
      if (c.col >= 0 && c.row >= 0 && c.col < m_width && c.row < m_height)
        m_expanded.setPixelColor(c.col, c.row, kExpanded);
  }
  update();
}

QRectF PathConstructionView::mapArea() const {
  if (m_width <= 0 || m_height <= 0)
    return {};
  const double scale = std::min((width() - 8.0) / m_width, (height() - 8.0) / m_height);
  const QSizeF size(m_width * scale, m_height * scale);
  return QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
}

QPointF PathConstructionView::toWidget(Point2 p) const {
  const QRectF area = mapArea();
  if (area.isEmpty())
    return {};
  return {area.left() + p.x * area.width() / m_width, area.top() + p.y * area.height() / m_height};
}

void PathConstructionView::paintPath(QPainter& painter, const Path& path, const QColor& colour,
                                     double width) const {
  if (path.size() < 2)
    return;
  QPainterPath line(toWidget(path.front()));
  for (std::size_t i = 1; i < path.size(); ++i)
    line.lineTo(toWidget(path[i]));
  painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(line);
}

void PathConstructionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QRectF area = mapArea();
  if (area.isEmpty())
    return;
  painter.drawImage(area, m_obstacles);
  if (!m_expanded.isNull())
    painter.drawImage(area, m_expanded);
  painter.setRenderHint(QPainter::Antialiasing);
  if (m_state.window) {
    const CellWindow& w = *m_state.window;
    painter.setPen(QPen(kWindow, 2, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRectF(toWidget({double(w.x0), double(w.y0)}),
                            toWidget({double(w.x1), double(w.y1)})));
  }
  if (m_state.slack.size() >= 2) {  // the path before the taut step, dashed under the new one
    QPainterPath slack(toWidget(m_state.slack.front()));
    for (std::size_t i = 1; i < m_state.slack.size(); ++i)
      slack.lineTo(toWidget(m_state.slack[i]));
    painter.setPen(QPen(kSight, 1.5, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(slack);
  }
  paintPath(painter, m_state.path, markers::pathColour(), 2.0);
  paintPath(painter, m_state.detour, kDetour, 3.0);
  painter.setPen(QPen(Qt::white, 1));
  painter.setBrush(kChosen);
  for (const Point2& p : m_state.chosen)
    painter.drawEllipse(toWidget(p), 4, 4);
  if (m_state.drop) {
    painter.setPen(QPen(kSight, 1.5, Qt::DashLine));
    painter.drawLine(toWidget(m_state.drop->from), toWidget(m_state.drop->to));
    const QPointF c = toWidget(m_state.drop->dropped);
    painter.setPen(QPen(kDetour, 2.5));
    painter.drawLine(c + QPointF(-6, -6), c + QPointF(6, 6));
    painter.drawLine(c + QPointF(-6, 6), c + QPointF(6, -6));
  }
  for (const auto& [p, kind] : {std::pair{m_start, markers::Marker::Start},
                                std::pair{m_goal, markers::Marker::Goal}})
    if (p.x >= 0 && p.y >= 0)
      markers::paintMarker(painter, kind, toWidget(p), 8.0);
}

}  // namespace bd
