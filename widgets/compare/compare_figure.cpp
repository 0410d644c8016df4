// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_figure.h"

#include <QCoreApplication>
#include <QPainter>
#include <algorithm>

#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_chart.h"
#include "widgets/export/figure_export.h"

namespace bd {

QString exportCompareFigure(const MapCanvas& canvas, const CompareChart& chart, const QString& file,
                            QSize size) {
  const auto paint = [&canvas, &chart](QPainter& painter, const QRectF& target) {
    painter.fillRect(target, Qt::white);
    // The map square on the left (as tall as the figure), the chart in the rest.
    const double side = std::min(target.height(), target.width() / 2);
    const QRectF map(target.topLeft(), QSizeF(side, side));
    const QRectF plot(QPointF(map.right() + 12, target.top()),
                      QPointF(target.right(), target.bottom()));
    canvas.renderScene(painter, map.adjusted(4, 4, -4, -4));
    chart.paint(painter, plot);
  };
  return exportFigure(paint, size, file,
                      QCoreApplication::translate("CompareFigure", "Planner comparison"));
}

}  // namespace bd
