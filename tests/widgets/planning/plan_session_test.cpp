// SPDX-License-Identifier: MIT
// Issue #24: the plan session holds the current plan and says when it is stale (the document
// changed since it was asked for), drops a plan of another map size, and applies live mode without
// a window.
#include "widgets/planning/plan_session.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "tests/widgets/fake_planner.h"
#include "widgets/document/map_document.h"
#include "widgets/planning/plan_controller.h"

namespace bd {
namespace {

class PlanSessionTest : public ::testing::Test {
 protected:
  PlanSessionTest()
      : m_session(&m_document,
                  [](const std::string&) { return std::make_unique<test::FakePlanner>(); },
                  PlanSession::Policy{}) {}

  // Waits until the newest request's result is the session's current plan.
  void waitForPlan() {
    QSignalSpy shown(&m_session, &PlanSession::resultShown);
    while (m_session.controller()->isBusy() || !m_session.current())
      ASSERT_TRUE(shown.wait(5000));
  }
  void load(int size) {
    m_document.load(OccupancyGrid(size, size), {1.5, 1.5}, {size - 1.5, size - 1.5}, "fake", {},
                    {});
  }

  MapDocument m_document;
  PlanSession m_session;
};

TEST_F(PlanSessionTest, AnOpenedMapIsPlannedAtOnceAndItsPlanIsCurrent) {
  EXPECT_FALSE(m_session.current());
  load(40);
  waitForPlan();
  ASSERT_TRUE(m_session.current());
  EXPECT_TRUE(m_session.current()->result.ok());
  EXPECT_EQ(m_session.current()->problem.goal, (Point2{38.5, 38.5}));
  EXPECT_FALSE(m_session.isStale());
}

TEST_F(PlanSessionTest, AnEditMakesThePlanStaleUntilItIsPlannedAgain) {
  load(40);
  waitForPlan();
  m_session.setLiveMode(false);  // on release: an edit during a drag plans nothing
  QSignalSpy stale(&m_session, &PlanSession::staleChanged);
  const quint64 before = m_session.controller()->latestId();
  m_session.editStarted();
  m_document.moveGoal({20.5, 20.5}, m_document.beginStroke());
  EXPECT_TRUE(m_session.isStale());
  ASSERT_EQ(stale.size(), 1);
  EXPECT_TRUE(stale.last().at(0).toBool());
  EXPECT_EQ(m_session.controller()->latestId(), before);
  m_session.editFinished();  // the drag's end plans
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  waitForPlan();
  EXPECT_FALSE(m_session.isStale());
  ASSERT_EQ(stale.size(), 2);
  EXPECT_FALSE(stale.last().at(0).toBool());
  EXPECT_EQ(m_session.current()->problem.goal, (Point2{20.5, 20.5}));
}

TEST_F(PlanSessionTest, LiveModePlansEveryEditAndOnReleasePlansWhenTheDragEnds) {
  load(40);
  waitForPlan();
  ASSERT_TRUE(m_session.liveMode());
  const quint64 before = m_session.controller()->latestId();
  m_document.moveGoal({20.5, 20.5});
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  m_session.setLiveMode(false);  // wanted, held back (as after slow re-plans)
  EXPECT_TRUE(m_session.plansOnRelease());
  m_session.setLiveWanted(false);
  EXPECT_FALSE(m_session.plansOnRelease());  // the user turned it off: only F5 plans
  m_session.setLiveWanted(true);
  m_session.editFinished();  // nothing changed since the last plan
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  m_session.editStarted();
  m_document.moveGoal({25.5, 25.5});
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);  // not during the drag
  m_session.editFinished();
  EXPECT_EQ(m_session.controller()->latestId(), before + 2);
}

// Issue #26: on release (a large map, slow re-plans), only a drag's changes wait for its end;
// Undo, Redo and the panels' edits are planned at once, and the plan is stale until it arrives.
TEST_F(PlanSessionTest, OnReleaseUndoAndRedoPlanAtOnce) {
  load(40);
  waitForPlan();
  m_session.setLiveMode(false);
  ASSERT_TRUE(m_session.plansOnRelease());
  m_session.editStarted();
  m_document.paintCells({{10, 10}, {11, 10}}, CellState::Occupied, m_document.beginStroke());
  m_session.editFinished();
  waitForPlan();
  ASSERT_FALSE(m_session.isStale());
  quint64 before = m_session.controller()->latestId();
  m_document.undoStack()->undo();
  EXPECT_TRUE(m_session.isStale());
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  waitForPlan();
  EXPECT_FALSE(m_session.isStale());
  before = m_session.controller()->latestId();
  m_document.undoStack()->redo();
  EXPECT_TRUE(m_session.isStale());
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  waitForPlan();
  EXPECT_FALSE(m_session.isStale());
  before = m_session.controller()->latestId();
  m_document.changeParameter("block", "12");  // a panel's edit: one step, planned at once
  EXPECT_EQ(m_session.controller()->latestId(), before + 1);
  m_session.setLiveWanted(false);  // live mode off: only F5 plans
  before = m_session.controller()->latestId();
  waitForPlan();
  m_document.undoStack()->undo();
  EXPECT_EQ(m_session.controller()->latestId(), before);
  EXPECT_TRUE(m_session.isStale());
}

TEST_F(PlanSessionTest, AMapOfAnotherSizeDropsThePlanAndALargeOnePlansOnRelease) {
  load(40);
  waitForPlan();
  QSignalSpy cleared(&m_session, &PlanSession::cleared);
  PlanSession::Policy small;
  small.liveMaxCells = 50 * 50;
  PlanSession session(&m_document,
                      [](const std::string&) { return std::make_unique<test::FakePlanner>(); },
                      small);
  QSignalSpy heldBack(&session, &PlanSession::liveHeldBackBySize);
  load(60);
  EXPECT_EQ(cleared.size(), 1);
  EXPECT_FALSE(m_session.current());  // until the new map's plan arrives
  EXPECT_TRUE(m_session.liveMode());  // the default policy: up to 1000 x 1000
  EXPECT_FALSE(session.liveMode());
  EXPECT_TRUE(session.plansOnRelease());
  ASSERT_EQ(heldBack.size(), 1);
  EXPECT_EQ(heldBack.last().at(0).toInt(), 50);
  waitForPlan();
  EXPECT_EQ(m_session.current()->problem.map->width(), 60);
}

TEST_F(PlanSessionTest, ThePlansSettleOnceAfterABurstOfLivePlans) {
  load(40);
  QSignalSpy settled(&m_session, &PlanSession::planSettled);
  for (int i = 0; i < 5; ++i)
    m_document.moveGoal({20.5 + i, 20.5});
  waitForPlan();
  ASSERT_TRUE(settled.wait(2000));
  EXPECT_FALSE(settled.wait(400));
  EXPECT_EQ(settled.size(), 1);
}

}  // namespace
}  // namespace bd
