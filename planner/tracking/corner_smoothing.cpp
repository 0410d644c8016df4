// SPDX-License-Identifier: MIT
#include "planner/tracking/corner_smoothing.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/core/input_error.h"

namespace bd {

namespace {


double distanceToSegment(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double l2 = dot(ab, ab);
  if (l2 <= 0.0)
    return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / l2, 0.0, 1.0);
  return distance(p, a + ab * t);
}

struct Bezier {
  Point2 p0, v, p3;  // control points p0, v, v, p3
  Point2 at(double t) const {
    const double u = 1 - t;
    return p0 * (u * u * u) + v * (3 * u * u * t + 3 * u * t * t) + p3 * (t * t * t);
  }
  Point2 d1(double t) const {
    const double u = 1 - t;
    return (v - p0) * (3 * u * u) + (p3 - v) * (3 * t * t);
  }
  Point2 d2(double t) const { return (v - p0) * (-6 * (1 - t)) + (p3 - v) * (6 * t); }
};

double bezierClearance(const Bezier& b, const ClearanceMap& clearance, double lengthPx) {
  const int n = std::max(16, static_cast<int>(std::ceil(lengthPx / 0.25)));
  double lowest = clearance.at(b.at(0));
  for (int i = 1; i <= n; ++i)
    lowest = std::min(lowest, clearance.at(b.at(double(i) / n)));
  return lowest;
}

Path withoutRepeats(const Path& path) {
  Path out;
  for (const Point2& p : path)
    if (out.empty() || distance(out.back(), p) > 1e-9)
      out.push_back(p);
  return out;
}

void checkPath(const OccupancyGrid& map, const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Point2 p = path[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !map.contains(p)) {
      std::ostringstream msg;
      msg << "path point " << i << " (" << p.x << ", " << p.y << ") is outside the " << map.width()
          << "x" << map.height() << " map";
      throw InputError(msg.str());
    }
  }
  if (withoutRepeats(path).size() < 2)
    throw InputError("path has fewer than two distinct points (" + std::to_string(path.size()) +
                     " given)");
}

class CurveBuilder {
 public:
  explicit CurveBuilder(Curve& curve) : m_curve(curve) {}

  void add(Point2 p, Point2 tangent, double kappa) {
    double theta = std::atan2(tangent.y, tangent.x);
    if (!m_curve.empty()) {
      const CurveSample& last = m_curve.back();
      theta = last.theta + std::remainder(theta - last.theta, 2 * M_PI);
      const double ds = std::hypot(p.x - last.x, p.y - last.y);
      if (ds < 1e-12) {  // same point again (a piece's first sample): keep the later curvature
        m_curve.back().kappa = kappa;
        return;
      }
      m_curve.push_back({last.s + ds, p.x, p.y, theta, kappa});
    } else {
      m_curve.push_back({0.0, p.x, p.y, theta, kappa});
    }
  }

  // Turn on the spot at the last sample to face `tangent` (the shorter way round).
  void pivot(Point2 tangent) {
    const CurveSample last = m_curve.back();
    const double theta = std::atan2(tangent.y, tangent.x);
    CurveSample s = last;
    s.theta = last.theta + std::remainder(theta - last.theta, 2 * M_PI);
    s.kappa = 0.0;
    s.pivot = true;
    m_curve.back().kappa = 0.0;
    m_curve.push_back(s);
  }

 private:
  Curve& m_curve;
};

}  // namespace

namespace {

// Greedy simplification: from each kept point, reach as far along the path as the tolerance and
// `keepsClear` allow. keepsClear.start(path, i) begins a run at i; keepsClear.allows(path, i, j)
// is asked for j = i + 2, i + 3, ... in turn while the run lasts.
template <typename ClearancePolicy>
Path simplifyGreedy(const Path& input, double tolerance, ClearancePolicy keepsClear) {
  const Path path = withoutRepeats(input);
  if (path.size() <= 2)
    return path;
  Path out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t best = i + 1;
    keepsClear.start(path, i);
    for (std::size_t j = i + 2; j < path.size(); ++j) {
      bool ok = true;
      for (std::size_t k = i + 1; k < j && ok; ++k)
        ok = distanceToSegment(path[k], path[i], path[j]) <= tolerance;
      if (!ok || !keepsClear.allows(path, i, j))
        break;
      best = j;
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

// A shortcut i-j keeps the required clearance, or at least the clearance the path had from i to j.
struct KeepsClearance {
  const ClearanceMap& clearance;
  double required;
  double original = 0.0;  // along the path from i to the last j asked

  void start(const Path& path, std::size_t i) {
    original = clearance.alongSegment(path[i], path[i + 1]);
  }
  bool allows(const Path& path, std::size_t i, std::size_t j) {
    original = std::min(original, clearance.alongSegment(path[j - 1], path[j]));
    return clearance.alongSegment(path[i], path[j]) >= std::min(original, required);
  }
};

struct NoObstacles {
  void start(const Path&, std::size_t) {}
  bool allows(const Path&, std::size_t, std::size_t) { return true; }
};

}  // namespace

Path simplifyPath(const Path& input, const ClearanceMap& clearance,
                  const SmoothingOptions& options) {
  return simplifyGreedy(input, options.simplifyTolerance,
                        KeepsClearance{clearance, options.requiredClearance});
}

Path simplifyPolyline(const Path& input, double tolerance) {
  return simplifyGreedy(input, tolerance, NoObstacles{});
}

double segmentLimitedBlend(Point2 a, Point2 v, Point2 b, double maxBlendTurn) {
  const double la = distance(a, v), lb = distance(v, b);
  const Point2 ua = (a - v) * (1 / la), ub = (b - v) * (1 / lb);
  // Straight on: nothing to round. Nearly back: turn on the spot.
  if (std::abs(cross(ua, ub)) < 1e-9 && dot(ua, ub) < 0)
    return 0.0;
  const double turn = M_PI - std::acos(std::clamp(dot(ua, ub), -1.0, 1.0));
  if (turn > maxBlendTurn)
    return 0.0;
  return std::min(la, lb) / 2;
}

std::vector<double> cornerBlendDistances(const Path& vertices, const ClearanceMap& clearance,
                                         const SmoothingOptions& options) {
  std::vector<double> d(vertices.size(), 0.0);
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    const Point2 a = vertices[i - 1], v = vertices[i], b = vertices[i + 1];
    double blend = segmentLimitedBlend(a, v, b, options.maxBlendTurn);
    if (blend <= 0.0)
      continue;
    const Point2 ua = (a - v) * (1 / distance(a, v)), ub = (b - v) * (1 / distance(v, b));
    while (blend >= options.minBlendDistance) {
      const Bezier curve{v + ua * blend, v, v + ub * blend};
      const double original =
          std::min(clearance.alongSegment(curve.p0, v), clearance.alongSegment(v, curve.p3));
      if (bezierClearance(curve, clearance, 2 * blend) >=
          std::min(original, options.requiredClearance))
        break;
      blend *= 0.7;
    }
    d[i] = blend >= options.minBlendDistance ? blend : 0.0;
  }
  return d;
}

Curve sampleBlendedPolyline(const std::vector<Point2>& vertices,
                            const std::vector<double>& blendDistances, double sampleSpacing) {
  Curve curve;
  CurveBuilder builder(curve);
  const auto addLine = [&](Point2 from, Point2 to) {
    const double length = distance(from, to);
    if (length <= 1e-12)
      return;
    const int n = std::max(1, static_cast<int>(std::ceil(length / sampleSpacing)));
    for (int k = 0; k <= n; ++k)
      builder.add(from + (to - from) * (double(k) / n), to - from, 0.0);
  };
  Point2 lineStart = vertices.front();
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    const double d = blendDistances[i];
    const Point2 v = vertices[i];
    const Point2 ua = (vertices[i - 1] - v) * (1 / distance(vertices[i - 1], v));
    const Point2 ub = (vertices[i + 1] - v) * (1 / distance(vertices[i + 1], v));
    if (d <= 0.0) {
      if (std::abs(cross(ua, ub)) < 1e-9 && dot(ua, ub) < 0)
        continue;  // straight on
      addLine(lineStart, v);
      builder.pivot(ub);
      lineStart = v;
      continue;
    }
    const Bezier b{v + ua * d, v, v + ub * d};
    addLine(lineStart, b.p0);
    // Adaptive: halve every interval whose heading turns by more than 0.01 rad or whose chord is
    // longer than the spacing. Near-reversals turn almost all their angle in a tiny stretch.
    const auto tangent = [&](double t) {
      const Point2 d1 = b.d1(t);
      return d1.norm() > 1e-9 ? d1 : ub;
    };
    const auto emit = [&](double t) {
      const Point2 d1 = b.d1(t), d2 = b.d2(t);
      const double speed = d1.norm();
      // A full reversal has a cusp in the middle; its curvature is capped (the robot turns on
      // the spot there, at the angular speed limit).
      const double kappa = speed > 1e-9 ? cross(d1, d2) / (speed * speed * speed)
                                        : (cross(ua * -1, ub) >= 0 ? 1e6 : -1e6);
      builder.add(b.at(t), tangent(t), std::clamp(kappa, -1e6, 1e6));
    };
    const auto refine = [&](auto&& self, double t0, double t1, int depth) -> void {
      const Point2 g0 = tangent(t0), g1 = tangent(t1);
      const double turn = std::abs(std::atan2(cross(g0, g1), dot(g0, g1)));
      if (depth < 40 && (turn > 0.01 || distance(b.at(t0), b.at(t1)) > sampleSpacing)) {
        const double mid = (t0 + t1) / 2;
        self(self, t0, mid, depth + 1);
        self(self, mid, t1, depth + 1);
      } else {
        emit(t1);
      }
    };
    emit(0.0);
    const int pieces = 16;  // a first uniform split, so no turn hides between two samples
    for (int k = 0; k < pieces; ++k)
      refine(refine, double(k) / pieces, double(k + 1) / pieces, 0);
    lineStart = b.p3;
  }
  addLine(lineStart, vertices.back());
  return curve;
}

Curve smoothPath(const OccupancyGrid& map, const Path& path, const SmoothingOptions& options) {
  checkPath(map, path);
  return smoothPath(map, ClearanceMap(map), path, options);
}

Curve smoothPath(const OccupancyGrid& map, const ClearanceMap& clearance, const Path& path,
                 const SmoothingOptions& options) {
  checkPath(map, path);
  if (!(options.sampleSpacing > 0.0))
    throw InputError("sample spacing must be positive, got " +
                     std::to_string(options.sampleSpacing));
  const Path vertices = simplifyPath(path, clearance, options);
  const std::vector<double> blendPx = cornerBlendDistances(vertices, clearance, options);
  std::vector<Point2> world;
  std::vector<double> blendM;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    world.push_back(map.toWorld(vertices[i]));
    blendM.push_back(blendPx[i] * map.resolution());
  }
  return sampleBlendedPolyline(world, blendM, options.sampleSpacing);
}

}  // namespace bd
