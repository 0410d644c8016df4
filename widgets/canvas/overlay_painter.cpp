// SPDX-License-Identifier: MIT
#include "widgets/canvas/overlay_painter.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace bd {

namespace {

QColor overlayColour(const OverlayPath& overlay) {
  return overlay.stale ? staleOverlayColour(overlay.colour) : overlay.colour;
}

QPen overlayPen(const OverlayPath& overlay, double width) {
  QPen pen(overlayColour(overlay), width);
  pen.setStyle(overlay.style);
  pen.setCapStyle(overlay.stale ? Qt::FlatCap : Qt::RoundCap);
  pen.setJoinStyle(Qt::RoundJoin);
  if (overlay.stale)
    pen.setDashPattern({3.0, 2.5});  // in pen widths, as the stale plan's
  return pen;
}

void paintTrap(QPainter& painter, const OverlayPath& overlay, double scale) {
  const double t = 7.0 / scale;
  const QPointF c(overlay.trap->x, overlay.trap->y);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(Qt::white, 5.0 / scale, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(c + QPointF(-t, -t), c + QPointF(t, t));
  painter.drawLine(c + QPointF(-t, t), c + QPointF(t, -t));
  painter.setPen(QPen(overlayColour(overlay), 3.0 / scale, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(c + QPointF(-t, -t), c + QPointF(t, t));
  painter.drawLine(c + QPointF(-t, t), c + QPointF(t, -t));
}

}  // namespace

QColor staleOverlayColour(const QColor& colour) {
  constexpr double kOwn = 0.2;
  const QColor grey(128, 128, 128);
  auto mix = [&](int own, int g) {
    return static_cast<int>(std::lround(kOwn * own + (1 - kOwn) * g));
  };
  return QColor(mix(colour.red(), grey.red()), mix(colour.green(), grey.green()),
                mix(colour.blue(), grey.blue()));
}

void paintOverlayPaths(QPainter& painter, const OverlayPaths& paths, double scale) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  const double width = std::clamp(scale * 0.45, 2.0, 3.5) / scale;
  for (const OverlayPath& overlay : paths) {
    if (overlay.path.size() >= 2) {
      QPolygonF line;
      line.reserve(static_cast<int>(overlay.path.size()));
      for (const Point2& p : overlay.path)
        line << QPointF(p.x, p.y);
      painter.setBrush(Qt::NoBrush);
      painter.setPen(overlayPen(overlay, width));
      painter.drawPolyline(line);
    }
    if (overlay.trap)
      paintTrap(painter, overlay, scale);
  }
  painter.restore();
}

QRectF overlayLegendBox(const QSizeF& size, const OverlayPaths& paths, const QRectF& area,
                        const QRectF& map, double scale) {
  constexpr double kMargin = 8;
  const double left = area.left() + kMargin, right = area.right() - kMargin - size.width();
  const double top = area.top() + kMargin, bottom = area.bottom() - kMargin - size.height();
  // The paths sampled every 10 output pixels along their segments (a long straight segment
  // has no waypoint under the box but still runs under it).
  auto pointsUnder = [&](const QRectF& box) {
    int n = 0;
    for (const OverlayPath& overlay : paths)
      for (std::size_t i = 0; i < overlay.path.size(); ++i) {
        const Point2 a = overlay.path[i], b = i + 1 < overlay.path.size() ? overlay.path[i + 1] : a;
        const int steps = std::max(1, static_cast<int>(distance(a, b) * scale / 10.0));
        for (int k = 0; k < steps; ++k) {
          const Point2 p = a + (b - a) * (double(k) / steps);
          n += box.contains(map.topLeft() + QPointF(p.x, p.y) * scale) ? 1 : 0;
        }
      }
    return n;
  };
  // Bottom left first (the top is where the canvas says why a plan failed), then bottom right,
  // top left, top right; the first that covers least of the map wins, a path sample counting as
  // much as a square of 20 output pixels.
  const QPointF corners[] = {{left, bottom}, {right, bottom}, {left, top}, {right, top}};
  QRectF best;
  double bestCover = -1;
  for (const QPointF& corner : corners) {
    const QRectF box(corner, size);
    const QRectF covered = box.intersected(map);
    const double cover =
        (covered.isValid() ? covered.width() * covered.height() : 0.0) + 400.0 * pointsUnder(box);
    if (bestCover < 0 || cover < bestCover - 1e-9) {
      best = box;
      bestCover = cover;
    }
  }
  return best;
}

void paintOverlayLegend(QPainter& painter, const OverlayPaths& paths, const QRectF& area,
                        const QRectF& map, double scale) {
  if (paths.empty())
    return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  QFont font = painter.font();
  font.setPixelSize(12);
  painter.setFont(font);
  const QFontMetricsF metrics(font);
  constexpr double kPad = 6, kSwatch = 22, kGap = 6;
  const double rowHeight = metrics.height() + 2;
  double textWidth = 0;
  for (const OverlayPath& overlay : paths)
    textWidth = std::max(textWidth, metrics.horizontalAdvance(overlay.label));
  const QSizeF size(kPad * 2 + kSwatch + kGap + textWidth,
                    kPad * 2 + rowHeight * static_cast<double>(paths.size()));
  const QRectF box = overlayLegendBox(size, paths, area, map, scale);
  painter.setPen(QPen(QColor(0, 0, 0, 90), 1));
  painter.setBrush(QColor(255, 255, 255, 225));
  painter.drawRoundedRect(box, 4, 4);
  double y = box.top() + kPad + rowHeight / 2;
  for (const OverlayPath& overlay : paths) {
    const double x = box.left() + kPad;
    painter.setPen(overlayPen(overlay, 3.0));
    painter.drawLine(QPointF(x, y), QPointF(x + kSwatch, y));
    painter.setPen(overlay.stale ? QColor(110, 110, 110) : QColor(Qt::black));
    painter.drawText(QRectF(x + kSwatch + kGap, y - rowHeight / 2, textWidth + 1, rowHeight),
                     Qt::AlignLeft | Qt::AlignVCenter, overlay.label);
    y += rowHeight;
  }
  painter.restore();
}

}  // namespace bd
