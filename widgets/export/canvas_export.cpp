// SPDX-License-Identifier: MIT
#include "widgets/export/canvas_export.h"

#include <QPainter>
#include <algorithm>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/export/figure_export.h"

namespace bd {

namespace {

QSize outputSize(const OccupancyGrid& map) {
  const int longest = std::max(1, std::max(map.width(), map.height()));
  const double scale = std::clamp(4096.0 / longest, 1.0, 4.0);
  return {std::max(1, static_cast<int>(map.width() * scale)),
          std::max(1, static_cast<int>(map.height() * scale))};
}

}  // namespace

QString exportCanvasImage(const MapCanvas& canvas, const QString& file) {
  return exportFigure(
      [&canvas](QPainter& painter, const QRectF& target) { canvas.renderScene(painter, target); },
      outputSize(canvas.document()->map()), file, QStringLiteral("Bulldozer Studio map"));
}

}  // namespace bd
