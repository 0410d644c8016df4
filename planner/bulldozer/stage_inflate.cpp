// SPDX-License-Identifier: MIT
#include <cstdio>
#include <string>

#include "planner/paths/narrow_passage.h"
#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

std::string tooNarrowMessage(const NarrowPassage& n, double radiusMetres,
                             const OccupancyGrid& map) {
  char text[256];
  std::snprintf(text, sizeof text,
                "too narrow for the robot: the narrowest passage on the way, at (%.1f, %.1f), is "
                "%.3f m wide; a robot of radius %.3f m needs %.3f m (and the grid up to one pixel, "
                "%.3f m, more)",
                n.where.x, n.where.y, n.widthPx * map.resolution(), radiusMetres, 2 * radiusMetres,
                map.resolution());
  return text;
}

}  // namespace

StageOutcome inflateStage(PipelineState& s) {
  if (s.stop.shouldStop())
    return s.stopped();
  bool reused = false;
  s.cache = &s.acquireCache(&reused);
  MapCache& cache = *s.cache;
  const Problem& problem = s.problem;
  s.result.diagnostics["map_cached"] = reused ? 1 : 0;
  s.radiusPx = s.settings.robotRadius / problem.map->resolution();
  s.wantPx = (s.settings.robotRadius + s.settings.clearance) / problem.map->resolution();
  // The radius alone is the inflation's business: the cost only with a clearance beyond it.
  s.cost = &cache.clearanceCost(s.settings.clearance > 0.0 ? s.wantPx : 0.0);
  const OccupancyGrid& map = s.map();
  if (auto failure = checkEndpoints(map, problem.start, problem.goal, problem.map.get()))
    return s.finish(failure->status, failure->message);
  if (auto failure = checkConnected(cache.components(), problem.start, problem.goal)) {
    if (s.radiusPx > 0.0) {
      s.result.narrowest = narrowestPassage(cache.clearanceField(), problem.start, problem.goal,
                                            s.radiusPx + 2.0, s.stop);
      if (s.stop.shouldStop())  // the search gave up: neither TooNarrow nor NoPath is known
        return s.stopped();
      if (s.result.narrowest)
        return s.finish(
            PlanStatus::TooNarrow,
            tooNarrowMessage(*s.result.narrowest, s.settings.robotRadius, *problem.map));
    }
    return s.finish(failure->status, failure->message);
  }
  s.component = cache.components().label(problem.start);
  if (s.stop.shouldStop())
    return s.stopped();
  return StageOutcome::Continue;
}

}  // namespace bd
