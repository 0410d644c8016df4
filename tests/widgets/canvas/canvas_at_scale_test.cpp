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

}  // namespace
}  // namespace bd
