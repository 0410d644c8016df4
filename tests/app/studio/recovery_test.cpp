// SPDX-License-Identifier: MIT
// Nothing lost when the application is killed: a real bulldozer-studio opens map4, makes an edit
// (--paint-obstacle), autosaves it (--autosave-seconds 1), and is killed with SIGKILL; the next
// start offers the recovery and restores the edit (--restore-recovery-to, which answers the
// question the next start asks and saves what it restored). app/studio/harness/recovery_hooks.h has
// the hooks.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QThread>

#include "planner/map/map_io.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

#ifdef BULLDOZER_HAS_STUDIO
class StudioProcess {
 public:
  explicit StudioProcess(const QTemporaryDir& dir) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("XDG_CONFIG_HOME", dir.filePath("config"));  // never the user's settings
    env.insert("XDG_DATA_HOME", dir.filePath("data"));      // ... nor their recovery file
    m_process.setProcessEnvironment(env);
  }
  QProcess& process() { return m_process; }
  void start(const QStringList& arguments) {
    m_process.start(test::qPath(test::studioProgram()), arguments);
  }
  // Runs to the end; the exit code, or -1 when it crashed or took over `ms`.
  int run(const QStringList& arguments, int ms = 120000) {
    start(arguments);
    if (!m_process.waitForFinished(ms)) {
      m_process.kill();
      m_process.waitForFinished();
      return -1;
    }
    m_out = m_process.readAllStandardOutput().toStdString();
    m_err = m_process.readAllStandardError().toStdString();
    return m_process.exitStatus() == QProcess::NormalExit ? m_process.exitCode() : -1;
  }
  const std::string& out() const { return m_out; }
  const std::string& err() const { return m_err; }

 private:
  QProcess m_process;
  std::string m_out, m_err;
};

// Waits (without asserting on time) until `file` exists while `process` runs; false if it ended
// or two minutes passed.
bool waitForFile(const QString& file, QProcess& process) {
  QElapsedTimer clock;
  clock.start();
  while (!QFileInfo::exists(file)) {
    if (process.state() != QProcess::Running || clock.elapsed() > 120000)
      return false;
    process.waitForFinished(100);
  }
  return true;
}
#endif

TEST(StudioRecovery, AnEditSurvivesSigkillAndTheNextStartRestoresIt) {
#ifndef BULLDOZER_HAS_STUDIO
  GTEST_SKIP() << "bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString map4 = test::qSourcePath("maps/map4.yaml");
  const LoadedMap original = loadMap(map4.toStdString());
  const Cell edited{10, 50};
  ASSERT_EQ(original.grid.state(edited.col, edited.row), CellState::Free);
  const QString recovery = dir.filePath("data/BulldozerStudio/bulldozer-studio/recovery.yaml");

  // 1. Edit, wait for the autosave (its .origin is written last), then SIGKILL: no clean exit.
  StudioProcess first(dir);
  first.start({"--autosave-seconds", "1", "--paint-obstacle", "10,50", map4});
  ASSERT_TRUE(first.process().waitForStarted(30000));
  ASSERT_TRUE(waitForFile(recovery + ".origin", first.process()))
      << "no autosave appeared: " << first.process().readAllStandardError().toStdString();
  ASSERT_EQ(::kill(static_cast<pid_t>(first.process().processId()), SIGKILL), 0);
  ASSERT_TRUE(first.process().waitForFinished(30000));
  EXPECT_EQ(first.process().exitStatus(), QProcess::CrashExit);
  ASSERT_TRUE(QFileInfo::exists(recovery)) << "the kill must leave the recovery file";

  // 2. The next start offers the recovery of the work on map4 and restores the edit.
  const QString restored = dir.filePath("restored.yaml");
  StudioProcess next(dir);
  ASSERT_EQ(next.run({"--restore-recovery-to", restored}), 0) << next.err();
  EXPECT_TRUE(contains(next.out(), "offered: the work on " +
                                       QFileInfo(map4).absoluteFilePath().toStdString() +
                                       " autosaved at "))
      << next.out();
  const LoadedMap back = loadMap(restored.toStdString());
  OccupancyGrid expected = original.grid;
  expected.setState(edited.col, edited.row, CellState::Occupied);
  EXPECT_EQ(back.grid.cells(), expected.cells()) << "map4 plus the one painted pixel";
  EXPECT_EQ(back.start, original.start);
  EXPECT_EQ(back.goal, original.goal);

  // 3. Restored and saved: the recovery file is gone, so the start after that offers nothing.
  EXPECT_FALSE(QFileInfo::exists(recovery));
  StudioProcess third(dir);
  EXPECT_EQ(third.run({"--restore-recovery-to", dir.filePath("again.yaml")}), 3) << third.err();
  EXPECT_TRUE(contains(third.err(), "no recovery file")) << third.err();
  EXPECT_FALSE(QFileInfo::exists(dir.filePath("again.yaml")));
#endif
}

}  // namespace
}  // namespace bd
