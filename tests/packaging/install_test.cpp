// SPDX-License-Identifier: MIT
// `cmake --install` into a temporary prefix, then the installed programs run as a user runs them:
// `bulldozer --help`, and `bulldozer-studio --screenshot` on an installed example map and on its
// default map, after the whole prefix has been moved elsewhere (the application finds its maps
// relative to its executable, wherever it is installed, and not in the source tree).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>

#include "tests/packaging/package_runner.h"
#include "tests/support/build_tree_qt.h"

namespace bd {
namespace {

using namespace bd::test;

// The installed application's screenshot of `arguments`, offscreen, settings in `home`.
CliRun screenshot(const QString& prefix, const QString& png, const QStringList& arguments,
                  const QString& home) {
  return runWithEnv(prefix + "/bin/bulldozer-studio",
                    QStringList{"--screenshot", png, "--size", "1000x700"} + arguments,
                    {{"QT_QPA_PLATFORM", "offscreen"},
                     {"XDG_CONFIG_HOME", home + "/config"},
                     {"XDG_DATA_HOME", home + "/data"}});
}

// A picture of a window: readable, as large as asked, and not one flat colour.
void expectWindowPicture(const QString& png) {
  const QImage image(png);
  ASSERT_FALSE(image.isNull()) << png.toStdString() << " is not a readable PNG";
  EXPECT_EQ(image.width(), 1000);
  EXPECT_EQ(image.height(), 700);
  int different = 0;
  const QRgb corner = image.pixel(0, 0);
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7)
      different += image.pixel(x, y) != corner;
  EXPECT_GT(different, 1000);
}

TEST(InstalledTree, HoldsTheProgramsMapsIconsAndDesktopFiles) {
  const ScopedScratchDir scratch("bd_install");
  const auto& dir = scratch.path();
  const QString prefix = QString::fromStdString((dir / "prefix").string());
  const CliRun install = installBuildTree(prefix);
  ASSERT_EQ(install.exitCode, 0) << install.out << install.err;

  for (const char* program : {"bulldozer", "bulldozer-studio", "bulldozer-robot-sim"}) {
    const QFileInfo info(prefix + "/bin/" + program);
    EXPECT_TRUE(info.isFile() && info.isExecutable()) << program;
  }
  for (const QString& file :
       {QString("share/bulldozer-studio/maps/map4.yaml"),
        QString("share/bulldozer-studio/maps/map4.pgm"),
        "share/applications/" + kAppId + ".desktop", "share/metainfo/" + kAppId + ".metainfo.xml",
        QString("share/mime/packages/bulldozer-studio.xml"),
        QString("share/icons/hicolor/scalable/apps/bulldozer-studio.svg"),
        QString("share/doc/bulldozer-studio/copyright"),
        QString("share/doc/bulldozer-studio/changelog.Debian.gz")})
    EXPECT_TRUE(QFileInfo(prefix + "/" + file).isFile()) << file.toStdString();
  // Each hicolor PNG is the size its directory says.
  for (int size : {16, 24, 32, 48, 64, 128, 256}) {
    const QString png = QStringLiteral("%1/share/icons/hicolor/%2x%2/apps/bulldozer-studio.png")
                            .arg(prefix)
                            .arg(size);
    const QImage icon(png);
    ASSERT_FALSE(icon.isNull()) << png.toStdString();
    EXPECT_EQ(icon.size(), QSize(size, size)) << png.toStdString();
  }
}

TEST(InstalledTree, RunsTheCommandLineAndTheApplicationFromAMovedPrefix) {
  const ScopedScratchDir scratch("bd_install_run");
  const QString home = scratch.qpath();
  const QString built = home + "/built", moved = home + "/moved";
  const CliRun install = installBuildTree(built);
  ASSERT_EQ(install.exitCode, 0) << install.out << install.err;
  // Wherever it is installed: the prefix moves after the install.
  ASSERT_TRUE(QDir().rename(built, moved));

  const CliRun help = runWithEnv(moved + "/bin/bulldozer", {"--help"});
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_TRUE(contains(help.out, "plan")) << help.out;

  // An installed example map, named on the command line.
  const QString example = home + "/example.png";
  const CliRun shot =
      screenshot(moved, example, {moved + "/share/bulldozer-studio/maps/map1.yaml"}, home);
  ASSERT_EQ(shot.exitCode, 0) << shot.err;
  expectWindowPicture(example);

  // The default map, found by the application itself in the moved prefix.
  const QString byDefault = home + "/default.png";
  const CliRun defaultShot = screenshot(moved, byDefault, {}, home);
  ASSERT_EQ(defaultShot.exitCode, 0) << defaultShot.err;
  expectWindowPicture(byDefault);

  // Without the installed maps it finds none: it was the installed copy, not the source tree's.
  if (QFileInfo::exists(test::qPath(test::installDataDir() + "/maps/map4.yaml")))
    GTEST_SKIP() << "maps are installed in " << test::installDataDir()
                 << ", the configured prefix: the application would find those";
  ASSERT_TRUE(QDir(moved + "/share/bulldozer-studio/maps").removeRecursively());
  const QString none = home + "/none.png";
  const CliRun noMaps = screenshot(moved, none, {}, home);
  EXPECT_EQ(noMaps.exitCode, 1);
  EXPECT_TRUE(contains(noMaps.err, "map4.yaml")) << noMaps.err;
  EXPECT_FALSE(QFileInfo::exists(none));
}

}  // namespace
}  // namespace bd
