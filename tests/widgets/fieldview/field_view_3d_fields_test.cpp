// SPDX-License-Identifier: MIT
// The 3-D view's data (its surface series, kept without OpenGL too): the three fields against
// values computed here from the fixture's own field, the height clamp, and the descent's line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "tests/widgets/fieldview/independent_descent.h"
#include "widgets/fieldview/field_view_3d.h"

namespace bd {
namespace {

// The fixture's field written again: distance to the goal, +5000 on the walls.
double rawAt(const FillScene& scene, int x, int y) {
  const double d = std::hypot(x + 0.5 - scene.goal.x, y + 0.5 - scene.goal.y);
  return d + (scene.obstacles(x, y) ? 5000.0 : 0.0);
}

// The mean of rawAt over block `id`'s pixels (the fixture's blocks: 10 x 10, row-major).
double blockMean(const FillScene& scene, int id) {
  const int bx = (id - 1) % 10, by = (id - 1) / 10;
  double sum = 0.0;
  for (int y = by * 10; y < by * 10 + 10; ++y)
    for (int x = bx * 10; x < bx * 10 + 10; ++x)
      sum += rawAt(scene, x, y);
  return sum / 100.0;
}

TEST(FieldView3DFields, RawAveragesAndFilledShowTheirValues) {
  const FillScene scene = testing::uScene();
  FieldView3D view;
  view.setScale(FieldScale::Linear);
  view.setScene(scene);
  ASSERT_EQ(view.sampleCols(), 100);  // 100 x 100: every pixel is a sample
  ASSERT_EQ(view.sampleRows(), 100);
  const int block = 37;  // at (60..70, 30..40): the right arm's wall (x 67..69) runs through it
  const int x = 68, y = 35;
  ASSERT_EQ(scene.blocks.blockAt({x + 0.5, y + 0.5}), block);

  EXPECT_EQ(view.field(), SurfaceField::Raw);
  EXPECT_NEAR(view.valueAt(x, y), rawAt(scene, x, y), 1e-9);
  EXPECT_NEAR(view.valueAt(5, 95), rawAt(scene, 5, 95), 1e-9);

  view.setField(SurfaceField::BlockAverages);
  EXPECT_NEAR(view.valueAt(x, y), blockMean(scene, block), 1e-9);
  EXPECT_NEAR(view.valueAt(x - 5, y - 3), blockMean(scene, block), 1e-9);  // the same block
  EXPECT_NEAR(view.valueAt(5, 95), blockMean(scene, 91), 1e-9);

  // Filled, at step 4 of the trace: the values replayed here from the trace itself.
  view.setField(SurfaceField::Filled);
  const std::vector<double> step4 = testing::replay(scene.blockValues, scene.fill.trace, 4);
  view.setStepValues(step4);
  const int raised = scene.fill.trace[3].block;
  const BlockGrid::Rect r = scene.blocks.rect(raised);
  EXPECT_DOUBLE_EQ(view.valueAt(r.x0 + 1, r.y0 + 1), scene.fill.trace[3].after);
  EXPECT_DOUBLE_EQ(view.valueAt(x, y), step4[block - 1]);
  // The height drawn is the value (linear scale, no clamp) within the colour range.
  EXPECT_FLOAT_EQ(view.heightAt(r.x0 + 1, r.y0 + 1),
                  static_cast<float>(std::min(
                      scene.fill.trace[3].after,
                      *std::max_element(scene.fill.values.begin(), scene.fill.values.end()))));
}

TEST(FieldView3DFields, TheClampCapsTheHeights) {
  const FillScene scene = testing::uScene();
  FieldView3D view;
  view.setScale(FieldScale::Linear);
  view.setScene(scene);
  // The linear range: the free pixels' smallest and largest value, computed here.
  double lo = 1e300, hi = -1e300;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (!scene.obstacles(x, y)) {
        lo = std::min(lo, rawAt(scene, x, y));
        hi = std::max(hi, rawAt(scene, x, y));
      }
  const double cap = lo + 0.25 * (hi - lo);
  view.setHeightClamp(0.25);
  EXPECT_DOUBLE_EQ(view.heightClamp(), 0.25);
  int capped = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      const double v = std::clamp(rawAt(scene, x, y), lo, cap);
      EXPECT_NEAR(view.heightAt(x, y), v, 1e-3 * std::max(1.0, v)) << x << "," << y;
      capped += rawAt(scene, x, y) > cap;
    }
  EXPECT_GT(capped, 1000);  // the clamp did cut: the walls and the far corners
  view.setHeightClamp(1.0);
  EXPECT_NEAR(view.heightAt(5, 5), rawAt(scene, 5, 5), 1e-3 * rawAt(scene, 5, 5));
}

TEST(FieldView3DFields, TheDescentRidesOnTheSurface) {
  const FillScene scene = testing::uScene();
  FieldView3D view;
  view.setScene(scene);
  // The descent over the block averages, computed with the tests' own descent.
  const std::vector<int> expected = testing::descentFrom(
      scene.startBlock(), scene.blocks.goalBlock, scene.blockValues,
      [&](int id) { return testing::paperNeighbours(10, 10, id); },
      [&](int id) { return scene.blocks.passable[id - 1] != 0 || id == scene.blocks.goalBlock; });
  EXPECT_EQ(view.descent(), expected);
  const std::vector<QVector3D>& line = view.descentLine();
  ASSERT_FALSE(line.empty());
  const Point2 first = scene.blocks.centreOf(expected.front());
  const Point2 last = scene.blocks.centreOf(expected.back());
  EXPECT_FLOAT_EQ(line.front().x(), first.x);
  EXPECT_FLOAT_EQ(line.front().z(), first.y);
  EXPECT_FLOAT_EQ(line.back().x(), last.x);
  EXPECT_FLOAT_EQ(line.back().z(), last.y);
  for (const QVector3D& p : line)
    EXPECT_GE(p.y(), view.heightAt(std::min(99, static_cast<int>(p.x())),
                                   std::min(99, static_cast<int>(p.z()))));
  // Filled at the last step, the descent follows the filled values.
  view.setField(SurfaceField::Filled);
  const std::vector<int> filled = testing::descentFrom(
      scene.startBlock(), scene.blocks.goalBlock, scene.fill.values,
      [&](int id) { return testing::paperNeighbours(10, 10, id); },
      [&](int id) { return scene.blocks.passable[id - 1] != 0 || id == scene.blocks.goalBlock; });
  EXPECT_EQ(view.descent(), filled);
}

}  // namespace
}  // namespace bd
