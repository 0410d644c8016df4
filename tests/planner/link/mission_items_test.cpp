// SPDX-License-Identifier: MIT
#include "planner/link/mission_items.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/core/input_error.h"
#include "planner/optimizers/random.h"

namespace bd::mav {
namespace {

// Half a step of the 1e-4 m encoding, plus what double arithmetic adds.
constexpr double kHalfStep = 0.5e-4 + 1e-9;

TEST(MissionItems, MapYIsNorthAndMapXIsEast) {
  const auto items = missionFromWorldPath({{2.0, 3.0}, {-1.25, 0.5}}, 1, 1);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].x, 30000);  // north = map y = 3 m
  EXPECT_EQ(items[0].y, 20000);  // east = map x = 2 m
  EXPECT_EQ(items[1].x, 5000);
  EXPECT_EQ(items[1].y, -12500);
}

TEST(MissionItems, PixelPathGoesThroughTheMapOriginYawAndDownwardRows) {
  // 100 x 50 px at 0.1 m/px. Pixel (10, 10) is 1.0 m right of the lower-left corner and
  // (50 - 10) * 0.1 = 4.0 m above it.
  OccupancyGrid map(100, 50, 0.1, MapOrigin{1.0, 2.0, 0.0});
  auto items = missionFromPixelPath(map, {{10.0, 10.0}}, 1, 1);
  EXPECT_EQ(items[0].x, 60000);  // north = 2 + 4
  EXPECT_EQ(items[0].y, 20000);  // east = 1 + 1
  // Origin yaw +90 deg: the image's right points north, its up points west.
  map.setOrigin(MapOrigin{1.0, 2.0, M_PI / 2});
  items = missionFromPixelPath(map, {{10.0, 10.0}}, 1, 1);
  EXPECT_EQ(items[0].x, 30000);   // north = 2 + 1
  EXPECT_EQ(items[0].y, -30000);  // east = 1 - 4
}

TEST(MissionItems, EveryItemIsALocalNedWaypoint) {
  const auto items = missionFromWorldPath({{0, 0}, {1, 0}, {1, 1}}, 7, 9, 0.3f);
  for (std::size_t i = 0; i < items.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(items[i].seq, i);
    EXPECT_EQ(items[i].targetSystem, 7);
    EXPECT_EQ(items[i].targetComponent, 9);
    EXPECT_EQ(items[i].frame, MAV_FRAME_LOCAL_NED);
    EXPECT_EQ(items[i].command, MAV_CMD_NAV_WAYPOINT);
    EXPECT_EQ(items[i].current, i == 0 ? 1 : 0);
    EXPECT_EQ(items[i].autocontinue, 1);
    EXPECT_EQ(items[i].param1, 0.0f);
    EXPECT_EQ(items[i].param2, 0.3f);
    EXPECT_EQ(items[i].z, 0.0f);
    EXPECT_EQ(items[i].missionType, MAV_MISSION_TYPE_MISSION);
  }
  EXPECT_EQ(missionFromWorldPath({{0, 0}}, 1, 1)[0].param2, kDefaultAcceptanceRadius);
}

TEST(MissionItems, RoundTripStaysWithinHalfAnEncodingStep) {
  Random random(20261215);
  const OccupancyGrid map(400, 300, 0.05, MapOrigin{-12.5, 7.25, 0.7});
  Path pixels;
  for (int i = 0; i < 5000; ++i)
    pixels.push_back({random.uniform() * map.width(), random.uniform() * map.height()});
  const auto items = missionFromPixelPath(map, pixels, 1, 1);
  const auto back = worldPathOf(items);
  ASSERT_EQ(back.size(), pixels.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Point2 world = map.toWorld(pixels[i]);
    worst = std::max({worst, std::abs(back[i].x - world.x), std::abs(back[i].y - world.y)});
  }
  EXPECT_LT(worst, kHalfStep);
  EXPECT_GT(worst, 1e-5);  // the encoding does round: the check above measures something
}

TEST(MissionItems, RoundTripFarFromTheOrigin) {
  Random random(7);
  std::vector<Point2> world;
  for (int i = 0; i < 2000; ++i)
    world.push_back({(random.uniform() - 0.5) * 4e5, (random.uniform() - 0.5) * 4e5});
  const auto back = worldPathOf(missionFromWorldPath(world, 1, 1));
  for (std::size_t i = 0; i < world.size(); ++i) {
    ASSERT_LT(std::abs(back[i].x - world[i].x), kHalfStep + 1e-6) << i;  // 1e-6: |x| ~ 2e5
    ASSERT_LT(std::abs(back[i].y - world[i].y), kHalfStep + 1e-6) << i;
  }
}

TEST(MissionItems, RefusesCoordinatesTheEncodingCannotHold) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(missionFromWorldPath({{0, 0}, {nan, 0}}, 1, 1), InputError);
  EXPECT_THROW(missionFromWorldPath({{0, inf}}, 1, 1), InputError);
  EXPECT_THROW(missionFromWorldPath({{214749.0, 0}}, 1, 1), InputError);   // east
  EXPECT_THROW(missionFromWorldPath({{0, -214749.0}}, 1, 1), InputError);  // north
  EXPECT_NO_THROW(missionFromWorldPath({{214748.0, -214748.0}}, 1, 1));
  try {
    missionFromWorldPath({{0, 0}, {0, 0}, {0, 1e9}}, 1, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 2"), std::string::npos) << e.what();
  }
}

TEST(MissionItems, RefusesMoreThan65535Waypoints) {
  EXPECT_NO_THROW(missionFromWorldPath(std::vector<Point2>(65535), 1, 1));
  EXPECT_THROW(missionFromWorldPath(std::vector<Point2>(65536), 1, 1), InputError);
}

TEST(MissionItems, MapToNedIsAReflectionAndItsOwnInverse) {
  const Eigen::Matrix2d m = mapToNed().linear();
  EXPECT_DOUBLE_EQ(m.determinant(), -1.0);
  EXPECT_TRUE((m * m).isApprox(Eigen::Matrix2d::Identity()));
  const Point2 p{3.5, -2.25};
  const Point2 q = mapFromNed(nedFromMap(p));
  EXPECT_DOUBLE_EQ(q.x, p.x);
  EXPECT_DOUBLE_EQ(q.y, p.y);
}

TEST(MissionItems, HeadingsMapCompassDirections) {
  EXPECT_NEAR(nedYawFromMapTheta(0.0), M_PI / 2, 1e-12);    // map east -> yaw 90 deg
  EXPECT_NEAR(nedYawFromMapTheta(M_PI / 2), 0.0, 1e-12);    // map north -> yaw 0
  EXPECT_NEAR(nedYawFromMapTheta(M_PI), -M_PI / 2, 1e-12);  // west -> -90 deg
  EXPECT_NEAR(nedYawFromMapTheta(-M_PI / 2), M_PI, 1e-12);  // south -> 180 deg
  EXPECT_NEAR(nedYawFromMapTheta(3 * M_PI / 4), -M_PI / 4, 1e-12);
  Random random(3);
  for (int i = 0; i < 100; ++i) {
    const Pose2 pose{random.uniform() * 10, random.uniform() * 10, (random.uniform() - 0.5) * 6};
    const NedPose ned = nedFromMap(pose);
    EXPECT_DOUBLE_EQ(ned.north, pose.y);
    EXPECT_DOUBLE_EQ(ned.east, pose.x);
    EXPECT_GT(ned.yaw, -M_PI);
    EXPECT_LE(ned.yaw, M_PI);
    const Pose2 back = mapFromNed(ned);
    EXPECT_NEAR(wrapAngle(back.theta - pose.theta), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace bd::mav
