// SPDX-License-Identifier: MIT
// Tracking the Bulldozer planner's paths on the paper's four maps from an initial offset, so that
// every feedback term of Kanayama's law has work to do. Without an offset the controller feeds
// forward the reference's speeds and the robot stays on the reference to 1e-6 m whatever the
// gains; from an offset the longitudinal (k1), lateral (k2) and heading (k3) errors must each be
// corrected by their own term. The bounds are close to what this build measures (in the comments,
// metres and seconds of simulated time), and the last test checks that they are tight enough:
// with any one gain near zero some map breaks them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "planner/map/map_io.h"
#include "planner/registry/planner_registry.h"
#include "planner/tracking/track_path.h"
#include "tests/support/build_tree.h"

namespace bd {
namespace {

struct PaperMap {
  OccupancyGrid grid;
  Path path;
};

const PaperMap& paperMap(int index) {
  static std::map<int, PaperMap> cache;
  if (auto it = cache.find(index); it != cache.end())
    return it->second;
  const LoadedMap m =
      loadMap(test::sourceDir() + "/maps/map" + std::to_string(index) + ".yaml");
  const std::unique_ptr<Planner> planner = makePlanner("bulldozer");
  const Result r = planner->solve(
      {std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}}, StopCondition::never());
  EXPECT_TRUE(r.ok()) << "map" << index;
  return cache.emplace(index, PaperMap{m.grid, r.path}).first->second;
}

// What the offset runs are judged by.
struct Settled {
  double after3s = 0.0;   // the largest distance to the reference point after 3 s
  double final = 0.0;     // at the end
  double rmseX = 0.0, rmseY = 0.0;
  double thetaAfter3s = 0.0;  // the largest heading error after 3 s, rad
  bool reachedGoal = false;
};

Settled track(int index, const Pose2& offset, const KanayamaGains& gains = {}) {
  const PaperMap& m = paperMap(index);
  TrackingSetup setup;
  setup.gains = gains;
  setup.simulation.initialOffset = offset;
  const TrackingRun run = trackPath(m.grid, m.path, setup);
  Settled s;
  for (const TrackingStep& step : run.result.steps) {
    if (step.t < 3.0)
      continue;
    s.after3s = std::max(s.after3s, std::hypot(step.reference.x - step.actual.x,
                                               step.reference.y - step.actual.y));
    s.thetaAfter3s = std::max(s.thetaAfter3s, std::abs(step.robotFrame.etheta));
  }
  const TrackingMetrics& t = run.result.metrics;
  s.final = t.finalPositionError;
  s.rmseX = t.x.rmse;
  s.rmseY = t.y.rmse;
  s.reachedGoal = t.reachedGoal;
  return s;
}

// The offsets: the benchmark's (BENCHMARKS.md, "Tracking"), and one behind and to the right with
// the heading turned the other way.
const Pose2 kOffsets[] = {{0.1, 0.1, 0.1}, {-0.1, -0.05, -0.15}};

// The bounds per map, about 1.5 times the larger of the two offsets' measurements (this build:
//   map1 after 3 s 0.0319 m, final 7.2e-8 m, rmse 0.0297 / 0.0354 m, heading after 3 s 0.071 rad;
//   map2 0.0289, 9.8e-9, 0.0365 / 0.0229, 0.064;  map3 0.0050, 7.8e-7, 0.0151 / 0.0149, 0.0093;
//   map4 0.0116, 7.5e-7, 0.0285 / 0.0249, 0.0243). A planner change that moves the paths moves
// these too: the test prints what it measures. Issue #25's taut path (the default since) turns
// map 3's path at the obstacle corners: its heading after 3 s 0.0093 -> 0.0144 rad, its bound
// 0.014 -> 0.022; the other figures stay within theirs.
struct Bounds {
  double after3s = 0.0, final = 0.0, rmse = 0.0, thetaAfter3s = 0.0;
};
constexpr Bounds kBounds[] = {
    {0.048, 2e-6, 0.053, 0.11},    // map1
    {0.043, 2e-6, 0.055, 0.096},   // map2
    {0.0075, 2e-6, 0.023, 0.022},  // map3
    {0.0175, 2e-6, 0.043, 0.037},  // map4
};

std::string violations(int index, const Settled& s) {
  const Bounds& b = kBounds[index - 1];
  std::string out;
  auto check = [&](const char* what, double value, double bound) {
    if (!(value <= bound))
      out += std::string(what) + " " + std::to_string(value) + " > " + std::to_string(bound) + "; ";
  };
  check("error after 3 s", s.after3s, b.after3s);
  check("final error", s.final, b.final);
  check("rmse x", s.rmseX, b.rmse);
  check("rmse y", s.rmseY, b.rmse);
  check("heading error after 3 s", s.thetaAfter3s, b.thetaAfter3s);
  if (!s.reachedGoal)
    out += "goal not reached; ";
  return out;
}

TEST(PaperMapsTracking, EveryMapConvergesFromAnOffset) {
  for (int index = 1; index <= 4; ++index)
    for (const Pose2& offset : kOffsets) {
      const Settled s = track(index, offset);
      std::printf("map%d offset (%g, %g, %g): after 3 s %.4f m, final %.2e m, rmse %.4f / %.4f m, "
                  "heading after 3 s %.4f rad\n",
                  index, offset.x, offset.y, offset.theta, s.after3s, s.final, s.rmseX, s.rmseY,
                  s.thetaAfter3s);
      EXPECT_EQ(violations(index, s), "") << "map" << index << " offset " << offset.x << ", " << offset.y
                                   << ", " << offset.theta;
    }
}

// Each feedback term is needed: with k1, k2 or k3 near zero (the controller refuses 0) the bounds
// above fail on at least one map, so a law that drops a term cannot pass the test above.
TEST(PaperMapsTracking, WithAnyGainNearZeroTheBoundsFail) {
  const KanayamaGains defaults;
  for (int which = 0; which < 3; ++which) {
    KanayamaGains g = defaults;
    (which == 0 ? g.k1 : which == 1 ? g.k2 : g.k3) = 1e-9;
    int failing = 0;
    for (int index = 1; index <= 4; ++index)
      for (const Pose2& offset : kOffsets)
        failing += violations(index, track(index, offset, g)).empty() ? 0 : 1;
    std::printf("k%d near zero: %d of 8 runs out of bounds\n", which + 1, failing);
    EXPECT_GE(failing, 1) << "k" << which + 1 << " near zero passes every bound";
  }
}

}  // namespace
}  // namespace bd
