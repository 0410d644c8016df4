// SPDX-License-Identifier: MIT
// Files through the main window: save and open, recovery, failed saves, exports, bad files, drag
// and drop, recent files.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include "planner/registry/planner_registry.h"
#include "planner/tracking/robot_profile.h"
#include "tests/support/build_tree_qt.h"
#include "tests/widgets/fake_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/document_robot.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/common/prompter.h"
#include "widgets/planning/plan_controller.h"

namespace bd {
namespace {

using test::ScriptedPrompter;

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

class FilesTest : public test::WindowTest {
 protected:
  // A small edited document: a wall, markers, a parameter.
  void edit(MapDocument* doc) {
    doc->load(OccupancyGrid(32, 24, 0.1), {2.5, 20.5}, {29.5, 3.5}, "fake",
              ParameterSet{{"block", "8"}}, {});
    std::vector<Cell> wall;
    for (int r = 4; r < 20; ++r)
      wall.push_back({15, r});
    doc->paintCells(wall, CellState::Occupied, doc->beginStroke());
    doc->paintCells({{3, 3}}, CellState::Unknown, doc->beginStroke());
    doc->moveGoal({27.5, 5.5});
    doc->changeParameter("block", "6");
  }
};

TEST_F(FilesTest, SaveThenOpenRoundTripsMapStartGoalAndParameters) {
  auto window = makeWindow();
  edit(window->document());
  ASSERT_TRUE(window->document()->isModified());
  ASSERT_TRUE(window->saveTo(file("saved.yaml"))) << m_prompter.errors.join('\n').toStdString();
  EXPECT_FALSE(window->document()->isModified());
  EXPECT_TRUE(QFileInfo::exists(file("saved_map.yaml")));
  EXPECT_TRUE(QFileInfo::exists(file("saved_map.pgm")));

  auto other = makeWindow();
  ASSERT_TRUE(other->openFile(file("saved.yaml"))) << m_prompter.errors.join('\n').toStdString();
  const MapDocument* a = window->document();
  const MapDocument* b = other->document();
  EXPECT_EQ(b->map().cells(), a->map().cells());
  EXPECT_DOUBLE_EQ(b->map().resolution(), 0.1);
  EXPECT_EQ(b->start(), a->start());
  EXPECT_EQ(b->goal(), (Point2{27.5, 5.5}));
  EXPECT_EQ(b->plannerName(), "fake");
  EXPECT_EQ(b->parameters(), (ParameterSet{{"block", "6"}}));
  EXPECT_FALSE(b->isModified());
  EXPECT_EQ(b->undoStack()->count(), 0);
}

// Issue #26: a scenario writes the robot as its parameters (robot-radius, clearance), not as the
// map's `robot:` key. map3 (made for the point robot) saved as a scenario and opened again by a
// window using the Pioneer 3-DX still plans for the point robot; the Pioneer chosen on map3
// before saving is the robot the reopened scenario has (map3's `robot:` does not come back).
TEST_F(FilesTest, AScenarioSavedFromMap3OpensAgainWithTheRobotItWasSavedWith) {
  auto realPlanners = [this] {
    MainWindow::Options o = test::windowOptions(m_prompter, file(QStringLiteral("recovery")));
    o.plannerFactory = {};  // the registry's planners, with the window's Pioneer 3-DX
    return std::make_unique<MainWindow>(o);
  };
  auto window = realPlanners();
  ASSERT_EQ(robotKey(documentRobot(*window->document())), QStringLiteral("p3dx"));
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/map3.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  ASSERT_EQ(robotKey(documentRobot(*window->document())), QStringLiteral("point"));
  ASSERT_TRUE(window->saveTo(file("map3_point.yaml"))) << m_prompter.errors.join('\n').toStdString();

  auto reopened = realPlanners();
  ASSERT_TRUE(reopened->openFile(file("map3_point.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  EXPECT_EQ(robotKey(documentRobot(*reopened->document())), QStringLiteral("point"));
  EXPECT_EQ(reopened->document()->parameters(), window->document()->parameters());

  ParameterSet pioneer = window->document()->parameters();
  applyRobot(*findRobotProfile("p3dx"), makePlanner("bulldozer")->parameters(), pioneer);
  window->document()->changeRobot(pioneer);
  ASSERT_TRUE(window->saveTo(file("map3_p3dx.yaml"))) << m_prompter.errors.join('\n').toStdString();
  ASSERT_TRUE(reopened->openFile(file("map3_p3dx.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  EXPECT_EQ(robotKey(documentRobot(*reopened->document())), QStringLiteral("p3dx"));
  EXPECT_EQ(reopened->document()->parameters(), pioneer);
}

TEST_F(FilesTest, AFailedSaveLeavesTheOldFileIntactAndTheDocumentModified) {
  auto window = makeWindow();
  edit(window->document());
  ASSERT_TRUE(window->saveTo(file("kept.yaml")));
  const QByteArray scenario = readAll(file("kept.yaml")), image = readAll(file("kept_map.pgm"));
  window->document()->paintCells({{1, 1}, {2, 1}}, CellState::Occupied,
                                 window->document()->beginStroke());

  // A path whose directory is a file: nothing can be written there.
  QFile blocker(file("notadir"));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  EXPECT_FALSE(window->saveTo(file("notadir/kept.yaml")));
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("notadir")));
  EXPECT_TRUE(window->document()->isModified());
  EXPECT_EQ(window->document()->filePath(), QFileInfo(file("kept.yaml")).absoluteFilePath());

  // The same target, with one of its files replaced by a non-empty directory so that the save
  // fails half-way (this works for root too): the scenario and the ROS YAML stay byte for byte.
  const QByteArray rosYaml = readAll(file("kept_map.yaml"));
  ASSERT_TRUE(QFile::remove(file("kept_map.pgm")));
  ASSERT_TRUE(QDir(m_dir.path()).mkpath(QStringLiteral("kept_map.pgm/inside")));
  EXPECT_FALSE(window->saveTo(file("kept.yaml")));
  EXPECT_EQ(m_prompter.errors.size(), 2);
  EXPECT_EQ(readAll(file("kept.yaml")), scenario);
  EXPECT_EQ(readAll(file("kept_map.yaml")), rosYaml);
  EXPECT_TRUE(window->document()->isModified());
  ASSERT_TRUE(QDir(file("kept_map.pgm")).removeRecursively());
  QFile pgm(file("kept_map.pgm"));
  ASSERT_TRUE(pgm.open(QIODevice::WriteOnly));
  pgm.write(image);
  pgm.close();

  // The same scenario in a read-only directory: the previous files stay byte for byte.
  QFile::setPermissions(m_dir.path(), QFile::ReadOwner | QFile::ExeOwner);
  const bool writable =
      QFileInfo(m_dir.path()).isWritable() && QFile(file("probe")).open(QIODevice::WriteOnly);
  QFile::remove(file("probe"));
  if (!writable) {  // root ignores permissions; the directory-is-a-file case above still ran
    EXPECT_FALSE(window->saveTo(file("kept.yaml")));
    EXPECT_EQ(readAll(file("kept.yaml")), scenario);
    EXPECT_EQ(readAll(file("kept_map.pgm")), image);
  }
  QFile::setPermissions(m_dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
}

// Dropping one map file on the window opens it; other drops are refused.
TEST_F(FilesTest, DroppingAMapFileOpensIt) {
  auto saved = makeWindow();
  edit(saved->document());
  ASSERT_TRUE(saved->saveTo(file("dropped.yaml")));
  QFile text(file("notes.txt"));
  ASSERT_TRUE(text.open(QIODevice::WriteOnly));
  text.close();

  auto window = makeWindow();
  auto drag = [&](const QList<QUrl>& urls) {
    QMimeData mime;
    mime.setUrls(urls);
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &enter);
    return enter.isAccepted();
  };
  EXPECT_FALSE(drag({QUrl::fromLocalFile(file("notes.txt"))}));
  EXPECT_FALSE(drag(
      {QUrl::fromLocalFile(file("dropped.yaml")), QUrl::fromLocalFile(file("dropped_map.yaml"))}));
  EXPECT_FALSE(drag({QUrl(QStringLiteral("https://example.org/map.yaml"))}));
  ASSERT_TRUE(drag({QUrl::fromLocalFile(file("dropped.yaml"))}));

  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(file("dropped.yaml"))});
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  QCoreApplication::sendEvent(window.get(), &drop);
  ASSERT_TRUE(opened.wait(20000));  // read in the background
  EXPECT_EQ(window->document()->filePath(), QFileInfo(file("dropped.yaml")).absoluteFilePath());
  EXPECT_EQ(window->document()->map().cells(), saved->document()->map().cells());
}

// Opened and saved files go to File > Open Recent, newest first; choosing one opens it, and
// Clear Recent Files empties the menu.
TEST_F(FilesTest, RecentFilesMenuOpensAndClears) {
  auto window = makeWindow();
  edit(window->document());
  ASSERT_TRUE(window->saveTo(file("first.yaml")));
  ASSERT_TRUE(window->saveTo(file("second.yaml")));
  QMenu* recent = nullptr;
  for (QMenu* m : window->findChildren<QMenu*>())
    if (m->title() == QStringLiteral("Open &Recent"))
      recent = m;
  ASSERT_NE(recent, nullptr);
  QStringList entries;
  for (QAction* a : recent->actions())
    if (!a->isSeparator())
      entries << a->text();
  const QString first = QDir::toNativeSeparators(QFileInfo(file("first.yaml")).absoluteFilePath());
  const QString second =
      QDir::toNativeSeparators(QFileInfo(file("second.yaml")).absoluteFilePath());
  ASSERT_GE(entries.size(), 3);
  EXPECT_EQ(entries[0], second);
  EXPECT_EQ(entries[1], first);
  EXPECT_EQ(entries.back(), QStringLiteral("Clear Recent Files"));

  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  for (QAction* a : recent->actions())
    if (a->text() == first)
      a->trigger();
  // The menu's handlers are queued (they rebuild the menu); the file is read in the background.
  ASSERT_TRUE(opened.wait(20000));
  EXPECT_EQ(window->document()->filePath(), QFileInfo(file("first.yaml")).absoluteFilePath());
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_EQ(recent->actions().front()->text(), first);  // reopened: first again
  recent->actions().back()->trigger();                  // Clear Recent Files
  QCoreApplication::processEvents();
  EXPECT_TRUE(recent->actions().isEmpty());
  EXPECT_FALSE(recent->isEnabled());
}

TEST_F(FilesTest, ABadFileIsReportedByNameAndTheOpenDocumentIsKept) {
  auto window = makeWindow();
  edit(window->document());
  const OccupancyGrid before = window->document()->map();
  QFile bad(file("broken.yaml"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("image: missing.pgm\nresolution: -1\n");
  bad.close();
  EXPECT_FALSE(window->openFile(file("broken.yaml")));
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("broken.yaml")));
  EXPECT_EQ(window->document()->map(), before);
  EXPECT_TRUE(window->document()->isModified());
}

TEST_F(FilesTest, ARecoveryFileIsOfferedAndRestored) {
  OccupancyGrid edited;
  Point2 goal;
  {
    auto crashed = makeWindow();
    edit(crashed->document());
    ASSERT_TRUE(crashed->writeRecoveryFile());
    edited = crashed->document()->map();
    goal = crashed->document()->goal();
    // No closeEvent: the window "crashes" and leaves the recovery file behind.
  }
  ASSERT_TRUE(QFileInfo::exists(file("recovery/recovery.yaml")));
  auto next = makeWindow();
  EXPECT_TRUE(next->offerRecovery());
  EXPECT_EQ(m_prompter.restoreQuestions, 1);
  EXPECT_EQ(next->document()->map().cells(), edited.cells());
  EXPECT_EQ(next->document()->goal(), goal);
  EXPECT_EQ(next->document()->parameters(), (ParameterSet{{"block", "6"}}));
  EXPECT_TRUE(next->document()->isModified());  // restored work is unsaved until saved

  // A clean exit removes it, so the next start asks nothing.
  m_prompter.saveAnswer = Prompter::SaveChoice::Discard;
  next->close();
  EXPECT_FALSE(QFileInfo::exists(file("recovery/recovery.yaml")));
  auto third = makeWindow();
  EXPECT_FALSE(third->offerRecovery());
  EXPECT_EQ(m_prompter.restoreQuestions, 1);
}

TEST_F(FilesTest, DecliningTheRecoveryDeletesIt) {
  {
    auto crashed = makeWindow();
    edit(crashed->document());
    ASSERT_TRUE(crashed->writeRecoveryFile());
  }
  m_prompter.restoreAnswer = false;
  auto next = makeWindow();
  EXPECT_FALSE(next->offerRecovery());
  EXPECT_FALSE(QFileInfo::exists(file("recovery/recovery.yaml")));
  EXPECT_FALSE(next->document()->isModified());
}

TEST_F(FilesTest, ClosingWithUnsavedChangesAsksAndCancelKeepsTheWindow) {
  auto window = makeWindow();
  window->show();
  edit(window->document());
  m_prompter.saveAnswer = Prompter::SaveChoice::Cancel;
  EXPECT_FALSE(window->close());
  EXPECT_EQ(m_prompter.saveQuestions, 1);
  m_prompter.saveAnswer = Prompter::SaveChoice::Discard;
  EXPECT_TRUE(window->close());
}

TEST_F(FilesTest, ExportsThePathAsCsvNavPathJsonAndYamlAndTheCanvasAsImages) {
  auto window = makeWindow();
  window->document()->load(OccupancyGrid(40, 20, 0.5), {2.5, 10.5}, {37.5, 10.5}, "fake", {}, {});
  QSignalSpy spy(window.get(), &MainWindow::planShown);
  window->plan();
  ASSERT_TRUE(spy.wait(5000));
  ASSERT_TRUE(window->exportPath(file("path.csv")));
  EXPECT_EQ(readAll(file("path.csv")), QByteArray("x,y\n2.5,10.5\n37.5,10.5\n"));
  ASSERT_TRUE(window->exportPath(file("path.json")));
  const QJsonObject root = QJsonDocument::fromJson(readAll(file("path.json"))).object();
  const QJsonArray poses = root["poses"].toArray();
  ASSERT_EQ(poses.size(), 2);
  // Pixel (2.5, 10.5) on a 20 px high map at 0.5 m/px: x = 1.25 m, y = (20 - 10.5) * 0.5 = 4.75 m.
  EXPECT_DOUBLE_EQ(poses[0].toObject()["pose"].toObject()["position"].toObject()["x"].toDouble(),
                   1.25);
  EXPECT_DOUBLE_EQ(poses[0].toObject()["pose"].toObject()["position"].toObject()["y"].toDouble(),
                   4.75);
  EXPECT_EQ(root["header"].toObject()["frame_id"].toString(), QStringLiteral("map"));
  ASSERT_TRUE(window->exportPath(file("path.yaml")));
  EXPECT_TRUE(readAll(file("path.yaml")).contains("position: {x: 1.25, y: 4.75, z: 0.0}"));
  EXPECT_FALSE(window->exportPath(file("path.txt")));

  ASSERT_TRUE(window->exportCanvas(file("map.png")));
  QImage png(file("map.png"));
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.width(), 2 * png.height());  // the map's aspect ratio
  ASSERT_TRUE(window->exportCanvas(file("map.svg")));
  EXPECT_TRUE(readAll(file("map.svg")).contains("<svg"));
  ASSERT_TRUE(window->exportCanvas(file("map.pdf")));
  EXPECT_TRUE(readAll(file("map.pdf")).startsWith("%PDF"));
}

}  // namespace
}  // namespace bd
