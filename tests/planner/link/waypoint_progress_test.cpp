// SPDX-License-Identifier: MIT
#include "planner/link/waypoint_progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bd::mav {
namespace {

TEST(WaypointProgress, ReportsAtTheClosestApproachWhenNeverWithinTheTolerance) {
  MissionReference reference;
  reference.passArcLength = {1.0};
  reference.passPoint = {{1.0, 0.0}};
  reference.passHeading = {0.0};
  WaypointProgress progress(reference, 3, {0.01});
  // The reference has not passed the waypoint yet: nothing, however close the robot.
  EXPECT_TRUE(progress.update(0.5, {1.0, 0.0, 0.0}).empty());
  // Passed it; the robot goes by 0.1 m to the side, closest at x = 1.
  EXPECT_TRUE(progress.update(1.1, {0.9, 0.1, 0.0}).empty());
  EXPECT_TRUE(progress.update(1.2, {1.0, 0.1, 0.0}).empty());
  EXPECT_EQ(progress.update(1.3, {1.1, 0.1, 0.0}), std::vector<std::size_t>{3});
  EXPECT_TRUE(progress.done());
  EXPECT_EQ(progress.next(), 4u);
}

TEST(WaypointProgress, ReportsWithinTheToleranceAndCoincidingWaypointsTogether) {
  MissionReference reference;
  reference.passArcLength = {1.0, 1.0, 2.0};
  reference.passPoint = {{1.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  reference.passHeading = {0.0, 0.0, 0.0};
  WaypointProgress progress(reference, 0, {0.05, 0.05, 0.05});
  EXPECT_EQ(progress.update(1.0, {0.97, 0.0, 0.0}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(progress.next(), 2u);
  EXPECT_TRUE(progress.update(1.9, {1.9, 0.0, 0.0}).empty());
}

TEST(WaypointProgress, WhileBrakingAWaypointCountsOnceTheRobotIsPastIt) {
  MissionReference reference;
  reference.passArcLength = {1.0, 2.0};
  reference.passPoint = {{1.0, 0.0}, {2.0, 1.0}};
  reference.passHeading = {M_PI / 2, M_PI / 2};  // the reference goes up (+y) through both
  WaypointProgress progress(reference, 0, {0.05, 0.05});
  // 0.1 m to the side, still below the pass point: not yet.
  EXPECT_TRUE(progress.updateWhileBraking({1.1, -0.01, M_PI / 2}, 0.2).empty());
  // Past it, but farther than the robot has braked: it cannot have passed it while braking.
  EXPECT_TRUE(progress.updateWhileBraking({1.1, 0.3, M_PI / 2}, 0.2).empty());
  // Past it, within the braked distance: reached; the next one is far ahead, not reached.
  EXPECT_EQ(progress.updateWhileBraking({1.1, 0.05, M_PI / 2}, 0.2), std::vector<std::size_t>{0});
  EXPECT_EQ(progress.next(), 1u);
}

}  // namespace
}  // namespace bd::mav
