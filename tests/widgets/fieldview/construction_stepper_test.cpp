// SPDX-License-Identifier: MIT
// The Fill dock's stepper going on through the path construction: every construction step shows
// its stage's recorded data (the descent's blocks, the pack of one round, the detour window, the
// path after a drop), and stepping back restores what the earlier step showed.
#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QTabWidget>
#include <algorithm>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/support/construction_fixture.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/block_search_view.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/fieldview/path_construction_view.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

// map4 planned for real with its construction recorded, and the Fill dock's scene of it (empty
// when the plan failed or recorded nothing).
struct RecordedPlan {
  Result result;
  FillScene scene;
};
RecordedPlan planMap4Recorded(ParameterSet parameters = {}) {
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/map4.yaml");
  BulldozerPlanner planner;
  Problem problem{std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal,
                  std::move(parameters)};
  problem.record = true;
  RecordedPlan plan;
  plan.result = planner.solve(problem, StopCondition::never());
  if (plan.result.ok() && plan.result.artifacts && plan.result.artifacts->construction)
    plan.scene = fillSceneOf(*plan.result.artifacts, *m.goal, *m.start, plan.result.path);
  return plan;
}

// The step number of construction step `index` (0-based) after the fill's steps.
int stepOf(const FillScene& scene, int index) {
  return static_cast<int>(scene.fill.trace.size()) + 1 + index;
}

TEST(ConstructionStepper, TheConstructionStepsFollowTheFillsSteps) {
  const FillScene scene = testing::uSceneWithConstruction();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill, scene.blocks, scene.construction);
  EXPECT_EQ(stepper.fillStepCount(), 12);
  EXPECT_EQ(stepper.stepCount(), 12 + 13);
  EXPECT_EQ(stepper.step(), 0);
  stepper.setStep(12);
  EXPECT_FALSE(stepper.constructionStep().has_value());
  EXPECT_TRUE(stepper.text().startsWith(QStringLiteral("Step 12 of 12")));
  stepper.forward();
  ASSERT_TRUE(stepper.constructionStep().has_value());
  EXPECT_EQ(*stepper.constructionStep(), (ConstructionStep{ConstructionStage::Descent, 0, 0}));
  EXPECT_TRUE(stepper.text().contains(QStringLiteral("block 45 (40.6) -> block 46 (38.2)")))
      << stepper.text().toStdString();
  EXPECT_TRUE(stepper.text().contains(QStringLiteral("3 passable neighbours")));
  // The fill's values stay the filled ones during the construction.
  EXPECT_EQ(stepper.values(), testing::replay(scene.blockValues, scene.fill.trace, 12));
  stepper.back();
  EXPECT_TRUE(stepper.text().startsWith(QStringLiteral("Step 12 of 12")));
}

// Issue #26: in Arabic the path step's number and count are in the language's digits too, and
// the descent says "from block ... to block ..." in words, not with an arrow.
TEST(ConstructionStepper, ArabicPathStepsUseArabicDigitsAndNoArrow) {
  const FillScene scene = testing::uSceneWithConstruction();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill, scene.blocks, scene.construction);
  setLanguage(QStringLiteral("ar"));
  stepper.setStep(stepOf(scene, 0));
  const QString text = stepper.text();
  setLanguage(QStringLiteral("en"));
  EXPECT_FALSE(text.contains(QRegularExpression(QStringLiteral("[0-9]")))) << text.toStdString();
  EXPECT_FALSE(text.contains(QStringLiteral("->"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("\u0625\u0644\u0649"))) << text.toStdString();  // "إلى"
}

TEST(ConstructionStepper, WithoutARecordOnlyTheFillIsStepped) {
  const FillScene scene = testing::uScene();
  FillStepper stepper;
  stepper.setTrace(scene.blockValues, scene.fill, scene.blocks);
  EXPECT_EQ(stepper.stepCount(), 12);
  stepper.setStep(40);
  EXPECT_EQ(stepper.step(), 12);
  EXPECT_FALSE(stepper.constructionStep().has_value());
}

TEST(ConstructionStepper, TheDescentStepOutlinesTheChosenBlockAndItsNeighbours) {
  const FillScene scene = testing::uSceneWithConstruction();
  FillExplorer explorer;
  explorer.setScene(scene);
  explorer.stepper()->setStep(stepOf(scene, 1));  // descent 46 -> 56
  EXPECT_EQ(explorer.tabs()->currentIndex(), 0);
  EXPECT_EQ(explorer.blockView()->highlightedBlock(), 56);
  EXPECT_EQ(explorer.blockView()->highlightedNeighbours(), (std::vector<int>{45, 56, 47}));
}

TEST(ConstructionStepper, EachRoundShowsTheRecordedPackAndLeaders) {
  const FillScene scene = testing::uSceneWithConstruction();
  const BlockSearch& search = scene.construction->searches[1];
  FillExplorer explorer;
  explorer.setScene(scene);
  for (int r = 0; r < 3; ++r) {
    explorer.stepper()->setStep(stepOf(scene, 3 + 3 + r));  // block 56's round r
    EXPECT_EQ(explorer.tabs()->currentIndex(), FillExplorer::kConstructionTab);
    const OptimizerRound& round = search.history.rounds[r];
    EXPECT_EQ(explorer.blockSearchView()->round(), r);
    EXPECT_EQ(explorer.blockSearchView()->shownLeaders(), round.leaders);
    // The pack drawn lighter: every agent that is not a leader, none lost, none added.
    std::vector<Point2> expected;
    for (const Point2& p : round.agents)
      if (std::find(round.leaders.begin(), round.leaders.end(), p) == round.leaders.end())
        expected.push_back(p);
    EXPECT_EQ(explorer.blockSearchView()->shownPack(), expected);
    EXPECT_EQ(explorer.blockSearchView()->shownBest(), round.best);
    EXPECT_TRUE(explorer.stepper()->text().contains(QStringLiteral("Block 56 (search 2 of 2)")));
  }
  const auto& curve = explorer.blockSearchView()->convergence();
  ASSERT_EQ(curve.size(), 3u);
  for (int r = 0; r < 3; ++r)
    EXPECT_DOUBLE_EQ(curve[r].second, search.history.rounds[r].bestValue);
  // Back to the first block's last round: its data again.
  explorer.stepper()->setStep(stepOf(scene, 3 + 2));
  EXPECT_EQ(explorer.blockSearchView()->shownLeaders(),
            scene.construction->searches[0].history.rounds[2].leaders);
  EXPECT_TRUE(explorer.stepper()->text().contains(QStringLiteral("The block's point")));
}

TEST(ConstructionStepper, TheDetourShowsEachWindowAndTheShortcutsEachDrop) {
  const FillScene scene = testing::uSceneWithConstruction();
  const ConstructionRecord& rec = *scene.construction;
  FillExplorer explorer;
  explorer.setScene(scene);
  explorer.stepper()->setStep(stepOf(scene, 9));  // the detour's first window: not found
  const PathConstructionState& first = explorer.pathView()->state();
  ASSERT_TRUE(first.window.has_value());
  EXPECT_EQ(*first.window, rec.detours[0].windows[0].window);
  EXPECT_EQ(first.expanded.size(), 3u);
  EXPECT_TRUE(first.detour.empty());
  EXPECT_EQ(first.path, rec.joined);
  EXPECT_TRUE(explorer.stepper()->text().contains(QStringLiteral("it grows")));
  explorer.stepper()->forward();  // the second window: the detour found
  const PathConstructionState& second = explorer.pathView()->state();
  EXPECT_EQ(*second.window, rec.detours[0].windows[1].window);
  EXPECT_EQ(second.detour, rec.detours[0].detour);
  EXPECT_EQ(second.path, rec.detoured);
  explorer.stepper()->forward();  // the first shortcut
  const PathConstructionState& drop = explorer.pathView()->state();
  ASSERT_TRUE(drop.drop.has_value());
  EXPECT_EQ(drop.drop->dropped, rec.shortcuts[0].dropped);
  EXPECT_EQ(drop.path.size(), rec.detoured.size() - 1);
  EXPECT_EQ(std::count(drop.path.begin(), drop.path.end(), rec.shortcuts[0].dropped), 0);
  explorer.stepper()->back();
  EXPECT_EQ(explorer.pathView()->state().path, rec.detoured);
}

// Planned for real (map 4, GWO, the recording on): the stepper has the fill's steps and then one per
// recorded descent step, round, window and drop; at every round of every block the pack and the
// leaders drawn are the optimizer's recorded ones, and the last step shows the planner's path.
TEST(ConstructionStepper, StepsThroughARealPlansRecord) {
  const RecordedPlan plan = planMap4Recorded();
  ASSERT_EQ(plan.result.status, PlanStatus::Success) << plan.result.message;
  ASSERT_TRUE(plan.scene.construction.has_value());
  const Result& result = plan.result;
  const FillScene& scene = plan.scene;
  const ConstructionRecord& rec = *scene.construction;
  FillExplorer explorer;
  explorer.setScene(scene);
  FillStepper* stepper = explorer.stepper();
  const int fillSteps = static_cast<int>(scene.fill.trace.size());
  int expected = fillSteps + static_cast<int>(rec.descent.size() + rec.shortcuts.size());
  for (const BlockSearch& search : rec.searches)
    expected += std::max<int>(1, search.history.rounds.size());
  for (const DetourRecord& detour : rec.detours)
    expected += std::max<int>(1, detour.windows.size());
  if (rec.taut.ran)  // the taut stage's one step (not in the paper)
    ++expected;
  EXPECT_EQ(stepper->stepCount(), expected);
  ASSERT_FALSE(rec.searches.empty());
  int k = fillSteps + static_cast<int>(rec.descent.size());
  for (const BlockSearch& search : rec.searches)
    for (const OptimizerRound& round : search.history.rounds) {
      stepper->setStep(++k);
      ASSERT_EQ(explorer.blockSearchView()->shownLeaders(), round.leaders) << "step " << k;
      EXPECT_EQ(explorer.blockSearchView()->shownBest(), round.best) << "step " << k;
      std::vector<Point2> pack;  // the rest of the pack: every recorded agent that is not a leader
      for (const Point2& p : round.agents)
        if (std::find(round.leaders.begin(), round.leaders.end(), p) == round.leaders.end())
          pack.push_back(p);
      EXPECT_EQ(explorer.blockSearchView()->shownPack(), pack) << "step " << k;
    }
  stepper->last();
  EXPECT_EQ(explorer.pathView()->state().path, result.path);
}

// The taut step (issue #25, not in the paper), planned for real on map 4: the last step draws the
// pulled path over the one the shortcuts left (dashed), says how much shorter it is, and stepping
// back shows the shortcuts' path alone. With --stages paper there is no such step.
TEST(ConstructionStepper, TheTautStepShowsThePathBeforeAndAfterAndTheLengthGained) {
  for (const bool paper : {false, true}) {
    SCOPED_TRACE(paper ? "--stages paper" : "defaults");
    const RecordedPlan plan =
        planMap4Recorded(paper ? ParameterSet{{"stages", "paper"}} : ParameterSet{});
    ASSERT_EQ(plan.result.status, PlanStatus::Success) << plan.result.message;
    ASSERT_TRUE(plan.scene.construction.has_value());
    const Result& result = plan.result;
    const FillScene& scene = plan.scene;
    const ConstructionRecord& rec = *scene.construction;
    FillExplorer explorer;
    explorer.setScene(scene);
    FillStepper* stepper = explorer.stepper();
    stepper->last();
    ASSERT_TRUE(stepper->constructionStep().has_value());
    const PathConstructionState& last = explorer.pathView()->state();
    EXPECT_EQ(last.path, result.path);
    if (paper) {
      EXPECT_FALSE(rec.taut.ran);
      EXPECT_EQ(stepper->constructionStep()->stage, ConstructionStage::Shortcut);
      EXPECT_TRUE(last.slack.empty());
      EXPECT_FALSE(stepper->text().contains(QStringLiteral("Taut path")));
      continue;
    }
    ASSERT_TRUE(rec.taut.ran);
    EXPECT_EQ(*stepper->constructionStep(), (ConstructionStep{ConstructionStage::Taut, 0, 0}));
    EXPECT_EQ(last.slack, rec.taut.before);
    EXPECT_LT(pathLength(rec.taut.after), pathLength(rec.taut.before));  // map 4's path gains
    const QString gained = QString::number(rec.taut.lengthBefore - rec.taut.lengthAfter, 'f', 2);
    EXPECT_TRUE(stepper->text().contains(QStringLiteral("Taut path (not in the paper)")))
        << stepper->text().toStdString();
    EXPECT_TRUE(stepper->text().contains(gained + QStringLiteral(" px shorter")))
        << stepper->text().toStdString();
    stepper->back();  // the last shortcut: the path before the taut step, nothing dashed
    const PathConstructionState& before = explorer.pathView()->state();
    EXPECT_EQ(before.path, rec.taut.before);
    EXPECT_TRUE(before.slack.empty());
    stepper->forward();
    EXPECT_EQ(explorer.pathView()->state().path, result.path);
  }
}

}  // namespace
}  // namespace bd
