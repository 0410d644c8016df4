// SPDX-License-Identifier: MIT
#include "planner/link/mission_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/core/input_error.h"

namespace bd::mav {
namespace {

TEST(MissionReference, AFirstWaypointWhereTheRobotStandsAddsNoTurn) {
  // The path starts where the robot stands, but 0.07 mm off (MISSION_ITEM_INT's 0.1 mm steps):
  // no turn towards that crumb, the robot sets off straight for the next waypoint.
  const Pose2 robot{1.23456789, 0.5, 0.0};
  const std::vector<Point2> waypoints = {{1.2346, 0.50005}, {3.0, 0.5}};
  const MissionReference r = buildMissionReference(robot, waypoints, pioneer3dxProfile(), {});
  for (const TrajectorySample& s : r.trajectory.samples()) {
    EXPECT_FALSE(s.pivot);
    EXPECT_NEAR(s.theta, 0.0, 1e-3);
  }
  EXPECT_EQ(r.passArcLength.front(), 0.0);
  EXPECT_NEAR(r.trajectory.length(), 3.0 - robot.x, 1e-9);
}

TEST(MissionReference, TurnsOnTheSpotToFaceTheFirstWaypoint) {
  const Pose2 robot{0.0, 0.0, 3.0};
  const MissionReference r =
      buildMissionReference(robot, {{1.0, 0.0}, {1.0, 1.0}}, pioneer3dxProfile(), {});
  const std::vector<TrajectorySample>& s = r.trajectory.samples();
  ASSERT_GE(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0].theta, 3.0);
  EXPECT_TRUE(s[1].pivot);
  EXPECT_NEAR(s[1].theta, 0.0, 1e-9);  // the shorter way round: -3 rad, not +3.28
  EXPECT_EQ(s[1].s, 0.0);
  // The corner's pass point is the middle of its blend, inside the corner.
  EXPECT_LT(r.passPoint[0].x, 1.0);
  EXPECT_GT(r.passPoint[0].y, 0.0);
  EXPECT_NEAR(r.passPoint[1].x, 1.0, 1e-9);
  EXPECT_NEAR(r.passPoint[1].y, 1.0, 1e-9);
  EXPECT_LT(r.passArcLength[0], r.passArcLength[1]);
}

TEST(MissionReference, SaysWhichPointIsOffTheMap) {
  const ReferenceMap map(OccupancyGrid(40, 40, 0.05));  // 2 x 2 m from the origin
  const auto error = [&](const Pose2& robot, const std::vector<Point2>& waypoints) {
    try {
      buildMissionReference(robot, waypoints, pioneer3dxProfile(), {}, &map);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({1, 1, 0}, {{1.5, 1}, {2.5, 1}}), "waypoint (2.50, 1.00) off the map");
  EXPECT_EQ(error({-0.5, 1, 0}, {{1.5, 1}}), "robot (-0.50, 1.00) off the map");
  EXPECT_EQ(error({1, 1, 0}, {{1.5, 1}, {1.5, 1.5}}), "no error");
}

}  // namespace
}  // namespace bd::mav
