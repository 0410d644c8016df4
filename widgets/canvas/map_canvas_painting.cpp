// SPDX-License-Identifier: MIT
// MapCanvas: painting the scene, on screen and into exports: the map, the inflation overlay, the
// grids, the plan's path (only what is in view), the overlay paths and their legend, the markers,
// the robot with its trail and current waypoint, and the failure banner.
#include <QPainter>
#include <QPainterPath>
#include <QPaintEvent>
#include <algorithm>
#include <cmath>

#include "widgets/canvas/canvas_style.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/canvas/overlay_painter.h"
#include "widgets/document/map_document.h"
#include "widgets/marker_style.h"
#include "widgets/planning/plan_summary.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

using namespace canvas_style;

namespace {

const QColor kStraight(25, 110, 235);
const QColor kDetour(235, 60, 150);
const QColor kKeyPoint(20, 160, 120);
const QColor kGoal = markers::goalColour();  // the trap's cross
const QColor kRobot(245, 140, 20);
const QColor kTrail(245, 120, 0);
const QColor kMissionCurrent(250, 200, 0);
// A stale plan (issue #26): one neutral grey, dashed, for every part of it.
const QColor kStale(128, 128, 128);
const QColor kNarrow(240, 90, 0);  // the narrowest passage of a too-narrow plan

}  // namespace

void MapCanvas::paintEvent(QPaintEvent* event) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(92, 96, 104));
  painter.save();
  painter.translate(m_offset);
  painter.scale(m_zoom, m_zoom);
  const OccupancyGrid& map = m_document->map();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(QRectF(0, 0, map.width(), map.height()), m_image);
  paintInflation(painter);
  painter.restore();
  painter.drawImage(QPoint(0, 0), gridOverlay());
  painter.save();
  painter.translate(m_offset);
  painter.scale(m_zoom, m_zoom);
  painter.setRenderHint(QPainter::Antialiasing, true);
  paintPath(painter, m_zoom, visibleMap(event->rect()));
  paintNarrowest(painter, m_zoom);
  paintOverlayPaths(painter, m_overlays, m_zoom);
  paintMarkers(painter, m_zoom);
  paintRobot(painter, m_zoom);
  if (m_tool) {
    painter.setRenderHint(QPainter::Antialiasing, false);
    m_tool->paintPreview(painter);
  }
  painter.restore();
  paintOverlayLegend(painter, m_overlays, rect(),
                     QRectF(m_offset, QSizeF(map.width() * m_zoom, map.height() * m_zoom)), m_zoom);
  paintFailure(painter, rect());
}

void MapCanvas::renderScene(QPainter& painter, const QRectF& target) const {
  const OccupancyGrid& map = m_document->map();
  const double scale = std::min(target.width() / map.width(), target.height() / map.height());
  painter.save();
  const QPointF corner = target.topLeft() + QPointF((target.width() - map.width() * scale) / 2,
                                                    (target.height() - map.height() * scale) / 2);
  painter.translate(corner);
  painter.scale(scale, scale);
  paintScene(painter, scale, QRectF(0, 0, map.width(), map.height()));
  painter.restore();
  paintOverlayLegend(painter, m_overlays, target,
                     QRectF(corner, QSizeF(map.width() * scale, map.height() * scale)), scale);
  paintFailure(painter, target);
}

void MapCanvas::paintScene(QPainter& painter, double scale, const QRectF& visibleMap) const {
  const OccupancyGrid& map = m_document->map();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(QRectF(0, 0, map.width(), map.height()), m_image);
  paintInflation(painter);
  if (m_pixelGrid && scale >= 8)
    paintGrid(painter, 1, kPixelGridColour, visibleMap);
  const int block = m_document->blockSize();
  if (m_blockGrid && scale * block >= 4)
    paintGrid(painter, block, kBlockGridColour, visibleMap);
  painter.setRenderHint(QPainter::Antialiasing, true);
  paintPath(painter, scale, visibleMap);
  paintNarrowest(painter, scale);
  paintOverlayPaths(painter, m_overlays, scale);
  paintMarkers(painter, scale);
  paintRobot(painter, scale);
}

void MapCanvas::paintPath(QPainter& painter, double scale, const QRectF& visibleMap) const {
  if (!m_plan)
    return;
  const Result& result = m_plan->result;
  const Path& path = result.path;
  const double width = std::max(2.0, std::min(4.0, scale * 0.6));
  // Issue #13: a detour on a big map has thousands of points; draw only those in view, each run of
  // one kind as one polyline.
  const QRectF view = visibleMap.adjusted(-8 / scale, -8 / scale, 8 / scale, 8 / scale);
  auto inView = [&](std::size_t i) {
    const QRectF box = QRectF(QPointF(path[i - 1].x, path[i - 1].y), QPointF(path[i].x, path[i].y))
                           .normalized()
                           .adjusted(-0.5, -0.5, 0.5, 0.5);
    return box.intersects(view);
  };
  QPolygonF run;
  bool runDetour = false;
  const bool stale = m_planStale;
  auto flush = [&] {
    if (run.size() >= 2) {
      QPen pen(stale ? kStale : runDetour ? kDetour : kStraight, width / scale);
      pen.setCapStyle(stale ? Qt::FlatCap : Qt::RoundCap);
      pen.setJoinStyle(Qt::RoundJoin);
      if (stale)
        pen.setDashPattern({3.0, 2.5});  // in pen widths
      painter.setPen(pen);
      painter.setBrush(Qt::NoBrush);
      painter.drawPolyline(run);
    }
    run.clear();
  };
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool detour =
        i - 1 < result.segmentKinds.size() && result.segmentKinds[i - 1] == SegmentKind::Detour;
    if (!inView(i) || detour != runDetour)
      flush();
    if (!inView(i))
      continue;
    runDetour = detour;
    if (run.isEmpty())
      run << QPointF(path[i - 1].x, path[i - 1].y);
    run << QPointF(path[i].x, path[i].y);
  }
  flush();
  painter.setPen(Qt::NoPen);
  painter.setBrush(stale ? kStale : kStraight.darker(140));
  const double dot = 2.2 / scale;
  for (const Point2& p : path)
    if (view.contains(QPointF(p.x, p.y)))
      painter.drawEllipse(QPointF(p.x, p.y), dot, dot);
  // The point chosen inside each block: a small diamond.
  painter.setPen(QPen(Qt::white, 1.0 / scale));
  painter.setBrush(stale ? kStale : kKeyPoint);
  const double k = 5.0 / scale;
  for (const Point2& p : result.keyPoints) {
    QPolygonF diamond;
    diamond << QPointF(p.x, p.y - k) << QPointF(p.x + k, p.y) << QPointF(p.x, p.y + k)
            << QPointF(p.x - k, p.y);
    painter.drawPolygon(diamond);
  }
  if (result.trap) {
    const double t = 7.0 / scale;
    painter.setPen(QPen(stale ? kStale : kGoal, 3.0 / scale));
    const QPointF c(result.trap->x, result.trap->y);
    painter.drawLine(c + QPointF(-t, -t), c + QPointF(t, t));
    painter.drawLine(c + QPointF(-t, t), c + QPointF(t, -t));
  }
}

void MapCanvas::paintMarkers(QPainter& painter, double scale) const {
  // The markers keep their screen size at every zoom (widgets/marker_style.h: every view's).
  auto marker = [&](Point2 p, markers::Marker kind) {
    painter.save();
    painter.translate(p.x, p.y);
    painter.scale(1.0 / scale, 1.0 / scale);
    markers::paintMarker(painter, kind, QPointF(0, 0), kMarkerRadius);
    painter.restore();
  };
  marker(m_document->start(), markers::Marker::Start);
  marker(m_document->goal(), markers::Marker::Goal);
}

void MapCanvas::paintRobot(QPainter& painter, double scale) const {
  const OccupancyGrid& map = m_document->map();
  const auto pixel = [&](Point2 world) {
    const Point2 p = map.toPixel(world);
    return QPointF(p.x, p.y);
  };
  QPen trailPen(kTrail, 2.5 / scale);
  trailPen.setJoinStyle(Qt::RoundJoin);
  painter.setPen(trailPen);
  painter.setBrush(Qt::NoBrush);
  std::size_t from = 0;  // each piece of the trail a line of its own, never joined to the next
  for (std::size_t k = 0; k <= m_trailBreaks.size(); ++k) {
    const std::size_t to = k < m_trailBreaks.size() ? m_trailBreaks[k] : m_trail.size();
    if (to >= from + 2) {
      QPolygonF line;
      line.reserve(static_cast<int>(to - from));
      for (std::size_t i = from; i < to; ++i)
        line << pixel(m_trail[i]);
      painter.drawPolyline(line);
    }
    from = to;
  }
  if (m_missionCurrent >= 0 && m_missionCurrent < static_cast<int>(m_missionPath.size())) {
    const Point2& w = m_missionPath[m_missionCurrent];
    painter.setPen(QPen(kMissionCurrent, 3.0 / scale));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(QPointF(w.x, w.y), 7.0 / scale, 7.0 / scale);
  }
  if (!m_robotPose)
    return;
  // The footprint at its size on the map (at least a few screen pixels), a nose towards the
  // heading; the heading goes through toPixel too, so the map's yaw and y-down axis are honoured.
  const QPointF centre = pixel({m_robotPose->x, m_robotPose->y});
  const double r = std::max(6.0 / scale, m_robotFootprint / map.resolution());
  const double step = r * map.resolution();
  const QPointF ahead = pixel({m_robotPose->x + step * std::cos(m_robotPose->theta),
                               m_robotPose->y + step * std::sin(m_robotPose->theta)});
  QPointF dir = ahead - centre;
  const double len = std::hypot(dir.x(), dir.y());
  dir = len > 0 ? dir / len : QPointF(1, 0);
  const QPointF side(-dir.y(), dir.x());
  painter.setPen(QPen(Qt::black, 1.5 / scale));
  painter.setBrush(QColor(kRobot.red(), kRobot.green(), kRobot.blue(), 190));
  painter.drawEllipse(centre, r, r);
  QPolygonF nose;
  nose << centre + dir * r * 1.35 << centre + side * r * 0.55 << centre - side * r * 0.55;
  painter.setBrush(kRobot.darker(150));
  painter.drawPolygon(nose);
}

MapCanvas::Banner MapCanvas::failureBanner(const QRectF& area) const {
  Banner banner;
  banner.background = QColor(190, 30, 30, 225);
  if (m_plan && !m_plan->result.ok() && m_plan->result.status != PlanStatus::Cancelled)
    banner.text = failureText(*m_plan);
  else if (m_plan && m_plan->result.status == PlanStatus::Cancelled) {
    banner.text = tr("Plan cancelled");
    banner.background = QColor(110, 110, 110, 225);
  }
  if (banner.text.isEmpty())
    return banner;
  if (m_planStale)  // said of a map that has changed since: greyed as the stale path is
    banner.background = QColor(110, 110, 110, 225);
  banner.font = font();
  banner.font.setPixelSize(15);
  banner.font.setBold(true);
  const QFontMetrics metrics(banner.font);
  const QRect textRect = metrics.boundingRect(QRect(0, 0, int(area.width()) - 40, 200),
                                              Qt::AlignCenter | Qt::TextWordWrap, banner.text);
  banner.box = QRectF(0, 0, textRect.width() + 24, textRect.height() + 14);
  banner.box.moveCenter(QPointF(area.center().x(), area.top() + 14 + banner.box.height() / 2));
  return banner;
}

void MapCanvas::paintFailure(QPainter& painter, const QRectF& area) const {
  const Banner banner = failureBanner(area);
  if (banner.text.isEmpty())
    return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setFont(banner.font);
  painter.setPen(Qt::NoPen);
  painter.setBrush(banner.background);
  painter.drawRoundedRect(banner.box, 6, 6);
  painter.setPen(Qt::white);
  painter.drawText(banner.box, Qt::AlignCenter | Qt::TextWordWrap, banner.text);
  painter.restore();
}

void MapCanvas::paintNarrowest(QPainter& painter, double scale) const {
  if (!m_plan || m_planStale || m_plan->result.status != PlanStatus::TooNarrow ||
      !m_plan->result.narrowest || !m_plan->problem.map)
    return;
  const NarrowPassage& narrow = *m_plan->result.narrowest;
  const QPointF c(narrow.where.x, narrow.where.y);
  const double needed = neededWidthMetres(*m_plan) / m_plan->problem.map->resolution();
  painter.save();
  painter.setBrush(Qt::NoBrush);
  if (needed > 0) {  // the robot's width, dashed: it does not fit in the ring inside
    QPen pen(kNarrow, 2.0 / scale, Qt::DashLine);
    painter.setPen(pen);
    painter.drawEllipse(c, needed / 2, needed / 2);
  }
  const double r = std::max(narrow.widthPx / 2, 4.0 / scale);
  painter.setPen(QPen(Qt::white, 5.0 / scale));
  painter.drawEllipse(c, r, r);
  painter.setPen(QPen(kNarrow, 3.0 / scale));
  painter.drawEllipse(c, r, r);
  painter.restore();
}

}  // namespace bd
