// SPDX-License-Identifier: MIT
#include "planner/core/occupancy_grid.h"

#include <gtest/gtest.h>

namespace bd {
namespace {

TEST(OccupancyGrid, WorldAndPixelFramesRoundTrip) {
  OccupancyGrid grid(40, 20, 0.1, MapOrigin{-1.0, 2.0, 0.3});
  const Point2 pixel{12.25, 7.5};
  const Point2 back = grid.toPixel(grid.toWorld(pixel));
  EXPECT_NEAR(back.x, pixel.x, 1e-9);
  EXPECT_NEAR(back.y, pixel.y, 1e-9);
}

TEST(OccupancyGrid, BottomLeftCornerIsTheOrigin) {
  OccupancyGrid grid(40, 20, 0.1, MapOrigin{-1.0, 2.0, 0.0});
  const Point2 w = grid.toWorld({0.0, 20.0});  // the image's bottom-left corner
  EXPECT_NEAR(w.x, -1.0, 1e-12);
  EXPECT_NEAR(w.y, 2.0, 1e-12);
  const Point2 top = grid.toWorld({0.0, 0.0});
  EXPECT_NEAR(top.y, 4.0, 1e-12);  // y grows upwards in the world frame
}

TEST(OccupancyGrid, OutsideAndUnknownAreNotFree) {
  OccupancyGrid grid(3, 3);
  grid.setState(1, 1, CellState::Unknown);
  grid.setState(2, 2, CellState::Occupied);
  EXPECT_TRUE(grid.isFree(0, 0));
  EXPECT_FALSE(grid.isFree(1, 1));
  EXPECT_FALSE(grid.isFree(2, 2));
  EXPECT_FALSE(grid.isFree(-1, 0));
  EXPECT_FALSE(grid.isFree(Point2{3.0, 0.5}));
  EXPECT_TRUE(grid.isFree(Point2{2.99, 0.5}));
  EXPECT_EQ(grid.count(CellState::Free), 7u);
}

TEST(OccupancyGrid, TheDatumIsPartOfTheMap) {
  OccupancyGrid a(3, 3), b(3, 3);
  EXPECT_FALSE(a.datum().has_value());
  a.setDatum(GeoDatum{48.1, 11.5, 0.0});
  EXPECT_NE(a, b);
  b.setDatum(GeoDatum{48.1, 11.5, 90.0});
  EXPECT_NE(a, b);
  b.setDatum(a.datum());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace bd
