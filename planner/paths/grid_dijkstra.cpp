// SPDX-License-Identifier: MIT
// The search, and the bound on a path that leaves the window.
//
// Leaving the window. A path from s to t that leaves the window W first steps out of W from some
// exit pixel q (a pixel of W with a legal step to a free pixel outside it) and last steps back in
// at some exit pixel q'. Its part up to q and its part from q' stay in W, so its cost is at least
// d_W(s, q) + d_W(q', t) >= d_W(s, q) + R, with R = min over exit pixels q' of d_W(q', t) (a search
// from t, by symmetry of the steps and their costs, which may stop once it passes C + 1), and at least d_W(s, q) + h(q) (the octile
// guide is a lower bound for any path). When A* popped t at cost C, an exit pixel it expanded has
// its exact d_W(s, q) = g(q); one it did not has g(q) + h(q) >= C, so a path through it costs at
// least max(C, C - h(q) + R). The least of these over the exit pixels is Search::leaveBound; R is
// only searched for when the first two alone do not already put the bound above C.
#include "planner/paths/grid_dijkstra.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

namespace bd {
namespace {

constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
const double kDiagonal = std::sqrt(2.0);

CellWindow clipped(CellWindow window, const OccupancyGrid& map) {
  window.x0 = std::max(window.x0, 0);
  window.y0 = std::max(window.y0, 0);
  window.x1 = std::min(window.x1, map.width());
  window.y1 = std::min(window.y1, map.height());
  return window;
}

// Whether (c, r), a pixel of the window, has a legal step to a free pixel of the map outside it
// (only pixels on a side of the window that is not the map's border can).
bool stepsOut(const OccupancyGrid& map, const CellWindow& window, int c, int r) {
  const bool edge = (c == window.x0 && c > 0) || (c == window.x1 - 1 && c + 1 < map.width()) ||
                    (r == window.y0 && r > 0) || (r == window.y1 - 1 && r + 1 < map.height());
  if (!edge)
    return false;
  for (int k = 0; k < 8; ++k) {
    const int nc = c + kDc[k], nr = r + kDr[k];
    if (window.contains({nc, nr}) || !map.isFree(nc, nr))  // isFree: false off the map
      continue;
    if (k < 4 || (map.isFree(nc, r) && map.isFree(c, nr)))
      return true;
  }
  return false;
}

// Calls f(c, r) for every pixel on the window's sides, each once.
template <class F>
void forEachSidePixel(const CellWindow& w, F f) {
  for (int c = w.x0; c < w.x1; ++c) {
    f(c, w.y0);
    if (w.y1 - 1 > w.y0)
      f(c, w.y1 - 1);
  }
  for (int r = w.y0 + 1; r < w.y1 - 1; ++r) {
    f(w.x0, r);
    if (w.x1 - 1 > w.x0)
      f(w.x1 - 1, r);
  }
}

}  // namespace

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

// One search from `source` inside `window` (clipped, holding source), guided by the octile
// distance to `guideTarget` (or not at all), until a pixel for which isGoal(c, r, its key g + h)
// holds is popped (and expanded): its
// index in the window, or -1 when none is reachable. The arrays cover the window, not the map
// (row-major in the window, so ties by index order the pixels as a map-wide index would): a
// detour on a big map costs memory for its window only. `resume` goes on with the last search
// (the same window, guide and weights) from where it returned.
template <class IsGoal>
std::int32_t GridDijkstra::search(const OccupancyGrid& map, const CellWindow& window, Cell source,
                                  Cell guideTarget, Guide guide, const Grid2D<float>* weights,
                                  const StopCondition& stop, const ExpansionRecorder* recorder,
                                  IsGoal isGoal, Search& result, bool resume) {
  const int x0 = window.x0, y0 = window.y0, w = window.x1 - window.x0;
  if (!resume)
    prepare(static_cast<std::size_t>(w) * (window.y1 - window.y0));
  const std::uint32_t gen = m_generation;
  auto idx = [=](int c, int r) { return (r - y0) * w + (c - x0); };
  // Octile distance to the target: consistent for these step costs, so the first pop of a cell is
  // final and the cost found is the Dijkstra cost (only fewer cells are expanded).
  auto h = [&](int c, int r) { return guide == Guide::None ? 0.0 : octile(c, r, guideTarget); };
  auto push = [&](double key, std::int32_t i) {  // (g + h, pixel index): ties by index
    m_heap.push_back({key, i});
    std::push_heap(m_heap.begin(), m_heap.end(), std::greater<>());
  };
  // Relaxes the steps out of expanded pixel i at (c, r).
  auto relax = [&](std::int32_t i, int c, int r) {
    const double d = m_dist[i];
    for (int k = 0; k < 8; ++k) {
      const int nc = c + kDc[k], nr = r + kDr[k];
      if (!window.contains({nc, nr}) || !map.isFree(nc, nr))
        continue;
      if (k >= 4 && (!map.isFree(nc, r) || !map.isFree(c, nr)))
        continue;  // no corner cutting
      const std::int32_t j = idx(nc, nr);
      const double step = k >= 4 ? kDiagonal : 1.0;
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
  };
  if (resume) {  // the pixel the last search returned at was expanded but not relaxed
    if (m_returned >= 0)
      relax(m_returned, x0 + m_returned % w, y0 + m_returned / w);
  } else {
    m_heap.clear();
    const std::int32_t s = idx(source.col, source.row);
    m_dist[s] = 0.0;
    m_parent[s] = -1;
    m_stamp[s] = gen;
    m_closed[s] = 0;
    push(h(source.col, source.row), s);
  }
  m_returned = -1;
  while (!m_heap.empty()) {
    std::pop_heap(m_heap.begin(), m_heap.end(), std::greater<>());
    const auto [key, i] = m_heap.back();
    m_heap.pop_back();
    if (m_closed[i])
      continue;
    m_closed[i] = 1;
    ++result.expanded;
    const int c = x0 + i % w, r = y0 + i / w;
    if (recorder && recorder->cells->size() < recorder->limit)
      recorder->cells->push_back({c, r});
    if (((result.expanded - 1) & 1023u) == 0 && stop.shouldStop()) {
      result.outcome = Outcome::Stopped;
      return -1;
    }
    if (isGoal(c, r, key))
      return m_returned = i;
    relax(i, c, r);
  }
  return -1;
}

double GridDijkstra::octile(int c, int r, Cell target) {
  const int dx = std::abs(c - target.col), dy = std::abs(r - target.row);
  return std::abs(dx - dy) + kDiagonal * std::min(dx, dy);
}

GridDijkstra::Search GridDijkstra::shortestPath(const OccupancyGrid& map, Cell source, Cell target,
                                                CellWindow window, const StopCondition& stop,
                                                Guide guide, const Grid2D<float>* weights,
                                                const ExpansionRecorder* recorder) {
  Search result;
  window = clipped(window, map);
  if (!window.contains(source) || !window.contains(target) || !map.isFree(source) ||
      !map.isFree(target))
    return result;
  const auto isTarget = [&](int c, int r, double) { return c == target.col && r == target.row; };
  const std::int32_t t =
      search(map, window, source, target, guide, weights, stop, recorder, isTarget, result, false);
  if (result.outcome == Outcome::Stopped || t < 0)
    return result;
  result.outcome = Outcome::Found;
  result.cost = m_dist[t];
  const int x0 = window.x0, y0 = window.y0, w = window.x1 - window.x0;
  for (std::int32_t i = t; i != -1; i = m_parent[i])
    result.cells.push_back({x0 + i % w, y0 + i / w});
  std::reverse(result.cells.begin(), result.cells.end());
  result.leaveBound = boundOnLeaving(map, window, target, guide, weights, stop, result);
  return result;
}

double GridDijkstra::boundOnLeaving(const OccupancyGrid& map, const CellWindow& window,
                                    Cell target, Guide guide, const Grid2D<float>* weights,
                                    const StopCondition& stop, Search& found) {
  const int x0 = window.x0, y0 = window.y0, w = window.x1 - window.x0;
  const double inf = std::numeric_limits<double>::infinity();
  const double cost = found.cost;
  // The exit pixels as the forward search has left them: the expanded ones with g and h; of the
  // others the largest h (each has g + h >= `unexpandedKey`).
  std::vector<std::pair<double, double>> expanded;  // (g, h)
  bool unexpanded = false;
  double unexpandedH = 0.0;
  auto collect = [&] {
    const std::uint32_t gen = m_generation;
    expanded.clear();
    unexpanded = false;
    unexpandedH = 0.0;
    forEachSidePixel(window, [&](int c, int r) {
      if (!map.isFree(c, r) || !stepsOut(map, window, c, r))
        return;
      const std::int32_t i = (r - y0) * w + (c - x0);
      const double hq = guide == Guide::None ? 0.0 : octile(c, r, target);
      if (m_stamp[i] == gen && m_closed[i]) {
        expanded.emplace_back(m_dist[i], hq);
      } else {
        unexpanded = true;
        unexpandedH = std::max(unexpandedH, hq);
      }
    });
  };
  // A path leaving through an unexpanded exit q costs >= g_W(q) + max(h(q), R) with
  // g_W(q) >= key - h(q).
  auto bound = [&](double unexpandedKey, double r) {
    double b = unexpanded ? std::max(unexpandedKey, unexpandedKey - unexpandedH + r) : inf;
    for (const auto& [g, hq] : expanded)
      b = std::min(b, g + std::max(hq, r));
    return b;
  };
  auto enough = [&](double b) { return cost < b - 1e-9; };

  collect();
  double b = bound(cost, 0.0);  // every unexpanded pixel has g + h >= cost (A* popped t first)
  if (enough(b))
    return b;
  // Ties: expand on to the first key above cost, so every pixel left has a larger key.
  Search more;
  const auto aboveCost = [&](int, int, double key) { return key > cost + 1e-9; };
  const std::int32_t last = search(map, window, target, target, guide, weights, stop, nullptr,
                                   aboveCost, more, true);
  found.boundExpanded += more.expanded;
  if (more.outcome == Outcome::Stopped)
    return b;
  const double nextKey =
      last < 0 ? inf : m_dist[last] + (guide == Guide::None ? 0.0 : octile(x0 + last % w,
                                                                         y0 + last / w, target));
  collect();
  b = bound(nextKey, 0.0);
  if (enough(b))
    return b;
  // R: the cheapest way from an exit pixel to the target, by a plain search from the target. It
  // stops past cost + 1 as well: every exit farther than that is above the cost anyway, so that
  // lower bound on R serves as well as R.
  Search back;
  const auto isExit = [&](int c, int r, double d) {
    return d > cost + 1.0 || stepsOut(map, window, c, r);
  };
  const std::int32_t exit = search(map, window, target, target, Guide::None, weights, stop,
                                   nullptr, isExit, back, false);
  found.boundExpanded += back.expanded;
  if (back.outcome == Outcome::Stopped)
    return b;
  return bound(nextKey, exit < 0 ? inf : m_dist[exit]);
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
