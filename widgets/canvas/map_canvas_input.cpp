// SPDX-License-Identifier: MIT
// MapCanvas: input: the markers dragged with any tool, pan with the middle button or Space+drag,
// Ctrl+wheel zoom and wheel scroll; the rest goes to the active tool. A drag's end is
// editFinished (on-release re-planning).
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

#include "widgets/canvas/canvas_style.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

using namespace canvas_style;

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
      emit editStarted();
      return;
    }
  }
  if (m_tool) {
    m_drag = Drag::Tool;
    emit editStarted();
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
      placeBannerBar();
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
