// SPDX-License-Identifier: MIT
// `--version` of the three executables: one line "<name> <CMake project version> (<revision>)",
// the same version in all three, and the revision a commit of this repository (or "unknown").
#include <gtest/gtest.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include "tests/support/build_tree_qt.h"

namespace {

struct Run {
  int exitCode = -1;
  QString out, err;
};

// `display` false: no X display and no platform chosen, as in a terminal over ssh.
Run run(const QString& program, const QStringList& arguments, bool display = true) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (display) {
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  } else {
    for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
      env.remove(QString::fromLatin1(name));
  }
  p.setProcessEnvironment(env);
  p.start(program, arguments);
  Run r;
  if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit)
    return r;
  r.exitCode = p.exitCode();
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

// The revision part of "name 0.1.0 (rev)"; fails the test when the line has another shape.
QString revisionOf(const QString& name, const Run& r) {
  // Standard error may carry Qt's notes about the environment (XDG_RUNTIME_DIR); the version goes
  // to standard output, alone.
  EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
  const QRegularExpression line(QStringLiteral("^%1 %2 \\(([^()\\s]+)\\)\\n$")
                                    .arg(QRegularExpression::escape(name),
                                         QRegularExpression::escape(BULLDOZER_PROJECT_VERSION)));
  const auto match = line.match(r.out);
  EXPECT_TRUE(match.hasMatch()) << r.out.toStdString();
  return match.captured(1);
}

// "unknown", or `git describe --always --dirty` output whose hash is a commit of the sources.
void expectRealRevision(const QString& revision) {
  if (revision == QLatin1String("unknown"))
    return;
  const QRegularExpression describe(QStringLiteral("(?:^|-g)([0-9a-f]{7,40})(?:-dirty)?$"));
  const auto match = describe.match(revision);
  ASSERT_TRUE(match.hasMatch()) << revision.toStdString();
  const Run git =
      run(QStringLiteral("git"),
          {QStringLiteral("-C"), bd::test::qPath(bd::test::sourceDir()), QStringLiteral("cat-file"),
           QStringLiteral("-e"), match.captured(1) + QStringLiteral("^{commit}")});
  if (git.exitCode == -1)
    GTEST_SKIP() << "git is not available";
  EXPECT_EQ(git.exitCode, 0) << revision.toStdString() << " is not a commit of the sources";
}

TEST(Version, BulldozerPrintsVersionAndRevision) {
  const QString revision = revisionOf(QStringLiteral("bulldozer"),
                                      run(bd::test::qPath(bd::test::cliProgram()), {"--version"}));
  expectRealRevision(revision);
}

#ifdef BULLDOZER_HAS_STUDIO
TEST(Version, StudioAndSimulatorPrintTheSameVersion) {
  const QString cli = revisionOf(QStringLiteral("bulldozer"),
                                 run(bd::test::qPath(bd::test::cliProgram()), {"--version"}));
  const QString studio = revisionOf(QStringLiteral("bulldozer-studio"),
                                    run(bd::test::qPath(bd::test::studioProgram()), {"--version"}));
  EXPECT_EQ(studio, cli);
#ifdef BULLDOZER_HAS_ROBOT_SIM
  const QString sim = revisionOf(QStringLiteral("bulldozer-robot-sim"),
                                 run(bd::test::qPath(bd::test::robotSimProgram()), {"--version"}));
  EXPECT_EQ(sim, cli);
#endif
}

// --help and --version need no display: they print and exit 0 in a terminal without one.
TEST(Version, StudioHelpAndVersionWorkWithoutADisplay) {
  const auto help = run(bd::test::qPath(bd::test::studioProgram()), {"--help"}, false);
  EXPECT_EQ(help.exitCode, 0) << help.err.toStdString();
  EXPECT_TRUE(help.out.contains(QStringLiteral("--screenshot"))) << help.out.toStdString();
  const auto version = run(bd::test::qPath(bd::test::studioProgram()), {"--version"}, false);
  EXPECT_EQ(version.exitCode, 0) << version.err.toStdString();
  EXPECT_TRUE(version.out.startsWith(QStringLiteral("bulldozer-studio ")))
      << version.out.toStdString();
}
#endif

}  // namespace
