// SPDX-License-Identifier: MIT
// The field views sample the field at their own resolution: a plan's GoalField evaluated where
// asked (the same numbers as the planner's full field), a big map drawn from at most about the
// view's size in samples, the readout exact at every pixel.
#include <gtest/gtest.h>

#include <random>

#include "planner/field/potential_field.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/field_scale.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"

namespace bd {
namespace {

TEST(FieldSampling, AGoalFieldSceneIsThePlannersFieldAtEveryPixel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> bump(0.0, 50.0);
  auto repulsive = std::make_shared<Grid2D<double>>(37, 23, 0.0);
  for (double& v : repulsive->data())
    v = bump(rng);
  const FieldParameters params;
  const Point2 goal{11.3, 17.8};
  const SceneField field(GoalField{repulsive, goal, params});
  const Grid2D<double> full = potentialField(*repulsive, goal, params);
  ASSERT_EQ(field.width(), 37);
  ASSERT_EQ(field.height(), 23);
  for (int r = 0; r < 23; ++r)
    for (int c = 0; c < 37; ++c)
      ASSERT_EQ(field.at(c, r), full(c, r)) << c << "," << r;
}

TEST(FieldSampling, SamplesTakeTheMiddlePixelOfTheirStride) {
  Grid2D<double> grid(1000, 300, 0.0);
  for (int r = 0; r < 300; ++r)
    for (int c = 0; c < 1000; ++c)
      grid(c, r) = c * 1000.0 + r;
  const SceneField field(grid);
  const SampleGrid samples = sampleGridFor(1000, 300, 160);
  EXPECT_EQ(samples.stride, 7);  // ceil(1000 / 160)
  EXPECT_EQ(samples.cols, 143);
  EXPECT_EQ(samples.rows, 43);
  const Grid2D<double> s = sampleField(field, samples);
  ASSERT_EQ(s.width(), 143);
  EXPECT_EQ(s(0, 0), 3 * 1000.0 + 3);
  EXPECT_EQ(s(10, 5), (10 * 7 + 3) * 1000.0 + (5 * 7 + 3));
  EXPECT_EQ(s(142, 42), 997 * 1000.0 + 297);         // the last, partial ones: clipped to the map
  EXPECT_EQ(sampleGridFor(100, 80, 160).stride, 1);  // smaller than asked: every pixel
}

TEST(FieldSampling, ABigMapIsDrawnAtTheViewsResolution) {
  FillScene scene;
  Grid2D<double> grid(3000, 2400, 0.0);
  for (int r = 0; r < 2400; ++r)
    for (int c = 0; c < 3000; ++c)
      grid(c, r) = std::hypot(c - 1500.0, r - 1200.0);
  scene.field = grid;
  scene.blocks = makeBlockLayout(3000, 2400, 10);
  scene.blockValues.assign(scene.blocks.count(), 1.0);
  FieldView2D view;
  view.resize(700, 600);
  view.setScene(scene);
  const QSize samples = view.sampleSize();
  EXPECT_LE(samples.width(), 2048);
  EXPECT_LT(samples.width() * samples.height(), 3000 * 2400 / 4);
  EXPECT_GE(samples.width(), 200);  // at least 256 asked, a whole stride each
  // The aspect ratio is kept, and the readout is the field itself at every pixel.
  EXPECT_NEAR(static_cast<double>(samples.height()) / samples.width(), 0.8, 0.01);
  EXPECT_DOUBLE_EQ(view.shownValue(1234.5, 777.5), grid(1234, 777));
  EXPECT_DOUBLE_EQ(view.shownValue(2999.5, 2399.5), grid(2999, 2399));
  FieldView3D surface;
  surface.setScene(scene);
  EXPECT_LE(surface.sampleCols(), 160);
  EXPECT_EQ(surface.valueAt(3, 2), grid(surface.samples().pixelX(3), surface.samples().pixelY(2)));
}

}  // namespace
}  // namespace bd
