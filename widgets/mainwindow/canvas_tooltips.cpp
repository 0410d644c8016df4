// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/canvas_tooltips.h"

#include <QEvent>
#include <QHelpEvent>
#include <QToolTip>
#include <cmath>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/planning/plan_request.h"

namespace bd {

namespace {

constexpr double kReach = 7.0;  // screen pixels around a mark that show its tooltip

}  // namespace

CanvasToolTips::CanvasToolTips(MapCanvas* canvas, PlanFn plan)
    : QObject(canvas), m_canvas(canvas), m_plan(std::move(plan)) {
  setObjectName(QStringLiteral("canvasToolTips"));
  canvas->installEventFilter(this);
}

bool CanvasToolTips::near(QPoint widgetPos, double mapX, double mapY) const {
  const QPointF at = m_canvas->mapToWidget({mapX, mapY});
  return std::hypot(at.x() - widgetPos.x(), at.y() - widgetPos.y()) <= kReach;
}

QString CanvasToolTips::textAt(QPoint widgetPos) const {
  const MapDocument* document = m_canvas->document();
  if (near(widgetPos, document->start().x, document->start().y))
    return tr("Start (S): drag it with any tool to move it");
  if (near(widgetPos, document->goal().x, document->goal().y))
    return tr("Goal (G): drag it with any tool to move it");
  if (const auto& pose = m_canvas->robotPose()) {
    const Point2 p = document->map().toPixel({pose->x, pose->y});
    if (near(widgetPos, p.x, p.y))
      return tr("The robot, where it last reported itself; the orange line is the trail it drove");
  }
  if (const PlanResponse* plan = m_plan()) {
    for (const Point2& p : plan->result.keyPoints)
      if (near(widgetPos, p.x, p.y))
        return tr("Block point: the point the optimizer chose inside its block for the path to "
                  "pass through. The shortcuts and the taut path may leave it off the final "
                  "path.");
  }
  return {};
}

bool CanvasToolTips::eventFilter(QObject* watched, QEvent* event) {
  if (watched != m_canvas || event->type() != QEvent::ToolTip)
    return false;
  auto* help = static_cast<QHelpEvent*>(event);
  const QString text = textAt(help->pos());
  if (text.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(help->globalPos(), text, m_canvas);
  return true;
}

}  // namespace bd
