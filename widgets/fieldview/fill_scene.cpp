// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_scene.h"

#include <algorithm>
#include <cmath>

#include "planner/blocks/block_descent.h"
#include "planner/bulldozer/bulldozer_planner.h"

namespace bd {

BlockGrid::Rect BlockLayout::rect(int id) const {
  const int r = rowOf(id);
  const int c = colOf(id);
  return {c * blockSize, r * blockSize, std::min((c + 1) * blockSize, widthPx),
          std::min((r + 1) * blockSize, heightPx)};
}

std::vector<int> BlockLayout::neighboursOf(int id) const {
  if (grid)
    return grid->neighbours(id);
  if (!neighbours.empty())
    return neighbours[id - 1];
  std::vector<int> out;
  const int r = rowOf(id);
  const int c = colOf(id);
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (dr == 0 && dc == 0)
        continue;
      const int nr = r + dr;
      const int nc = c + dc;
      if (nr >= 0 && nc >= 0 && nr < rows && nc < cols)
        out.push_back(this->id(nr, nc));
    }
  }
  return out;  // row-major loop order is ascending id
}

int BlockLayout::blockAt(Point2 p) const {
  if (blockSize <= 0 || p.x < 0.0 || p.y < 0.0 || p.x >= widthPx || p.y >= heightPx)
    return 0;
  const int c = static_cast<int>(std::floor(p.x)) / blockSize;
  const int r = static_cast<int>(std::floor(p.y)) / blockSize;
  return id(r, c);
}

int BlockLayout::nodeAt(Point2 p) const {
  const int block = blockAt(p);
  return block != 0 && grid ? grid->nodeAt(p) : block;
}

int BlockLayout::nodeAtCell(int x, int y) const {
  return grid ? grid->nodeAtCell(x, y) : id(y / blockSize, x / blockSize);
}

Point2 BlockLayout::centreOf(int node) const {
  if (grid)
    return grid->centre(node);
  const BlockGrid::Rect r = rect(node);
  return {(r.x0 + r.x1) / 2.0, (r.y0 + r.y1) / 2.0};
}

BlockLayout makeBlockLayout(int widthPx, int heightPx, int blockSize, int goalBlock) {
  BlockLayout layout;
  layout.blockSize = blockSize;
  layout.widthPx = widthPx;
  layout.heightPx = heightPx;
  layout.cols = blockSize > 0 ? (widthPx + blockSize - 1) / blockSize : 0;
  layout.rows = blockSize > 0 ? (heightPx + blockSize - 1) / blockSize : 0;
  layout.goalBlock = goalBlock;
  return layout;
}

BlockLayout blockLayoutOf(const BlockGrid& blocks, int widthPx, int heightPx, int goalBlock) {
  BlockLayout layout;
  layout.blockSize = blocks.blockSize();
  layout.rows = blocks.rows();
  layout.cols = blocks.cols();
  layout.widthPx = widthPx;
  layout.heightPx = heightPx;
  layout.goalBlock = goalBlock;
  layout.grid = blocks;
  return layout;
}

std::vector<int> localMinima(const BlockLayout& layout, const std::vector<double>& values) {
  if (values.size() < static_cast<std::size_t>(layout.nodeCount()))
    return {};
  return descentTraps(
      layout.nodeCount(), layout.goalBlock, values, [&](int id) { return layout.neighboursOf(id); },
      [&](int id) { return layout.isPassable(id) || id == layout.goalBlock; });
}

std::vector<int> greedyDescent(const BlockLayout& layout, const std::vector<double>& values,
                               int startBlock) {
  if (!layout.containsNode(startBlock) ||
      values.size() < static_cast<std::size_t>(layout.nodeCount()))
    return {};
  return steepestDescent(
      startBlock, layout.goalBlock, values, [&](int id) { return layout.neighboursOf(id); },
      [&](int id) { return layout.isPassable(id) || id == layout.goalBlock; },
      [] { return false; });
}

Grid2D<std::uint8_t> obstacleMask(const OccupancyGrid& map) {
  Grid2D<std::uint8_t> mask(map.width(), map.height(), 0);
  // One pass over the cells in storage order (both grids row-major): 16 M pixels in a few ms.
  const std::vector<CellState>& cells = map.cells().data();
  std::vector<std::uint8_t>& out = mask.data();
  for (std::size_t i = 0; i < cells.size(); ++i)
    out[i] = cells[i] == CellState::Free ? 0 : 1;
  return mask;
}

FillScene makeFillScene(const OccupancyGrid& map, const SceneField& field,
                        const BlockGrid& blocks, int goalBlock, const FillResult& fill, Point2 goal,
                        std::optional<Point2> start) {
  FillScene scene;
  scene.field = field;
  scene.obstacles = obstacleMask(map);
  scene.blocks = blockLayoutOf(blocks, field.width(), field.height(), goalBlock);
  scene.blockValues = blocks.values();
  scene.fill = fill;
  scene.goal = goal;
  if (start) {
    scene.start = *start;
    scene.startNode = blocks.nodeAt(*start);
  }
  return scene;
}

FillScene fillSceneOf(const BulldozerArtifacts& artifacts, Point2 goal,
                      std::optional<Point2> start, const Path& path) {
  const OccupancyGrid empty;
  const OccupancyGrid& map = artifacts.planningMap ? *artifacts.planningMap : empty;
  FillScene scene = makeFillScene(map, artifacts.field, artifacts.blocks, artifacts.goalBlock,
                                  artifacts.fill, goal, start);
  scene.path = path;
  scene.construction = artifacts.construction;
  return scene;
}

}  // namespace bd
