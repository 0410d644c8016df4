// SPDX-License-Identifier: MIT
// Seeded random test maps shared by the planners' property tests and benchmarks: U-traps in four
// orientations (start in front of or inside the U), nested traps, mazes with corridors of one to
// two blocks, clutter, walls with narrow gaps of 3-8 px, and sealed maps without a path. Sizes
// 100-400.
#pragma once

#include <cstdint>
#include <string>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd::test {

enum class MapFamily {
  UTrapFront,   // start in front of the U's opening, goal behind its closed side
  UTrapInside,  // start inside the U
  NestedTraps,  // a U inside a U, start in the inner one
  Maze,         // corridors blockSize..2*blockSize wide
  Clutter,      // random rectangles and discs (may be unsolvable)
  NarrowGap,    // a wall across the map with 1-3 gaps of 3-8 px
  Sealed,       // the goal (or the start) is enclosed: never solvable
};
inline constexpr int kMapFamilyCount = 7;
const char* toString(MapFamily family);

struct Scenario {
  OccupancyGrid map;
  Point2 start;
  Point2 goal;
  MapFamily family = MapFamily::Clutter;
  std::uint64_t seed = 0;
  std::string describe() const;  // "UTrapFront seed 17 (240x180)"
};

// One scenario of `family`; the same (family, seed, blockSize) gives the same scenario. Start and
// goal lie in free pixels at a random sub-pixel position, never on a pixel border.
Scenario makeScenario(MapFamily family, std::uint64_t seed, int blockSize = 10);

// A U-trap with a given orientation (0: opening to -x, 1: to -y, 2: to +x, 3: to +y) of size w x h.
Scenario makeUTrap(int width, int height, int orientation, bool startInside, std::uint64_t seed);

// 50 x 30 px at 0.05 m: a pocket walled on three sides against the top edge (columns 20 and 29,
// row 20), its own free component. At s = 10 the geometric neighbourhood sees the pocket's blocks 3
// and 8 through the walls as the lowest neighbours of block 2: a descent from (15.5, 5.5) towards
// (35.5, 5.5) is stuck there.
OccupancyGrid sealedPocketMap();

// The fill's small scenes: seeded maps of 30-80 px with a goal only (the fill needs no start), so
// that a thousand run in seconds: U-traps in four orientations, nested traps, mazes, clutter and
// walls with narrow gaps, by seed % 6. Another family set than makeScenario's; the fill's
// property tests have run on these maps since they were written.
struct SmallScene {
  OccupancyGrid map;
  Point2 goal;
  std::string kind;  // "u0".."u3", "nested", "maze", "clutter", "gaps"
};
SmallScene smallScene(unsigned seed);

// For maps drawn by hand: the cells of [x0, x1) x [y0, y1) inside the map set to `s`, and a U with
// walls `t` thick in the box [x0, x1) x [y0, y1) opening away from a goal on `side` (0 = the goal
// below, the U opens up; 1 = above; 2 = right, opens left; 3 = left).
void fillRect(OccupancyGrid& m, int x0, int y0, int x1, int y1, CellState s = CellState::Occupied);
void drawU(OccupancyGrid& m, int side, int x0, int y0, int x1, int y1, int t);

}  // namespace bd::test
