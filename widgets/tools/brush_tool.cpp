// SPDX-License-Identifier: MIT
#include "widgets/tools/brush_tool.h"

#include <QPainter>

#include "widgets/document/map_document.h"
#include "widgets/tools/raster.h"

namespace bd {

BrushTool::BrushTool(QObject* parent)
    : BrushTool(QStringLiteral("brush"), QKeySequence(Qt::Key_B), CellState::Occupied, parent) {}

BrushTool::BrushTool(QString id, QKeySequence shortcut, CellState primary, QObject* parent)
    : AbstractTool(std::move(id), std::move(shortcut), parent), m_primary(primary) {}

void BrushTool::mousePressed(const ToolEvent& e) {
  if (e.button != Qt::LeftButton && e.button != Qt::RightButton)
    return;
  const CellState other = m_primary == CellState::Free ? CellState::Occupied : CellState::Free;
  m_state = e.button == Qt::LeftButton ? m_primary : other;
  m_painting = true;
  m_stroke = document()->beginStroke();
  m_last = e.pos;
  document()->paintCells(brushCells(e.pos, brushSize()), m_state, m_stroke, paintTool());
}

void BrushTool::mouseMoved(const ToolEvent& e) {
  m_hover = e.pos;
  emit previewChanged();
  if (!m_painting)
    return;
  document()->paintCells(strokeCells(m_last, e.pos, brushSize()), m_state, m_stroke, paintTool());
  m_last = e.pos;
}

void BrushTool::mouseReleased(const ToolEvent& e) {
  if (!m_painting)
    return;
  mouseMoved(e);
  m_painting = false;
}

void BrushTool::paintPreview(QPainter& painter) const {
  if (m_hover.x < 0)
    return;
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 140, 0, 110));
  for (const Cell& c : brushCells(m_hover, brushSize()))
    painter.drawRect(QRectF(c.col, c.row, 1, 1));
}

}  // namespace bd
