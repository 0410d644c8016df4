// SPDX-License-Identifier: MIT
#include "planner/planning/grid_dijkstra.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

namespace bd {

void GridDijkstra::prepare(std::size_t cells) {
  if (m_stamp.size() < cells) {  // grows only: a smaller window reuses the arrays
    m_dist.assign(cells, 0.0);
    m_parent.assign(cells, -1);
    m_stamp.assign(cells, 0);
    m_closed.assign(cells, 0);
    m_generation = 0;
  }
  if (++m_generation == 0) {  // wrapped: clear the stamps once
    std::fill(m_stamp.begin(), m_stamp.end(), 0);
    m_generation = 1;
  }
}

GridDijkstra::Search GridDijkstra::shortestPath(const OccupancyGrid& map, Cell source, Cell target,
                                                CellWindow window, const StopCondition& stop,
                                                Guide guide, const Grid2D<float>* weights,
                                                const ExpansionRecorder* recorder) {
  Search result;
  window.x0 = std::max(window.x0, 0);
  window.y0 = std::max(window.y0, 0);
  window.x1 = std::min(window.x1, map.width());
  window.y1 = std::min(window.y1, map.height());
  if (!window.contains(source) || !window.contains(target) || !map.isFree(source) ||
      !map.isFree(target))
    return result;
  // The arrays cover the window, not the map (row-major in the window, so ties by index order the
  // pixels as a map-wide index would): a detour on a big map costs memory for its window only.
  const int x0 = window.x0, y0 = window.y0, w = window.x1 - window.x0;
  prepare(static_cast<std::size_t>(w) * (window.y1 - window.y0));
  const std::uint32_t gen = m_generation;
  auto idx = [=](int c, int r) { return (r - y0) * w + (c - x0); };

  // Octile distance to the target: consistent for these step costs, so the first pop of a cell is
  // final and the cost found is the Dijkstra cost (only fewer cells are expanded).
  const double diag = std::sqrt(2.0);
  auto h = [&](int c, int r) {
    if (guide == Guide::None)
      return 0.0;
    const int dx = std::abs(c - target.col), dy = std::abs(r - target.row);
    return std::abs(dx - dy) + diag * std::min(dx, dy);
  };
  using Entry = std::pair<double, std::int32_t>;  // (g + h, pixel index): ties by index
  m_heap.clear();
  auto push = [&](double key, std::int32_t i) {
    m_heap.push_back({key, i});
    std::push_heap(m_heap.begin(), m_heap.end(), std::greater<>());
  };
  const std::int32_t s = idx(source.col, source.row), t = idx(target.col, target.row);
  m_dist[s] = 0.0;
  m_parent[s] = -1;
  m_stamp[s] = gen;
  m_closed[s] = 0;
  push(h(source.col, source.row), s);
  static constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!m_heap.empty()) {
    std::pop_heap(m_heap.begin(), m_heap.end(), std::greater<>());
    const std::int32_t i = m_heap.back().second;
    m_heap.pop_back();
    if (m_closed[i])
      continue;
    const double d = m_dist[i];
    m_closed[i] = 1;
    ++result.expanded;
    if (recorder && recorder->cells->size() < recorder->limit)
      recorder->cells->push_back({x0 + i % w, y0 + i / w});
    if (((result.expanded - 1) & 1023u) == 0 && stop.shouldStop()) {
      result.outcome = Outcome::Stopped;
      return result;
    }
    if (i == t)
      break;
    const int c = x0 + i % w, r = y0 + i / w;
    for (int k = 0; k < 8; ++k) {
      const int nc = c + kDc[k], nr = r + kDr[k];
      if (!window.contains({nc, nr}) || !map.isFree(nc, nr))
        continue;
      if (k >= 4 && (!map.isFree(nc, r) || !map.isFree(c, nr)))
        continue;  // no corner cutting
      const std::int32_t j = idx(nc, nr);
      const double step = k >= 4 ? diag : 1.0;
      const double nd = d + (weights ? step * 0.5 * ((*weights)(c, r) + (*weights)(nc, nr)) : step);
      if (m_stamp[j] != gen) {
        m_stamp[j] = gen;
        m_closed[j] = 0;
      } else if (m_closed[j] || nd >= m_dist[j]) {
        continue;
      }
      m_dist[j] = nd;
      m_parent[j] = i;
      push(nd + h(nc, nr), j);
    }
  }
  if (m_stamp[t] != gen || !m_closed[t])
    return result;
  result.outcome = Outcome::Found;
  result.cost = m_dist[t];
  for (std::int32_t i = t; i != -1; i = m_parent[i])
    result.cells.push_back({x0 + i % w, y0 + i / w});
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

GridDijkstra::PointSearch GridDijkstra::shortestPath(const OccupancyGrid& map, Point2 source,
                                                     Point2 target, CellWindow window,
                                                     const StopCondition& stop, Guide guide,
                                                     const Grid2D<float>* weights) {
  PointSearch result;
  Search cells = shortestPath(map, cellOf(source), cellOf(target), window, stop, guide, weights);
  result.outcome = cells.outcome;
  result.expanded = cells.expanded;
  if (cells.outcome != Outcome::Found)
    return result;
  result.path.push_back(source);
  for (std::size_t k = 1; k + 1 < cells.cells.size(); ++k)
    result.path.push_back(centreOf(cells.cells[k]));
  if (!(target == source))
    result.path.push_back(target);
  return result;
}

}  // namespace bd
