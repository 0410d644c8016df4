// SPDX-License-Identifier: MIT
#include "widgets/tracking/tracking_panel.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

namespace bd {
namespace {

OccupancyGrid roomWithBlock() {
  OccupancyGrid map(120, 100, 0.05);
  for (int r = 40; r < 60; ++r)
    for (int c = 50; c < 70; ++c)
      map.setState(c, r, CellState::Occupied);
  return map;
}

const Path kPath{{10, 20}, {100, 20}, {100, 85}, {20, 85}};

// Issue #11: the simulation's footprint is the planner's robot radius, else the profile's.
TEST(TrackingPanel, SimulatesTheFootprintThePathWasPlannedFor) {
  TrackingPanel panel;
  const double profileRadius = panel.setup().profile.footprintRadius;
  EXPECT_GT(profileRadius, 0.0);
  panel.setRobotRadius(0.1);
  EXPECT_DOUBLE_EQ(panel.setup().profile.footprintRadius, 0.1);
  panel.setRobotRadius(0.0);  // a point robot's plan: the profile's footprint
  EXPECT_DOUBLE_EQ(panel.setup().profile.footprintRadius, profileRadius);
}

TEST(TrackingPanel, RunFillsTheMetricsTable) {
  TrackingPanel panel;
  panel.resize(1400, 950);
  const QTableWidget* table = panel.metricsTable();
  ASSERT_NE(table, nullptr);
  EXPECT_TRUE(table->item(0, 0)->text().isEmpty());
  panel.setProblem(roomWithBlock(), kPath);
  QSignalSpy finished(&panel, &TrackingPanel::finished);
  QSignalSpy driven(&panel, &TrackingPanel::drivenTrajectoryChanged);
  ASSERT_TRUE(panel.run());
  EXPECT_EQ(finished.count(), 1);
  ASSERT_EQ(driven.count(), 1);
  ASSERT_NE(panel.lastRun(), nullptr);
  const TrackingMetrics& m = panel.lastRun()->result.metrics;
  // The table shows the run's numbers (X, Y, theta rows; max abs, MAE, RMSE, final columns).
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      bool ok = false;
      table->item(r, c)->text().toDouble(&ok);
      EXPECT_TRUE(ok) << r << "," << c << ": '" << table->item(r, c)->text().toStdString() << "'";
    }
  EXPECT_NEAR(table->item(0, 0)->text().toDouble(), m.x.maxAbs, 1e-3 * m.x.maxAbs + 1e-12);
  EXPECT_NEAR(table->item(3, 0)->text().toDouble(), m.maxPositionError,
              1e-3 * m.maxPositionError + 1e-12);
  // Without an offset the robot follows closely; the driven path ends at the path's end.
  EXPECT_LT(m.maxPositionError, 0.05);
  const Path pixels = driven.front().front().value<Path>();
  ASSERT_FALSE(pixels.empty());
  EXPECT_LT(distance(pixels.back(), kPath.back()), 0.5);

  if (const QString dir = qEnvironmentVariable("BULLDOZER_SCREENSHOT_DIR"); !dir.isEmpty()) {
    panel.show();
    panel.grab().save(QDir(dir).filePath("tracking_panel.png"));
    panel.exportFigure(TrackingPanel::Figure::Commands, QDir(dir).filePath("commands.png"));
    panel.exportFigure(TrackingPanel::Figure::Trajectory, QDir(dir).filePath("trajectory.png"));
  }
}

TEST(TrackingPanel, OffsetAndExports) {
  TrackingPanel panel;
  panel.setProblem(roomWithBlock(), kPath);
  TrackingSetup setup = panel.setup();
  setup.simulation.initialOffset = {0.0, 0.2, 0.0};
  panel.setSetup(setup);
  ASSERT_TRUE(panel.run());
  EXPECT_GT(panel.lastRun()->result.metrics.maxPositionError, 0.19);
  EXPECT_NEAR(panel.lastRun()->info.simulation.initialOffset.y, 0.2, 1e-9);
  QTemporaryDir dir;
  QString error;
  ASSERT_TRUE(panel.exportFigure(TrackingPanel::Figure::Tracking, dir.filePath("t.png"), &error))
      << error.toStdString();
  ASSERT_TRUE(panel.exportFigure(TrackingPanel::Figure::Commands, dir.filePath("c.pdf"), &error))
      << error.toStdString();
  EXPECT_GT(QFile(dir.filePath("t.png")).size(), 1000);
  EXPECT_GT(QFile(dir.filePath("c.pdf")).size(), 1000);
  EXPECT_FALSE(panel.exportFigure(TrackingPanel::Figure::Tracking, dir.filePath("t.bmp"), &error));
  ASSERT_TRUE(panel.exportLog(dir.filePath("log.csv"), &error)) << error.toStdString();
  QFile log(dir.filePath("log.csv"));
  ASSERT_TRUE(log.open(QIODevice::ReadOnly));
  const int lines = QString::fromUtf8(log.readAll()).trimmed().count('\n');
  EXPECT_EQ(static_cast<std::size_t>(lines), panel.lastRun()->result.steps.size());
}

// The Run button's way: the simulation runs in a worker, the panel says so, and the result is the
// same as the waiting run()'s.
TEST(TrackingPanel, StartSimulatesInAWorkerAndShowsTheSameResult) {
  TrackingPanel reference;
  reference.setProblem(roomWithBlock(), kPath);
  ASSERT_TRUE(reference.run());

  TrackingPanel panel;
  panel.setProblem(roomWithBlock(), kPath);
  QSignalSpy finished(&panel, &TrackingPanel::finished);
  panel.start();
  EXPECT_TRUE(panel.isRunning());
  ASSERT_TRUE(finished.wait(30000));
  EXPECT_FALSE(panel.isRunning());
  ASSERT_NE(panel.lastRun(), nullptr);
  EXPECT_EQ(panel.lastRun()->result.steps.size(), reference.lastRun()->result.steps.size());
  EXPECT_EQ(panel.lastRun()->result.metrics.maxPositionError,
            reference.lastRun()->result.metrics.maxPositionError);
}

// A new path while a run is in flight: that run's result is for the old path and is dropped.
TEST(TrackingPanel, ANewProblemDropsTheRunInFlight) {
  TrackingPanel panel;
  panel.setProblem(roomWithBlock(), kPath);
  QSignalSpy finished(&panel, &TrackingPanel::finished);
  panel.start();
  const Path other{{10, 20}, {100, 20}};
  panel.setProblem(roomWithBlock(), other);
  EXPECT_FALSE(panel.isRunning());
  EXPECT_FALSE(finished.wait(1000));  // the old run ends (in ~0.1 s), but nothing is shown
  EXPECT_EQ(panel.lastRun(), nullptr);
  panel.start();
  ASSERT_TRUE(finished.wait(30000));
  ASSERT_NE(panel.lastRun(), nullptr);
  EXPECT_LT(panel.lastRun()->info.referenceLength, 90.0 * 0.05 + 0.1);  // the new, shorter path
}

TEST(TrackingPanel, RunWithoutAPathFails) {
  TrackingPanel panel;
  QSignalSpy failed(&panel, &TrackingPanel::failed);
  EXPECT_FALSE(panel.run());
  EXPECT_EQ(failed.count(), 1);
  panel.setProblem(roomWithBlock(), Path{{10, 10}, {500, 10}});  // leaves the map
  EXPECT_FALSE(panel.run());
  EXPECT_EQ(failed.count(), 2);
  EXPECT_EQ(panel.lastRun(), nullptr);
}

}  // namespace
}  // namespace bd
