// SPDX-License-Identifier: MIT
// The main window planning through the REAL Bulldozer planner in the worker (not the fake one the
// other widget tests use): the path it shows is collision-free by the tests' own check, a cancel
// from the GUI in the middle of a plan leaves no path (nor the points chosen so far) on the
// canvas, and the next plan shows the first one's path again.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <QTest>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/path_checks.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"

namespace bd {
namespace {

constexpr int kLong = 30000;  // ms: generous, for a loaded 2-core machine

// Where the worker's plan is held: every plan's stop checks are counted; when armed, the plan's
// last-but-one check (after the points in the blocks are chosen: the detours', the shortcuts' or
// the taut path's)
// waits until the test releases it, then answers with the GUI's own stop condition.
struct Hold {
  std::atomic<bool> armed{false};
  std::atomic<bool> reached{false};
  std::atomic<bool> released{false};
  std::atomic<long> lastChecks{0};  // of the last successful plan
};

// The real planner from the registry; only its stop condition passes through the hold.
class HeldPlanner final : public Planner {
 public:
  HeldPlanner(std::unique_ptr<Planner> real, std::shared_ptr<Hold> hold)
      : m_real(std::move(real)), m_hold(std::move(hold)) {}
  std::string name() const override { return m_real->name(); }
  std::string description() const override { return m_real->description(); }
  ParameterSpecs parameters() const override { return m_real->parameters(); }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    const long holdAt = m_hold->armed.exchange(false) ? m_hold->lastChecks - 1 : 0;
    auto checks = std::make_shared<std::atomic<long>>(0);
    const StopCondition counted = StopCondition::withProbe([stop, checks, holdAt, hold = m_hold] {
      if (++*checks == holdAt) {
        hold->reached = true;
        while (!hold->released)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      return stop.reason();
    });
    Result result = m_real->solve(problem, counted);
    if (result.ok())
      m_hold->lastChecks = checks->load();
    return result;
  }

 private:
  std::unique_ptr<Planner> m_real;
  std::shared_ptr<Hold> m_hold;
};

class RealPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
    options.plannerFactory = [hold = m_hold](const std::string& name) -> std::unique_ptr<Planner> {
      auto real = makePlanner(name);
      if (!real)
        return nullptr;
      return std::make_unique<HeldPlanner>(std::move(real), hold);
    };
    m_window = std::make_unique<MainWindow>(options);
    m_window->show();
    ASSERT_TRUE(m_window->openFile(test::qSourcePath("maps/map4.yaml")));
    ASSERT_EQ(m_window->document()->plannerName(), "bulldozer");
  }

  // A failed assertion must not leave the worker held (the window's destructor waits for it).
  void TearDown() override { m_hold->released = true; }

  // Waits until the worker is idle and the canvas shows a plan with `status`.
  bool waitForShown(PlanStatus status) {
    return QTest::qWaitFor(
        [&] {
          const auto& plan = m_window->planSession()->current();
          return plan && plan->result.status == status && !m_window->planController()->isBusy();
        },
        kLong);
  }

  // The shown path, checked against the planned map grown by the planned robot radius (the
  // tests' own brute-force inflation and exact segment check).
  void expectShownPathCollisionFree() {
    const PlanResponse& plan = *m_window->planSession()->current();
    const OccupancyGrid& map = *plan.problem.map;
    const double radius = std::stod(plan.problem.parameters.raw("robot-radius").value_or("0"));
    const OccupancyGrid grown = test::inflateBruteForce(map, radius / map.resolution());
    ASSERT_FALSE(plan.result.path.empty());
    EXPECT_EQ(plan.result.path.front(), plan.problem.start);
    EXPECT_EQ(plan.result.path.back(), plan.problem.goal);
    const auto collision = test::findCollision(grown, plan.result.path);
    EXPECT_FALSE(collision.has_value()) << collision.value_or("");
  }

  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
  std::shared_ptr<Hold> m_hold = std::make_shared<Hold>();
  std::unique_ptr<MainWindow> m_window;
};

TEST_F(RealPlannerTest, PlansCancelsMidPlanAndReplans) {
  m_window->plan();
  ASSERT_TRUE(waitForShown(PlanStatus::Success));
  expectShownPathCollisionFree();
  const Path first = m_window->planSession()->current()->result.path;
  ASSERT_GT(m_hold->lastChecks.load(), 2);

  // Hold the next plan at a stop check inside the pipeline, cancel from the GUI, let it go on.
  m_hold->armed = true;
  m_window->plan();
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_hold->reached.load(); }, kLong));
  m_window->cancelPlan();
  m_hold->released = true;
  ASSERT_TRUE(waitForShown(PlanStatus::Cancelled));
  EXPECT_TRUE(m_window->planSession()->current()->result.stoppedIn == "detours" ||
              m_window->planSession()->current()->result.stoppedIn == "shortcuts" ||
              m_window->planSession()->current()->result.stoppedIn == "taut")
      << m_window->planSession()->current()->result.stoppedIn;
  const Result& cancelled = m_window->planSession()->current()->result;
  EXPECT_TRUE(cancelled.path.empty()) << cancelled.path.size() << " waypoints shown";
  EXPECT_TRUE(cancelled.segmentKinds.empty());
  EXPECT_TRUE(cancelled.keyPoints.empty()) << cancelled.keyPoints.size() << " key points shown";

  // The cancel left nothing broken in the worker's planner: the same path again.
  m_window->plan();
  ASSERT_TRUE(waitForShown(PlanStatus::Success));
  expectShownPathCollisionFree();
  EXPECT_EQ(m_window->planSession()->current()->result.path, first);
}

}  // namespace
}  // namespace bd
