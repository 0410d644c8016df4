// SPDX-License-Identifier: MIT
// Turns a planner's polyline (pixels) into a curve a differential-drive robot can follow: the
// polyline is first simplified, then every corner is replaced by a cubic Bezier blend whose
// control points are (P0, V, V, P3) with P0 and P3 on the two segments at equal distance d from
// the corner V. Its curvature is zero at both ends, so heading and curvature are continuous
// (G2). d is the largest that keeps the blends apart (half the shorter adjacent segment) and
// keeps the blend as clear of obstacles as the corner it replaces (or the required clearance).
// Where that leaves too small a blend, or the path almost reverses, the robot stops at the corner
// and turns on the spot instead (a differential drive can; a huge curvature would only make it
// crawl round a cusp).
#pragma once

#include <cmath>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/tracking/clearance_map.h"
#include "planner/tracking/curve.h"

namespace bd {

struct SmoothingOptions {
  // Pixels: points that lie within this distance of a straighter polyline are dropped, which
  // removes the pixel staircase of grid and gradient paths.
  double simplifyTolerance = 1.5;
  // Pixels: a simplified segment or a blend must keep this clearance, or, where the original
  // path came closer to an obstacle, at least the original's clearance.
  double requiredClearance = 5.0;
  double sampleSpacing = 0.01;  // m, between curve samples on straight stretches
  // Corners turning by more than this (rad), or whose blend would be shorter than
  // minBlendDistance (pixels), become stops with a turn on the spot.
  double maxBlendTurn = 150.0 * M_PI / 180.0;
  double minBlendDistance = 0.5;
};

// Throws InputError when the path has fewer than two distinct points or a point outside the map.
Path simplifyPath(const Path& path, const ClearanceMap& clearance, const SmoothingOptions& options);
// The same with no obstacles to keep clear of (e.g. a polyline in metres without a map): only the
// tolerance, in the points' unit.
Path simplifyPolyline(const Path& path, double tolerance);

// The largest blend distance at corner v of a-v-b that the segments allow (half the shorter one,
// so neighbouring blends never overlap), in the points' unit; 0 where the polyline goes straight
// on or turns by more than maxBlendTurn (rad), where the robot turns on the spot instead.
double segmentLimitedBlend(Point2 a, Point2 v, Point2 b, double maxBlendTurn);

// The blend distance d (pixels) chosen at each interior vertex of `vertices`; 0 where the
// polyline goes straight on or where the robot turns on the spot. Index 0 and the last are 0.
std::vector<double> cornerBlendDistances(const Path& vertices, const ClearanceMap& clearance,
                                         const SmoothingOptions& options);

// The whole pipeline: simplify, blend, and sample in the map's world frame (metres).
Curve smoothPath(const OccupancyGrid& map, const Path& path, const SmoothingOptions& options);
Curve smoothPath(const OccupancyGrid& map, const ClearanceMap& clearance, const Path& path,
                 const SmoothingOptions& options);

// Samples a world-frame polyline with the given blend distances (metres) as a curve, with a pivot
// sample at every turning vertex whose distance is 0; exposed for tests and for callers that
// already work in metres.
Curve sampleBlendedPolyline(const std::vector<Point2>& vertices,
                            const std::vector<double>& blendDistances, double sampleSpacing);

}  // namespace bd
