// SPDX-License-Identifier: MIT
// `bulldozer-studio --screenshot out.png --dock fill --tab T --step K FILE`, run as the README
// runs it: the view alone at step K, showing the fill as far as step K (as many blocks in the
// raised colour as the fill has raised by then); bad values exit 1 with one line on stderr.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

#if defined(BULLDOZER_HAS_STUDIO)

int distinctColours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      colours.insert(image.pixel(x, y));
  return static_cast<int>(colours.size());
}

// The block fill most of the pixels that changed from `before` to `after` have in `after`. The
// fills are pale tints (the gradient a third on white); the step's outlines (the raised block's
// magenta, its neighbours' amber) are saturated and left out.
QRgb dominantChangedColour(const QImage& before, const QImage& after) {
  std::map<QRgb, int> counts;
  for (int y = 0; y < after.height(); ++y)
    for (int x = 0; x < after.width(); ++x) {
      const QRgb c = after.pixel(x, y);
      if (before.pixel(x, y) != c && std::min({qRed(c), qGreen(c), qBlue(c)}) >= 120)
        ++counts[c];
    }
  QRgb best = 0;
  int most = 0;
  for (const auto& [colour, n] : counts)
    if (n > most) {
      best = colour;
      most = n;
    }
  return best;
}

// Pixels in the raised blocks' colour: the figure tints each raised block a little by its value, so
// every colour within a few degrees of hue, a little saturation and bright as `raised` counts.
int pixelsLike(const QImage& image, QRgb raised) {
  const QColor ref(raised);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c(image.pixel(x, y));
      n += c.hsvHue() >= 0 && std::abs(c.hsvHue() - ref.hsvHue()) <= 12 &&
           std::abs(c.hsvSaturationF() - ref.hsvSaturationF()) < 0.12 && c.valueF() > 0.9;
    }
  return n;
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
  // The dock's view alone, at the size asked for.
  EXPECT_EQ(a.size(), QSize(900, 700));
  EXPECT_EQ(b.size(), QSize(900, 700));
  EXPECT_GT(distinctColours(b), 200);  // a heat map
  // Steps 1 and 2 of the blocks figure, to see what one raised block looks like.
  const QString one = dir.filePath("blocks-1.png"), two = dir.filePath("blocks-2.png");
  for (const auto& [file, step] : {std::pair{one, "1"}, std::pair{two, "2"}}) {
    run = runStudio(dir, {"--screenshot", file, "--size", "900x700", "--dock", "fill", "--tab",
                          "blocks", "--step", step, kMap});
    ASSERT_EQ(run.exitCode, 0) << run.err;
  }
  const QImage s1(one), s2(two);
  ASSERT_FALSE(s1.isNull());
  ASSERT_FALSE(s2.isNull());
  // How many blocks the fill raises on map4 for the application: it plans for a P3-DX by default
  // (README, "Defaults, and why they differ"), which `bulldozer plan --profile p3dx` reports (the
  // default fill raises a block at most once).
  const QString report = dir.filePath("report.json");
  const CliRun plan = runBulldozer({"plan", "--map", kMap, "--profile", "p3dx", "--out",
                                    dir.filePath("path.csv"), "--report", report});
  ASSERT_EQ(plan.exitCode, 0) << plan.err;
  const std::string json = readText(report.toStdString());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, std::regex("\"fill_iterations\": *([0-9]+)"))) << json;
  const int raisedAtTheEnd = std::stoi(m[1]);
  ASSERT_GE(raisedAtTheEnd, 3);
  // Step 1 raises one block: most of what changed from step 0 is that block in the raised colour.
  const QRgb raised = dominantChangedColour(a, s1);
  const int oneBlock = pixelsLike(s1, raised);
  EXPECT_GT(oneBlock, 1200) << "a 900 x 700 figure of 10 x 10 blocks: ~55 x 55 px a block";
  EXPECT_LT(oneBlock, 3200);
  // Before the fill no block is in that colour, at step 2 two are (drawn under the same step
  // highlights as at step 1), at the last step every block the fill raised: there without the
  // step's trap marker and neighbour outlines, so each shows up to a third more of its colour
  // (measured: 1980 px at step 1, 4014 at step 2, 42572 for the 16 blocks at the end).
  EXPECT_EQ(pixelsLike(a, raised), 0);
  EXPECT_NEAR(pixelsLike(s2, raised), 2.0 * oneBlock, 0.15 * 2 * oneBlock);
  const int atTheEnd = pixelsLike(c, raised);
  EXPECT_GT(atTheEnd, double(raisedAtTheEnd) * oneBlock) << raisedAtTheEnd << " blocks raised";
  EXPECT_LT(atTheEnd, 1.5 * raisedAtTheEnd * oneBlock) << raisedAtTheEnd << " blocks raised";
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
