// SPDX-License-Identifier: MIT
#include "planner/paths/taut_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "planner/paths/corner_index.h"
#include "planner/paths/line_of_sight.h"

namespace bd {
namespace {

Point2 unit(Point2 v) {
  const double n = v.norm();
  return n > 0.0 ? v * (1.0 / n) : Point2{};
}

// segmentFree, and also for the segment moved sideways by kSideMarginPx either way. The taut path's
// points are arbitrary doubles, so a segment may pass exactly through a blocked square's corner
// (two nudged corners whose offsets cancel there), where segmentFree's tie is decided by one
// rounding (line_of_sight.h); moved sideways it crosses the square by far more than a rounding.
constexpr double kSideMarginPx = 1e-7;
bool freeWithMargin(const OccupancyGrid& map, Point2 a, Point2 b) {
  if (!segmentFree(map, a, b))
    return false;
  const Point2 d = b - a;
  const double n = d.norm();
  if (n == 0.0)
    return true;
  const Point2 side{-d.y / n * kSideMarginPx, d.x / n * kSideMarginPx};
  return segmentFree(map, a + side, b + side) && segmentFree(map, a - side, b - side);
}

// What the pulling treats as an obstacle: pixels not free on the map (outside it too) and, in a
// comfortable stretch, the pixels short of the wanted clearance; `corners` indexes the same set.
struct Obstacles {
  const OccupancyGrid& map;
  const ClearanceCost* comfort = nullptr;  // non-null: pixels lacking clearance are obstacles
  const CornerIndex& corners;

  bool blocked(int c, int r) const {
    if (!map.isFree(c, r))
      return true;
    return comfort && comfort->lack({c, r}) > 0.0;
  }
};

// The triangle a, p, b, with sigma = +1 when p lies left of a -> b, -1 when right.
struct Triangle {
  Point2 a, p, b;
  double sigma;

  bool contains(Point2 q) const {
    const double tol = 1e-9;
    return sigma * cross(b - a, q - a) >= -tol * distance(a, b) &&
           sigma * cross(p - b, q - b) >= -tol * distance(p, b) &&
           sigma * cross(a - p, q - p) >= -tol * distance(a, p);
  }
  // The x-range of the triangle on the horizontal line y = Y (empty when lo > hi).
  void span(double Y, double& lo, double& hi) const {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    const Point2 v[3] = {a, p, b};
    for (int k = 0; k < 3; ++k) {
      const Point2 P = v[k], Q = v[(k + 1) % 3];
      if (P.y == Q.y) {
        if (P.y == Y) {
          lo = std::min({lo, P.x, Q.x});
          hi = std::max({hi, P.x, Q.x});
        }
        continue;
      }
      if ((P.y - Y) * (Q.y - Y) > 0.0)
        continue;
      const double x = P.x + (Y - P.y) * (Q.x - P.x) / (Q.y - P.y);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
};

// The blocked corners in the closed triangle that can lie on its hull: per grid row, the leftmost
// and the rightmost one (those between them are inside the hull of the two).
std::vector<Point2> cornersInTriangle(const Obstacles& obstacles, const Triangle& t) {
  std::vector<Point2> corners;
  const int y0 = static_cast<int>(std::ceil(std::min({t.a.y, t.p.y, t.b.y})));
  const int y1 = static_cast<int>(std::floor(std::max({t.a.y, t.p.y, t.b.y})));
  for (int y = y0; y <= y1; ++y) {
    double lo = 0.0, hi = 0.0;
    t.span(y, lo, hi);
    if (lo > hi)
      continue;
    const int x0 = static_cast<int>(std::ceil(lo - 1e-9));
    const int x1 = static_cast<int>(std::floor(hi + 1e-9));
    // The first and the last corner of the row in the span (the index's binary searches); a
    // corner the span's tolerance let in but the triangle does not hold is passed over.
    auto inside = [&](int x) { return t.contains({double(x), double(y)}); };
    std::optional<int> from = obstacles.corners.firstFrom(y, x0, x1);
    while (from && !inside(*from))
      from = obstacles.corners.firstFrom(y, *from + 1, x1);
    if (!from)
      continue;
    std::optional<int> to = obstacles.corners.lastUpTo(y, *from, x1);
    while (to && *to > *from && !inside(*to))
      to = obstacles.corners.lastUpTo(y, *from, *to - 1);
    const int first = *from, last = to ? *to : first;
    if (first <= last) {
      corners.push_back({double(first), double(y)});
      if (last != first)
        corners.push_back({double(last), double(y)});
    }
  }
  return corners;
}

// Of `corners` (in row order, ascending x within a row: as cornersInTriangle gives them), those on
// the boundary of the convex hull of a, b and the corners, collinear ones kept, and a few near it:
// two monotone chains over the row order, O(n), popping a point only when it is clearly inside
// (the corners are whole vertices, so the tolerance only covers a and b's rounding). The chain
// from a to b round them (hullChain) is a part of that boundary, so it is the same for these few
// as for all; hullChain's angle sort then has a handful of points instead of two per row.
std::vector<Point2> onHull(const Triangle& t, const std::vector<Point2>& corners) {
  if (corners.size() < 3)
    return corners;
  struct Item {
    Point2 q;
    int corner;  // index into corners, -1 for a and b
  };
  std::vector<Item> items;
  items.reserve(corners.size() + 2);
  for (std::size_t k = 0; k < corners.size(); ++k)
    items.push_back({corners[k], static_cast<int>(k)});
  auto before = [](const Item& u, const Item& v) {
    return u.q.y != v.q.y ? u.q.y < v.q.y : u.q.x < v.q.x;
  };
  for (Point2 end : {t.a, t.b}) {
    const Item e{end, -1};
    items.insert(std::upper_bound(items.begin(), items.end(), e, before), e);
  }
  constexpr double kTolerance = 1e-6;
  std::vector<char> keep(corners.size(), 0);
  for (const double side : {1.0, -1.0}) {
    std::vector<const Item*> chain;
    for (const Item& it : items) {
      while (chain.size() >= 2 &&
             side * cross(chain.back()->q - chain[chain.size() - 2]->q, it.q - chain.back()->q) <
                 -kTolerance)
        chain.pop_back();
      chain.push_back(&it);
    }
    for (const Item* it : chain)
      if (it->corner >= 0)
        keep[it->corner] = 1;
  }
  std::vector<Point2> kept;
  for (std::size_t k = 0; k < corners.size(); ++k)
    if (keep[k])
      kept.push_back(corners[k]);
  return kept;
}

// The convex chain from a to b on p's side around `corners` (all in the triangle): a Graham scan
// about a, the points in order of angle from a -> p towards a -> b (nearer first on one ray).
// Collinear points stay (each becomes a turning point of its own, nudged off its corner).
Path hullChain(const Triangle& t, std::vector<Point2> corners) {
  const Point2 chord = t.b - t.a;
  struct Keyed {
    double angle, dist;
    Point2 q;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(corners.size() + 1);
  // Angles from the chord, p's side positive; a corner on the chord within the rounding gets 0,
  // and b sorts last among the points on the chord.
  for (Point2 q : corners) {
    if (distance(q, t.a) <= 1e-12 || distance(q, t.b) <= 1e-12)
      continue;
    const Point2 d = q - t.a;
    keyed.push_back(
        {std::max(0.0, std::atan2(t.sigma * cross(chord, d), dot(chord, d))), dot(d, d), q});
  }
  keyed.push_back({0.0, std::numeric_limits<double>::infinity(), t.b});
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& u, const Keyed& v) {
    return u.angle != v.angle ? u.angle > v.angle : u.dist < v.dist;
  });
  Path chain{t.a};
  for (const Keyed& k : keyed) {
    while (chain.size() >= 2 &&
           t.sigma * cross(chain.back() - chain[chain.size() - 2], k.q - chain.back()) > 0.0)
      chain.pop_back();
    chain.push_back(k.q);
  }
  return chain;
}

// The corner v nudged into the free pixel beside it that faces away from the turn (the turn's
// inside, where the obstacle is, lies along the bisector of v -> prev and v -> next).
std::optional<Point2> nudged(const Obstacles& obstacles, Point2 v, Point2 prev, Point2 next,
                             Point2 fallbackOutward) {
  Point2 outward = (unit(prev - v) + unit(next - v)) * -1.0;
  if (outward.norm() < 1e-9)
    outward = fallbackOutward;
  const int x = static_cast<int>(v.x), y = static_cast<int>(v.y);
  std::optional<Point2> best;
  double bestDot = -std::numeric_limits<double>::infinity();
  for (int dy : {-1, 1})
    for (int dx : {-1, 1}) {
      if (obstacles.blocked(dx < 0 ? x - 1 : x, dy < 0 ? y - 1 : y))
        continue;
      const double d = dot({double(dx), double(dy)}, outward);
      if (d > bestDot) {
        bestDot = d;
        best = Point2{v.x + dx * kCornerOffsetPx, v.y + dy * kCornerOffsetPx};
      }
    }
  return best;
}

class Puller {
 public:
  Puller(const OccupancyGrid& map, const ClearanceCost* cost, TautCorners corners)
      : m_map(map), m_cost(cost), m_corners(corners) {}

  // The interior points of a chain shorter than a -> p -> b that may replace it, or nothing.
  std::optional<Path> pull(Point2 a, Point2 p, Point2 b, TautStats& stats) {
    const double before = distance(a, p) + distance(p, b);
    if (m_cost && m_cost->comfortable(a, p) && m_cost->comfortable(p, b)) {
      // Comfortable: the pixels short of the clearance are obstacles, and the chain stays clear.
      return freeChain(around({m_map, m_cost, comfortCorners()}, a, p, b, before), stats, true);
    }
    if (!m_cost)
      return freeChain(around({m_map, nullptr, mapCorners()}, a, p, b, before), stats);
    // Not comfortable (a pixel it touches lacks clearance, often only by the pixels' lower bound:
    // the points themselves may keep it): first round the pixels short of the clearance, then
    // round the map's obstacles; either kept only when it costs no more (the shortcuts' rule).
    // Round the map's alone, the chain hugs the radius and costs more, so it was refused where
    // the one round the clearance's pixels is shorter and as cheap (issue #25, the P3-DX maps).
    const double cost = m_cost->segment(a, p) + m_cost->segment(p, b);
    for (const Obstacles& obstacles :
         {Obstacles{m_map, m_cost, comfortCorners()}, Obstacles{m_map, nullptr, mapCorners()}}) {
      const std::optional<Path> chain = around(obstacles, a, p, b, before);
      if (!chain)
        continue;
      if (m_cost->path(*chain) > cost + 1e-9) {
        ++stats.rejected;
        continue;
      }
      if (auto kept = freeChain(chain, stats))
        return kept;
    }
    return std::nullopt;
  }

  const ClearanceCost* cost() const { return m_cost; }

 private:
  // The shortest chain from a to b round `obstacles` inside the triangle a, p, b, its corners
  // nudged into the free pixels beside them; nothing when it is not shorter than `before`.
  std::optional<Path> around(const Obstacles& obstacles, Point2 a, Point2 p, Point2 b,
                             double before) const {
    const double area = cross(b - a, p - a);
    Path chain;
    if (std::abs(area) <= 1e-12 * std::max(1.0, distance(a, b) * distance(a, p))) {
      chain = {a, b};  // a, p, b on one line: the chord is all there is
    } else {
      const Triangle t{a, p, b, area > 0.0 ? 1.0 : -1.0};
      const Path corners = hullChain(t, onHull(t, cornersInTriangle(obstacles, t)));
      const Point2 normal = unit(Point2{-(b - a).y, (b - a).x} * t.sigma);
      chain = {a};
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        const auto q = nudged(obstacles, corners[k], corners[k - 1], corners[k + 1], normal);
        if (!q)
          return std::nullopt;
        chain.push_back(*q);
      }
      chain.push_back(b);
    }
    if (pathLength(chain) >= before - 1e-9)
      return std::nullopt;
    return chain;
  }

  // The chain's interior points when every segment is free on the map (and, when `comfortable`,
  // keeps the clearance), else nothing (counted).
  std::optional<Path> freeChain(const std::optional<Path>& chain, TautStats& stats,
                                bool comfortable = false) const {
    if (!chain)
      return std::nullopt;
    for (std::size_t k = 1; k < chain->size(); ++k)
      if (!freeWithMargin(m_map, (*chain)[k - 1], (*chain)[k]) ||
          (comfortable && !m_cost->comfortable((*chain)[k - 1], (*chain)[k]))) {
        ++stats.rejected;
        return std::nullopt;
      }
    return Path(chain->begin() + 1, chain->end() - 1);
  }

  // The caller's indexes, else built here on first use (a pass over the whole map).
  const CornerIndex& mapCorners() {
    if (!m_corners.map)
      m_corners.map = &m_ownMap.emplace(mapCornerIndex(m_map));
    return *m_corners.map;
  }
  const CornerIndex& comfortCorners() {
    if (!m_corners.comfort)
      m_corners.comfort = &m_ownComfort.emplace(comfortCornerIndex(m_map, *m_cost));
    return *m_corners.comfort;
  }

  const OccupancyGrid& m_map;
  const ClearanceCost* m_cost;
  TautCorners m_corners;
  std::optional<CornerIndex> m_ownMap, m_ownComfort;
};

// Collinear corners each became a turning point of their own: drop every waypoint whose neighbours
// see each other (and, with a cost, when that costs no more), the shortcuts' rule.
void dropStraightThrough(const OccupancyGrid& map, Path& path, std::vector<SegmentKind>& kinds,
                         const ClearanceCost* cost) {
  for (std::size_t i = 1; i + 1 < path.size();) {
    const Point2 a = path[i - 1], p = path[i], b = path[i + 1];
    const bool cheaper =
        !cost || cost->segment(a, b) <= cost->segment(a, p) + cost->segment(p, b) + 1e-9;
    if (cheaper && freeWithMargin(map, a, b)) {
      const auto at = static_cast<std::ptrdiff_t>(i);
      const SegmentKind kind =
          kinds[i - 1] == SegmentKind::Detour || kinds[i] == SegmentKind::Detour
              ? SegmentKind::Detour
              : SegmentKind::Straight;
      path.erase(path.begin() + at);
      kinds.erase(kinds.begin() + at);
      kinds[i - 1] = kind;
    } else {
      ++i;
    }
  }
}

}  // namespace

CornerIndex mapCornerIndex(const OccupancyGrid& map) {
  return CornerIndex(map.width(), map.height(), [&](int c, int r) { return !map.isFree(c, r); });
}

CornerIndex comfortCornerIndex(const OccupancyGrid& map, const ClearanceCost& cost) {
  return CornerIndex(map.width(), map.height(), [&](int c, int r) {
    return !map.isFree(c, r) || cost.lack({c, r}) > 0.0;
  });
}

TautStats pullTaut(const OccupancyGrid& map, Path& path, std::vector<SegmentKind>* kinds,
                   const StopCondition& stop, const ClearanceCost* cost,
                   const TautCorners& corners) {
  TautStats stats;
  stats.lengthBefore = stats.lengthAfter = pathLength(path);
  if (path.size() < 3)
    return stats;
  std::vector<SegmentKind> localKinds;
  std::vector<SegmentKind>& k = kinds ? *kinds : localKinds;
  if (k.size() + 1 != path.size())
    k.assign(path.size() - 1, SegmentKind::Straight);
  Puller puller(map, cost && cost->active() ? cost : nullptr, corners);

  // A waypoint is looked at again only when a neighbour moved. Every accepted move shortens the
  // path by more than 1e-9 px; the guard bounds the work on adversarial input all the same.
  std::vector<char> dirty(path.size(), 1);
  const int guard = 200 * static_cast<int>(path.size()) + 100000;
  bool moved = true;
  while (moved && stats.checks < guard) {
    moved = false;
    for (std::size_t i = 1; i + 1 < path.size() && stats.checks < guard;) {
      if (stop.shouldStop())
        return stats;
      if (!dirty[i]) {
        ++i;
        continue;
      }
      dirty[i] = 0;
      ++stats.checks;
      const auto chain = puller.pull(path[i - 1], path[i], path[i + 1], stats);
      if (!chain) {
        ++i;
        continue;
      }
      const SegmentKind kind = k[i - 1] == SegmentKind::Detour || k[i] == SegmentKind::Detour
                                   ? SegmentKind::Detour
                                   : SegmentKind::Straight;
      const auto at = static_cast<std::ptrdiff_t>(i);
      path.erase(path.begin() + at);
      path.insert(path.begin() + at, chain->begin(), chain->end());
      k.erase(k.begin() + at - 1, k.begin() + at + 1);
      k.insert(k.begin() + at - 1, chain->size() + 1, kind);
      dirty.erase(dirty.begin() + at);
      dirty.insert(dirty.begin() + at, chain->size(), 1);
      dirty[i - 1] = 1;
      dirty[i + chain->size()] = 1;
      ++stats.moves;
      moved = true;
      i = i > 1 ? i - 1 : 1;
    }
  }
  dropStraightThrough(map, path, k, puller.cost());
  stats.lengthAfter = pathLength(path);
  return stats;
}

}  // namespace bd
