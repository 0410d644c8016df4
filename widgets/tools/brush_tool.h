// SPDX-License-Identifier: MIT
// Freehand painting: left button draws obstacles, right button frees cells. One press-to-release
// stroke is one undo step.
#pragma once

#include "planner/core/occupancy_grid.h"
#include "widgets/document/paint_tool.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

class BrushTool : public AbstractTool {
  Q_OBJECT

 public:
  explicit BrushTool(QObject* parent = nullptr);
  QString name() const override { return tr("Brush"); }

  void mousePressed(const ToolEvent& e) override;
  void mouseMoved(const ToolEvent& e) override;
  void mouseReleased(const ToolEvent& e) override;
  void cancel() override { m_painting = false; }
  void paintPreview(QPainter& painter) const override;

 protected:
  BrushTool(QString id, QKeySequence shortcut, CellState primary, QObject* parent);

 private:
  PaintTool paintTool() const {
    return m_primary == CellState::Free ? PaintTool::Eraser : PaintTool::Brush;
  }
  CellState m_primary;  // the left button's state; the right button paints the other one
  CellState m_state = CellState::Occupied;
  bool m_painting = false;
  int m_stroke = 0;
  Point2 m_last;
  Point2 m_hover{-1, -1};
};

}  // namespace bd
