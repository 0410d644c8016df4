// SPDX-License-Identifier: MIT
#include "planner/baselines/astar_planner.h"

#include <algorithm>
#include <cmath>

namespace bd::baselines {

namespace {

constexpr double kSqrt2 = 1.4142135623730950488;

struct Move {
  int dc, dr;
  double cost;
};
constexpr Move kMoves[8] = {{1, 0, 1.0},    {-1, 0, 1.0},    {0, 1, 1.0},     {0, -1, 1.0},
                            {1, 1, kSqrt2}, {1, -1, kSqrt2}, {-1, 1, kSqrt2}, {-1, -1, kSqrt2}};

double octile(int dc, int dr) {
  const int a = std::abs(dc), b = std::abs(dr);
  return std::max(a, b) + (kSqrt2 - 1.0) * std::min(a, b);
}

// The heap's order: smallest f first; among equal f, the deeper node (larger g) first.
bool later(const auto& a, const auto& b) {
  return a.f > b.f || (a.f == b.f && a.g < b.g);
}

}  // namespace

std::string AStarPlanner::description() const {
  return "8-connected A* with the octile heuristic, no corner cutting, on a resampled grid.\n"
         "Hart, Nilsson and Raphael 1968; lengths match the Moving AI benchmarks' optima.";
}

ParameterSpecs AStarPlanner::parameters() const {
  return {{"resolution",
           ParameterSpec::Type::Int,
           0,
           8192,
           "0",
           {},
           "cells along the map's longer side (0 = one cell per pixel); a cell is blocked if any "
           "pixel in it is"},
          robotRadiusSpec()};
}

void AStarPlanner::prepareBuffers(std::size_t cells) {
  if (m_g.size() != cells) {
    m_g.assign(cells, 0.0);
    m_parent.assign(cells, 0);
    m_seen.assign(cells, 0);
    m_closed.assign(cells, 0);
    m_generation = 0;
  }
  if (++m_generation == 0) {  // wrapped: stamps of 2^32 queries ago would look current
    std::fill(m_seen.begin(), m_seen.end(), 0);
    std::fill(m_closed.begin(), m_closed.end(), 0);
    m_generation = 1;
  }
  m_open.clear();
}

bool AStarPlanner::search(std::uint32_t startCell, std::uint32_t goalCell,
                          const StopCondition& stop, std::size_t& expanded) {
  const CoarseGrid& grid = m_grid;
  const int goalCol = static_cast<int>(goalCell % grid.cols);
  const int goalRow = static_cast<int>(goalCell / grid.cols);
  const double step = grid.cellSize;
  auto h = [&](int c, int r) { return step * octile(c - goalCol, r - goalRow); };
  auto cmp = [](const QueueEntry& a, const QueueEntry& b) { return later(a, b); };

  const std::uint32_t gen = m_generation;
  m_g[startCell] = 0.0;
  m_parent[startCell] = startCell;
  m_seen[startCell] = gen;
  m_open.push_back(
      {h(static_cast<int>(startCell % grid.cols), static_cast<int>(startCell / grid.cols)), 0.0,
       startCell});
  expanded = 0;
  while (!m_open.empty()) {
    std::pop_heap(m_open.begin(), m_open.end(), cmp);
    const QueueEntry top = m_open.back();
    m_open.pop_back();
    if (m_closed[top.cell] == gen || top.g > m_g[top.cell])
      continue;  // stale entry
    m_closed[top.cell] = gen;
    if (top.cell == goalCell)
      return true;
    if ((++expanded & 1023) == 0 && stop.shouldStop())
      return false;
    const int c = static_cast<int>(top.cell % grid.cols);
    const int r = static_cast<int>(top.cell / grid.cols);
    for (const Move& m : kMoves) {
      const int nc = c + m.dc, nr = r + m.dr;
      if (!grid.isFree(nc, nr))
        continue;
      if (m.dc != 0 && m.dr != 0 && (!grid.isFree(c + m.dc, r) || !grid.isFree(c, r + m.dr)))
        continue;  // no corner cutting
      const auto next = static_cast<std::uint32_t>(grid.index(nc, nr));
      if (m_closed[next] == gen)
        continue;
      const double g = top.g + m.cost * step;
      if (m_seen[next] == gen && g >= m_g[next])
        continue;
      m_seen[next] = gen;
      m_g[next] = g;
      m_parent[next] = top.cell;
      m_open.push_back({g + h(nc, nr), g, next});
      std::push_heap(m_open.begin(), m_open.end(), cmp);
    }
  }
  return false;
}

Result AStarPlanner::solve(const Problem& problem, const StopCondition& stop) {
  Stopwatch clock;
  const ParameterSpecs specs = parameters();
  if (auto failure = checkProblem(problem, specs, m_inflated))
    return *failure;
  const int resolution = getInt(specs, problem.parameters, "resolution");
  const OccupancyGrid& map = m_inflated.current();

  if (!m_inflated.lastWasHit() || m_gridSource != &map || m_gridResolution != resolution) {
    m_grid = resample(map, resolution);
    m_gridSource = &map;
    m_gridResolution = resolution;
  }
  Result result;
  result.timings.push_back({"grid", clock.lap()});
  // The search checks every 1024 expansions, so a short one never would: once here, always.
  if (stop.shouldStop()) {
    Result stopped = stoppedResult(stop, "A*");
    stopped.timings = result.timings;
    stopped.totalMs = clock.totalMs();
    return stopped;
  }

  const Cell s = m_grid.cellOf(problem.start), g = m_grid.cellOf(problem.goal);
  const std::string atResolution = " lies in a cell that is blocked at resolution " +
                                   std::to_string(resolution) +
                                   " (a cell is blocked when any pixel in it is)";
  if (!m_grid.isFree(s.col, s.row)) {
    result.status = PlanStatus::StartInvalid;
    result.message = "start " + formatPoint(problem.start) + atResolution;
    result.totalMs = clock.totalMs();
    return result;
  }
  if (!m_grid.isFree(g.col, g.row)) {
    result.status = PlanStatus::GoalInvalid;
    result.message = "goal " + formatPoint(problem.goal) + atResolution;
    result.totalMs = clock.totalMs();
    return result;
  }

  prepareBuffers(m_grid.free.size());
  const auto startCell = static_cast<std::uint32_t>(m_grid.index(s.col, s.row));
  const auto goalCell = static_cast<std::uint32_t>(m_grid.index(g.col, g.row));
  std::size_t expanded = 0;
  const bool found = search(startCell, goalCell, stop, expanded);
  result.timings.push_back({"search", clock.lap()});
  result.diagnostics["expanded_nodes"] = static_cast<double>(expanded);
  result.diagnostics["cells"] = static_cast<double>(m_grid.free.size());
  result.diagnostics["cell_size_px"] = m_grid.cellSize;
  if (!found) {
    if (stop.shouldStop()) {
      Result stopped = stoppedResult(stop, "A*");
      stopped.timings = result.timings;
      stopped.diagnostics = result.diagnostics;
      stopped.totalMs = clock.totalMs();
      return stopped;
    }
    result.status = PlanStatus::NoPath;
    result.message =
        "the goal cannot be reached from the start at resolution " + std::to_string(resolution);
    result.totalMs = clock.totalMs();
    return result;
  }

  // Cells from start to goal; the polyline replaces the end cells' centres by the exact start and
  // goal and keeps only the cells where the direction changes.
  std::vector<std::uint32_t> cells;
  for (std::uint32_t c = goalCell;; c = m_parent[c]) {
    cells.push_back(c);
    if (c == startCell)
      break;
  }
  std::reverse(cells.begin(), cells.end());
  result.path.push_back(problem.start);
  auto delta = [&](std::uint32_t a, std::uint32_t b) {
    return std::pair<int, int>(
        static_cast<int>(b % m_grid.cols) - static_cast<int>(a % m_grid.cols),
        static_cast<int>(b / m_grid.cols) - static_cast<int>(a / m_grid.cols));
  };
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    const bool straight = i >= 2 &&
                          delta(cells[i - 1], cells[i]) == delta(cells[i], cells[i + 1]) &&
                          i + 2 < cells.size();
    if (straight)
      continue;
    result.path.push_back(m_grid.centreOf(static_cast<int>(cells[i] % m_grid.cols),
                                          static_cast<int>(cells[i] / m_grid.cols)));
  }
  result.path.push_back(problem.goal);
  result.diagnostics["grid_cost_px"] = m_g[goalCell];
  result.status = PlanStatus::Success;
  result.message = "path found";
  result.totalMs = clock.totalMs();
  return result;
}

}  // namespace bd::baselines
