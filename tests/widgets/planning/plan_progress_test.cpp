// SPDX-License-Identifier: MIT
// Issue #13: the status bar's plan progress follows the real planner's phases in order, and its
// Cancel button stops a running plan: a cancelled status, no path shown.
#include <gtest/gtest.h>

#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <chrono>
#include <thread>

#include "planner/bulldozer/bulldozer_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"
#include "widgets/planning/plan_progress_bar.h"

namespace bd {
namespace {

// The real Bulldozer planner; after the phase `holdAfter` it waits (up to 20 s) until the plan is
// cancelled, so a test can press Cancel while the plan is surely running.
class HeldBulldozer : public Planner {
 public:
  explicit HeldBulldozer(std::string holdAfter) : m_holdAfter(std::move(holdAfter)) {}
  std::string name() const override { return m_inner.name(); }
  std::string description() const override { return m_inner.description(); }
  ParameterSpecs parameters() const override { return m_inner.parameters(); }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    StopCondition held = stop;
    held.setProgressObserver([&](const PlanProgress& p) {
      stop.reportProgress(p);
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (p.phase == m_holdAfter && !stop.shouldStop() && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    return m_inner.solve(problem, held);
  }

 private:
  BulldozerPlanner m_inner;
  std::string m_holdAfter;
};

class PlanProgressTest : public ::testing::Test {
 protected:
  std::unique_ptr<MainWindow> makeWindow(std::string holdAfter) {
    MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
    options.plannerFactory = [holdAfter](const std::string&) {
      return std::make_unique<HeldBulldozer>(holdAfter);
    };
    auto window = std::make_unique<MainWindow>(options);
    window->resize(900, 700);
    window->show();
    m_bar = window->findChild<PlanProgressBar*>(QStringLiteral("planProgress"));
    return window;
  }
  // A 120 x 120 map with a wall the path must go around.
  static OccupancyGrid walled() {
    OccupancyGrid map(120, 120);
    for (int r = 0; r < 90; ++r)
      for (int c = 55; c < 65; ++c)
        map.setState(c, r, CellState::Occupied);
    return map;
  }

  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
  PlanProgressBar* m_bar = nullptr;
};

TEST_F(PlanProgressTest, TheBarGoesThroughThePlannersPhasesInOrder) {  // #13
  auto window = makeWindow("");
  ASSERT_NE(m_bar, nullptr);
  std::vector<std::pair<int, QString>> shown;
  QObject::connect(m_bar->bar(), &QProgressBar::valueChanged, [&](int value) {
    if (value > 0)
      shown.emplace_back(value, m_bar->text());
  });
  QSignalSpy results(window->planController(), &PlanController::resultReady);
  window->document()->load(walled(), {10.5, 10.5}, {110.5, 10.5}, "bulldozer", {}, {});
  ASSERT_TRUE(results.wait(20000));
  const auto response = results.last().at(0).value<PlanResponse>();
  ASSERT_TRUE(response.result.ok()) << response.result.message;
  // The planner's own record of its phases, in the order it ran them.
  const auto& timings = response.result.timings;
  ASSERT_EQ(shown.size(), timings.size());
  for (std::size_t k = 0; k < shown.size(); ++k) {
    EXPECT_EQ(shown[k].first, static_cast<int>(k) + 1);
    EXPECT_EQ(shown[k].second, QStringLiteral("%1/%2 %3")
                                   .arg(k + 1)
                                   .arg(timings.size())
                                   .arg(QString::fromStdString(timings[k].phase)));
  }
  EXPECT_EQ(m_bar->total(), static_cast<int>(timings.size()));
}

TEST_F(PlanProgressTest, CancelStopsTheRunningPlanWithoutAPartialPath) {  // #13
  auto window = makeWindow("field");
  ASSERT_NE(m_bar, nullptr);
  QSignalSpy results(window->planController(), &PlanController::resultReady);
  window->document()->load(walled(), {10.5, 10.5}, {110.5, 10.5}, "bulldozer", {}, {});
  // The plan holds after its second phase; the bar shows it (after its short delay).
  for (int i = 0; i < 500 && !(m_bar->isVisible() && m_bar->done() == 2); ++i)
    QTest::qWait(20);
  ASSERT_TRUE(m_bar->isVisible());
  ASSERT_EQ(m_bar->done(), 2);
  EXPECT_TRUE(results.isEmpty());
  ASSERT_TRUE(m_bar->cancelButton()->isEnabled());
  QTest::mouseClick(m_bar->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(results.wait(20000));
  const auto response = results.last().at(0).value<PlanResponse>();
  EXPECT_EQ(response.result.status, PlanStatus::Cancelled);
  EXPECT_TRUE(response.result.path.empty());
  ASSERT_TRUE(window->planSession()->current().has_value());
  EXPECT_EQ(window->planSession()->current()->result.status, PlanStatus::Cancelled);
  EXPECT_TRUE(window->planSession()->current()->result.path.empty());
  EXPECT_FALSE(m_bar->isVisible());
}

}  // namespace
}  // namespace bd
