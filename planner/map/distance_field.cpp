// SPDX-License-Identifier: MIT
#include "planner/map/distance_field.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace bd {

namespace {

// One-dimensional squared distance transform of f (the lower envelope of the parabolas rooted at
// the finite samples), in place. Only finite samples are sites, so the arithmetic stays on exact
// integers (no "infinity minus infinity").
void transform1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kNoObstacle)
      continue;
    double s = -std::numeric_limits<double>::infinity();
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k])
        break;
      --k;
    }
    if (k < 0)
      s = -std::numeric_limits<double>::infinity();
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0)
    return;  // no site: everything stays at kNoObstacle
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q)
      ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
  for (int q = 0; q < n; ++q)
    f[q] = d[q];
}

// The exact squared Euclidean distance transform of a site mask (1 = site), in cells^2.
Grid2D<double> squaredDistanceToSites(const Grid2D<std::uint8_t>& sites) {
  const int w = sites.width(), h = sites.height();
  Grid2D<double> dist(w, h, kNoObstacle);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (sites(c, r))
        dist(c, r) = 0.0;
  // Columns first, in two row-major sweeps (Meijster et al. 2000): the distance to the nearest
  // site in the same column, downwards then upwards; then squared.
  for (int r = 1; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (dist(c, r) != 0.0)
        dist(c, r) = std::min(kNoObstacle, dist(c, r - 1) + 1.0);
    }
  }
  for (int r = h - 2; r >= 0; --r) {
    for (int c = 0; c < w; ++c)
      dist(c, r) = std::min(dist(c, r), dist(c, r + 1) + 1.0);
  }
  for (double& x : dist.data())
    x = x >= kNoObstacle ? kNoObstacle : x * x;
  // Then each row: the lower envelope of the parabolas (Felzenszwalb and Huttenlocher).
  const int n = std::max(w, h);
  std::vector<double> f, d(n);
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  f.reserve(n);
  for (int r = 0; r < h; ++r) {  // rows
    f.assign(w, 0.0);
    for (int c = 0; c < w; ++c)
      f[c] = dist(c, r);
    d.resize(w);
    transform1d(f, d, v, z);
    for (int c = 0; c < w; ++c)
      dist(c, r) = f[c];
  }
  return dist;
}

bool isBlocked(const OccupancyGrid& map, int c, int r, bool unknownBlocks) {
  const CellState s = map.state(c, r);
  return s == CellState::Occupied || (unknownBlocks && s == CellState::Unknown);
}

// The sites of `map` under `rule`, on a grid one cell larger all round when the border blocks
// (its ring is the obstacle outside the map); `grow`: each blocked cell with its 8 neighbours.
Grid2D<std::uint8_t> sitesOf(const OccupancyGrid& map, DistanceRule rule, bool grow) {
  const int pad = rule.border == MapBorder::Blocked ? 1 : 0;
  const int w = map.width() + 2 * pad, h = map.height() + 2 * pad;
  Grid2D<std::uint8_t> blocked(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const int mc = c - pad, mr = r - pad;
      const bool outside = mc < 0 || mr < 0 || mc >= map.width() || mr >= map.height();
      blocked(c, r) = outside || isBlocked(map, mc, mr, rule.unknownBlocks) ? 1 : 0;
    }
  if (!grow)
    return blocked;
  Grid2D<std::uint8_t> sites(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!blocked(c, r))
        continue;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
          if (sites.inBounds(c + dc, r + dr))
            sites(c + dc, r + dr) = 1;
    }
  return sites;
}

// The transform of the sites, cut back to the map's cells.
Grid2D<double> distanceOnMap(const OccupancyGrid& map, DistanceRule rule, bool grow) {
  Grid2D<double> padded = squaredDistanceToSites(sitesOf(map, rule, grow));
  if (rule.border == MapBorder::Open)
    return padded;
  Grid2D<double> out(map.width(), map.height(), 0.0);
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      out(c, r) = padded(c + 1, r + 1);
  return out;
}

}  // namespace

Grid2D<double> squaredCentreDistance(const OccupancyGrid& map, DistanceRule rule) {
  return distanceOnMap(map, rule, false);
}

Grid2D<double> squaredSquareDistance(const OccupancyGrid& map, DistanceRule rule) {
  return distanceOnMap(map, rule, true);
}

}  // namespace bd
