// SPDX-License-Identifier: MIT
#include "widgets/canvas/map_canvas.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "planner/map/inflation.h"
#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "widgets/canvas/overlay_painter.h"
#include "widgets/document/map_document.h"
#include "widgets/marker_style.h"
#include "widgets/planning/plan_summary.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

namespace {

constexpr double kMinZoom = 0.05, kMaxZoom = 64.0;
constexpr double kMarkerRadius = 8.0;  // screen pixels

QRgb colourOf(CellState s) {
  switch (s) {
    case CellState::Free:
      return qRgb(250, 250, 247);
    case CellState::Occupied:
      return qRgb(38, 41, 48);
    case CellState::Unknown:
      return qRgb(150, 150, 158);
  }
  return qRgb(255, 0, 255);
}

const QColor kStraight(25, 110, 235);
const QColor kDetour(235, 60, 150);
const QColor kKeyPoint(20, 160, 120);
const QColor kGoal = markers::goalColour();  // the trap's cross
const QColor kPixelGridColour(0, 0, 0, 28);
const QColor kBlockGridColour(40, 90, 200, 110);
const QColor kRobot(245, 140, 20);
const QColor kTrail(245, 120, 0);
const QColor kMissionCurrent(250, 200, 0);
// The trail keeps a point every centimetre and at most this many (hours of driving at 10 Hz).
constexpr double kTrailSpacing = 0.01;  // metres
constexpr std::size_t kTrailMax = 50'000;

}  // namespace

MapCanvas::MapCanvas(MapDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setAcceptDrops(false);  // the main window takes dropped files
  rebuildImage();
  connect(document, &MapDocument::cellsChanged, this, &MapCanvas::updateImage);
  connect(document, &MapDocument::mapReplaced, this, [this] {
    const bool sizeChanged =
        m_image.size() != QSize(m_document->map().width(), m_document->map().height());
    m_inflationRadius = 0.0;  // redrawn in full at the next paint
    rebuildImage();
    if (sizeChanged) {
      m_plan.reset();
      m_autoFit = true;
      fitToWindow();
    }
    update();
  });
  connect(document, &MapDocument::startGoalChanged, this, qOverload<>(&QWidget::update));
  connect(document, &MapDocument::parametersChanged, this, qOverload<>(&QWidget::update));
}

void MapCanvas::setTool(AbstractTool* tool) {
  if (tool == m_tool)
    return;
  if (m_tool) {
    m_tool->deactivate();
    disconnect(m_tool, nullptr, this, nullptr);
  }
  m_tool = tool;
  if (m_tool) {
    m_tool->activate();
    connect(m_tool, &AbstractTool::previewChanged, this, qOverload<>(&QWidget::update));
  }
  update();
}

void MapCanvas::setPlan(const PlanResponse& response) {
  m_plan = response;
  m_driven.clear();
  update();
}

void MapCanvas::setOverlayPaths(OverlayPaths paths) {
  m_overlays = std::move(paths);
  update();
}

void MapCanvas::setDrivenTrajectory(const Path& pixels) {
  m_driven = pixels;
  update();
}

void MapCanvas::setRobotPose(const Pose2& world) {
  m_robotPose = world;
  update();
}

void MapCanvas::clearRobotPose() {
  m_robotPose.reset();
  update();
}

void MapCanvas::setRobotFootprint(double radiusMetres) {
  m_robotFootprint = radiusMetres;
  update();
}

void MapCanvas::appendTrail(Point2 world) {
  if (!m_trail.empty() && distance(m_trail.back(), world) < kTrailSpacing)
    return;
  if (m_trail.size() >= kTrailMax)
    m_trail.erase(m_trail.begin(), m_trail.begin() + kTrailMax / 10);
  m_trail.push_back(world);
  update();
}

void MapCanvas::clearTrail() {
  m_trail.clear();
  update();
}

void MapCanvas::setMissionPath(const Path& pixels) {
  m_missionPath = pixels;
  m_missionCurrent = -1;
  update();
}

void MapCanvas::setMissionCurrent(int index) {
  m_missionCurrent = index;
  update();
}

void MapCanvas::clearPlan() {
  m_plan.reset();
  update();
}

void MapCanvas::setBusy(bool busy) {
  m_busy = busy;
  update();
}

void MapCanvas::rebuildImage() {
  const OccupancyGrid& map = m_document->map();
  m_image = QImage(std::max(1, map.width()), std::max(1, map.height()), QImage::Format_RGB32);
  m_image.fill(colourOf(CellState::Free));
  updateImage(QRect(0, 0, map.width(), map.height()));
}

void MapCanvas::updateImage(const QRect& region) {
  const OccupancyGrid& map = m_document->map();
  const QRect r = region.intersected(QRect(0, 0, map.width(), map.height()));
  for (int y = r.top(); y <= r.bottom(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(y));
    for (int x = r.left(); x <= r.right(); ++x)
      line[x] = colourOf(map.state(x, y));
  }
  // Issue #13: an edit redraws what it touched, the inflation overlay included (the cells within
  // the robot's radius of it), never the whole map.
  if (inflationCurrent(robotRadius())) {
    const int m = inflationMargin();
    inflateRegion(r.adjusted(-m, -m, m, m));
  }
  update();
}

double MapCanvas::robotRadius() const {
  try {
    return bd::robotFootprint(m_document->parameters()).radius;
  } catch (const InputError&) {
    return 0.0;
  }
}

bool MapCanvas::inflationCurrent(double radius) const {
  const OccupancyGrid& map = m_document->map();
  return radius > 0.0 && radius == m_inflationRadius &&
         m_inflation.size() == QSize(map.width(), map.height());
}

int MapCanvas::inflationMargin() const {
  return static_cast<int>(std::ceil(m_inflationRadius / m_document->map().resolution())) + 2;
}

void MapCanvas::inflateRegion(const QRect& target) const {
  const OccupancyGrid& map = m_document->map();
  const QRect bounds(0, 0, map.width(), map.height());
  const QRect t = target.intersected(bounds);
  if (t.isEmpty())
    return;
  // A cell's inflation depends on the blocked cells within the radius (plus its square): a crop
  // that wide around the target decides every cell of it as the whole map would.
  const int m = inflationMargin();
  const QRect c = t.adjusted(-m, -m, m, m).intersected(bounds);
  OccupancyGrid crop;
  if (c != bounds) {
    crop = OccupancyGrid(c.width(), c.height(), map.resolution());
    for (int y = c.top(); y <= c.bottom(); ++y)
      for (int x = c.left(); x <= c.right(); ++x)
        crop.setState(x - c.left(), y - c.top(), map.state(x, y));
  }
  const OccupancyGrid inflated = inflate(c != bounds ? crop : map, m_inflationRadius);
  const QRgb light = qPremultiply(qRgba(38, 41, 48, 70));  // the obstacles' colour, faint
  for (int y = t.top(); y <= t.bottom(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(m_inflation.scanLine(y));
    for (int x = t.left(); x <= t.right(); ++x)
      line[x] = map.isFree(x, y) && !inflated.isFree(x - c.left(), y - c.top()) ? light : 0;
  }
}

void MapCanvas::paintInflation(QPainter& painter) const {
  const double radius = robotRadius();
  if (!(radius > 0.0))
    return;
  const OccupancyGrid& map = m_document->map();
  if (!inflationCurrent(radius)) {
    m_inflationRadius = radius;
    m_inflation = QImage(std::max(1, map.width()), std::max(1, map.height()),
                         QImage::Format_ARGB32_Premultiplied);
    inflateRegion(QRect(0, 0, map.width(), map.height()));
  }
  painter.drawImage(QRectF(0, 0, map.width(), map.height()), m_inflation);
}

QRectF MapCanvas::visibleMap(const QRect& widgetRect) const {
  const Point2 a = widgetToMap(widgetRect.topLeft()), b = widgetToMap(widgetRect.bottomRight());
  return QRectF(QPointF(a.x, a.y), QPointF(b.x + 1 / m_zoom, b.y + 1 / m_zoom));
}

QPointF MapCanvas::mapToWidget(Point2 p) const {
  return m_offset + QPointF(p.x, p.y) * m_zoom;
}

Point2 MapCanvas::widgetToMap(QPointF p) const {
  const QPointF m = (p - m_offset) / m_zoom;
  return {m.x(), m.y()};
}

void MapCanvas::setZoom(double zoom) {
  zoomAround(zoom, QPointF(width() / 2.0, height() / 2.0));
}

void MapCanvas::zoomAround(double zoom, QPointF anchor) {
  zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  const Point2 fixed = widgetToMap(anchor);
  m_zoom = zoom;
  m_offset = anchor - QPointF(fixed.x, fixed.y) * m_zoom;
  m_autoFit = false;
  emit zoomChanged(m_zoom);
  update();
}

void MapCanvas::fitToWindow() {
  const OccupancyGrid& map = m_document->map();
  if (map.width() <= 0 || map.height() <= 0 || width() <= 0 || height() <= 0)
    return;
  const double margin = 16;
  m_zoom =
      std::clamp(std::min((width() - margin) / map.width(), (height() - margin) / map.height()),
                 kMinZoom, kMaxZoom);
  m_offset = QPointF((width() - map.width() * m_zoom) / 2, (height() - map.height() * m_zoom) / 2);
  m_autoFit = true;
  emit zoomChanged(m_zoom);
  update();
}

void MapCanvas::setPixelGridVisible(bool visible) {
  m_pixelGrid = visible;
  update();
}

void MapCanvas::setBlockGridVisible(bool visible) {
  m_blockGrid = visible;
  update();
}

void MapCanvas::resizeEvent(QResizeEvent*) {
  if (m_autoFit) {
    fitToWindow();
    m_autoFit = true;
  }
}

// ---- painting ------------------------------------------------------------------------------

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
  paintOverlayPaths(painter, m_overlays, m_zoom);
  paintMarkers(painter, m_zoom);
  paintRobot(painter, m_zoom);
  if (m_tool) {
    painter.setRenderHint(QPainter::Antialiasing, false);
    m_tool->paintPreview(painter);
  }
  painter.restore();
  paintOverlayLegend(painter, m_overlays, rect());
  paintFailure(painter, rect());
}

const QImage& MapCanvas::gridOverlay() const {
  const OccupancyGrid& map = m_document->map();
  const int block = m_document->blockSize();
  const bool pixels = m_pixelGrid && m_zoom >= 8;
  const bool blocks = m_blockGrid && block > 0 && m_zoom * block >= 4;
  const GridOverlayKey key{width(),     height(),     m_zoom, m_offset.x(), m_offset.y(),
                           map.width(), map.height(), block,  pixels,       blocks};
  if (key == m_gridOverlayKey)
    return m_gridOverlay;
  m_gridOverlayKey = key;
  m_gridOverlay =
      QImage(std::max(1, width()), std::max(1, height()), QImage::Format_ARGB32_Premultiplied);
  m_gridOverlay.fill(Qt::transparent);
  const int w = m_gridOverlay.width(), h = m_gridOverlay.height();
  // The map's extent in widget pixels, clipped to the widget.
  const auto toX = [&](double x) {
    return static_cast<int>(std::floor(m_offset.x() + x * m_zoom));
  };
  const auto toY = [&](double y) {
    return static_cast<int>(std::floor(m_offset.y() + y * m_zoom));
  };
  const int left = std::max(0, toX(0)), right = std::min(w, toX(map.width()) + 1);
  const int top = std::max(0, toY(0)), bottom = std::min(h, toY(map.height()) + 1);
  auto draw = [&](int step, QColor colour) {
    const QRgb c = qPremultiply(colour.rgba());
    for (int x = 0; x <= map.width(); x += step) {
      const int px = std::min(toX(x), toX(map.width()) - (x == map.width() ? 1 : 0));
      if (px < 0 || px >= w)
        continue;
      for (int y = top; y < bottom; ++y)
        reinterpret_cast<QRgb*>(m_gridOverlay.scanLine(y))[px] = c;
    }
    for (int y = 0; y <= map.height(); y += step) {
      const int py = std::min(toY(y), toY(map.height()) - (y == map.height() ? 1 : 0));
      if (py < 0 || py >= h)
        continue;
      QRgb* line = reinterpret_cast<QRgb*>(m_gridOverlay.scanLine(py));
      for (int x = left; x < right; ++x)
        line[x] = c;
    }
  };
  if (pixels)
    draw(1, kPixelGridColour);
  if (blocks)
    draw(block, kBlockGridColour);
  return m_gridOverlay;
}

void MapCanvas::renderScene(QPainter& painter, const QRectF& target) const {
  const OccupancyGrid& map = m_document->map();
  const double scale = std::min(target.width() / map.width(), target.height() / map.height());
  painter.save();
  painter.translate(target.topLeft() + QPointF((target.width() - map.width() * scale) / 2,
                                               (target.height() - map.height() * scale) / 2));
  painter.scale(scale, scale);
  paintScene(painter, scale, QRectF(0, 0, map.width(), map.height()));
  painter.restore();
  paintOverlayLegend(painter, m_overlays, target);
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
  paintOverlayPaths(painter, m_overlays, scale);
  paintMarkers(painter, scale);
  paintRobot(painter, scale);
}

void MapCanvas::paintGrid(QPainter& painter, int step, const QColor& colour,
                          const QRectF& visibleMap) const {
  const OccupancyGrid& map = m_document->map();
  QPen pen(colour, 0);  // cosmetic: one screen pixel at any zoom
  painter.setPen(pen);
  const int x0 = std::max(0, static_cast<int>(std::floor(visibleMap.left() / step)) * step);
  const int x1 = std::min(map.width(), static_cast<int>(std::ceil(visibleMap.right())));
  const int y0 = std::max(0, static_cast<int>(std::floor(visibleMap.top() / step)) * step);
  const int y1 = std::min(map.height(), static_cast<int>(std::ceil(visibleMap.bottom())));
  for (int x = x0; x <= x1; x += step)
    painter.drawLine(QPointF(x, 0), QPointF(x, map.height()));
  for (int y = y0; y <= y1; y += step)
    painter.drawLine(QPointF(0, y), QPointF(map.width(), y));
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
  auto flush = [&] {
    if (run.size() >= 2) {
      QPen pen(runDetour ? kDetour : kStraight, width / scale);
      pen.setCapStyle(Qt::RoundCap);
      pen.setJoinStyle(Qt::RoundJoin);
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
  painter.setBrush(kStraight.darker(140));
  const double dot = 2.2 / scale;
  for (const Point2& p : path)
    if (view.contains(QPointF(p.x, p.y)))
      painter.drawEllipse(QPointF(p.x, p.y), dot, dot);
  // The point chosen inside each block: a small diamond.
  painter.setPen(QPen(Qt::white, 1.0 / scale));
  painter.setBrush(kKeyPoint);
  const double k = 5.0 / scale;
  for (const Point2& p : result.keyPoints) {
    QPolygonF diamond;
    diamond << QPointF(p.x, p.y - k) << QPointF(p.x + k, p.y) << QPointF(p.x, p.y + k)
            << QPointF(p.x - k, p.y);
    painter.drawPolygon(diamond);
  }
  if (result.trap) {
    const double t = 7.0 / scale;
    painter.setPen(QPen(kGoal, 3.0 / scale));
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
  if (m_trail.size() >= 2) {
    QPolygonF line;
    line.reserve(static_cast<int>(m_trail.size()));
    for (const Point2& w : m_trail)
      line << pixel(w);
    QPen pen(kTrail, 2.5 / scale);
    pen.setJoinStyle(Qt::RoundJoin);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    painter.drawPolyline(line);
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

void MapCanvas::paintFailure(QPainter& painter, const QRectF& area) const {
  QString text;
  QColor background(190, 30, 30, 225);
  if (m_plan && !m_plan->result.ok() && m_plan->result.status != PlanStatus::Cancelled)
    text = failureText(*m_plan);
  else if (m_plan && m_plan->result.status == PlanStatus::Cancelled) {
    text = tr("Plan cancelled");
    background = QColor(110, 110, 110, 225);
  }
  if (text.isEmpty())
    return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  QFont font = painter.font();
  font.setPixelSize(15);
  font.setBold(true);
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const QRect textRect = metrics.boundingRect(QRect(0, 0, int(area.width()) - 40, 200),
                                              Qt::AlignCenter | Qt::TextWordWrap, text);
  QRectF box(0, 0, textRect.width() + 24, textRect.height() + 14);
  box.moveCenter(QPointF(area.center().x(), area.top() + 14 + box.height() / 2));
  painter.setPen(Qt::NoPen);
  painter.setBrush(background);
  painter.drawRoundedRect(box, 6, 6);
  painter.setPen(Qt::white);
  painter.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, text);
  painter.restore();
}

// ---- input ---------------------------------------------------------------------------------

ToolEvent MapCanvas::toolEvent(QMouseEvent* event) const {
  return {widgetToMap(event->position()), event->button(), event->buttons(), event->modifiers()};
}

MapCanvas::Drag MapCanvas::markerAt(QPointF widgetPos) const {
  auto near = [&](Point2 p) {
    const QPointF d = mapToWidget(p) - widgetPos;
    return std::hypot(d.x(), d.y()) <= kMarkerRadius + 2;
  };
  if (near(m_document->goal()))
    return Drag::Goal;
  if (near(m_document->start()))
    return Drag::Start;
  return Drag::None;
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
  if (m_drag != Drag::None)
    return;
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
    m_drag = Drag::Pan;
    m_lastPan = event->position();
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() == Qt::LeftButton) {
    const Drag marker = markerAt(event->position());
    if (marker != Drag::None) {
      m_drag = marker;
      m_markerDrag = m_document->beginStroke();
      return;
    }
  }
  if (m_tool) {
    m_drag = Drag::Tool;
    m_tool->mousePressed(toolEvent(event));
  }
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event) {
  const Point2 p = widgetToMap(event->position());
  emit cursorMoved(p, m_document->map().contains(p));
  switch (m_drag) {
    case Drag::Pan:
      m_offset += event->position() - m_lastPan;
      m_lastPan = event->position();
      m_autoFit = false;
      update();
      return;
    case Drag::Start:
      m_document->moveStart(centreOf(cellOf(p)), m_markerDrag);
      return;
    case Drag::Goal:
      m_document->moveGoal(centreOf(cellOf(p)), m_markerDrag);
      return;
    case Drag::Tool:
    case Drag::None:
      if (m_tool)
        m_tool->mouseMoved(toolEvent(event));
      setCursor(m_spaceHeld                                 ? Qt::OpenHandCursor
                : markerAt(event->position()) != Drag::None ? Qt::PointingHandCursor
                                                            : Qt::CrossCursor);
      return;
  }
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
  const Drag drag = m_drag;
  if (drag == Drag::Pan &&
      (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
    m_drag = Drag::None;
    setCursor(m_spaceHeld ? Qt::OpenHandCursor : Qt::CrossCursor);
  } else if ((drag == Drag::Start || drag == Drag::Goal) && event->button() == Qt::LeftButton) {
    m_drag = Drag::None;
    m_markerDrag = 0;
    emit editFinished();
  } else if (drag == Drag::Tool && !(event->buttons() & (Qt::LeftButton | Qt::RightButton))) {
    m_drag = Drag::None;
    if (m_tool)
      m_tool->mouseReleased(toolEvent(event));
    emit editFinished();
  }
}

void MapCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  if (m_tool && event->button() == Qt::LeftButton)
    m_tool->mouseDoubleClicked(toolEvent(event));
}

void MapCanvas::wheelEvent(QWheelEvent* event) {
  const QPoint delta = event->angleDelta();
  if (event->modifiers() & Qt::ControlModifier) {
    zoomAround(m_zoom * std::pow(1.25, delta.y() / 120.0), event->position());
  } else {
    const bool horizontal = event->modifiers() & Qt::ShiftModifier;
    m_offset +=
        horizontal ? QPointF(delta.y() / 2.0, 0) : QPointF(delta.x() / 2.0, delta.y() / 2.0);
    m_autoFit = false;
    update();
  }
  event->accept();
}

void MapCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    m_spaceHeld = true;
    setCursor(Qt::OpenHandCursor);
    return;
  }
  if (m_tool && m_tool->keyPressed(event))
    return;
  QWidget::keyPressEvent(event);
}

void MapCanvas::keyReleaseEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    m_spaceHeld = false;
    setCursor(Qt::CrossCursor);
    return;
  }
  QWidget::keyReleaseEvent(event);
}

void MapCanvas::leaveEvent(QEvent*) {
  emit cursorLeft();
}

}  // namespace bd
