// SPDX-License-Identifier: MIT
#include "planner/optimizers/optimizer.h"

#include <algorithm>
#include <cmath>

#include "planner/optimizers/abc_optimizer.h"
#include "planner/optimizers/exact_optimizer.h"
#include "planner/optimizers/ga_optimizer.h"
#include "planner/optimizers/gwo_optimizer.h"
#include "planner/optimizers/pso_optimizer.h"

namespace bd {

SearchRegion::SearchRegion(const OccupancyGrid& map, int x0, int y0, int x1, int y1)
    : SearchRegion(std::max(0, x0), std::max(0, y0), std::min(map.width(), x1),
                   std::min(map.height(), y1), [&map](Cell c) { return map.isFree(c); }) {}

SearchRegion::SearchRegion(int x0, int y0, int x1, int y1, const std::function<bool(Cell)>& allowed)
    : m_x0(x0), m_y0(y0), m_x1(x1), m_y1(y1) {
  if (m_x1 <= m_x0 || m_y1 <= m_y0) {
    m_x1 = m_x0;
    m_y1 = m_y0;
    return;
  }
  m_mask.assign(static_cast<std::size_t>(m_x1 - m_x0) * (m_y1 - m_y0), 0);
  for (int r = m_y0; r < m_y1; ++r)
    for (int c = m_x0; c < m_x1; ++c)
      if (allowed({c, r})) {
        m_free.push_back({c, r});
        m_mask[static_cast<std::size_t>(r - m_y0) * (m_x1 - m_x0) + (c - m_x0)] = 1;
      }
}

bool SearchRegion::contains(Point2 p) const {
  if (!(p.x >= m_x0 && p.y >= m_y0 && p.x < m_x1 && p.y < m_y1))
    return false;
  const Cell c = cellOf(p);
  return m_mask[static_cast<std::size_t>(c.row - m_y0) * (m_x1 - m_x0) + (c.col - m_x0)] != 0;
}

Point2 SearchRegion::clamp(Point2 p) const {
  if (std::isnan(p.x))
    p.x = m_x0;
  if (std::isnan(p.y))
    p.y = m_y0;
  return {std::clamp(p.x, m_x0 + kBorderInset, m_x1 - kBorderInset),
          std::clamp(p.y, m_y0 + kBorderInset, m_y1 - kBorderInset)};
}

Point2 SearchRegion::randomPoint(Random& rng) const {
  std::uniform_int_distribution<std::size_t> pick(0, m_free.size() - 1);
  const Cell c = m_free[pick(rng)];
  return clamp({c.col + rng.uniform(), c.row + rng.uniform()});
}

std::unique_ptr<Optimizer> makeOptimizer(const std::string& name) {
  if (name == "gwo")
    return std::make_unique<GwoOptimizer>();
  if (name == "pso")
    return std::make_unique<PsoOptimizer>();
  if (name == "ga")
    return std::make_unique<GaOptimizer>();
  if (name == "abc")
    return std::make_unique<AbcOptimizer>();
  if (name == "exact")
    return std::make_unique<ExactOptimizer>();
  return nullptr;
}

std::vector<std::string> optimizerNames() {
  return {"gwo", "pso", "ga", "abc", "exact"};
}

}  // namespace bd
