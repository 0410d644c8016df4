// SPDX-License-Identifier: MIT
#include "planner/bulldozer/construction_steps.h"

#include <gtest/gtest.h>

#include "tests/support/construction_fixture.h"

namespace bd {
namespace {

TEST(ConstructionSteps, OneStepPerDescentStepRoundWindowAndDrop) {
  const ConstructionRecord rec = testing::handRecord();
  const std::vector<ConstructionStep> steps = constructionSteps(rec);
  ASSERT_EQ(steps.size(), 3u + 3u + 3u + 2u + 2u);
  EXPECT_EQ(steps[0], (ConstructionStep{ConstructionStage::Descent, 0, 0}));
  EXPECT_EQ(steps[3], (ConstructionStep{ConstructionStage::Search, 0, 0}));
  EXPECT_EQ(steps[8], (ConstructionStep{ConstructionStage::Search, 1, 2}));
  EXPECT_EQ(steps[10], (ConstructionStep{ConstructionStage::Detour, 0, 1}));
  EXPECT_EQ(steps[12], (ConstructionStep{ConstructionStage::Shortcut, 1, 0}));
}

TEST(ConstructionSteps, DetoursAndShortcutsReplayToTheRecordedPaths) {
  const ConstructionRecord rec = testing::handRecord();
  EXPECT_EQ(pathAfterDetours(rec, 0), rec.joined);
  EXPECT_EQ(pathAfterDetours(rec, 1), rec.detoured);
  EXPECT_EQ(pathAfterShortcuts(rec, 0), rec.detoured);
  const Path final{rec.joined[0], rec.joined[2], rec.detours[0].detour[1], rec.detours[0].detour[3], rec.joined[3]};
  EXPECT_EQ(pathAfterShortcuts(rec, 2), final);
  EXPECT_EQ(pathAfterShortcuts(rec, 1).size(), rec.detoured.size() - 1);
}

TEST(ConstructionSteps, AKeptStraightDetourLeavesItsSegment) {
  ConstructionRecord rec = testing::handRecord();
  rec.detours[0].keptStraight = true;
  EXPECT_EQ(pathAfterDetours(rec, 1), rec.joined);
}

TEST(ConstructionSteps, ChosenPointsSkipSearchesThatFoundNone) {
  ConstructionRecord rec = testing::handRecord();
  rec.searches[0].found = false;
  EXPECT_EQ(chosenPoints(rec, 2), Path{rec.searches[1].chosen});
  EXPECT_TRUE(chosenPoints(rec, 0).empty());
}

}  // namespace
}  // namespace bd
