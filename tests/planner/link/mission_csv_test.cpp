// SPDX-License-Identifier: MIT
#include "planner/link/mission_csv.h"

#include <gtest/gtest.h>

#include <sstream>

#include "planner/link/mission_items.h"

namespace bd::mav {
namespace {

TEST(MissionCsv, HeaderThenOneLinePerWaypointInMapMetres) {
  const std::vector<Point2> path = {{1.2345, -0.5}, {12.0, 3.0001}, {-7.25, 0.0}};
  const std::string text = formatMissionCsv(missionFromWorldPath(path, 1, 1));
  EXPECT_EQ(text, "seq,x,y\n0,1.2345,-0.5\n1,12,3.0001\n2,-7.25,0\n");
}

TEST(MissionCsv, ReadsBackAsTheDecodedWaypoints) {
  std::vector<Point2> path;
  for (int i = 0; i < 200; ++i)
    path.push_back({0.123456789 * i - 5.0, 1e3 / (i + 1.0)});
  const std::vector<MissionItemInt> mission = missionFromWorldPath(path, 1, 1);
  std::istringstream in(formatMissionCsv(mission));
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "seq,x,y");
  const std::vector<Point2> decoded = worldPathOf(mission);
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream fields(line);
    std::string seq, x, y;
    std::getline(fields, seq, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    EXPECT_EQ(std::stoul(seq), i);
    EXPECT_EQ(std::stod(x), decoded[i].x) << line;  // exactly the double the vehicle holds
    EXPECT_EQ(std::stod(y), decoded[i].y) << line;
  }
  EXPECT_FALSE(std::getline(in, line));
}

}  // namespace
}  // namespace bd::mav
