// SPDX-License-Identifier: MIT
#include "widgets/tools/polygon_tool.h"

#include <QKeyEvent>
#include <QPainter>
#include <QPolygonF>

#include "widgets/document/map_document.h"
#include "widgets/tools/raster.h"

namespace bd {

void PolygonTool::mousePressed(const ToolEvent& e) {
  if (e.button != Qt::LeftButton && e.button != Qt::RightButton)
    return;
  if (m_vertices.empty())
    m_state = e.button == Qt::LeftButton ? CellState::Occupied : CellState::Free;
  else if (m_vertices.size() >= 3 && distance(e.pos, m_vertices.front()) < 1.5) {
    finish();
    return;
  }
  m_vertices.push_back(e.pos);
  m_hover = e.pos;
  emit previewChanged();
}

void PolygonTool::mouseMoved(const ToolEvent& e) {
  m_hover = e.pos;
  if (!m_vertices.empty())
    emit previewChanged();
}

void PolygonTool::mouseDoubleClicked(const ToolEvent&) {
  finish();
}

bool PolygonTool::keyPressed(QKeyEvent* event) {
  if (m_vertices.empty())
    return false;
  switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
      finish();
      return true;
    case Qt::Key_Escape:
      cancel();
      return true;
    case Qt::Key_Backspace:
      m_vertices.pop_back();
      emit previewChanged();
      return true;
    default:
      return false;
  }
}

void PolygonTool::cancel() {
  m_vertices.clear();
  emit previewChanged();
}

void PolygonTool::finish() {
  std::vector<Point2> vertices;
  vertices.swap(m_vertices);
  if (!vertices.empty())
    document()->paintCells(polygonCells(vertices), m_state, document()->beginStroke(),
                           PaintTool::Polygon);
  emit previewChanged();
}

void PolygonTool::paintPreview(QPainter& painter) const {
  if (m_vertices.empty())
    return;
  QPolygonF polygon;
  for (const auto& v : m_vertices)
    polygon << QPointF(v.x, v.y);
  polygon << QPointF(m_hover.x, m_hover.y);
  painter.setBrush(m_state == CellState::Occupied ? QColor(255, 140, 0, 90)
                                                  : QColor(80, 200, 255, 90));
  painter.setPen(QPen(QColor(255, 140, 0), 0));
  painter.drawPolygon(polygon);
}

}  // namespace bd
