// SPDX-License-Identifier: MIT
// 8-connected Dijkstra on the pixel grid, restricted to a window, without corner cutting (a
// diagonal step needs both side pixels free). Steps cost 1 and sqrt(2). Buffers are kept between
// calls, so repeated local searches (Bulldozer's detours, the baselines' queries) do not
// reallocate.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/stop_condition.h"

namespace bd {

// A pixel window [x0, x1) x [y0, y1), clipped to the map by the search.
struct CellWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  static CellWindow whole(const OccupancyGrid& map) { return {0, 0, map.width(), map.height()}; }
  bool contains(Cell c) const { return c.col >= x0 && c.col < x1 && c.row >= y0 && c.row < y1; }
  friend bool operator==(const CellWindow&, const CellWindow&) = default;
};

class GridDijkstra {
 public:
  enum class Outcome { Found, NotFound, Stopped };
  // None: plain Dijkstra. Octile: guided by the octile distance to the target (A*); the cost found
  // is the same, fewer pixels are expanded. Ties are broken by (key, pixel index) either way.
  enum class Guide { None, Octile };

  struct Search {
    Outcome outcome = Outcome::NotFound;
    std::vector<Cell> cells;  // from the source cell to the target cell, inclusive
    double cost = 0.0;        // in pixels
    std::size_t expanded = 0;
    // A lower bound on the cost of every path from the source to the target that leaves the
    // window (infinity when none can; see the .cpp): when `cost` is below it, the path found is
    // the whole map's, and a search in a larger window finds the same one.
    double leaveBound = 0.0;
    std::size_t boundExpanded = 0;  // pixels the bound's own search (from the target) expanded
  };

  // Receives the pixels in the order they are expanded, for teaching (at most `limit`; Search::
  // expanded counts all of them).
  struct ExpansionRecorder {
    std::vector<Cell>* cells = nullptr;
    std::size_t limit = 0;
  };

  // Shortest 8-connected path between two free pixels inside `window`. Ties are broken by the
  // pixel index, so the result is deterministic. The stop condition is polled every 1024 pops.
  // `weights` (optional, one per pixel, each >= 1) makes a step cost its length times the mean
  // weight of its two pixels: the clearance penalty (clearance_cost.h). The cost stays at least
  // the length, so the octile guide and a Euclidean bound on the cost remain valid. `recorder`
  // (optional) receives the expanded pixels. Search::leaveBound says whether a larger window could
  // do better.
  Search shortestPath(const OccupancyGrid& map, Cell source, Cell target, CellWindow window,
                      const StopCondition& stop = StopCondition::never(),
                      Guide guide = Guide::Octile, const Grid2D<float>* weights = nullptr,
                      const ExpansionRecorder* recorder = nullptr);

  // The same between two continuous points: the polyline source point, the pixel centres of the
  // cell path strictly between the end pixels, and the target point. The first and last segments
  // stay inside the end pixels' neighbours, so the polyline is as free as the cell path.
  struct PointSearch {
    Outcome outcome = Outcome::NotFound;
    Path path;
    std::size_t expanded = 0;
  };
  PointSearch shortestPath(const OccupancyGrid& map, Point2 source, Point2 target,
                           CellWindow window, const StopCondition& stop = StopCondition::never(),
                           Guide guide = Guide::Octile, const Grid2D<float>* weights = nullptr);

 private:
  void prepare(std::size_t cells);
  template <class IsGoal>
  std::int32_t search(const OccupancyGrid& map, const CellWindow& window, Cell source,
                      Cell guideTarget, Guide guide, const Grid2D<float>* weights,
                      const StopCondition& stop, const ExpansionRecorder* recorder, IsGoal isGoal,
                      Search& result, bool resume);
  double boundOnLeaving(const OccupancyGrid& map, const CellWindow& window, Cell target,
                        Guide guide, const Grid2D<float>* weights, const StopCondition& stop,
                        Search& found);
  static double octile(int c, int r, Cell target);

  std::vector<double> m_dist;
  std::vector<std::int32_t> m_parent;
  std::vector<std::uint32_t> m_stamp;  // m_dist/m_parent are valid where m_stamp == m_generation
  std::vector<std::uint8_t> m_closed;
  std::vector<std::pair<double, std::int32_t>> m_heap;
  std::uint32_t m_generation = 0;
  std::int32_t m_returned = -1;  // where the last search stopped (expanded, not relaxed), or -1
};

}  // namespace bd
