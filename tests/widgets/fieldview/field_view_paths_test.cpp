// SPDX-License-Identifier: MIT
// The planned path and the start / goal markers in the field views: the path drawn is the
// scene's, and the start and goal have one colour in every view (the canvas's: start green, goal
// red; widgets/marker_style.h), read back from what the views draw.
#include <gtest/gtest.h>

#include <QImage>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"
#include "tests/widgets/fieldview/fieldview_fixture.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/field_view_2d.h"
#include "widgets/fieldview/field_view_3d.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/fieldview/fill_stepper.h"
#include "widgets/marker_style.h"
#include "widgets/planning/plan_worker.h"

namespace bd {
namespace {

FillScene sceneWithPath() {
  FillScene scene = testing::uScene();
  // Around the U's right arm, from the start inside it to the goal below it.
  scene.path = {scene.start, {50.5, 20.5}, {80.5, 20.5}, {80.5, 85.5}, scene.goal};
  return scene;
}

// Pixels within `radius` of `centre` that are `colour` (within a small tolerance).
int pixelsNear(const QImage& image, QPointF centre, double radius, QColor colour) {
  int n = 0;
  for (int y = static_cast<int>(centre.y() - radius); y <= centre.y() + radius; ++y)
    for (int x = static_cast<int>(centre.x() - radius); x <= centre.x() + radius; ++x) {
      if (!image.rect().contains(x, y))
        continue;
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
               std::abs(c.blue() - colour.blue()) <
           8;
    }
  return n;
}

TEST(FieldViewPaths, TheTwoDViewDrawsTheScenesPath) {
  const FillScene scene = sceneWithPath();
  FieldView2D view;
  view.setScene(scene);
  const QVector<QPointF> drawn = view.drawnPath();
  ASSERT_EQ(drawn.size(), static_cast<int>(scene.path.size()));
  for (int i = 0; i < drawn.size(); ++i) {
    EXPECT_DOUBLE_EQ(drawn[i].x(), scene.path[i].x) << i;
    EXPECT_DOUBLE_EQ(drawn[i].y(), scene.path[i].y) << i;
  }
  FillScene none = scene;
  none.path.clear();
  view.setScene(none);
  EXPECT_TRUE(view.drawnPath().isEmpty());
}

TEST(FieldViewPaths, TheThreeDViewRaisesThePathOnTheSurface) {
  const FillScene scene = sceneWithPath();
  FieldView3D view;
  view.setScene(scene);
  const std::vector<QVector3D>& line = view.pathLine();
  ASSERT_GE(line.size(), scene.path.size());
  // It starts and ends where the path does, and every corner of the path is on it.
  EXPECT_FLOAT_EQ(line.front().x(), scene.path.front().x);
  EXPECT_FLOAT_EQ(line.front().z(), scene.path.front().y);
  EXPECT_FLOAT_EQ(line.back().x(), scene.path.back().x);
  EXPECT_FLOAT_EQ(line.back().z(), scene.path.back().y);
  for (const Point2& corner : scene.path) {
    const bool found = std::any_of(line.begin(), line.end(), [&](const QVector3D& p) {
      return std::abs(p.x() - corner.x) < 1e-4 && std::abs(p.z() - corner.y) < 1e-4;
    });
    EXPECT_TRUE(found) << corner.x << "," << corner.y;
  }
  // On the surface: never below the height drawn at the sample under it.
  for (const QVector3D& p : line) {
    const int i = static_cast<int>(p.x()) / view.samples().stride;
    const int j = static_cast<int>(p.z()) / view.samples().stride;
    EXPECT_GE(p.y(), view.heightAt(std::min(i, view.sampleCols() - 1),
                                   std::min(j, view.sampleRows() - 1)));
  }
}

TEST(FieldViewPaths, TheBlockViewDrawsThePathAndTheMarkers) {
  const FillScene scene = sceneWithPath();
  BlockView view;
  testing::setUpBlockView(view, scene, {520, 560}, scene.blockValues);
  view.setMarkers(scene.start, scene.goal, scene.path);
  EXPECT_EQ(view.path().size(), scene.path.size());
  const QImage image = view.grab().toImage();
  const QRectF startBlock = view.blockRect(scene.blocks.blockAt(scene.start));
  const QRectF goalBlock = view.blockRect(scene.blocks.blockAt(scene.goal));
  // The marker is drawn at the point itself: look around the point's position in the block.
  const double scale = startBlock.width() / scene.blocks.blockSize;
  const QPointF start(startBlock.left() + (scene.start.x - 50) * scale,
                      startBlock.top() + (scene.start.y - 40) * scale);
  const QPointF goal(goalBlock.left() + (scene.goal.x - 40) * scale,
                     goalBlock.top() + (scene.goal.y - 80) * scale);
  EXPECT_GT(pixelsNear(image, start, 8, markers::startColour()), 20);
  EXPECT_GT(pixelsNear(image, goal, 8, markers::goalColour()), 20);
  // The start is not drawn in the goal's colour and the other way round (as the views did).
  EXPECT_EQ(pixelsNear(image, start, 8, markers::goalColour()), 0);
  EXPECT_EQ(pixelsNear(image, goal, 8, markers::startColour()), 0);
  // Some of the path's colour along its second leg (above the U, row 20.5).
  const QPointF leg(startBlock.left() + (65.0 - 50) * scale,
                    startBlock.top() + (20.5 - 40) * scale);
  EXPECT_GT(pixelsNear(image, leg, 4, markers::pathColour()), 3);
}

TEST(FieldViewPaths, StartAndGoalHaveTheCanvasColoursInEveryView) {
  // The canvas's colours (map_canvas.cpp's before they were shared): start green, goal red.
  EXPECT_EQ(markers::startColour(), QColor(30, 170, 60));
  EXPECT_EQ(markers::goalColour(), QColor(220, 45, 45));
  const FillScene scene = sceneWithPath();
  FieldView2D flat;
  flat.setScene(scene);
  FieldView3D surface;
  surface.setScene(scene);
  for (markers::Marker m : {markers::Marker::Start, markers::Marker::Goal}) {
    EXPECT_EQ(flat.markerColour(m), markers::colourOf(m));
    EXPECT_EQ(surface.markerColour(m), markers::colourOf(m));
  }
  // And in the picture the 2-D view renders, at the markers' positions.
  const QImage image = flat.renderPlot(QSize(600, 600));
  const QPointF start = flat.plotPosition(scene.start.x, scene.start.y);
  const QPointF goal = flat.plotPosition(scene.goal.x, scene.goal.y);
  EXPECT_GT(pixelsNear(image, start, 8, markers::startColour()), 20);
  EXPECT_GT(pixelsNear(image, goal, 8, markers::goalColour()), 20);
  EXPECT_EQ(pixelsNear(image, start, 8, markers::goalColour()), 0);
  EXPECT_EQ(pixelsNear(image, goal, 8, markers::startColour()), 0);
}

TEST(FieldViewPaths, TheDocksSceneCarriesThePlannedPathAndTheFieldOnDemand) {
  // A real Bulldozer plan of map 4, as the worker hands it to the Fill dock.
  const LoadedMap map = loadMap(test::sourceDir() + "/maps/map4.yaml");
  PlanResponse plan;
  plan.problem.map = std::make_shared<const OccupancyGrid>(map.grid);
  plan.problem.start = *map.start;
  plan.problem.goal = *map.goal;
  BulldozerPlanner planner;
  plan.result = planner.solve(plan.problem, StopCondition::never());
  ASSERT_EQ(plan.result.status, PlanStatus::Success);
  const FillScene scene = fillSceneOf(plan);
  EXPECT_EQ(scene.path, plan.result.path);
  // The scene's field is the plan's, pixel for pixel (the planner's own full field).
  const Grid2D<double> full = plan.result.artifacts->field.full();
  ASSERT_EQ(scene.field.width(), full.width());
  for (int r = 0; r < full.height(); r += 7)
    for (int c = 0; c < full.width(); c += 7)
      ASSERT_EQ(scene.field.at(c, r), full(c, r));
  // And the views draw that path, once it is finished: none at step 0 (#26), at the last step.
  FillExplorer explorer;
  explorer.setScene(scene);
  EXPECT_TRUE(explorer.fieldView2D()->drawnPath().isEmpty());
  EXPECT_TRUE(explorer.blockView()->path().empty());
  EXPECT_TRUE(explorer.fieldView3D()->pathLine().empty());
  explorer.stepper()->last();
  EXPECT_EQ(explorer.fieldView2D()->drawnPath().size(), static_cast<int>(plan.result.path.size()));
  EXPECT_EQ(explorer.blockView()->path(), plan.result.path);
  EXPECT_EQ(explorer.fieldView3D()->pathLine().front().x(),
            static_cast<float>(plan.result.path.front().x));
}

}  // namespace
}  // namespace bd
