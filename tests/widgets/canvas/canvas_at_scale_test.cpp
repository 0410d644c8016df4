// SPDX-License-Identifier: MIT
// Issue #13: the canvas redraws only what an edit touched. Its picture after many edits (the
// robot-radius overlay included) must be the one a canvas drawing the whole map from scratch makes.
#include <gtest/gtest.h>

#include <QImage>
#include <memory>

#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"

namespace bd {
namespace {

QImage render(MapDocument& doc) {
  MapCanvas canvas(&doc);
  canvas.resize(500, 400);
  canvas.setPixelGridVisible(false);
  canvas.setBlockGridVisible(false);
  canvas.fitToWindow();
  return canvas.grab().toImage();
}

TEST(CanvasAtScale, EditsRedrawTheirRegionAsAFullRedrawWould) {  // #13
  MapDocument doc;
  OccupancyGrid map(90, 70);
  for (int r = 20; r < 50; ++r)
    map.setState(30, r, CellState::Occupied);
  doc.load(map, {2.5, 2.5}, {87.5, 67.5}, "fake",
           ParameterSet(std::map<std::string, std::string>{{"robot-radius", "0.2"}}), {});
  MapCanvas canvas(&doc);
  canvas.resize(500, 400);
  canvas.setPixelGridVisible(false);
  canvas.setBlockGridVisible(false);
  canvas.fitToWindow();
  const QImage before = canvas.grab().toImage();  // draws the overlay for the whole map once
  // Obstacles painted, some erased again (the wall cut), one stroke undone, near the border too.
  int stroke = doc.beginStroke();
  for (int i = 0; i < 40; ++i)
    doc.paintCells({{10 + i, 10 + i / 3}, {11 + i, 10 + i / 3}}, CellState::Occupied, stroke);
  doc.paintCells({{30, 30}, {30, 31}, {30, 32}}, CellState::Free, doc.beginStroke());
  doc.paintCells({{0, 69}, {89, 0}, {60, 60}}, CellState::Occupied, doc.beginStroke());
  stroke = doc.beginStroke();
  doc.paintCells({{70, 20}, {71, 20}, {72, 21}}, CellState::Unknown, stroke);
  doc.undoStack()->undo();
  const QImage edited = canvas.grab().toImage();
  EXPECT_NE(edited, before);
  EXPECT_EQ(edited, render(doc));
}

// The two margins of an incremental redraw, each where it matters (radius 0.2 m = 4 px): a lone
// cell painted far from everything needs its whole ring of radius 4 re-inflated (the region's
// margin), and a ring cell next to an obstacle outside the redrawn region must still see it (the
// crop's margin). Either margin cut to 0 changes the picture.
TEST(CanvasAtScale, BothMarginsOfTheOverlayRedrawMatter) {  // #13
  MapDocument doc;
  OccupancyGrid map(90, 70);
  for (int r = 0; r < 70; ++r)
    map.setState(58, r, CellState::Occupied);  // a wall 9 px right of the second edit
  doc.load(map, {2.5, 2.5}, {87.5, 67.5}, "fake",
           ParameterSet(std::map<std::string, std::string>{{"robot-radius", "0.2"}}), {});
  MapCanvas canvas(&doc);
  canvas.resize(500, 400);  // as render() draws it
  canvas.setPixelGridVisible(false);
  canvas.setBlockGridVisible(false);
  canvas.fitToWindow();
  (void)canvas.grab();  // the overlay for the whole map, once
  doc.paintCells({{20, 35}}, CellState::Occupied, doc.beginStroke());  // alone: its ring appears
  EXPECT_EQ(canvas.grab().toImage(), render(doc));
  // Painted and freed beside the wall's inflated band (columns 54..62): the redrawn region (43..55,
  // the margin 6) takes in the band's columns 54 and 55 but not the wall at 58; those cells keep
  // their overlay only when the crop around the region takes in the wall.
  doc.paintCells({{49, 35}}, CellState::Occupied, doc.beginStroke());
  doc.paintCells({{49, 35}}, CellState::Free, doc.beginStroke());
  EXPECT_EQ(canvas.grab().toImage(), render(doc));
}

}  // namespace
}  // namespace bd
