// SPDX-License-Identifier: MIT
// The map with the path as it is being built: the points chosen in the blocks so far, a detour's
// Dijkstra window with the pixels it expanded and the detour found, a dropped waypoint with the
// line of sight that allowed it. Painted with QPainter over the obstacle mask, map pixels square.
#pragma once

#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

#include "planner/core/grid2d.h"
#include "planner/bulldozer/construction_steps.h"
#include "widgets/common/retranslator.h"

namespace bd {

// What the view draws at one step.
struct PathConstructionState {
  Path path;                          // the polyline as it stands (empty: none yet)
  Path chosen;                        // the points chosen in the blocks so far
  std::optional<CellWindow> window;   // a detour's search window
  std::vector<Cell> expanded;         // the pixels that search expanded
  Path detour;                        // the detour found (when accepted)
  std::optional<ShortcutDrop> drop;   // the waypoint dropped at this step
  Path slack;                         // the taut step: the path before it was pulled taut
};

// The state after construction step `step` of `record` (constructionSteps order).
PathConstructionState constructionStateAt(const ConstructionRecord& record,
                                          const ConstructionStep& step);

class PathConstructionView : public QWidget {
  Q_OBJECT

 public:
  explicit PathConstructionView(QWidget* parent = nullptr);

  // The obstacles (1 = blocked), start and goal in map pixels.
  void setMap(const Grid2D<std::uint8_t>& obstacles, Point2 start, Point2 goal);
  void setState(const PathConstructionState& state);
  const PathConstructionState& state() const { return m_state; }

  // Where map pixel point p is drawn now.
  QPointF toWidget(Point2 p) const;
  QSize sizeHint() const override { return {480, 360}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QRectF mapArea() const;
  void paintPath(QPainter& painter, const Path& path, const QColor& colour, double width) const;

  QImage m_obstacles;  // one texel per map pixel
  int m_width = 0, m_height = 0;
  Point2 m_start{-1, -1}, m_goal{-1, -1};
  PathConstructionState m_state;
  QImage m_expanded;  // the expanded pixels as a translucent overlay
};

}  // namespace bd
