// SPDX-License-Identifier: MIT
// The base of the drag-a-shape tools (line, rectangle, ellipse): press at one corner, drag, release
// to paint; left button obstacles, right button free; Escape drops the shape.
#pragma once

#include <vector>

#include "planner/core/occupancy_grid.h"
#include "widgets/document/paint_tool.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

class ShapeTool : public AbstractTool {
  Q_OBJECT

 public:
  using AbstractTool::AbstractTool;

  void mousePressed(const ToolEvent& e) override;
  void mouseMoved(const ToolEvent& e) override;
  void mouseReleased(const ToolEvent& e) override;
  bool keyPressed(QKeyEvent* event) override;
  void cancel() override;
  void paintPreview(QPainter& painter) const override;

 protected:
  // The cells of the shape dragged from a to b (constrain: Shift is held).
  virtual std::vector<Cell> shapeCells(Point2 a, Point2 b, bool constrain) const = 0;
  virtual PaintTool paintTool() const = 0;  // the edit's name in the History

 private:
  bool m_dragging = false;
  bool m_constrain = false;
  CellState m_state = CellState::Occupied;
  Point2 m_from, m_to;
};

}  // namespace bd
