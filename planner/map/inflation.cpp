// SPDX-License-Identifier: MIT
#include "planner/map/inflation.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "planner/core/input_error.h"

namespace bd {

namespace {

constexpr double kInfinity = 1e20;  // larger than any squared distance on a map we can hold

// One-dimensional squared distance transform of f (the lower envelope of the parabolas rooted at
// the finite samples), in place. Only finite samples are sites, so the arithmetic stays on exact
// integers (no "infinity minus infinity").
void transform1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kInfinity)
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
    return;  // no site: everything stays at kInfinity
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
  Grid2D<double> dist(w, h, kInfinity);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (sites(c, r))
        dist(c, r) = 0.0;
  // Columns first, in two row-major sweeps (Meijster et al. 2000): the distance to the nearest
  // site in the same column, downwards then upwards; then squared.
  for (int r = 1; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (dist(c, r) != 0.0)
        dist(c, r) = std::min(kInfinity, dist(c, r - 1) + 1.0);
    }
  }
  for (int r = h - 2; r >= 0; --r) {
    for (int c = 0; c < w; ++c)
      dist(c, r) = std::min(dist(c, r), dist(c, r + 1) + 1.0);
  }
  for (double& x : dist.data())
    x = x >= kInfinity ? kInfinity : x * x;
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

bool isBlocked(const OccupancyGrid& map, int c, int r, bool fromUnknown) {
  const CellState s = map.state(c, r);
  return s == CellState::Occupied || (fromUnknown && s == CellState::Unknown);
}

}  // namespace

Grid2D<double> squaredDistanceToBlocked(const OccupancyGrid& map, bool fromUnknown) {
  Grid2D<std::uint8_t> sites(map.width(), map.height(), 0);
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      sites(c, r) = isBlocked(map, c, r, fromUnknown) ? 1 : 0;
  return squaredDistanceToSites(sites);
}

Grid2D<double> squaredSquareDistanceToBlocked(const OccupancyGrid& map, bool fromUnknown) {
  // The blocked set grown by its 8 neighbours: its centre distances are the square distances.
  const int w = map.width(), h = map.height();
  Grid2D<std::uint8_t> sites(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!isBlocked(map, c, r, fromUnknown))
        continue;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
          if (sites.inBounds(c + dc, r + dr))
            sites(c + dc, r + dr) = 1;
    }
  return squaredDistanceToSites(sites);
}

OccupancyGrid inflate(const OccupancyGrid& map, double radiusMetres, bool fromUnknown) {
  if (!std::isfinite(radiusMetres) || radiusMetres < 0.0) {
    throw InputError("robot radius must be a finite number >= 0 metres");
  }
  if (map.resolution() <= 0.0)
    throw InputError("the map's resolution must be > 0");
  OccupancyGrid out = map;
  if (radiusMetres == 0.0 || map.width() == 0 || map.height() == 0)
    return out;
  const double r = radiusMetres / map.resolution();
  const double limit = r * r * (1.0 - 1e-9);
  const Grid2D<double> dist = squaredSquareDistanceToBlocked(map, fromUnknown);
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      if (map.state(col, row) == CellState::Free && dist(col, row) < limit) {
        out.setState(col, row, CellState::Occupied);
      }
    }
  }
  return out;
}

}  // namespace bd
