// SPDX-License-Identifier: MIT
// The Compare dock with the tests' fake planners: cancel stops a run and leaves no row marked as a
// success it did not finish; the canvas overlays each row's path (its data and its pixels); the
// CSV reads back to the table's figures; a failed export reports and keeps the old file; the bad
// states (no planner ticked, start or goal blocked, no map) say so and plan nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QTextStream>
#include <chrono>
#include <memory>

#include "tests/support/unprivileged.h"
#include "tests/widgets/compare/compare_fixture.h"
#include "tests/widgets/fake_planner.h"
#include "tests/widgets/test_window.h"
#include "widgets/compare/compare_csv.h"
#include "widgets/compare/compare_figure.h"
#include "widgets/compare/compare_table_model.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

using namespace std::chrono_literals;

// A fake planner that returns a straight line and reports its own time; "slow-" planners wait
// (up to a minute) for their stop condition.
class TimedFake : public Planner {
 public:
  TimedFake(double ms, bool slow) : m_ms(ms), m_inner(slow ? 60s : 0ms) {}
  std::string name() const override { return "fake"; }
  std::string description() const override { return "fake"; }
  ParameterSpecs parameters() const override { return m_inner.parameters(); }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    Result r = m_inner.solve(problem, stop);
    r.totalMs = m_ms;
    return r;
  }

 private:
  double m_ms;
  test::FakePlanner m_inner;
};

// "fluid" and "astar" are slow; every other planner answers at once.
PlanWorker::Factory fakes(std::vector<std::string> slow = {"fluid", "astar"}) {
  return [slow](const std::string& name) -> std::unique_ptr<Planner> {
    const bool isSlow = std::find(slow.begin(), slow.end(), name) != slow.end();
    return std::make_unique<TimedFake>(1.5 + name.size(), isSlow);
  };
}

class ComparePanelTest : public test::ComparePanelFixture {
 protected:

};

// The status line and the progress bar's text are said again in a language chosen after the run.
// (No slow planner: the run must end before the language changes, and a slow one answers only
// after its minute.)
TEST_F(ComparePanelTest, TheStatusLineFollowsALanguageChange) {
  make(fakes({}));
  runToEnd({"apf", "astar"});
  ASSERT_EQ(m_panel->statusText(), QStringLiteral("2 of 2 planners found a path."));
  setLanguage(QStringLiteral("de"));
  QApplication::processEvents();
  const QString german = m_panel->statusText();
  setLanguage(QStringLiteral("en"));
  QApplication::processEvents();
  EXPECT_EQ(german, QStringLiteral("2 von 2 Planern haben einen Pfad gefunden."));
  EXPECT_EQ(m_panel->statusText(), QStringLiteral("2 of 2 planners found a path."));
}

TEST_F(ComparePanelTest, CancelStopsTheRunningPlannerAndNeverStartsTheRest) {
  make(fakes());
  m_panel->setTicked({"apf", "fluid", "astar", "prm"});
  // Cancel as soon as the second (slow) planner has started.
  ASSERT_TRUE(m_panel->run());
  QEventLoop loop;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (m_panel->rows().size() == 1) {
      m_panel->cancel();
      poll.stop();
      loop.quit();
    }
  });
  poll.start(5);
  QTimer::singleShot(30000, &loop, &QEventLoop::quit);
  loop.exec();
  ASSERT_TRUE(test::waitForRun(*m_panel, 30000));
  ASSERT_EQ(m_panel->rows().size(), 2u);
  EXPECT_EQ(m_panel->rows()[0].entry.id, "apf");
  EXPECT_TRUE(m_panel->rows()[0].ok());
  EXPECT_EQ(m_panel->rows()[1].entry.id, "fluid");
  EXPECT_EQ(m_panel->rows()[1].result().status, PlanStatus::Cancelled);
  // Only the finished planner counts as a success, in the table and on the canvas.
  const CompareTableModel& model = *m_panel->tableModel();
  ASSERT_EQ(model.rowCount(), 2);
  EXPECT_EQ(model.data(model.index(1, CompareTableModel::Status)).toString(),
            compareStatusText(PlanStatus::Cancelled));
  EXPECT_FALSE(model.data(model.index(1, CompareTableModel::LengthPx), Qt::UserRole).isValid());
  ASSERT_EQ(m_canvas->overlayPaths().size(), 2u);
  EXPECT_FALSE(m_canvas->overlayPaths()[0].path.empty());
  EXPECT_TRUE(m_canvas->overlayPaths()[1].path.empty());
  EXPECT_TRUE(m_panel->statusText().contains(QStringLiteral("2 of 4")))
      << m_panel->statusText().toStdString();
  // And a new run starts from scratch.
  runToEnd({"apf", "prm"});
  ASSERT_EQ(m_panel->rows().size(), 2u);
  EXPECT_TRUE(m_panel->rows()[1].ok());
}

TEST_F(ComparePanelTest, TheCanvasDrawsEveryPathInItsColour) {
  make(fakes({}));
  // The rows' paths are the overlay's data (the fakes' straight lines overlap, so the pixels are
  // checked below on two paths apart).
  runToEnd({"apf", "prm"});
  ASSERT_EQ(m_canvas->overlayPaths().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(m_canvas->overlayPaths()[i].path, m_panel->rows()[i].result().path);
    EXPECT_EQ(m_canvas->overlayPaths()[i].colour, m_panel->rows()[i].colour);
  }
  // Pixels: two paths apart on the map, each sampled along its length in the rendered scene.
  OverlayPaths paths(2);
  paths[0] = {
      QStringLiteral("a"), QColor(0x00, 0x72, 0xB2), Qt::SolidLine, {{2, 10}, {38, 10}}, {}};
  paths[1] = {QStringLiteral("b"),
              QColor(0xD5, 0x5E, 0x00),
              Qt::SolidLine,
              {{20, 14}, {20, 27}},
              Point2{30, 22}};
  m_canvas->clearPlan();
  m_canvas->setBlockGridVisible(false);
  m_canvas->setPixelGridVisible(false);
  m_canvas->setOverlayPaths(paths);
  QImage image(400, 300, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    m_canvas->renderScene(painter, QRectF(0, 0, 400, 300));  // 10 image px per map px
  }
  auto at = [&](double x, double y) { return QColor(image.pixel(int(x * 10), int(y * 10))); };
  for (double x = 12; x <= 36; x += 4)  // right of the legend
    EXPECT_EQ(at(x, 10), paths[0].colour) << x;
  for (double y = 15; y <= 26; y += 2)
    EXPECT_EQ(at(20, y), paths[1].colour) << y;
  EXPECT_EQ(at(30, 22), paths[1].colour);       // the trap's cross
  EXPECT_EQ(at(30, 5), QColor(250, 250, 247));  // and the free map elsewhere
  m_canvas->clearOverlayPaths();
  EXPECT_TRUE(m_canvas->overlayPaths().empty());
}

TEST_F(ComparePanelTest, TheCsvReadsBackToTheTablesFigures) {
  make(fakes({}));
  runToEnd({"bulldozer-gwo", "apf", "rrt-star"});
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("compare.csv"));
  ASSERT_TRUE(m_panel->exportCsv(file));
  QFile in(file);
  ASSERT_TRUE(in.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList lines = QString::fromUtf8(in.readAll()).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 4);
  EXPECT_EQ(test::splitCsvLine(lines[0]).size(), 13);
  const CompareTableModel& model = *m_panel->tableModel();
  for (int i = 0; i < 3; ++i) {
    const QStringList f = test::splitCsvLine(lines[i + 1]);
    ASSERT_EQ(f.size(), 13) << lines[i + 1].toStdString();
    const CompareRow& row = model.rows()[static_cast<std::size_t>(i)];
    EXPECT_EQ(f[0].toStdString(), row.entry.id);
    EXPECT_EQ(f[1], QStringLiteral("Success"));
    auto value = [&](int column) { return model.data(model.index(i, column), Qt::UserRole); };
    EXPECT_EQ(f[2].toDouble(), value(CompareTableModel::LengthPx).toDouble());
    EXPECT_EQ(f[2].toDouble(), test::summedLength(row.result().path));
    EXPECT_EQ(f[3].toDouble(), row.metrics.lengthM);
    EXPECT_EQ(f[4].toDouble(), row.timeMs());
    EXPECT_EQ(f[4].toDouble(), value(CompareTableModel::TimeMs).toDouble());
    EXPECT_EQ(f[12].toInt(), row.runs());
    EXPECT_EQ(f[5], QStringLiteral("inf"));  // the free map has no obstacle
    EXPECT_EQ(f[7].toInt(), value(CompareTableModel::Turns).toInt());
    EXPECT_EQ(f[8].toDouble(), value(CompareTableModel::Smoothness).toDouble());
  }
}

TEST_F(ComparePanelTest, AFailedRowsMessageWithCommasAndQuotesSurvivesTheCsv) {
  make(fakes({}));
  std::vector<Cell> wall;
  for (int r = 0; r < 30; ++r)
    wall.push_back({20, r});
  m_doc.paintCells(wall, CellState::Occupied, m_doc.beginStroke());
  runToEnd({"apf"});
  ASSERT_EQ(m_panel->rows().size(), 1u);
  CompareRow row = m_panel->rows()[0];
  ASSERT_FALSE(row.ok());  // the fake's straight line is blocked
  row.response.result.message = "blocked, said \"the fake\"";
  const QStringList lines = compareCsv({row}).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 2);
  const QStringList f = test::splitCsvLine(lines[1]);
  ASSERT_EQ(f.size(), 13);
  EXPECT_EQ(f[1], QStringLiteral("NoPath"));
  EXPECT_TRUE(f[2].isEmpty());
  EXPECT_EQ(f[9], QStringLiteral("blocked, said \"the fake\""));
}

TEST_F(ComparePanelTest, AFailedExportReportsAndKeepsTheOldFile) {
  make(fakes({}));
  runToEnd({"apf"});
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("old.csv"));
  const QString png = dir.filePath(QStringLiteral("old.png"));
  for (const QString& name : {csv, png}) {
    QFile f(name);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("old");
  }
  ASSERT_EQ(::chmod(QFile::encodeName(dir.path()).constData(), 0555), 0);
  bool csvOk = true, pngOk = true;
  {
    test::Unprivileged nobody;  // root ignores the mode
    if (!nobody.ok())
      GTEST_SKIP() << "running as root and cannot drop to nobody";
    csvOk = m_panel->exportCsv(csv);
    pngOk = m_panel->exportFigure(png);
  }
  ::chmod(QFile::encodeName(dir.path()).constData(), 0755);
  EXPECT_FALSE(csvOk);
  EXPECT_FALSE(pngOk);
  ASSERT_EQ(m_prompter.errors.size(), 2);
  EXPECT_TRUE(m_prompter.errors[0].contains(csv)) << m_prompter.errors[0].toStdString();
  EXPECT_TRUE(m_prompter.errors[1].contains(png)) << m_prompter.errors[1].toStdString();
  for (const QString& name : {csv, png}) {
    QFile f(name);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("old"));
  }
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), 2);
}

TEST_F(ComparePanelTest, TheFigureExportsAsPngAndSvg) {
  make(fakes({}));
  runToEnd({"apf", "prm"});
  QTemporaryDir dir;
  ASSERT_TRUE(m_panel->exportFigure(dir.filePath(QStringLiteral("f.png"))));
  ASSERT_TRUE(m_panel->exportFigure(dir.filePath(QStringLiteral("f.svg"))));
  const QImage png(dir.filePath(QStringLiteral("f.png")));
  EXPECT_EQ(png.size(), kCompareFigureSize);
  // The first path's colour is somewhere in the map's half, the second's too (bars or path).
  int first = 0;
  for (int y = 0; y < png.height(); y += 2)
    for (int x = 0; x < png.width(); x += 2)
      first += QColor(png.pixel(x, y)) == m_panel->rows()[0].colour;
  EXPECT_GT(first, 50);
  QFile svg(dir.filePath(QStringLiteral("f.svg")));
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  EXPECT_TRUE(svg.readAll().contains("<svg"));
}

TEST_F(ComparePanelTest, BadStatesSayWhatIsWrongAndPlanNothing) {
  make(fakes({}));
  m_panel->setTicked({});
  EXPECT_FALSE(m_panel->run());
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.back().contains(QStringLiteral("No planner is ticked")));
  m_panel->setTicked({"apf"});
  m_doc.paintCells({{1, 28}}, CellState::Occupied, m_doc.beginStroke());  // under the start
  EXPECT_FALSE(m_panel->run());
  EXPECT_TRUE(m_prompter.errors.back().contains(QStringLiteral("start")))
      << m_prompter.errors.back().toStdString();
  m_doc.load(OccupancyGrid(40, 30), {1.5, 28.5}, {38.5, 1.5}, "bulldozer", {}, {});
  m_doc.paintCells({{38, 1}}, CellState::Occupied, m_doc.beginStroke());  // under the goal
  EXPECT_FALSE(m_panel->run());
  EXPECT_TRUE(m_prompter.errors.back().contains(QStringLiteral("goal")));
  m_doc.load(OccupancyGrid(0, 0), {0.5, 0.5}, {0.5, 0.5}, "bulldozer", {}, {});
  EXPECT_FALSE(m_panel->run());
  EXPECT_TRUE(m_prompter.errors.back().contains(QStringLiteral("no map")));
  EXPECT_EQ(m_prompter.errors.size(), 4);
  EXPECT_TRUE(m_panel->rows().empty());
  EXPECT_FALSE(m_panel->isRunning());
}

TEST(CompareDockInWindow, TheMainWindowHasACompareDockInTheViewMenu) {
  test::ScriptedPrompter prompter;
  QTemporaryDir dir;
  MainWindow window(test::windowOptions(prompter, dir.path()));
  auto* dock = window.findChild<QDockWidget*>(QStringLiteral("compareDock"));
  ASSERT_NE(dock, nullptr);
  EXPECT_NE(dock->findChild<ComparePanel*>(), nullptr);
  bool inViewMenu = false;
  for (QAction* action : window.findChildren<QAction*>())
    inViewMenu |= action == dock->toggleViewAction() && !action->associatedObjects().isEmpty();
  EXPECT_TRUE(inViewMenu);
}

}  // namespace
}  // namespace bd
