// SPDX-License-Identifier: MIT
#include "widgets/tools/bucket_fill_tool.h"

#include "widgets/document/map_document.h"
#include "widgets/tools/raster.h"

namespace bd {

void BucketFillTool::mousePressed(const ToolEvent& e) {
  if (e.button != Qt::LeftButton && e.button != Qt::RightButton)
    return;
  const CellState state = e.button == Qt::LeftButton ? CellState::Occupied : CellState::Free;
  const Cell seed = cellOf(e.pos);
  if (!document()->map().inBounds(seed) || document()->map().state(seed) == state)
    return;
  document()->paintCells(floodRegion(document()->map(), seed), state, document()->beginStroke(),
                         PaintTool::BucketFill);
}

}  // namespace bd
