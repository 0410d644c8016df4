// SPDX-License-Identifier: MIT
// The map view: the grid as an image, pixel and block grids, the start and goal markers (draggable
// with any tool), the planned path and, when a plan fails, why. Zoom with Ctrl+wheel, pan with the
// middle button or Space+drag. Editing is delegated to the active AbstractTool. A robot on the link
// is drawn over it all: its live pose, the trail it drove and its mission's current waypoint.
#pragma once

#include <QColor>
#include <QFont>
#include <QImage>
#include <QList>
#include <QString>
#include <QWidget>
#include <optional>

#include "planner/core/geometry.h"
#include "planner/tracking/pose.h"
#include "widgets/canvas/overlay_path.h"
#include "widgets/planning/plan_request.h"

class QAction;

namespace bd {

class AbstractTool;
class MapDocument;

class MapCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit MapCanvas(MapDocument* document, QWidget* parent = nullptr);

  void setTool(AbstractTool* tool);
  AbstractTool* tool() const { return m_tool; }
  MapDocument* document() const { return m_document; }

  // The plan to draw (the plan session's current one: the canvas only draws it) and its
  // failure banner; clearPlan() draws none.
  void setPlan(const PlanResponse& response);
  void clearPlan();
  // The plan no longer belongs to the map (the document changed since it was asked for: an edit,
  // Undo, the robot, a re-plan on its way): drawn dashed and grey until the new one arrives.
  void setPlanStale(bool stale);
  bool isPlanStale() const { return m_planStale; }
  // Buttons under the failure banner, one per action (the fixes a failure offers: "Robot:
  // Point"); shown while the banner is and the plan is not stale. The canvas does not own them.
  void setBannerActions(const QList<QAction*>& actions);
  QWidget* bannerBar() const { return m_bannerBar; }
  void setBusy(bool busy);
  // Extra paths over the plan, each in its colour, with a legend (the Compare dock); an empty
  // list hides them and the legend.
  void setOverlayPaths(OverlayPaths paths);
  void clearOverlayPaths() { setOverlayPaths({}); }
  const OverlayPaths& overlayPaths() const { return m_overlays; }
  // A robot's driven trajectory (pixels) drawn over the path; empty hides it.
  void setDrivenTrajectory(const Path& pixels);

  // The robot on the link, in the map's world frame (metres; drawn through OccupancyGrid::toPixel):
  // an oriented marker of the robot's footprint, the trail it drove (bounded: the oldest points go
  // first) and the waypoint `index` of the path sent to it (pixels), highlighted.
  void setRobotPose(const Pose2& world);
  void clearRobotPose();
  const std::optional<Pose2>& robotPose() const { return m_robotPose; }
  void setRobotFootprint(double radiusMetres);  // 0, a point robot: the smallest marker
  double robotFootprint() const { return m_robotFootprint; }
  void appendTrail(Point2 world);
  // The next point starts a new piece of the trail, not joined to the last (a reconnect, a
  // restart, a jump): the trail never draws a line the robot did not drive.
  void breakTrail();
  void clearTrail();
  const std::vector<Point2>& trail() const { return m_trail; }
  // Where each piece after the first starts in trail(), ascending.
  const std::vector<std::size_t>& trailBreaks() const { return m_trailBreaks; }
  std::vector<Point2> currentTrail() const;  // the last piece: the trail since its last break
  void setMissionPath(const Path& pixels);  // the path the robot holds; empty: none
  void setMissionCurrent(int index);        // -1: none
  int missionCurrent() const { return m_missionCurrent; }

  double zoom() const { return m_zoom; }
  void setZoom(double zoom);  // around the widget's centre
  void fitToWindow();
  void actualSize() { setZoom(1.0); }
  bool pixelGridVisible() const { return m_pixelGrid; }
  bool blockGridVisible() const { return m_blockGrid; }
  void setPixelGridVisible(bool visible);
  void setBlockGridVisible(bool visible);

  // Widget coordinates <-> continuous map pixels.
  QPointF mapToWidget(Point2 p) const;
  Point2 widgetToMap(QPointF p) const;

  // Draws the map, grids, path and markers scaled into `target` (for PNG, SVG and PDF export).
  void renderScene(QPainter& painter, const QRectF& target) const;

  QSize sizeHint() const override { return {800, 600}; }

 signals:
  void cursorMoved(bd::Point2 pixel, bool insideMap);
  void cursorLeft();
  void zoomChanged(double zoom);
  // A marker drag or a tool's press-drag-release began / ended (on-release re-planning).
  void editStarted();
  void editFinished();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  enum class Drag { None, Pan, Start, Goal, Tool };

  void rebuildImage();
  void updateImage(const QRect& region);
  void zoomAround(double zoom, QPointF anchor);
  // The scene in map coordinates; `scale` is screen pixels per map pixel (for cosmetic sizes).
  // The map, the grids as lines (for exports: vector output), the path and the markers.
  void paintScene(QPainter& painter, double scale, const QRectF& visibleMap) const;
  void paintGrid(QPainter& painter, int step, const QColor& colour, const QRectF& visibleMap) const;
  // On screen the grids are one overlay image in widget pixels, drawn with one call: hundreds of
  // thin lines through QPainter cost ~50 ms a frame on a 2-core machine (Qt's raster engine hands
  // every long span run to its thread pool), which made live re-planning paint-bound.
  const QImage& gridOverlay() const;
  // Issue #11: the cells the robot's radius blocks (robot-radius of the document), lighter than
  // the obstacles, cached per map snapshot and radius.
  void paintInflation(QPainter& painter) const;
  double robotRadius() const;  // metres, the document's robot-radius (0 when unset)
  bool inflationCurrent(double radius) const;
  int inflationMargin() const;  // cells an edit reaches in the overlay
  void inflateRegion(const QRect& target) const;
  // The path's segments and points inside `visibleMap` (map pixels; exports pass the whole map).
  void paintPath(QPainter& painter, double scale, const QRectF& visibleMap) const;
  QRectF visibleMap(const QRect& widgetRect) const;  // the part of the map in that widget rect
  void paintMarkers(QPainter& painter, double scale) const;
  void paintRobot(QPainter& painter, double scale) const;
  void paintFailure(QPainter& painter, const QRectF& area) const;
  // The failure banner's text, colour and box in `area` (empty text: no banner).
  struct Banner {
    QString text;
    QColor background;
    QFont font;
    QRectF box;
  };
  Banner failureBanner(const QRectF& area) const;
  void placeBannerBar();
  // Issue #26: a plan too narrow for the robot: the narrowest passage ringed at its width and the
  // width the robot needs, dashed.
  void paintNarrowest(QPainter& painter, double scale) const;
  Drag markerAt(QPointF widgetPos) const;
  struct ToolEvent toolEvent(QMouseEvent* event) const;

  MapDocument* m_document;
  AbstractTool* m_tool = nullptr;
  QImage m_image;
  mutable QImage m_gridOverlay;
  // What the overlay was drawn for: the widget, the view and the grids.
  struct GridOverlayKey {
    int width = 0, height = 0;
    double zoom = 0, offsetX = 0, offsetY = 0;
    int mapWidth = 0, mapHeight = 0, blockSize = 0;
    bool pixels = false, blocks = false;
    bool operator==(const GridOverlayKey&) const = default;
  };
  mutable GridOverlayKey m_gridOverlayKey;
  mutable QImage m_inflation;        // map-sized, kept current cell by cell as the map changes
  mutable double m_inflationRadius = 0.0;  // what m_inflation was drawn for; 0: not drawn
  std::optional<PlanResponse> m_plan;
  Path m_driven;
  OverlayPaths m_overlays;
  std::optional<Pose2> m_robotPose;
  double m_robotFootprint = 0.25;  // metres
  std::vector<Point2> m_trail;     // world
  std::vector<std::size_t> m_trailBreaks;
  Path m_missionPath;
  int m_missionCurrent = -1;
  bool m_busy = false;
  bool m_planStale = false;
  QWidget* m_bannerBar = nullptr;  // the banner's buttons
  double m_zoom = 4.0;
  QPointF m_offset{0, 0};  // widget position of the map's top-left corner
  bool m_autoFit = true;   // refit on resize until the user zooms or pans
  bool m_pixelGrid = true;
  bool m_blockGrid = true;
  bool m_spaceHeld = false;
  Drag m_drag = Drag::None;
  int m_markerDrag = 0;
  QPointF m_lastPan;
};

}  // namespace bd
