// SPDX-License-Identifier: MIT
#include "widgets/tools/shape_tool.h"

#include <QKeyEvent>
#include <QPainter>

#include "widgets/document/map_document.h"

namespace bd {

void ShapeTool::mousePressed(const ToolEvent& e) {
  if (e.button != Qt::LeftButton && e.button != Qt::RightButton)
    return;
  m_dragging = true;
  m_state = e.button == Qt::LeftButton ? CellState::Occupied : CellState::Free;
  m_from = m_to = e.pos;
  m_constrain = e.modifiers & Qt::ShiftModifier;
  emit previewChanged();
}

void ShapeTool::mouseMoved(const ToolEvent& e) {
  if (!m_dragging)
    return;
  m_to = e.pos;
  m_constrain = e.modifiers & Qt::ShiftModifier;
  emit previewChanged();
}

void ShapeTool::mouseReleased(const ToolEvent& e) {
  if (!m_dragging)
    return;
  mouseMoved(e);
  m_dragging = false;
  document()->paintCells(shapeCells(m_from, m_to, m_constrain), m_state, document()->beginStroke(),
                         paintTool());
  emit previewChanged();
}

bool ShapeTool::keyPressed(QKeyEvent* event) {
  if (event->key() != Qt::Key_Escape || !m_dragging)
    return false;
  cancel();
  return true;
}

void ShapeTool::cancel() {
  m_dragging = false;
  emit previewChanged();
}

void ShapeTool::paintPreview(QPainter& painter) const {
  if (!m_dragging)
    return;
  painter.setPen(Qt::NoPen);
  painter.setBrush(m_state == CellState::Occupied ? QColor(255, 140, 0, 130)
                                                  : QColor(80, 200, 255, 130));
  for (const Cell& c : shapeCells(m_from, m_to, m_constrain))
    painter.drawRect(QRectF(c.col, c.row, 1, 1));
}

}  // namespace bd
