// SPDX-License-Identifier: MIT
// Opening a file from the menus reads it in a worker: the window keeps processing events while a
// 4000 x 4000 map is read, shows it when done, reports a bad file in a dialog with the open map
// untouched, and asks again when the user edited while the file was read.
#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>

#include "tests/support/build_tree_qt.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {
namespace {

class OpenInBackground : public test::WindowTest {};

TEST_F(OpenInBackground, TheWindowProcessesEventsWhileABigMapIsRead) {
  auto window = makeWindow();
  const QString path = test::qSourcePath("maps/warehouse.yaml");
  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ticks += window->isOpening() ? 1 : 0; });
  timer.start(0);
  ASSERT_TRUE(window->openFileInBackground(path));
  EXPECT_TRUE(window->isOpening());
  EXPECT_FALSE(window->openFileInBackground(path));  // one at a time
  ASSERT_TRUE(opened.wait(60000));
  EXPECT_TRUE(opened.front().at(1).toBool());
  EXPECT_GT(ticks, 0);  // the event loop ran while the file was read
  EXPECT_FALSE(window->isOpening());
  EXPECT_EQ(window->document()->map().width(), 4000);
  EXPECT_EQ(window->document()->map().height(), 4000);
  EXPECT_TRUE(m_prompter.errors.isEmpty()) << m_prompter.errors.join('\n').toStdString();
}

TEST_F(OpenInBackground, ABadFileIsReportedAndTheOpenMapKept) {
  auto window = makeWindow();
  window->document()->load(OccupancyGrid(20, 10, 0.1), {1.5, 1.5}, {18.5, 8.5}, "bulldozer", {},
                           {});
  const OccupancyGrid before = window->document()->map();
  QFile bad(m_dir.filePath(QStringLiteral("truncated.png")));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("\x89PNG\r\n\x1a\n\0\0", 10);
  bad.close();
  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  ASSERT_TRUE(window->openFileInBackground(bad.fileName()));
  ASSERT_TRUE(opened.wait(20000));
  EXPECT_FALSE(opened.front().at(1).toBool());
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("truncated.png")));
  EXPECT_EQ(window->document()->map(), before);
}

// An edit made while the file was read is not thrown away silently: the save question comes again,
// and Cancel keeps the edited map.
TEST_F(OpenInBackground, AnEditDuringTheReadAsksBeforeItIsReplaced) {
  auto window = makeWindow();
  window->document()->load(OccupancyGrid(20, 10, 0.1), {1.5, 1.5}, {18.5, 8.5}, "bulldozer", {},
                           {});
  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  ASSERT_TRUE(window->openFileInBackground(test::qSourcePath("maps/warehouse.yaml")));
  window->document()->paintCells({{5, 5}}, CellState::Occupied, window->document()->beginStroke());
  m_prompter.saveAnswer = Prompter::SaveChoice::Cancel;
  ASSERT_TRUE(opened.wait(60000));
  EXPECT_EQ(m_prompter.saveQuestions, 1);
  EXPECT_FALSE(opened.front().at(1).toBool());
  EXPECT_EQ(window->document()->map().width(), 20);
  EXPECT_EQ(window->document()->map().state(5, 5), CellState::Occupied);
}

}  // namespace
}  // namespace bd
