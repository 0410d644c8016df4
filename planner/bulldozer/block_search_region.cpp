// SPDX-License-Identifier: MIT
#include "planner/bulldozer/block_search_region.h"

#include <algorithm>

namespace bd {
namespace {

// Marks in `reached` (row-major over the window u = the union's bounding box) the free pixels of
// blocks r and p reachable from `from` by 8-connected steps without corner cutting that stay in
// the two blocks (the side pixels of a diagonal step may lie outside them, as where two diagonal
// blocks meet at a corner).
void reachableInBlocks(const OccupancyGrid& map, const BlockGrid::Rect& r, const BlockGrid::Rect& p,
                       const CellWindow& u, Cell from, std::vector<std::uint8_t>& reached) {
  const int uw = u.x1 - u.x0, uh = u.y1 - u.y0;
  auto inUnion = [&](int x, int y) {
    const bool inR = x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
    const bool inP = x >= p.x0 && x < p.x1 && y >= p.y0 && y < p.y1;
    return (inR || inP) && map.isFree(x, y);
  };
  reached.assign(static_cast<std::size_t>(uw) * uh, 0);
  std::vector<int> stack{(from.row - u.y0) * uw + (from.col - u.x0)};
  reached[stack.back()] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = u.x0 + i % uw, y = u.y0 + i / uw;
    const int nx[8] = {x - 1, x + 1, x, x, x - 1, x + 1, x - 1, x + 1};
    const int ny[8] = {y, y, y - 1, y + 1, y - 1, y - 1, y + 1, y + 1};
    for (int n = 0; n < 8; ++n) {
      if (nx[n] < u.x0 || ny[n] < u.y0 || nx[n] >= u.x1 || ny[n] >= u.y1 || !inUnion(nx[n], ny[n]))
        continue;
      if (n >= 4 && (!map.isFree(nx[n], y) || !map.isFree(x, ny[n])))
        continue;
      std::uint8_t& seen = reached[(ny[n] - u.y0) * uw + (nx[n] - u.x0)];
      if (seen)
        continue;
      seen = 1;
      stack.push_back((ny[n] - u.y0) * uw + (nx[n] - u.x0));
    }
  }
}

// The largest clearance (px) a block part offers, up to wantPx.
template <typename InPart>
double partClearance(const BlockGrid::Rect& r, InPart inPart, const ClearanceField& field,
                     double wantPx) {
  double best = 0.0;
  for (int y = r.y0; y < r.y1 && best < wantPx; ++y)
    for (int x = r.x0; x < r.x1 && best < wantPx; ++x)
      if (inPart(Cell{x, y}))
        best = std::max(best, field.ofPixel(Cell{x, y}));
  return std::min(best, wantPx);
}

SearchRegion freePartRegion(PipelineState& s, int node) {
  const BlockGrid& blocks = s.artifacts->blocks;
  const OccupancyGrid& map = s.map();
  const auto r = blocks.rect(node);
  auto inPart = [&](Cell c) { return map.isFree(c) && blocks.nodeAtCell(c.col, c.row) == node; };
  const double level =
      s.cost->active() ? partClearance(r, inPart, s.cache->clearanceField(), s.wantPx) : 0.0;
  return SearchRegion(r.x0, r.y0, r.x1, r.y1, [&](Cell c) {
    return inPart(c) && (level <= 0.0 || s.cache->clearanceField().ofPixel(c) >= level);
  });
}

SearchRegion reachableRegion(PipelineState& s, int node, Point2 previous,
                             std::vector<std::uint8_t>& reached, bool* fallback) {
  const BlockGrid& blocks = s.artifacts->blocks;
  const auto r = blocks.rect(node);
  const auto p = blocks.rect(blocks.blockAt(previous));
  const CellWindow u{std::min(r.x0, p.x0), std::min(r.y0, p.y0), std::max(r.x1, p.x1),
                     std::max(r.y1, p.y1)};
  reachableInBlocks(s.map(), r, p, u, cellOf(previous), reached);
  const int uw = u.x1 - u.x0;
  SearchRegion region(r.x0, r.y0, r.x1, r.y1,
                      [&](Cell c) { return reached[(c.row - u.y0) * uw + (c.col - u.x0)] != 0; });
  if (!region.empty())
    return region;
  *fallback = true;
  const Grid2D<int>& labels = s.cache->components().labels();
  return SearchRegion(r.x0, r.y0, r.x1, r.y1, [&](Cell c) { return labels(c) == s.component; });
}

}  // namespace

SearchRegion blockSearchRegion(PipelineState& s, int node, Point2 previous,
                               std::vector<std::uint8_t>& reached, bool* fallback) {
  *fallback = false;
  if (s.artifacts->blocks.connectivity() == Connectivity::Free)
    return freePartRegion(s, node);
  return reachableRegion(s, node, previous, reached, fallback);
}

}  // namespace bd
