// SPDX-License-Identifier: MIT
// What the canvas' marks are, said on hover: the block points (the green diamonds: the point the
// optimizer chose inside each block, which the shortcuts may leave off the path), the start and
// the goal, the robot, its trail and the current waypoint of the path it holds.
#pragma once

#include <QObject>
#include <QPoint>
#include <QString>
#include <functional>

namespace bd {

class MapCanvas;
struct PlanResponse;

class CanvasToolTips : public QObject {
  Q_OBJECT

 public:
  using PlanFn = std::function<const PlanResponse*()>;  // the plan the canvas shows, or nullptr
  CanvasToolTips(MapCanvas* canvas, PlanFn plan);

  // The tooltip at a widget position of the canvas; empty over nothing explained.
  QString textAt(QPoint widgetPos) const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool near(QPoint widgetPos, double mapX, double mapY) const;

  MapCanvas* m_canvas;
  PlanFn m_plan;
};

}  // namespace bd
