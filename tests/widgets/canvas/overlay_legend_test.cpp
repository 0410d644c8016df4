// SPDX-License-Identifier: MIT
// Issue #26: the Compare legend covered the map. It goes beside the map where there is room, and
// over the map's emptiest corner where there is none.
#include "widgets/canvas/overlay_painter.h"

#include <gtest/gtest.h>

namespace bd {
namespace {

TEST(OverlayLegend, BesideTheMapWhereThereIsRoom) {  // #26
  const QRectF area(0, 0, 1000, 500);
  const QRectF map(250, 0, 500, 500);  // a square map fitted into a wide canvas, scale 5
  const QSizeF size(180, 120);
  OverlayPaths paths{{QStringLiteral("A*"), Qt::black, Qt::SolidLine, {{2, 98}, {98, 2}}, {}}};
  const QRectF box = overlayLegendBox(size, paths, area, map, 5.0);
  EXPECT_EQ(box.size(), size);
  EXPECT_TRUE(area.contains(box));
  EXPECT_FALSE(box.intersects(map)) << box.x() << "," << box.y();
}

TEST(OverlayLegend, OverTheCornerWithoutPathsWhenTheMapFillsTheCanvas) {  // #26
  const QRectF area(0, 0, 500, 500);
  const QRectF map(0, 0, 500, 500);  // scale 5
  const QSizeF size(180, 120);
  // Paths along the bottom and the left edge: only the top right corner is empty.
  Path bottom, left;
  for (int i = 0; i <= 100; i += 2) {
    bottom.push_back({double(i), 95.0});
    left.push_back({5.0, double(i)});
  }
  OverlayPaths paths{{QStringLiteral("APF"), Qt::red, Qt::SolidLine, bottom, {}},
                     {QStringLiteral("PRM"), Qt::blue, Qt::SolidLine, left, {}}};
  const QRectF box = overlayLegendBox(size, paths, area, map, 5.0);
  EXPECT_GT(box.left(), 250);
  EXPECT_LT(box.top(), 250);
}

}  // namespace
}  // namespace bd
