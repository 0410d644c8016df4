// SPDX-License-Identifier: MIT
// README "Bad input" in the application: opening each bad file shows one dialog (through the
// prompter) naming the file and the problem, and the open map is untouched; a map whose start or
// goal cannot be planned opens with a warning; a save onto a full disk, into a read-only folder or
// a folder that vanished shows a dialog and leaves the old files byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>

#include "planner/map/atomic_file.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/unprivileged.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {
namespace {

using test::ScriptedPrompter;

const QString kMap4 = test::qSourcePath("maps/map4.yaml");

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

class BadInputWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    QFile::setPermissions(m_dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                            QFile::ReadGroup | QFile::ExeGroup | QFile::ReadOther |
                                            QFile::ExeOther);
    m_window = std::make_unique<MainWindow>(
        test::windowOptions(m_prompter, m_dir.filePath(QStringLiteral("recovery"))));
    // The open document: map4 with an edit, not yet saved.
    ASSERT_TRUE(m_window->openFile(kMap4));
    MapDocument* doc = m_window->document();
    doc->paintCells({{1, 1}, {2, 1}}, CellState::Occupied, doc->beginStroke());
    m_before = doc->map();
    m_start = doc->start();
    m_goal = doc->goal();
    m_prompter.errors.clear();
  }
  void TearDown() override { setFullDiskForTesting(false); }

  QString file(const QString& name) const { return m_dir.filePath(name); }
  void write(const QString& name, const QByteArray& bytes) const {
    QDir().mkpath(QFileInfo(file(name)).absolutePath());
    QFile f(file(name));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
  }
  void scenario(const QString& name, const QByteArray& extra) const {
    write(name, "map: " + kMap4.toUtf8() + "\n" + extra);
  }

  // Opening `name` fails with one dialog naming it and saying `problem`; nothing changed.
  void expectRefused(const QString& name, const QString& problem) {
    m_prompter.errors.clear();
    EXPECT_FALSE(m_window->openFile(file(name))) << name.toStdString();
    ASSERT_EQ(m_prompter.errors.size(), 1) << name.toStdString();
    const QString text = m_prompter.errors.front();
    EXPECT_TRUE(text.contains(QDir::toNativeSeparators(file(name))) || text.contains(file(name)))
        << text.toStdString();
    EXPECT_TRUE(text.contains(problem)) << name.toStdString() << ": " << text.toStdString();
    expectUntouched();
  }
  void expectUntouched() const {
    const MapDocument* doc = m_window->document();
    EXPECT_EQ(doc->map(), m_before);
    EXPECT_EQ(doc->start(), m_start);
    EXPECT_EQ(doc->goal(), m_goal);
    EXPECT_EQ(doc->filePath(), QFileInfo(kMap4).absoluteFilePath());
    EXPECT_TRUE(doc->isModified());
  }

  QTemporaryDir m_dir;
  ScriptedPrompter m_prompter;
  std::unique_ptr<MainWindow> m_window;
  OccupancyGrid m_before;
  Point2 m_start, m_goal;
};

TEST_F(BadInputWindow, EveryBadFileIsOneDialogAndTheMapIsUntouched) {
  QImage okImage(30, 20, QImage::Format_Grayscale8);
  okImage.fill(255);
  okImage.save(file("ok.png"));
  write("cut.png", readAll(file("ok.png")).left(readAll(file("ok.png")).size() / 2));
  write("empty.yaml", "");
  write("empty.png", "");
  write("zero.pgm", "P5\n0 0\n255\n");
  write("huge.pgm", "P5\n100000 100000\n255\n");
  write("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
  write("huge_ros.yaml", "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  write("twice.yaml", "image: ok.png\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 1\n");
  write("type.yaml", "image: ok.png\nresolution: [1]\norigin: [0, 0, 0]\n");
  write("missing_image.yaml", "image: nope.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  write("missing_map.yaml", "map: nope.yaml\n");
  scenario("nan.yaml", "planner: bulldozer\nparameters:\n  block: nan\n");
  scenario("inf.yaml", "planner: bulldozer\nparameters:\n  sigma: .inf\n");
  scenario("negative.yaml", "planner: bulldozer\nparameters:\n  robot-radius: -0.5\n");
  scenario("block.yaml", "planner: bulldozer\nparameters:\n  block: 300\n");
  scenario("outside.yaml", "start: [100.5, 3]\n");
  QDir().mkpath(file("folder.yaml"));
  expectRefused("cut.png", "not a readable PNG image (truncated");
  expectRefused("empty.yaml", "empty file");
  expectRefused("empty.png", "image file is empty");
  expectRefused("zero.pgm", "0x0 pixels (empty)");
  expectRefused("huge.pgm", "larger than the limit");
  expectRefused("huge.map", "larger than the map limit");
  expectRefused("huge_ros.yaml", "larger than the limit");
  expectRefused("twice.yaml", "duplicate key 'resolution'");
  expectRefused("type.yaml", "resolution: expected a number, found a list");
  expectRefused("missing_image.yaml", "image file does not exist");
  expectRefused("missing_map.yaml", "file does not exist");
  expectRefused("nan.yaml", "parameters: block: 'nan' is not a number");
  expectRefused("inf.yaml", "parameters: sigma: '.inf' is not a number");
  expectRefused("negative.yaml", "robot-radius: -0.5 is below the minimum 0");
  expectRefused("block.yaml", "block: 300 px is larger than the 100x100 map");
  expectRefused("outside.yaml", "start: [100.5, 3] lies outside the 100x100 map");
  expectRefused("folder.yaml", "is a directory");
  expectRefused("nothing-here.yaml", "does not exist");
}

TEST_F(BadInputWindow, AnUnreadableFileIsOneDialog) {
  write("locked.yaml", "image: ok.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  QFile::setPermissions(file("locked.yaml"), QFileDevice::Permissions());
  test::Unprivileged nobody;  // root reads any file
  if (!nobody.ok())
    GTEST_SKIP() << "running as root and cannot drop to nobody";
  expectRefused("locked.yaml", "Permission denied");
}

TEST_F(BadInputWindow, NonAsciiAndSpacePathsOpenAndAreNamedInDialogs) {
  const QString dir = QStringLiteral("Kärten mit Leerzeichen/日本 地図");
  QDir().mkpath(file(dir));
  ASSERT_TRUE(QFile::copy(test::qSourcePath("maps/map4.pgm"), file(dir + "/map 4 ü.pgm")));
  write(dir + "/map 4.yaml", readAll(kMap4).replace("image: map4.pgm", "image: map 4 ü.pgm"));
  write(dir + "/kaputt ö.yaml", "image: fehlt ä.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  expectRefused(dir + "/kaputt ö.yaml", "fehlt ä.pgm: image file does not exist");
  m_prompter.errors.clear();
  ASSERT_TRUE(m_window->openFile(file(dir + "/map 4.yaml")))
      << m_prompter.errors.join('\n').toStdString();
  EXPECT_TRUE(m_prompter.errors.isEmpty());
  EXPECT_EQ(m_window->document()->map().width(), 100);
  EXPECT_EQ(m_window->document()->filePath(),
            QFileInfo(file(dir + "/map 4.yaml")).absoluteFilePath());
}

// A valid map whose start or goal cannot be planned opens (the Start and Goal tools fix it) with
// one warning saying what to fix.
TEST_F(BadInputWindow, AStartInAnObstacleOrEqualToTheGoalOpensWithAWarning) {
  // map4's first blocked pixel, found by scanning the open document's map.
  Point2 blocked{-1, -1};
  for (int r = 0; r < m_before.height() && blocked.x < 0; ++r)
    for (int c = 0; c < m_before.width() && blocked.x < 0; ++c)
      if (m_before.state(c, r) == CellState::Occupied && !(r == 1 && c <= 2))
        blocked = {c + 0.5, r + 0.5};
  ASSERT_GE(blocked.x, 0);
  scenario("blocked.yaml",
           QStringLiteral("start: [%1, %2]\n").arg(blocked.x).arg(blocked.y).toUtf8());
  scenario("same.yaml", "start: [45.5, 8.5]\ngoal: [45.5, 8.5]\n");
  ASSERT_TRUE(m_window->openFile(file("blocked.yaml")));
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(
      QStringLiteral("The start (%1, %2) lies in an obstacle").arg(blocked.x).arg(blocked.y)))
      << m_prompter.errors.front().toStdString();
  EXPECT_EQ(m_window->document()->start(), blocked);
  m_prompter.errors.clear();
  ASSERT_TRUE(m_window->openFile(file("same.yaml")));
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("equals the start")));
  m_prompter.errors.clear();
  ASSERT_TRUE(m_window->openFile(kMap4));
  EXPECT_TRUE(m_prompter.errors.isEmpty()) << "a good map opens without a warning";
}

TEST_F(BadInputWindow, SixteenBitAndAlphaPngsOpenAsMaps) {
  QImage grey16(3, 2, QImage::Format_Grayscale16);
  grey16.fill(Qt::white);
  reinterpret_cast<quint16*>(grey16.scanLine(1))[1] = 1000;
  ASSERT_TRUE(grey16.save(file("g16.png")));
  QImage rgba(3, 2, QImage::Format_RGBA8888);
  rgba.fill(QColor(0, 0, 0, 0));
  rgba.setPixelColor(0, 0, QColor(0, 0, 0, 255));
  ASSERT_TRUE(rgba.save(file("rgba.png")));
  ASSERT_TRUE(m_window->openFile(file("g16.png"))) << m_prompter.errors.join('\n').toStdString();
  EXPECT_EQ(m_window->document()->map().state(1, 1), CellState::Occupied);
  EXPECT_EQ(m_window->document()->map().count(CellState::Occupied), 1u);
  ASSERT_TRUE(m_window->openFile(file("rgba.png"))) << m_prompter.errors.join('\n').toStdString();
  EXPECT_EQ(m_window->document()->map().state(0, 0), CellState::Occupied);
  EXPECT_EQ(m_window->document()->map().count(CellState::Occupied), 1u);
}

// ---- saves that fail -----------------------------------------------------------------------

class FailedSaveWindow : public BadInputWindow {
 protected:
  void SetUp() override {
    BadInputWindow::SetUp();
    ASSERT_TRUE(QDir().mkpath(file("kept")));
    ASSERT_TRUE(m_window->saveTo(file("kept/s.yaml")));
    for (const char* f : {"s.yaml", "s_map.yaml", "s_map.pgm"})
      m_saved[f] = readAll(file(QStringLiteral("kept/") + f));
    MapDocument* doc = m_window->document();
    doc->paintCells({{5, 5}}, CellState::Occupied, doc->beginStroke());
    m_prompter.errors.clear();
  }
  void expectKept() {
    for (const auto& [name, bytes] : m_saved)
      EXPECT_EQ(readAll(file(QStringLiteral("kept/") + QString::fromStdString(name))), bytes)
          << name;
    EXPECT_EQ(QDir(file("kept")).entryList(QDir::Files | QDir::Hidden).size(), 3)
        << "no temporary file left";
    EXPECT_TRUE(m_window->document()->isModified());
    EXPECT_EQ(m_window->document()->map().state(5, 5), CellState::Occupied) << "the edit is kept";
  }
  std::map<std::string, QByteArray> m_saved;
};

TEST_F(FailedSaveWindow, AFullDiskIsOneDialogAndTheOldFilesStay) {
  setFullDiskForTesting(true);
  EXPECT_FALSE(m_window->save());
  setFullDiskForTesting(false);
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("No space left on device")))
      << m_prompter.errors.front().toStdString();
  expectKept();
}

TEST_F(FailedSaveWindow, AReadOnlyFolderIsOneDialogAndTheOldFilesStay) {
  QFile::setPermissions(file("kept"), QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup |
                                          QFile::ExeGroup | QFile::ReadOther | QFile::ExeOther);
  bool saved = true;
  {
    test::Unprivileged nobody;  // root ignores the mode
    if (!nobody.ok())
      GTEST_SKIP() << "running as root and cannot drop to nobody";
    saved = m_window->save();
  }
  QFile::setPermissions(file("kept"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
  EXPECT_FALSE(saved);
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("Permission denied")))
      << m_prompter.errors.front().toStdString();
  expectKept();
}

TEST_F(FailedSaveWindow, AFolderThatVanishedIsOneDialogAndTheWorkIsKept) {
  ASSERT_TRUE(QDir(file("kept")).removeRecursively());
  EXPECT_FALSE(m_window->save());
  ASSERT_EQ(m_prompter.errors.size(), 1);
  EXPECT_TRUE(m_prompter.errors.front().contains(QStringLiteral("No such file or directory")))
      << m_prompter.errors.front().toStdString();
  EXPECT_TRUE(m_prompter.errors.front().contains(file("kept")));
  EXPECT_FALSE(QFileInfo::exists(file("kept")));
  EXPECT_TRUE(m_window->document()->isModified());
  EXPECT_EQ(m_window->document()->map().state(5, 5), CellState::Occupied);
}

}  // namespace
}  // namespace bd
