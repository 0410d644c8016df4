// SPDX-License-Identifier: MIT
// MapCanvas: the pixel and block grids: on screen one overlay image in widget pixels, cached for
// the widget's size, the view and the grids; in exports, lines (vector output).
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "widgets/canvas/canvas_style.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"

namespace bd {

using namespace canvas_style;

const QImage& MapCanvas::gridOverlay() const {
  const OccupancyGrid& map = m_document->map();
  const int block = m_document->blockSize();
  const bool pixels = m_pixelGrid && m_zoom >= 8;
  const bool blocks = m_blockGrid && block > 0 && m_zoom * block >= 4;
  const GridOverlayKey key{width(),     height(),     m_zoom, m_offset.x(), m_offset.y(),
                           map.width(), map.height(), block,  pixels,       blocks};
  if (key == m_gridOverlayKey)
    return m_gridOverlay;
  m_gridOverlayKey = key;
  m_gridOverlay =
      QImage(std::max(1, width()), std::max(1, height()), QImage::Format_ARGB32_Premultiplied);
  m_gridOverlay.fill(Qt::transparent);
  const int w = m_gridOverlay.width(), h = m_gridOverlay.height();
  // The map's extent in widget pixels, clipped to the widget.
  const auto toX = [&](double x) {
    return static_cast<int>(std::floor(m_offset.x() + x * m_zoom));
  };
  const auto toY = [&](double y) {
    return static_cast<int>(std::floor(m_offset.y() + y * m_zoom));
  };
  const int left = std::max(0, toX(0)), right = std::min(w, toX(map.width()) + 1);
  const int top = std::max(0, toY(0)), bottom = std::min(h, toY(map.height()) + 1);
  auto draw = [&](int step, QColor colour) {
    const QRgb c = qPremultiply(colour.rgba());
    for (int x = 0; x <= map.width(); x += step) {
      const int px = std::min(toX(x), toX(map.width()) - (x == map.width() ? 1 : 0));
      if (px < 0 || px >= w)
        continue;
      for (int y = top; y < bottom; ++y)
        reinterpret_cast<QRgb*>(m_gridOverlay.scanLine(y))[px] = c;
    }
    for (int y = 0; y <= map.height(); y += step) {
      const int py = std::min(toY(y), toY(map.height()) - (y == map.height() ? 1 : 0));
      if (py < 0 || py >= h)
        continue;
      QRgb* line = reinterpret_cast<QRgb*>(m_gridOverlay.scanLine(py));
      for (int x = left; x < right; ++x)
        line[x] = c;
    }
  };
  if (pixels)
    draw(1, kPixelGridColour);
  if (blocks)
    draw(block, kBlockGridColour);
  return m_gridOverlay;
}

void MapCanvas::paintGrid(QPainter& painter, int step, const QColor& colour,
                          const QRectF& visibleMap) const {
  const OccupancyGrid& map = m_document->map();
  QPen pen(colour, 0);  // cosmetic: one screen pixel at any zoom
  painter.setPen(pen);
  const int x0 = std::max(0, static_cast<int>(std::floor(visibleMap.left() / step)) * step);
  const int x1 = std::min(map.width(), static_cast<int>(std::ceil(visibleMap.right())));
  const int y0 = std::max(0, static_cast<int>(std::floor(visibleMap.top() / step)) * step);
  const int y1 = std::min(map.height(), static_cast<int>(std::ceil(visibleMap.bottom())));
  for (int x = x0; x <= x1; x += step)
    painter.drawLine(QPointF(x, 0), QPointF(x, map.height()));
  for (int y = y0; y <= y1; y += step)
    painter.drawLine(QPointF(0, y), QPointF(map.width(), y));
}

}  // namespace bd
