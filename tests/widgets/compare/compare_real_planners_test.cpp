// SPDX-License-Identifier: MIT
// The Compare dock with the REAL planners on the paper's map 3 (issue 12): every ticked planner
// gets one row, in order, planned with the parameters it should have (the document's for
// Bulldozer with its optimizer, defaults and a fixed seed for the others), and each row shows
// exactly the figures of its Result: length summed here segment by segment, turns and turning
// counted here, clearance by brute force over every blocked pixel, time as the planner reported
// it. Re-planning each entry here, outside the dock, gives the same path (seeds fixed). The
// canvas overlays and the chart show the same rows.
#include <gtest/gtest.h>

#include <QLocale>
#include <memory>

#include "planner/map/map_io.h"
#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree.h"
#include "tests/widgets/compare/compare_fixture.h"
#include "widgets/compare/compare_chart.h"
#include "widgets/compare/compare_entry.h"
#include "widgets/compare/compare_table_model.h"

namespace bd {
namespace {

class CompareRealPlanners : public ::testing::Test {
 protected:
  void SetUp() override {
    LoadedMap loaded = loadMap(test::sourcePath("maps/map3.yaml"));
    ASSERT_TRUE(loaded.start && loaded.goal);
    m_doc.load(loaded.grid, *loaded.start, *loaded.goal, "bulldozer",
               {{"block", "10"}, {"seed", "7"}, {"robot-radius", "0.05"}}, {});
    m_canvas = std::make_unique<MapCanvas>(&m_doc);
    m_panel = std::make_unique<ComparePanel>(&m_doc, m_canvas.get(), &m_prompter);
    m_panel->setRepeats(1);  // one run each: the figures are checked, not the times' spread
  }

  // What entry `e` must plan with, written out here rather than through compareParameters.
  ParameterSet expectedParameters(const CompareEntry& e) const {
    if (e.plannerName == "bulldozer")
      return {{"block", "10"}, {"seed", "7"}, {"robot-radius", "0.05"}, {"optimizer", e.optimizer}};
    ParameterSet set{{"robot-radius", "0.05"}};
    const ParameterSpecs specs = makePlanner(e.plannerName)->parameters();
    if (findSpec(specs, "seed"))
      set.set("seed", "1");
    return set;
  }

  MapDocument m_doc;
  std::unique_ptr<MapCanvas> m_canvas;
  test::ScriptedPrompter m_prompter;
  std::unique_ptr<ComparePanel> m_panel;
};

TEST_F(CompareRealPlanners, EveryPlannerGetsARowWithExactlyItsResultsFigures) {
  std::vector<std::string> all;
  for (const CompareEntry& e : compareEntries())
    all.push_back(e.id);
  m_panel->setTicked(all);
  ASSERT_TRUE(m_panel->run()) << m_panel->statusText().toStdString();
  ASSERT_TRUE(test::waitForRun(*m_panel));
  EXPECT_TRUE(m_prompter.errors.isEmpty());

  const CompareTableModel& model = *m_panel->tableModel();
  ASSERT_EQ(model.rowCount(), static_cast<int>(all.size()));
  const OccupancyGrid& map = m_doc.map();
  int successes = 0;
  for (int i = 0; i < model.rowCount(); ++i) {
    const CompareRow& row = model.rows()[static_cast<std::size_t>(i)];
    const CompareEntry& entry = compareEntries()[static_cast<std::size_t>(i)];
    SCOPED_TRACE(entry.id);
    EXPECT_EQ(row.entry, entry);
    EXPECT_EQ(row.response.problem.parameters, expectedParameters(entry));
    EXPECT_EQ(row.response.problem.start, m_doc.start());
    EXPECT_EQ(row.response.problem.goal, m_doc.goal());
    auto cell = [&](int column, int role = Qt::UserRole) {
      return model.data(model.index(i, column), role);
    };
    EXPECT_EQ(cell(CompareTableModel::Planner, Qt::DisplayRole).toString(),
              compareEntryLabel(entry));
    EXPECT_EQ(cell(CompareTableModel::TimeMs).toDouble(), row.result().totalMs);

    // The same entry planned here, outside the dock: the same status and path (fixed seeds).
    const Result again =
        makePlanner(entry.plannerName)
            ->solve({m_doc.snapshot(), m_doc.start(), m_doc.goal(), expectedParameters(entry)},
                    StopCondition::never());
    EXPECT_EQ(row.result().status, again.status);
    EXPECT_EQ(row.result().path, again.path);

    if (!row.result().ok()) {
      EXPECT_FALSE(cell(CompareTableModel::LengthPx).isValid());
      EXPECT_TRUE(cell(CompareTableModel::LengthPx, Qt::DisplayRole).toString().isEmpty());
      continue;
    }
    ++successes;
    const Path& path = row.result().path;
    const double length = test::summedLength(path);
    EXPECT_NEAR(cell(CompareTableModel::LengthPx).toDouble(), length, 1e-9);
    EXPECT_EQ(cell(CompareTableModel::LengthPx, Qt::DisplayRole).toString(),
              QLocale().toString(length, 'f', 2));
    const test::Turning turning = test::turningOf(path);
    EXPECT_EQ(cell(CompareTableModel::Turns).toInt(), turning.turns);
    EXPECT_NEAR(cell(CompareTableModel::Smoothness).toDouble(),
                turning.totalRad / (length * map.resolution()), 1e-9);
    EXPECT_NEAR(cell(CompareTableModel::ClearanceM).toDouble(),
                test::bruteForceClearance(map, path) * map.resolution(), 1e-9);
  }
  // Bulldozer solves map 3 with every optimizer; so do A* and RRT-Connect.
  EXPECT_GE(successes, 7);
  for (int i : {0, 1, 2, 3, 4, 8, 11})
    EXPECT_TRUE(model.rows()[static_cast<std::size_t>(i)].ok()) << compareEntries()[i].id;

  // The canvas shows each row's path in its colour; the chart one bar per row.
  const OverlayPaths& overlays = m_canvas->overlayPaths();
  ASSERT_EQ(overlays.size(), model.rows().size());
  const std::vector<CompareChart::Bar> bars = m_panel->chart()->bars();
  ASSERT_EQ(bars.size(), model.rows().size());
  for (std::size_t i = 0; i < overlays.size(); ++i) {
    const CompareRow& row = model.rows()[i];
    EXPECT_EQ(overlays[i].colour, row.colour);
    EXPECT_EQ(overlays[i].path, row.ok() ? row.result().path : Path{});
    EXPECT_EQ(overlays[i].trap, row.result().trap);
    EXPECT_EQ(bars[i].colour, row.colour);
    EXPECT_EQ(bars[i].lengthPx.has_value(), row.ok());
    if (row.ok()) {
      EXPECT_DOUBLE_EQ(*bars[i].lengthPx, test::summedLength(row.result().path));
    }
    EXPECT_DOUBLE_EQ(bars[i].timeMs, row.result().totalMs);
    EXPECT_TRUE(bars[i].label.startsWith(compareEntryLabel(row.entry)));
  }
  // The first eight colours are all different.
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = i + 1; j < 8; ++j)
      EXPECT_NE(overlays[i].colour, overlays[j].colour);
}

}  // namespace
}  // namespace bd
