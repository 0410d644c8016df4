// SPDX-License-Identifier: MIT
// The canvas's robot overlay: the live pose as an oriented marker where OccupancyGrid::toPixel
// puts it, the bounded trail, and the highlighted current waypoint.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <cmath>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"

namespace bd {
namespace {

class RobotOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // An origin away from zero and a quarter turn of yaw: the overlay must go through toPixel.
    OccupancyGrid map(40, 30, 0.05, MapOrigin{1.0, -2.0, M_PI / 2});
    m_doc.load(map, {1.5, 28.5}, {38.5, 1.5}, "fake", {}, {});
    m_canvas = std::make_unique<MapCanvas>(&m_doc);
    m_canvas->resize(416, 316);
    m_canvas->setPixelGridVisible(false);
    m_canvas->setBlockGridVisible(false);
    m_canvas->show();
    m_canvas->fitToWindow();
  }
  QColor colourAt(const QImage& image, Point2 pixel) const {
    return image.pixelColor(m_canvas->mapToWidget(pixel).toPoint());
  }
  static bool orange(const QColor& c) {
    return c.red() > 150 && c.green() > 50 && c.green() < 190 && c.blue() < 120;
  }

  MapDocument m_doc;
  std::unique_ptr<MapCanvas> m_canvas;
};

TEST_F(RobotOverlayTest, ThePoseIsDrawnWhereToPixelPutsItAndPointsItsHeading) {
  const OccupancyGrid& map = m_doc.map();
  const Point2 centrePx{20.5, 15.5};
  const Point2 world = map.toWorld(centrePx);
  // Heading along the pixel +x axis, whatever the map's yaw: the world direction of that axis.
  const Point2 east = map.toWorld({21.5, 15.5});
  const double theta = std::atan2(east.y - world.y, east.x - world.x);
  m_canvas->setRobotFootprint(0.25);  // 5 map pixels
  const QImage before = m_canvas->grab().toImage();
  m_canvas->setRobotPose({world.x, world.y, theta});
  const QImage after = m_canvas->grab().toImage();

  // The footprint's disc is orange behind its nose (whose base runs through the centre).
  const double r = 5.0;
  const Point2 behind{centrePx.x - 0.5 * r, centrePx.y};
  EXPECT_FALSE(orange(colourAt(before, behind)));
  EXPECT_TRUE(orange(colourAt(after, behind))) << colourAt(after, behind).name().toStdString();
  // Outside the footprint the nose sticks out on the heading side only (it reaches 1.35 radii).
  EXPECT_NE(colourAt(after, {centrePx.x + 1.15 * r, centrePx.y}), colourAt(before, centrePx));
  EXPECT_EQ(colourAt(after, {centrePx.x - 1.15 * r, centrePx.y}), colourAt(before, centrePx));
  EXPECT_EQ(colourAt(after, {centrePx.x, centrePx.y + 1.15 * r}), colourAt(before, centrePx));

  m_canvas->clearRobotPose();
  EXPECT_FALSE(m_canvas->robotPose().has_value());
  EXPECT_EQ(m_canvas->grab().toImage(), before);
}

TEST_F(RobotOverlayTest, TheTrailSkipsTinyStepsAndStaysBounded) {
  m_canvas->appendTrail({1.0, 1.0});
  m_canvas->appendTrail({1.004, 1.0});  // under a centimetre: not kept
  m_canvas->appendTrail({1.02, 1.0});
  ASSERT_EQ(m_canvas->trail().size(), 2u);
  EXPECT_EQ(m_canvas->trail().back(), (Point2{1.02, 1.0}));
  for (int i = 0; i < 60'000; ++i)
    m_canvas->appendTrail({2.0 + 0.02 * i, 1.0});
  EXPECT_LE(m_canvas->trail().size(), 50'000u);
  EXPECT_GT(m_canvas->trail().size(), 40'000u);
  EXPECT_EQ(m_canvas->trail().back(), (Point2{2.0 + 0.02 * 59'999, 1.0}));
  m_canvas->clearTrail();
  EXPECT_TRUE(m_canvas->trail().empty());
}

TEST_F(RobotOverlayTest, TheTrailIsDrawnOnTheMap) {
  const OccupancyGrid& map = m_doc.map();
  const QImage before = m_canvas->grab().toImage();
  for (double x = 5.5; x <= 30.5; x += 0.5)
    m_canvas->appendTrail(map.toWorld({x, 10.5}));
  const QImage after = m_canvas->grab().toImage();
  EXPECT_TRUE(orange(colourAt(after, {17.5, 10.5})));
  EXPECT_FALSE(orange(colourAt(after, {17.5, 20.5})));
  EXPECT_NE(after, before);
}

// Issue #26: after a break (a reconnect, a restart, a jump) the trail goes on as a new piece: no
// line joins the old pose to the new one.
TEST_F(RobotOverlayTest, ABrokenTrailDrawsNoLineAcrossTheBreak) {
  const OccupancyGrid& map = m_doc.map();
  for (double x = 5.5; x <= 12.5; x += 0.5)
    m_canvas->appendTrail(map.toWorld({x, 10.5}));
  m_canvas->breakTrail();
  m_canvas->breakTrail();  // twice is once
  for (double x = 25.5; x <= 32.5; x += 0.5)
    m_canvas->appendTrail(map.toWorld({x, 10.5}));
  ASSERT_EQ(m_canvas->trailBreaks(), (std::vector<std::size_t>{15}));
  const QImage image = m_canvas->grab().toImage();
  EXPECT_TRUE(orange(colourAt(image, {9.5, 10.5})));
  EXPECT_TRUE(orange(colourAt(image, {29.5, 10.5})));
  EXPECT_FALSE(orange(colourAt(image, {19.0, 10.5}))) << "the pieces are joined";
  EXPECT_EQ(m_canvas->currentTrail().size(), 15u);  // the tracking plot gets the last piece
  EXPECT_EQ(m_canvas->currentTrail().front(), map.toWorld({25.5, 10.5}));
  m_canvas->clearTrail();
  EXPECT_TRUE(m_canvas->trailBreaks().empty());
}

TEST_F(RobotOverlayTest, TheCurrentWaypointOfTheSentPathIsHighlighted) {
  const Path sent{{5.5, 5.5}, {20.5, 5.5}, {20.5, 25.5}};
  m_canvas->setMissionPath(sent);
  EXPECT_EQ(m_canvas->missionCurrent(), -1);
  const QImage none = m_canvas->grab().toImage();
  m_canvas->setMissionCurrent(1);
  const QImage image = m_canvas->grab().toImage();
  // A yellow ring 7 screen pixels around waypoint 1, none around waypoint 2.
  const auto ring = [&](const QImage& im, Point2 p) {
    return im.pixelColor(m_canvas->mapToWidget(p).toPoint() + QPoint(7, 0));
  };
  const QColor c = ring(image, sent[1]);
  EXPECT_TRUE(c.red() > 200 && c.green() > 150 && c.blue() < 100) << c.name().toStdString();
  EXPECT_EQ(ring(image, sent[2]), ring(none, sent[2]));
  EXPECT_NE(ring(none, sent[1]), c);
  m_canvas->setMissionPath(sent);  // a newly accepted mission: nothing current yet
  EXPECT_EQ(m_canvas->missionCurrent(), -1);
}

}  // namespace
}  // namespace bd
