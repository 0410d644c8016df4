// SPDX-License-Identifier: MIT
// Issue #26: Compare runs each planner once to warm up and then `repeats` times, and shows the
// median time and the range of the timed runs; every planner of the dock has its own colour.
// (A comparison that no longer belongs to the map: compare_stale_test.cpp.)
#include <gtest/gtest.h>

#include <QApplication>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "tests/widgets/compare/compare_fixture.h"
#include "tests/widgets/fake_planner.h"
#include "widgets/compare/compare_entry.h"
#include "widgets/compare/compare_palette.h"
#include "widgets/compare/compare_table_model.h"

namespace bd {
namespace {

// Counts its calls per planner name, across the worker threads; reports the times of `kTimes`
// in turn: the first (the warm-up) far slower than the rest.
struct CallLog {
  std::mutex mutex;
  std::map<std::string, int> calls;
  int next(const std::string& name) {
    const std::lock_guard lock(mutex);
    return calls[name]++;
  }
};

constexpr double kTimes[] = {100.0, 3.0, 1.0, 2.0, 5.0, 4.0};

class CountingFake : public Planner {
 public:
  CountingFake(std::string name, CallLog* log) : m_name(std::move(name)), m_log(log) {}
  std::string name() const override { return m_name; }
  std::string description() const override { return "fake"; }
  ParameterSpecs parameters() const override { return m_inner.parameters(); }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    const int call = m_log->next(m_name);
    Result r = m_inner.solve(problem, stop);
    r.totalMs = kTimes[call % 6];
    return r;
  }

 private:
  std::string m_name;
  CallLog* m_log;
  test::FakePlanner m_inner;
};

class CompareRepeatsTest : public test::ComparePanelFixture {
 protected:
  CompareRepeatsTest() {
    make([this](const std::string& name) { return std::make_unique<CountingFake>(name, &m_log); });
  }
  int solves(const std::string& name) {
    const std::lock_guard lock(m_log.mutex);
    return m_log.calls[name];
  }

  CallLog m_log;
};

TEST_F(CompareRepeatsTest, EachPlannerRunsAfterAWarmUpAndTheTableShowsTheMedianAndRange) {  // #26
  EXPECT_EQ(m_panel->repeats(), 5);  // the default
  m_panel->setRepeats(3);
  runToEnd({"apf", "astar"});
  EXPECT_EQ(solves("apf"), 4);  // one warm-up, three timed
  EXPECT_EQ(solves("astar"), 4);
  const CompareTableModel& model = *m_panel->tableModel();
  ASSERT_EQ(model.rowCount(), 2);
  for (int i = 0; i < 2; ++i) {
    const CompareRow& row = model.rows()[static_cast<std::size_t>(i)];
    EXPECT_EQ(row.runs(), 3);
    // 3, 1, 2 ms: the warm-up's 100 ms is not among them.
    EXPECT_DOUBLE_EQ(model.data(model.index(i, CompareTableModel::TimeMs), Qt::UserRole).toDouble(),
                     2.0);
    EXPECT_DOUBLE_EQ(
        model.data(model.index(i, CompareTableModel::TimeRangeMs), Qt::UserRole).toDouble(), 2.0);
    EXPECT_EQ(model.data(model.index(i, CompareTableModel::TimeRangeMs)).toString(),
              QStringLiteral("%1–%2").arg(QLocale().toString(1.0, 'f', 3),
                                          QLocale().toString(3.0, 'f', 3)));
  }
  // One run: no warm-up and no range.
  m_panel->setRepeats(1);
  runToEnd({"apf"});
  EXPECT_EQ(solves("apf"), 5);
  EXPECT_EQ(m_panel->rows()[0].runs(), 1);
  EXPECT_FALSE(model.data(model.index(0, CompareTableModel::TimeRangeMs), Qt::UserRole).isValid());
}

// CIE L*a*b* of an sRGB colour (D65), for how far apart two colours look (CIE76).
std::array<double, 3> lab(const QColor& c) {
  auto linear = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = linear(c.redF()), g = linear(c.greenF()), b = linear(c.blueF());
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

TEST_F(CompareRepeatsTest, EveryPlannerHasAClearlyDistinctColour) {  // #26
  std::vector<std::string> all;
  for (const CompareEntry& e : compareEntries())
    all.push_back(e.id);
  ASSERT_LE(all.size(), static_cast<std::size_t>(kComparePaletteSize));
  m_panel->setRepeats(1);
  runToEnd(all);
  const auto& rows = m_panel->rows();
  ASSERT_EQ(rows.size(), all.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].style, Qt::SolidLine) << rows[i].entry.id;
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const auto a = lab(rows[i].colour), b = lab(rows[j].colour);
      const double distance = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      EXPECT_GE(distance, 25.0) << rows[i].entry.id << " and " << rows[j].entry.id;
    }
  }
  // A planner keeps its colour whatever else is ticked.
  const QColor astar =
      rows[static_cast<std::size_t>(compareEntryIndex(*findCompareEntry("astar")))].colour;
  runToEnd({"astar"});
  EXPECT_EQ(m_panel->rows()[0].colour, astar);
}

}  // namespace
}  // namespace bd
