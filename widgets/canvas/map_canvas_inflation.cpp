// SPDX-License-Identifier: MIT
// MapCanvas: issue #11's overlay of the cells the robot's radius blocks (the document's
// robot-radius), lighter than the obstacles: a map-sized image, drawn in full once per map and
// radius and then kept current around each edit (issue #13).
#include <QPainter>
#include <cmath>

#include "planner/core/input_error.h"
#include "planner/core/robot_footprint.h"
#include "planner/map/inflation.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"

namespace bd {

double MapCanvas::robotRadius() const {
  try {
    return bd::robotFootprint(m_document->parameters()).radius;
  } catch (const InputError&) {
    return 0.0;
  }
}

bool MapCanvas::inflationCurrent(double radius) const {
  const OccupancyGrid& map = m_document->map();
  return radius > 0.0 && radius == m_inflationRadius &&
         m_inflation.size() == QSize(map.width(), map.height());
}

int MapCanvas::inflationMargin() const {
  return static_cast<int>(std::ceil(m_inflationRadius / m_document->map().resolution())) + 2;
}

void MapCanvas::inflateRegion(const QRect& target) const {
  const OccupancyGrid& map = m_document->map();
  const QRect bounds(0, 0, map.width(), map.height());
  const QRect t = target.intersected(bounds);
  if (t.isEmpty())
    return;
  // A cell's inflation depends on the blocked cells within the radius (plus its square): a crop
  // that wide around the target decides every cell of it as the whole map would.
  const int m = inflationMargin();
  const QRect c = t.adjusted(-m, -m, m, m).intersected(bounds);
  OccupancyGrid crop;
  if (c != bounds) {
    crop = OccupancyGrid(c.width(), c.height(), map.resolution());
    for (int y = c.top(); y <= c.bottom(); ++y)
      for (int x = c.left(); x <= c.right(); ++x)
        crop.setState(x - c.left(), y - c.top(), map.state(x, y));
  }
  const OccupancyGrid inflated = inflate(c != bounds ? crop : map, m_inflationRadius);
  const QRgb light = qPremultiply(qRgba(38, 41, 48, 70));  // the obstacles' colour, faint
  for (int y = t.top(); y <= t.bottom(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(m_inflation.scanLine(y));
    for (int x = t.left(); x <= t.right(); ++x)
      line[x] = map.isFree(x, y) && !inflated.isFree(x - c.left(), y - c.top()) ? light : 0;
  }
}

void MapCanvas::paintInflation(QPainter& painter) const {
  const double radius = robotRadius();
  if (!(radius > 0.0))
    return;
  const OccupancyGrid& map = m_document->map();
  if (!inflationCurrent(radius)) {
    m_inflationRadius = radius;
    m_inflation = QImage(std::max(1, map.width()), std::max(1, map.height()),
                         QImage::Format_ARGB32_Premultiplied);
    inflateRegion(QRect(0, 0, map.width(), map.height()));
  }
  painter.drawImage(QRectF(0, 0, map.width(), map.height()), m_inflation);
}

}  // namespace bd
