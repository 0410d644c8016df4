// SPDX-License-Identifier: MIT
// `bulldozer-studio --screenshot out.png --dock fill --tab T --step K FILE`, run as the README
// runs it: the view alone at step K, a real picture; bad values exit 1 with one line on stderr.
#include <gtest/gtest.h>

#include <QImage>
#include <QTemporaryDir>
#include <set>

#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

#if defined(BULLDOZER_HAS_STUDIO)
CliRun runStudio(const QTemporaryDir& dir, const QStringList& arguments) {
  return runProgram(test::qPath(test::studioProgram()), arguments, {}, 120000,
                    {{"QT_QPA_PLATFORM", "offscreen"},
                     {"XDG_CONFIG_HOME", dir.filePath("config")},  // never the user's settings
                     {"XDG_DATA_HOME", dir.filePath("data")},
                     {"XDG_RUNTIME_DIR", dir.path()}});
}

int distinctColours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      colours.insert(image.pixel(x, y));
  return static_cast<int>(colours.size());
}

const QString kMap = test::qSourcePath("maps/map4.yaml");
#endif

TEST(StudioDockScreenshot, RendersTheFillDocksViewsAtAStep) {
#if !defined(BULLDOZER_HAS_STUDIO)
  GTEST_SKIP() << "bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  const QString blocks = dir.filePath("blocks.png"), field = dir.filePath("field2d.png");
  const QString last = dir.filePath("blocks-last.png");
  CliRun run = runStudio(dir, {"--screenshot", blocks, "--size", "900x700", "--dock", "fill",
                               "--tab", "blocks", "--step", "0", kMap});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  run = runStudio(dir, {"--screenshot", field, "--size", "900x700", "--dock", "fill", "--tab",
                        "field2d", "--step", "2", kMap});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // A step beyond the last is the last (clamped to the stepper's steps).
  run = runStudio(dir, {"--screenshot", last, "--size", "900x700", "--dock", "fill", "--tab",
                        "blocks", "--step", "100000", kMap});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const QImage a(blocks), b(field), c(last);
  ASSERT_FALSE(a.isNull());
  ASSERT_FALSE(b.isNull());
  ASSERT_FALSE(c.isNull());
  // The dock's view alone, at the size asked for, and real pictures.
  EXPECT_EQ(a.size(), QSize(900, 700));
  EXPECT_GT(distinctColours(a), 50);
  EXPECT_GT(distinctColours(b), 200);  // a heat map
  EXPECT_NE(a, b);
  // Step 0 (the blocks before the fill) is not the last step: the fill changed blocks.
  EXPECT_NE(a, c);
#endif
}

TEST(StudioDockScreenshot, BadValuesExitOneWithOneLine) {
#if !defined(BULLDOZER_HAS_STUDIO)
  GTEST_SKIP() << "bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  const QString png = dir.filePath("x.png");
  struct Case {
    QStringList args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--dock", "nosuch"}, "no dock 'nosuch'"},
      {{"--dock", "fill", "--tab", "field4d"}, "no tab 'field4d'"},
      {{"--dock", "fill", "--tab", "blocks", "--step", "-1"}, "--step: '-1'"},
      {{"--dock", "fill", "--step", "two"}, "--step: 'two'"},
      {{"--dock", "tracking", "--tab", "blocks"}, "need --dock fill"},
  };
  for (const Case& c : cases) {
    const CliRun run =
        runStudio(dir, QStringList{"--screenshot", png} + c.args + QStringList{kMap});
    EXPECT_EQ(run.exitCode, 1) << c.args.join(' ').toStdString();
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
    EXPECT_TRUE(contains(run.err, c.says)) << run.err;
  }
  EXPECT_FALSE(QFile::exists(png));
#endif
}

}  // namespace
}  // namespace bd
