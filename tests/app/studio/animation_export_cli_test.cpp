// SPDX-License-Identifier: MIT
// `bulldozer-studio FILE --export-animation out.gif --dock fill --tab T --steps A..B --fps N`, run
// as a user runs it: one frame per step (read back with Qt's GIF reader); bad values exit 1 with
// one line on stderr and write nothing.
#include <gtest/gtest.h>

#include <QDir>
#include <QImageReader>
#include <QTemporaryDir>

#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

#if defined(BULLDOZER_HAS_STUDIO)
#endif

TEST(StudioAnimationExport, WritesOneFramePerStep) {
#if !defined(BULLDOZER_HAS_STUDIO)
  GTEST_SKIP() << "bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  const QString gif = dir.filePath("fill.gif");
  const CliRun run = runStudio(
      dir, {"--export-animation", gif, "--dock", "fill", "--tab", "blocks", "--steps", "0..3",
            "--fps", "2", "--size", "700x560", test::qSourcePath("maps/map4.yaml")});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "wrote 4 frames")) << run.out;
  QImageReader reader(gif);
  ASSERT_TRUE(reader.canRead()) << reader.errorString().toStdString();
  EXPECT_EQ(reader.imageCount(), 4);
  ASSERT_FALSE(reader.read().isNull());
  EXPECT_EQ(reader.nextImageDelay(), 500);  // 2 frames per second
#endif
}

TEST(StudioAnimationExport, BadValuesExitOneWithOneLine) {
#if !defined(BULLDOZER_HAS_STUDIO)
  GTEST_SKIP() << "bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  const QString gif = dir.filePath("x.gif");
  struct Case {
    QStringList args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--export-animation", gif, "--dock", "fill", "--steps", "9..2"},
       "--steps: 9..2 runs backwards"},
      {{"--export-animation", gif, "--dock", "fill", "--steps", "0..999999"},
       "--steps 0..999999: the Fill dock has steps 0.."},
      {{"--export-animation", gif, "--dock", "fill", "--steps", "one..two"}, "--steps: 'one..two'"},
      {{"--export-animation", gif, "--dock", "fill", "--fps", "0"}, "--fps: '0'"},
      {{"--export-animation", dir.filePath("x.png"), "--dock", "fill"}, "not a .gif or an .mp4"},
      {{"--export-animation", gif}, "needs --dock fill"},
      {{"--export-animation", gif, "--dock", "fill", "--tab", "field3d"}, "needs OpenGL"},
      {{"--steps", "0..3", "--dock", "fill"}, "need --export-animation"},
  };
  for (const Case& c : cases) {
    const CliRun run = runStudio(dir, c.args + QStringList{test::qSourcePath("maps/map4.yaml")});
    EXPECT_EQ(run.exitCode, 1) << c.args.join(' ').toStdString();
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
    EXPECT_TRUE(contains(run.err, c.says)) << c.says << " in: " << run.err;
  }
  EXPECT_TRUE(QDir(dir.path())
                  .entryList({"*.gif", "*.png", ".*part*"}, QDir::Files | QDir::Hidden)
                  .isEmpty());
#endif
}

}  // namespace
}  // namespace bd
