// SPDX-License-Identifier: MIT
// The one reader of the robot's footprint parameters.
#include "planner/core/robot_footprint.h"

#include <gtest/gtest.h>

#include "planner/core/input_error.h"

namespace bd {
namespace {

TEST(RobotFootprint, ReadsRadiusAndClearanceInMetres) {
  EXPECT_EQ(robotFootprint({}), (RobotFootprint{0.0, 0.0})) << "absent: a point robot";
  EXPECT_EQ(robotFootprint({{"robot-radius", "0.25"}, {"clearance", "0.1"}}),
            (RobotFootprint{0.25, 0.1}));
  EXPECT_EQ(robotFootprint({{"robot-radius", "0.3"}}), (RobotFootprint{0.3, 0.0}));
}

TEST(RobotFootprint, AMalformedNumberIsAnErrorThatNamesIt) {
  try {
    robotFootprint({{"robot-radius", "0.25"}, {"clearance", "ten"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "clearance: 'ten' is not a number");
  }
  EXPECT_THROW(robotFootprint({{"robot-radius", "0.2m"}}), InputError);
  EXPECT_THROW(robotFootprint({{"robot-radius", "nan"}}), InputError);
}

}  // namespace
}  // namespace bd
