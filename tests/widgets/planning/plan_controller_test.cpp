// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_controller.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include "tests/widgets/fake_planner.h"

namespace bd {
namespace {

Problem problem(double goalX) {
  return {std::make_shared<const OccupancyGrid>(50, 50), {2.5, 2.5}, {goalX, 40.5}, {}};
}

TEST(PlanController, ReturnsTheResultThroughATypedSignal) {
  PlanController controller(
      [](const std::string&) { return std::make_unique<test::FakePlanner>(); });
  QSignalSpy spy(&controller, &PlanController::resultReady);
  const QThread* emittedIn = nullptr;  // the worker plans; the result arrives in this thread
  QObject::connect(
      &controller, &PlanController::resultReady, &controller,
      [&](const PlanResponse&) { emittedIn = QThread::currentThread(); }, Qt::DirectConnection);
  const quint64 id = controller.request("fake", problem(30.5));
  ASSERT_TRUE(spy.wait(5000));
  EXPECT_EQ(emittedIn, QThread::currentThread());
  const auto response = spy.at(0).at(0).value<PlanResponse>();
  EXPECT_EQ(response.id, id);
  EXPECT_TRUE(response.result.ok());
  EXPECT_EQ(response.result.path.back(), (Point2{30.5, 40.5}));
}

TEST(PlanController, TheNewestRequestWinsAndOlderOnesAreCancelled) {
  PlanController controller([](const std::string&) {
    return std::make_unique<test::FakePlanner>(std::chrono::milliseconds(300));
  });
  QSignalSpy spy(&controller, &PlanController::resultReady);
  QSignalSpy busy(&controller, &PlanController::busyChanged);
  controller.request("fake", problem(10.5));
  controller.request("fake", problem(20.5));  // queued, then replaced
  const quint64 newest = controller.request("fake", problem(30.5));
  ASSERT_TRUE(spy.wait(5000));
  QTest::qWait(50);
  ASSERT_EQ(spy.count(), 1);  // the superseded plans never reach the view
  const auto response = spy.at(0).at(0).value<PlanResponse>();
  EXPECT_EQ(response.id, newest);
  EXPECT_EQ(response.problem.goal.x, 30.5);
  EXPECT_TRUE(response.result.ok());
  EXPECT_EQ(controller.completedCount(),
            2u);  // the first (cancelled) and the newest; the middle never ran
  EXPECT_FALSE(controller.isBusy());
  ASSERT_EQ(busy.count(), 2);  // busy once, idle once
  EXPECT_TRUE(busy.at(0).at(0).toBool());
  EXPECT_FALSE(busy.at(1).at(0).toBool());
}

TEST(PlanController, CancelStopsTheRunningPlan) {
  PlanController controller([](const std::string&) {
    return std::make_unique<test::FakePlanner>(std::chrono::milliseconds(20000));
  });
  QSignalSpy spy(&controller, &PlanController::resultReady);
  controller.request("fake", problem(10.5));
  QTest::qWait(20);
  controller.cancel();
  ASSERT_TRUE(spy.wait(5000));  // well before the planner's 20 s
  EXPECT_EQ(spy.at(0).at(0).value<PlanResponse>().result.status, PlanStatus::Cancelled);
}

TEST(PlanController, AnUnknownPlannerIsReportedNotCrashed) {
  PlanController controller([](const std::string&) { return std::unique_ptr<Planner>(); });
  QSignalSpy spy(&controller, &PlanController::resultReady);
  controller.request("nonesuch", problem(10.5));
  ASSERT_TRUE(spy.wait(5000));
  const auto response = spy.at(0).at(0).value<PlanResponse>();
  EXPECT_FALSE(response.result.ok());
  EXPECT_NE(response.result.message.find("nonesuch"), std::string::npos);
}

}  // namespace
}  // namespace bd
