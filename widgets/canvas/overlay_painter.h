// SPDX-License-Identifier: MIT
// How the canvas draws its overlay paths: the lines and trap crosses in map coordinates, and the
// legend in widget (or export) coordinates, so the screen and the PNG/SVG/PDF export share them.
#pragma once

#include <QColor>
#include <QRectF>
#include <QSizeF>

#include "widgets/canvas/overlay_path.h"

class QPainter;

namespace bd {

// A stale overlay's colour (issue #26): mostly the stale plan's grey, a fifth of `colour` left so
// that a legend still tells the paths apart. The Compare chart greys its bars with it too.
QColor staleOverlayColour(const QColor& colour);

// `painter` maps map pixels; `scale` is output pixels per map pixel (for cosmetic widths).
void paintOverlayPaths(QPainter& painter, const OverlayPaths& paths, double scale);
// A box with a short line in each path's colour and style and its label, in the corner of `area`
// that covers least of the map (issue #26: the legend hid it): beside the map where there is
// room, else over the corner with the fewest path points. `map` is the map's rectangle in the
// output's coordinates; `scale` output pixels per map pixel.
void paintOverlayLegend(QPainter& painter, const OverlayPaths& paths, const QRectF& area,
                        const QRectF& map, double scale);
// Where that box of `size` goes.
QRectF overlayLegendBox(const QSizeF& size, const OverlayPaths& paths, const QRectF& area,
                        const QRectF& map, double scale);

}  // namespace bd
