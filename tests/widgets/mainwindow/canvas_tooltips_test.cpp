// SPDX-License-Identifier: MIT
// Issue #26: the green diamonds off the path (the block points) say what they are on hover, and
// so do the start and the goal; elsewhere the canvas shows no tooltip.
#include "widgets/mainwindow/canvas_tooltips.h"

#include <gtest/gtest.h>

#include <QTest>

#include "tests/widgets/canvas_fixture.h"
#include "widgets/planning/plan_request.h"

namespace bd {
namespace {

using CanvasToolTipsTest = test::CanvasFixture;

TEST_F(CanvasToolTipsTest, TheBlockPointsStartAndGoalSayWhatTheyAre) {
  PlanResponse plan;
  plan.result.keyPoints = {{20.5, 15.5}, {30.5, 8.5}};
  const CanvasToolTips tips(m_canvas.get(), [&plan] { return &plan; });
  EXPECT_TRUE(tips.textAt(at(20.5, 15.5)).startsWith(QStringLiteral("Block point")));
  EXPECT_TRUE(tips.textAt(at(30.5, 8.5) + QPoint(3, -2)).startsWith(QStringLiteral("Block point")));
  EXPECT_TRUE(tips.textAt(at(1.5, 28.5)).startsWith(QStringLiteral("Start")));
  EXPECT_TRUE(tips.textAt(at(38.5, 1.5)).startsWith(QStringLiteral("Goal")));
  EXPECT_EQ(tips.textAt(at(10.5, 10.5)), QString());
  const CanvasToolTips noPlan(m_canvas.get(), [] { return nullptr; });
  EXPECT_EQ(noPlan.textAt(at(20.5, 15.5)), QString());
}

}  // namespace
}  // namespace bd
