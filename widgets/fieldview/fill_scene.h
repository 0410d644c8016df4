// SPDX-License-Identifier: MIT
// The plain data the field views show: the pixel field, the obstacles, the block layout and the
// fill's trace. The views never call the planner; whoever owns a plan fills one of these in.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/bulldozer/construction_record.h"

namespace bd {

// How the map is cut into blocks: ids are 1-based and row-major, as in BlockGrid. A layout either
// shows a planner BlockGrid (blockLayoutOf: its passability, connections, and with Free
// connectivity the further parts of blocks cut by walls, nodes count()+1..nodeCount(), are read
// from it) or is made by hand (makeBlockLayout, with optional passable and neighbours lists).
// Values, passability and neighbours are per node; rect() of a part is its block's.
struct BlockLayout {
  int blockSize = 0;
  int rows = 0;
  int cols = 0;
  int widthPx = 0;  // the map's size in pixels (edge blocks may be partial)
  int heightPx = 0;
  int goalBlock = 0;                         // 0 = none
  std::optional<BlockGrid> grid;             // the planner's blocks shown, if any
  std::vector<std::uint8_t> passable;        // without a grid: index id - 1; empty = all passable
  std::vector<std::vector<int>> neighbours;  // without a grid: index id - 1; empty = geometric

  int count() const { return rows * cols; }
  int nodeCount() const { return grid ? grid->nodeCount() : count(); }
  bool contains(int id) const { return id >= 1 && id <= count(); }  // a block
  bool containsNode(int id) const { return id >= 1 && id <= nodeCount(); }
  int blockOf(int node) const { return grid ? grid->blockOf(node) : node; }
  // Every node of a block: the block's id first, then its further parts.
  std::vector<int> partsOf(int block) const {
    return grid ? grid->partsOf(block) : std::vector<int>{block};
  }
  int id(int row, int col) const { return row * cols + col + 1; }
  int rowOf(int id) const { return (blockOf(id) - 1) / cols; }
  int colOf(int id) const { return (blockOf(id) - 1) % cols; }
  bool isPassable(int id) const {
    return grid ? grid->passable(id) : passable.empty() || passable[id - 1] != 0;
  }
  // The pixel rectangle [x0, x1) x [y0, y1) of a block (of a node's block), clipped to the map.
  BlockGrid::Rect rect(int id) const;
  // The block's neighbours: the stored list, or the existing 8 around it (ascending id).
  std::vector<int> neighboursOf(int id) const;
  // The block that contains pixel point p, 0 when outside.
  int blockAt(Point2 p) const;
  // The node that holds pixel point p: its part of a split block, else its block; 0 when outside.
  int nodeAt(Point2 p) const;
  int nodeAtCell(int x, int y) const;  // (x, y) inside the map
  // Where to draw a node (map pixels): the centre of its free pixels, else of its block.
  Point2 centreOf(int node) const;
};

// A regular layout over a widthPx x heightPx map (every block passable, geometric neighbours).
BlockLayout makeBlockLayout(int widthPx, int heightPx, int blockSize, int goalBlock = 0);
// The layout of a planner BlockGrid (which it keeps: a copy shares the grid's parts and graph).
BlockLayout blockLayoutOf(const BlockGrid& blocks, int widthPx, int heightPx, int goalBlock);

// Local-minimum blocks, as the fill defines them (planner/fill/fill.h, localMinima): passable, not
// the goal's, and no strictly lower step to a neighbour that is passable or the goal's (ascending).
std::vector<int> localMinima(const BlockLayout& layout, const std::vector<double>& values);

// The robot's block-level descent as plain APF would take it: from node `startBlock`, step to the
// lowest neighbour (passable or the goal's) that is strictly lower, lowest id on ties, until the
// goal's block or a block with no lower step (a trap). Includes both ends; empty for an invalid
// start. On the unfilled field this shows the trap; on the filled one the way to the goal.
std::vector<int> greedyDescent(const BlockLayout& layout, const std::vector<double>& values,
                               int startBlock);

// The potential at pixel centres, evaluated where a view asks for it: a plan's GoalField (the
// per-map repulsive field, shared, plus a*E per sample) or a grid made by hand (tests, small
// scenes; shared too). A view samples it at its own resolution (field_scale.h, sampleField), so a
// 4000 x 4000 map never becomes a 16 M-pixel per-goal grid for a 600-pixel view.
class SceneField {
 public:
  SceneField() = default;
  SceneField(GoalField field) : m_goal(std::move(field)) {}  // NOLINT: a plan's field is one
  SceneField(Grid2D<double> grid)                            // NOLINT: so is a hand-made grid
      : m_grid(std::make_shared<const Grid2D<double>>(std::move(grid))) {}

  int width() const { return m_grid ? m_grid->width() : m_goal.width(); }
  int height() const { return m_grid ? m_grid->height() : m_goal.height(); }
  bool empty() const { return width() == 0 || height() == 0; }
  // The potential at pixel (c, r), inside the map.
  double at(int c, int r) const { return m_grid ? (*m_grid)(c, r) : m_goal.at({c, r}); }

 private:
  GoalField m_goal;
  std::shared_ptr<const Grid2D<double>> m_grid;
};

// Everything the field views show about one fill.
struct FillScene {
  SceneField field;                // the potential at pixel centres, before the fill
  Grid2D<std::uint8_t> obstacles;  // 1 = blocked (occupied or unknown); empty = none drawn
  BlockLayout blocks;
  std::vector<double> blockValues;  // block means before the fill, index id - 1
  FillResult fill;
  Point2 goal{-1.0, -1.0};  // in pixels; negative = not shown
  Point2 start{-1.0, -1.0};
  Path path;          // the planned path in pixels (empty = none drawn)
  int startNode = 0;  // the node holding the start (its part of a split block); 0 = its block
  std::optional<ConstructionRecord> construction;  // how the path was built, when recorded
  int startBlock() const { return startNode ? startNode : hasStart() ? blocks.blockAt(start) : 0; }

  bool hasGoal() const { return goal.x >= 0.0 && goal.y >= 0.0; }
  bool hasStart() const { return start.x >= 0.0 && start.y >= 0.0; }
};

// 1 where the map is not free (unknown counts as blocked, as planning sees it).
Grid2D<std::uint8_t> obstacleMask(const OccupancyGrid& map);

// The scene of one planner run: the map, its field, its blocks (values before the fill) and the
// fill's result. Plain copies; nothing is computed here.
FillScene makeFillScene(const OccupancyGrid& map, const SceneField& field, const BlockGrid& blocks,
                        int goalBlock, const FillResult& fill, Point2 goal,
                        std::optional<Point2> start = std::nullopt);

struct BulldozerArtifacts;
// The scene of a BulldozerPlanner run (Result::artifacts).
// `path`: the run's Result::path, drawn on the views.
FillScene fillSceneOf(const BulldozerArtifacts& artifacts, Point2 goal,
                      std::optional<Point2> start = std::nullopt, const Path& path = {});

}  // namespace bd
