// SPDX-License-Identifier: MIT
// MapCanvas: what it is given to draw, the map as an image kept current cell by cell, and the view
// transform (zoom, pan, fit). Beside it by job: map_canvas_painting.cpp (the scene),
// map_canvas_grid.cpp (the grids' cached overlay), map_canvas_inflation.cpp (the robot-radius
// overlay) and map_canvas_input.cpp (mouse, wheel and keys).
#include "widgets/canvas/map_canvas.h"

#include <QHBoxLayout>
#include <QToolButton>
#include <algorithm>
#include <cmath>

#include "widgets/document/map_document.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

namespace {

constexpr double kMinZoom = 0.05, kMaxZoom = 64.0;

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
    if (sizeChanged) {  // the plan session drops its plan of the old size
      m_autoFit = true;
      fitToWindow();
    }
    update();
  });
  connect(document, &MapDocument::startGoalChanged, this, [this] {
    placeBannerBar();  // out of the markers' way
    update();
  });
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
  placeBannerBar();
  update();
}

void MapCanvas::setBannerActions(const QList<QAction*>& actions) {
  if (m_bannerBar)
    m_bannerBar->deleteLater();  // its button may be the one being clicked
  m_bannerBar = nullptr;
  if (!actions.isEmpty()) {
    m_bannerBar = new QWidget(this);
    m_bannerBar->setObjectName(QStringLiteral("bannerActions"));
    auto* layout = new QHBoxLayout(m_bannerBar);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QAction* action : actions) {
      auto* button = new QToolButton(m_bannerBar);
      button->setDefaultAction(action);
      button->setToolButtonStyle(Qt::ToolButtonTextOnly);
      layout->addWidget(button);
    }
  }
  placeBannerBar();
}

// Centred under the banner; hidden with it and while the plan is stale (its fixes are of a map
// that changed).
void MapCanvas::placeBannerBar() {
  if (!m_bannerBar)
    return;
  const Banner banner = failureBanner(rect());
  if (banner.text.isEmpty() || m_planStale) {
    m_bannerBar->hide();
    return;
  }
  m_bannerBar->adjustSize();
  // Under the banner: centred, else at its left or its right end, whichever hides no marker.
  QRect bar(QPoint(0, 0), m_bannerBar->sizeHint());
  bar.moveTop(int(banner.box.bottom()) + 6);
  const auto hidesAMarker = [&](const QRect& r) {
    const QRect near = r.adjusted(-12, -12, 12, 12);
    return near.contains(mapToWidget(m_document->start()).toPoint()) ||
           near.contains(mapToWidget(m_document->goal()).toPoint());
  };
  bar.moveCenter(QPoint(int(banner.box.center().x()), bar.center().y()));
  if (hidesAMarker(bar))
    bar.moveLeft(int(banner.box.left()));
  if (hidesAMarker(bar))
    bar.moveRight(int(banner.box.right()));
  m_bannerBar->setGeometry(bar);
  m_bannerBar->show();
  m_bannerBar->raise();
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
  const bool pieceStarts = !m_trailBreaks.empty() && m_trailBreaks.back() == m_trail.size();
  if (!m_trail.empty() && !pieceStarts && distance(m_trail.back(), world) < kTrailSpacing)
    return;
  if (m_trail.size() >= kTrailMax) {
    const std::size_t dropped = kTrailMax / 10;
    m_trail.erase(m_trail.begin(), m_trail.begin() + dropped);
    std::erase_if(m_trailBreaks, [dropped](std::size_t at) { return at <= dropped; });
    for (std::size_t& at : m_trailBreaks)
      at -= dropped;
  }
  m_trail.push_back(world);
  update();
}

void MapCanvas::breakTrail() {
  if (!m_trail.empty() && (m_trailBreaks.empty() || m_trailBreaks.back() != m_trail.size()))
    m_trailBreaks.push_back(m_trail.size());
}

std::vector<Point2> MapCanvas::currentTrail() const {
  const std::size_t from = m_trailBreaks.empty() ? 0 : m_trailBreaks.back();
  return {m_trail.begin() + static_cast<std::ptrdiff_t>(std::min(from, m_trail.size())),
          m_trail.end()};
}

void MapCanvas::clearTrail() {
  m_trail.clear();
  m_trailBreaks.clear();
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

void MapCanvas::setPlanStale(bool stale) {
  if (stale == m_planStale)
    return;
  m_planStale = stale;
  placeBannerBar();
  update();
}

void MapCanvas::clearPlan() {
  m_plan.reset();
  placeBannerBar();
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
  placeBannerBar();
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
  placeBannerBar();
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
  placeBannerBar();
  if (m_autoFit) {
    fitToWindow();
    m_autoFit = true;
  }
}

}  // namespace bd
