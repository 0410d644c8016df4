// SPDX-License-Identifier: MIT
#include "planner/link/mission_reference.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "planner/core/input_error.h"
#include "planner/tracking/corner_smoothing.h"

namespace bd::mav {

namespace {

// Below this (m) two points are the same place.
constexpr double kSamePlace = 1e-6;
// A pass point is the first local minimum of the distance along the curve; the distance must grow
// this much (m) past it before the search stops, so sampling noise does not end it early.
constexpr double kPassHysteresis = 0.05;
// Headings closer than this (rad) need no turn on the spot before setting off.
constexpr double kHeadingTolerance = 1e-3;

std::vector<Point2> polylineFrom(const Pose2& start, const std::vector<Point2>& waypoints) {
  std::vector<Point2> line{{start.x, start.y}};
  for (const Point2& p : waypoints) {
    const double merge = line.size() == 1 ? kStartMerge : kSamePlace;
    if (distance(line.back(), p) > merge)
      line.push_back(p);
  }
  return line;
}

Curve curveWithoutMap(const std::vector<Point2>& waypointLine, const SmoothingOptions& smoothing) {
  const std::vector<Point2> line = simplifyPolyline(waypointLine, kSimplifyWithoutMap);
  std::vector<double> blend(line.size(), 0.0);
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const double d = segmentLimitedBlend(line[i - 1], line[i], line[i + 1], smoothing.maxBlendTurn);
    blend[i] = d >= kMinBlendWithoutMap ? d : 0.0;
  }
  return sampleBlendedPolyline(line, blend, smoothing.sampleSpacing);
}

// "(1.25, -3.5)": metres, short enough for a STATUSTEXT.
std::string metres(Point2 p) {
  char text[48];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

Curve curveOnMap(const std::vector<Point2>& line, const RobotProfile& profile,
                 const TrajectoryOptions& options, const ReferenceMap& map) {
  Path pixels;
  for (const Point2& p : line) {
    pixels.push_back(map.grid.toPixel(p));
    if (!map.grid.contains(pixels.back()))
      throw InputError((pixels.size() == 1 ? "robot " : "waypoint ") + metres(p) + " off the map");
  }
  SmoothingOptions smoothing = options.smoothing;
  if (options.clearanceFromFootprint)
    smoothing.requiredClearance = profile.footprintRadius / map.grid.resolution();
  return smoothPath(map.grid, map.clearance, pixels, smoothing);
}

// The robot starts at rest facing `theta`: turn on the spot to the curve's first heading (the
// shorter way), so the controller does not have to correct a heading error from standstill.
void prependTurn(Curve& curve, double theta) {
  const double turn = std::remainder(curve.front().theta - theta, 2 * M_PI);
  if (std::abs(turn) <= kHeadingTolerance)
    return;
  CurveSample first = curve.front();
  first.theta -= turn;
  first.kappa = 0.0;
  curve.front().pivot = true;
  curve.insert(curve.begin(), first);
}

void locatePasses(const std::vector<Point2>& waypoints, MissionReference& out) {
  const std::vector<TrajectorySample>& samples = out.trajectory.samples();
  std::size_t from = 0;
  for (const Point2& wp : waypoints) {
    std::size_t best = from;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t j = from; j < samples.size(); ++j) {
      const double d = std::hypot(samples[j].x - wp.x, samples[j].y - wp.y);
      if (d < bestDistance) {
        bestDistance = d;
        best = j;
      } else if (d > bestDistance + kPassHysteresis) {
        break;
      }
    }
    out.passArcLength.push_back(samples[best].s);
    out.passPoint.push_back({samples[best].x, samples[best].y});
    out.passHeading.push_back(samples[best].theta);
    from = best;
  }
}

}  // namespace

MissionReference buildMissionReference(const Pose2& start, const std::vector<Point2>& waypoints,
                                       const RobotProfile& profile,
                                       const TrajectoryOptions& options, const ReferenceMap* map) {
  if (waypoints.empty())
    throw InputError("the mission has no waypoint");
  MissionReference out;
  const std::vector<Point2> line = polylineFrom(start, waypoints);
  if (line.size() < 2) {  // already there
    out.passArcLength.assign(waypoints.size(), 0.0);
    out.passPoint.assign(waypoints.size(), line.front());
    out.passHeading.assign(waypoints.size(), start.theta);
    return out;
  }
  Curve curve =
      map ? curveOnMap(line, profile, options, *map) : curveWithoutMap(line, options.smoothing);
  prependTurn(curve, start.theta);
  out.trajectory = timeParameterise(curve, profile, options.desiredSpeed, options.limitShare);
  locatePasses(waypoints, out);
  return out;
}

}  // namespace bd::mav
