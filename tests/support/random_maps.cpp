// SPDX-License-Identifier: MIT
#include "tests/support/random_maps.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "planner/optimizers/random.h"

namespace bd::test {

namespace {

// The product's generator and its own integer and real mappings, not the standard
// distributions (whose numbers differ between standard libraries): the same maps everywhere.
using Rng = Random;

// Uniform in [lo, hi] (lo <= hi).
int uniformInt(Rng& rng, int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
  return static_cast<int>(lo + static_cast<std::int64_t>(rng.below(span)));
}
// Uniform in [lo, hi).
double uniformReal(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

void fillDisc(OccupancyGrid& map, double cx, double cy, double radius) {
  for (int r = std::max(0, int(cy - radius) - 1); r < std::min(map.height(), int(cy + radius) + 2);
       ++r)
    for (int c = std::max(0, int(cx - radius) - 1); c < std::min(map.width(), int(cx + radius) + 2);
         ++c)
      if (std::hypot(c + 0.5 - cx, r + 0.5 - cy) <= radius)
        map.setState(c, r, CellState::Occupied);
}

// A point at a random sub-pixel position inside pixel (c, r), never on its border.
Point2 inside(Rng& rng, int c, int r) {
  return {c + uniformReal(rng, 0.1, 0.9), r + uniformReal(rng, 0.1, 0.9)};
}

// A random free pixel in [x0, x1) x [y0, y1) (falls back to any free pixel, then to the centre).
Point2 randomFreePoint(Rng& rng, const OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, map.width() - 1);
  x1 = std::clamp(x1, x0 + 1, map.width());
  y0 = std::clamp(y0, 0, map.height() - 1);
  y1 = std::clamp(y1, y0 + 1, map.height());
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int c = uniformInt(rng, x0, x1 - 1), r = uniformInt(rng, y0, y1 - 1);
    if (map.isFree(c, r))
      return inside(rng, c, r);
  }
  std::vector<Cell> free;
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      if (map.isFree(c, r))
        free.push_back({c, r});
  if (free.empty())
    return {map.width() / 2.0 + 0.5, map.height() / 2.0 + 0.5};
  const Cell c = free[uniformInt(rng, 0, int(free.size()) - 1)];
  return inside(rng, c.col, c.row);
}

// Turns the scenario a quarter turn clockwise: (x, y) -> (H - y, x).
Scenario rotateQuarter(const Scenario& s) {
  const int w = s.map.width(), h = s.map.height();
  Scenario out = s;
  out.map = OccupancyGrid(h, w, s.map.resolution(), s.map.origin());
  for (int r = 0; r < w; ++r)
    for (int c = 0; c < h; ++c)
      out.map.setState(c, r, s.map.state(r, h - 1 - c));
  out.start = {h - s.start.y, s.start.x};
  out.goal = {h - s.goal.y, s.goal.x};
  return out;
}

Scenario rotate(Scenario s, int quarterTurns) {
  for (int k = 0; k < ((quarterTurns % 4) + 4) % 4; ++k)
    s = rotateQuarter(s);
  return s;
}

// Draws a U with its opening towards -x: arms from x0 to the back wall, inner height innerH.
struct UShape {
  int x0, x1;  // outer x extent: opening at x0, back wall ends at x1
  int y0, y1;  // outer y extent
  int wall;
};
void drawU(OccupancyGrid& map, const UShape& u) {
  fillRect(map, u.x0, u.y0, u.x1, u.y0 + u.wall);  // upper arm
  fillRect(map, u.x0, u.y1 - u.wall, u.x1, u.y1);  // lower arm
  fillRect(map, u.x1 - u.wall, u.y0, u.x1, u.y1);  // back wall
}

Scenario makeNested(Rng& rng, int w, int h) {
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int wall = uniformInt(rng, 2, 5);
  const int cy = h / 2 + uniformInt(rng, -h / 10, h / 10);
  const int outerDepth = uniformInt(rng, w * 2 / 5, w / 2),
            outerHalf = uniformInt(rng, h / 4, h / 3);
  const int ox1 = w * 3 / 4;
  UShape outer{ox1 - outerDepth, ox1, cy - outerHalf, cy + outerHalf, wall};
  drawU(s.map, outer);
  // The inner U opens the other way (towards +x), inside the outer one.
  const int innerDepth = outerDepth / 2, innerHalf = outerHalf / 2;
  const int ix0 = outer.x0 + wall + uniformInt(rng, 4, 8);
  UShape inner{ix0, ix0 + innerDepth, cy - innerHalf, cy + innerHalf, wall};
  fillRect(s.map, inner.x0, inner.y0, inner.x1, inner.y0 + wall);
  fillRect(s.map, inner.x0, inner.y1 - wall, inner.x1, inner.y1);
  fillRect(s.map, inner.x0, inner.y0, inner.x0 + wall, inner.y1);
  s.start = randomFreePoint(rng, s.map, inner.x0 + wall + 1, inner.y0 + wall + 1, inner.x1 - 1,
                            inner.y1 - wall - 1);
  s.goal = randomFreePoint(rng, s.map, ox1 + 4, cy - 10, w - 3, cy + 10);
  return rotate(s, uniformInt(rng, 0, 3));
}

Scenario makeMaze(Rng& rng, int w, int h, int blockSize) {
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int corridor = uniformInt(rng, blockSize, 2 * blockSize);
  const int wall = uniformInt(rng, 1, 4);
  const int pitch = corridor + wall;
  const int nx = std::max(2, (w - wall) / pitch), ny = std::max(2, (h - wall) / pitch);
  // Everything blocked, then carve cells and passages (recursive backtracker, seeded).
  fillRect(s.map, 0, 0, w, h);
  auto carveCell = [&](int i, int j) {
    fillRect(s.map, wall + i * pitch, wall + j * pitch, wall + i * pitch + corridor,
             wall + j * pitch + corridor, CellState::Free);
  };
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  carveCell(0, 0);
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::vector<std::pair<int, int>> next;
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a >= 0 && b >= 0 && a < nx && b < ny && !seen[b * nx + a])
        next.push_back({a, b});
    }
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const auto [a, b] = next[uniformInt(rng, 0, int(next.size()) - 1)];
    seen[b * nx + a] = 1;
    carveCell(a, b);
    // The passage between the two cells.
    const int x0 = wall + std::min(i, a) * pitch, y0 = wall + std::min(j, b) * pitch;
    if (a != i)
      fillRect(s.map, x0, y0, x0 + pitch + corridor, y0 + corridor, CellState::Free);
    else
      fillRect(s.map, x0, y0, x0 + corridor, y0 + pitch + corridor, CellState::Free);
    stack.push_back({a, b});
  }
  // A few extra openings make loops (so that more than one route exists).
  const int extra = uniformInt(rng, 0, nx * ny / 8);
  for (int k = 0; k < extra; ++k) {
    const int i = uniformInt(rng, 0, nx - 2), j = uniformInt(rng, 0, ny - 1);
    const int x0 = wall + i * pitch, y0 = wall + j * pitch;
    fillRect(s.map, x0, y0, x0 + pitch + corridor, y0 + corridor, CellState::Free);
  }
  auto cellPoint = [&](int i, int j) {
    return randomFreePoint(rng, s.map, wall + i * pitch, wall + j * pitch,
                           wall + i * pitch + corridor, wall + j * pitch + corridor);
  };
  s.start = cellPoint(uniformInt(rng, 0, nx / 3), uniformInt(rng, 0, ny - 1));
  s.goal = cellPoint(uniformInt(rng, nx * 2 / 3, nx - 1), uniformInt(rng, 0, ny - 1));
  return s;
}

Scenario makeClutter(Rng& rng, int w, int h) {
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int count = uniformInt(rng, w * h / 4000, w * h / 1200);
  for (int k = 0; k < count; ++k) {
    if (uniformInt(rng, 0, 1) == 0) {
      const int x = uniformInt(rng, 0, w - 1), y = uniformInt(rng, 0, h - 1);
      fillRect(s.map, x, y, x + uniformInt(rng, 2, 25), y + uniformInt(rng, 2, 25));
    } else {
      fillDisc(s.map, uniformReal(rng, 0, w), uniformReal(rng, 0, h), uniformReal(rng, 1.5, 10));
    }
  }
  s.start = randomFreePoint(rng, s.map, 0, 0, w / 3, h);
  s.goal = randomFreePoint(rng, s.map, w * 2 / 3, 0, w, h);
  return rotate(s, uniformInt(rng, 0, 3));
}

Scenario makeNarrowGap(Rng& rng, int w, int h) {
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int thickness = uniformInt(rng, 2, 10);
  const int x0 = uniformInt(rng, w / 3, w * 2 / 3 - thickness);
  fillRect(s.map, x0, 0, x0 + thickness, h);
  const int gaps = uniformInt(rng, 1, 3);
  for (int k = 0; k < gaps; ++k) {
    const int gap = uniformInt(rng, 3, 8);
    const int y = uniformInt(rng, 1, h - gap - 1);
    fillRect(s.map, x0, y, x0 + thickness, y + gap, CellState::Free);
  }
  // Some clutter on both sides.
  const int count = uniformInt(rng, 0, 6);
  for (int k = 0; k < count; ++k) {
    const int x = uniformInt(rng, 0, w - 1), y = uniformInt(rng, 0, h - 1);
    if (x + 12 >= x0 - 3 && x <= x0 + thickness + 3)
      continue;  // keep the gaps' approaches open
    fillRect(s.map, x, y, x + uniformInt(rng, 2, 12), y + uniformInt(rng, 2, 12));
  }
  s.start = randomFreePoint(rng, s.map, 0, 0, x0 - 2, h);
  s.goal = randomFreePoint(rng, s.map, x0 + thickness + 2, 0, w, h);
  return rotate(s, uniformInt(rng, 0, 3));
}

Scenario makeSealed(Rng& rng, int w, int h) {
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int wall = uniformInt(rng, 1, 4);
  const int bw = uniformInt(rng, 12, w / 3), bh = uniformInt(rng, 12, h / 3);
  const int x0 = uniformInt(rng, 1, w - bw - 1), y0 = uniformInt(rng, 1, h - bh - 1);
  fillRect(s.map, x0, y0, x0 + bw, y0 + bh);
  fillRect(s.map, x0 + wall, y0 + wall, x0 + bw - wall, y0 + bh - wall, CellState::Free);
  const Point2 boxed =
      randomFreePoint(rng, s.map, x0 + wall, y0 + wall, x0 + bw - wall, y0 + bh - wall);
  // The outside point: away from the box.
  Point2 outside{};
  for (int attempt = 0; attempt < 100; ++attempt) {
    outside = randomFreePoint(rng, s.map, 0, 0, w, h);
    if (outside.x < x0 || outside.x >= x0 + bw || outside.y < y0 || outside.y >= y0 + bh)
      break;
  }
  if (uniformInt(rng, 0, 1) == 0) {
    s.start = outside;
    s.goal = boxed;
  } else {
    s.start = boxed;
    s.goal = outside;
  }
  return s;
}

}  // namespace

const char* toString(MapFamily family) {
  switch (family) {
    case MapFamily::UTrapFront:
      return "UTrapFront";
    case MapFamily::UTrapInside:
      return "UTrapInside";
    case MapFamily::NestedTraps:
      return "NestedTraps";
    case MapFamily::Maze:
      return "Maze";
    case MapFamily::Clutter:
      return "Clutter";
    case MapFamily::NarrowGap:
      return "NarrowGap";
    case MapFamily::Sealed:
      return "Sealed";
  }
  return "?";
}

std::string Scenario::describe() const {
  return std::string(toString(family)) + " seed " + std::to_string(seed) + " (" +
         std::to_string(map.width()) + "x" + std::to_string(map.height()) + ", start " +
         std::to_string(start.x) + "," + std::to_string(start.y) + ", goal " +
         std::to_string(goal.x) + "," + std::to_string(goal.y) + ")";
}

Scenario makeUTrap(int width, int height, int orientation, bool startInside, std::uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 11);
  // Built with the opening towards -x in a frame whose x extent is `w`, then turned.
  const bool turned = orientation % 2 == 1;
  const int w = turned ? height : width, h = turned ? width : height;
  Scenario s;
  s.map = OccupancyGrid(w, h);
  const int wall = uniformInt(rng, 2, 8);
  const int depth = uniformInt(rng, std::max(20, w / 5), std::max(21, w * 2 / 5));
  const int half = uniformInt(rng, std::max(10, h / 8), std::max(11, h / 4));
  const int x1 = uniformInt(rng, w / 2 + depth / 4, std::max(w / 2 + depth / 4 + 1, w * 3 / 4));
  const int cy = h / 2 + uniformInt(rng, -h / 10, h / 10);
  const UShape u{std::max(2, x1 - depth), x1, cy - half - wall, cy + half + wall, wall};
  drawU(s.map, u);
  s.goal = randomFreePoint(rng, s.map, u.x1 + 3, cy - half / 2, std::min(w - 2, u.x1 + 40),
                           cy + half / 2);
  if (startInside)
    s.start = randomFreePoint(rng, s.map, u.x0 + 2, cy - half + 2, u.x1 - wall - 2, cy + half - 2);
  else
    s.start = randomFreePoint(rng, s.map, std::max(1, u.x0 - 40), cy - half, u.x0 - 3, cy + half);
  // Quarter turns that take "opening to -x" to the requested orientation.
  static constexpr int kTurns[4] = {0, 1, 2, 3};
  return rotate(s, kTurns[orientation % 4]);
}

Scenario makeScenario(MapFamily family, std::uint64_t seed, int blockSize) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(family) * 1000003ull + 1);
  const int w = uniformInt(rng, 100, 400), h = uniformInt(rng, 100, 400);
  Scenario s;
  switch (family) {
    case MapFamily::UTrapFront:
    case MapFamily::UTrapInside:
      s = makeUTrap(w, h, uniformInt(rng, 0, 3), family == MapFamily::UTrapInside, rng());
      break;
    case MapFamily::NestedTraps:
      s = makeNested(rng, w, h);
      break;
    case MapFamily::Maze:
      s = makeMaze(rng, w, h, blockSize);
      break;
    case MapFamily::Clutter:
      s = makeClutter(rng, w, h);
      break;
    case MapFamily::NarrowGap:
      s = makeNarrowGap(rng, w, h);
      break;
    case MapFamily::Sealed:
      s = makeSealed(rng, w, h);
      break;
  }
  s.family = family;
  s.seed = seed;
  return s;
}

OccupancyGrid sealedPocketMap() {
  OccupancyGrid map(50, 30, 0.05);
  for (int y = 0; y <= 20; ++y) {
    map.setState(20, y, CellState::Occupied);
    map.setState(29, y, CellState::Occupied);
  }
  for (int x = 20; x <= 29; ++x)
    map.setState(x, 20, CellState::Occupied);
  return map;
}

// The fill's small scenes (until issue #24 tests/planner/fill/random_maps.h, inline): the same
// code, so the same maps for the same seeds.

void fillRect(OccupancyGrid& m, int x0, int y0, int x1, int y1, CellState s) {
  for (int r = std::max(0, y0); r < std::min(m.height(), y1); ++r)
    for (int c = std::max(0, x0); c < std::min(m.width(), x1); ++c)
      m.setState(c, r, s);
}

void drawU(OccupancyGrid& m, int side, int x0, int y0, int x1, int y1, int t) {
  switch (side) {
    case 0:  // bottom wall, two arms up
      fillRect(m, x0, y1 - t, x1, y1);
      fillRect(m, x0, y0, x0 + t, y1);
      fillRect(m, x1 - t, y0, x1, y1);
      break;
    case 1:
      fillRect(m, x0, y0, x1, y0 + t);
      fillRect(m, x0, y0, x0 + t, y1);
      fillRect(m, x1 - t, y0, x1, y1);
      break;
    case 2:
      fillRect(m, x1 - t, y0, x1, y1);
      fillRect(m, x0, y0, x1, y0 + t);
      fillRect(m, x0, y1 - t, x1, y1);
      break;
    default:
      fillRect(m, x0, y0, x0 + t, y1);
      fillRect(m, x0, y0, x1, y0 + t);
      fillRect(m, x0, y1 - t, x1, y1);
      break;
  }
}

namespace {

Point2 goalBehind(int side, int w, int h, int x0, int y0, int x1, int y1) {
  const double cx = (x0 + x1) / 2.0, cy = (y0 + y1) / 2.0;
  switch (side) {
    case 0:
      return {cx, std::min(h - 1.5, y1 + (h - y1) / 2.0)};
    case 1:
      return {cx, std::max(1.5, y0 / 2.0)};
    case 2:
      return {std::min(w - 1.5, x1 + (w - x1) / 2.0), cy};
    default:
      return {std::max(1.5, x0 / 2.0), cy};
  }
}

SmallScene uTrap(std::mt19937& rng, int side, bool nested) {
  const int w = 40 + int(rng() % 41), h = 40 + int(rng() % 41);
  OccupancyGrid m(w, h);
  const int t = 1 + int(rng() % 4);
  const int x0 = w / 5 + int(rng() % 5), y0 = h / 5 + int(rng() % 5);
  const int x1 = w - w / 5 - int(rng() % 5), y1 = h - h / 5 - int(rng() % 5);
  test::drawU(m, side, x0, y0, x1, y1, t);
  if (nested) {
    const int inset = t + 3 + int(rng() % 4);
    if (x1 - x0 > 2 * inset + 3 * t && y1 - y0 > 2 * inset + 3 * t)
      test::drawU(m, side, x0 + inset, y0 + inset, x1 - inset, y1 - inset, t);
  }
  Point2 g = goalBehind(side, w, h, x0, y0, x1, y1);
  return {std::move(m), g, nested ? "nested" : "u" + std::to_string(side)};
}

SmallScene maze(std::mt19937& rng) {
  const int cell = 4 + int(rng() % 5), n = 4 + int(rng() % 5), wall = 1 + int(rng() % 2);
  const int size = n * cell + wall;
  OccupancyGrid m(size, size);
  fillRect(m, 0, 0, size, size);
  std::vector<char> seen(n * n, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  auto open = [&](int i) {
    const int cx = (i % n) * cell + wall, cy = (i / n) * cell + wall;
    fillRect(m, cx, cy, cx + cell - wall, cy + cell - wall, CellState::Free);
  };
  open(0);
  while (!stack.empty()) {
    const int cur = stack.back();
    std::vector<int> next;
    const int cx = cur % n, cy = cur / n;
    if (cx > 0 && !seen[cur - 1])
      next.push_back(cur - 1);
    if (cx < n - 1 && !seen[cur + 1])
      next.push_back(cur + 1);
    if (cy > 0 && !seen[cur - n])
      next.push_back(cur - n);
    if (cy < n - 1 && !seen[cur + n])
      next.push_back(cur + n);
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const int nb = next[rng() % next.size()];
    seen[nb] = 1;
    open(nb);
    // Knock the wall between cur and nb.
    const int ax = std::min(cur % n, nb % n) * cell + wall,
              ay = std::min(cur / n, nb / n) * cell + wall;
    if (cur / n == nb / n)
      fillRect(m, ax, ay, ax + 2 * cell - wall, ay + cell - wall, CellState::Free);
    else
      fillRect(m, ax, ay, ax + cell - wall, ay + 2 * cell - wall, CellState::Free);
    stack.push_back(nb);
  }
  const int gi = int(rng() % (n * n));
  const Point2 g{(gi % n) * cell + wall + 0.5, (gi / n) * cell + wall + 0.5};
  return {std::move(m), g, "maze"};
}

Point2 randomFree(std::mt19937& rng, const OccupancyGrid& m) {
  for (int i = 0; i < 10000; ++i) {
    const int c = int(rng() % m.width()), r = int(rng() % m.height());
    if (m.isFree(c, r))
      return {c + 0.5, r + 0.5};
  }
  return {0.5, 0.5};
}

SmallScene clutter(std::mt19937& rng) {
  const int w = 30 + int(rng() % 51), h = 30 + int(rng() % 51);
  OccupancyGrid m(w, h);
  const int count = 3 + int(rng() % 12);
  for (int i = 0; i < count; ++i) {
    const int x = int(rng() % w), y = int(rng() % h);
    fillRect(m, x, y, x + 2 + int(rng() % 12), y + 2 + int(rng() % 12));
  }
  Point2 g = randomFree(rng, m);
  return {std::move(m), g, "clutter"};
}

SmallScene narrowGaps(std::mt19937& rng) {
  const int w = 40 + int(rng() % 41), h = 40 + int(rng() % 41);
  OccupancyGrid m(w, h);
  const int walls = 1 + int(rng() % 3);
  for (int i = 0; i < walls; ++i) {
    const int t = 1 + int(rng() % 3), gap = 1 + int(rng() % 4);
    if (rng() % 2) {
      const int x = 5 + int(rng() % (w - 10)), g0 = int(rng() % (h - gap));
      fillRect(m, x, 0, x + t, g0);
      fillRect(m, x, g0 + gap, x + t, h);
    } else {
      const int y = 5 + int(rng() % (h - 10)), g0 = int(rng() % (w - gap));
      fillRect(m, 0, y, g0, y + t);
      fillRect(m, g0 + gap, y, w, y + t);
    }
  }
  Point2 g = randomFree(rng, m);
  return {std::move(m), g, "gaps"};
}

}  // namespace

SmallScene smallScene(unsigned seed) {
  std::mt19937 rng(seed);
  switch (seed % 6) {
    case 0:
      return uTrap(rng, int(seed / 6 % 4), false);
    case 1:
      return uTrap(rng, int(seed / 6 % 4), true);
    case 2:
      return maze(rng);
    case 3:
      return clutter(rng);
    case 4:
      return narrowGaps(rng);
    default:
      return uTrap(rng, int(seed / 6 % 4), rng() % 2 == 0);
  }
}

}  // namespace bd::test
