// SPDX-License-Identifier: MIT
#include "planner/bulldozer/stages.h"

namespace bd {

// The repulsive part and its block means once per map; per goal only the block means of the
// attraction (O(1) per block far from the goal, planner/field/distance_means.h), and the
// optimizer's samples (samplePotential): no pass over every pixel.
StageOutcome fieldStage(PipelineState& s) {
  MapCache& cache = *s.cache;
  const std::vector<double>& repulsiveMeans = cache.repulsiveBlockMeans(s.settings.blockSize);
  s.artifacts = std::make_shared<BulldozerArtifacts>();
  BulldozerArtifacts& a = *s.artifacts;
  a.planningMap = cache.planningMap();
  a.field = GoalField{cache.repulsive(), s.problem.goal, s.settings.field};
  if (s.problem.record)
    s.record = &a.construction.emplace();
  const OccupancyGrid& map = s.map();
  s.blockValues = blockPotentialMeans(repulsiveMeans, map.width(), map.height(),
                                      s.settings.blockSize, s.problem.goal, s.settings.field);
  if (s.stop.shouldStop())
    return s.stopped();
  return StageOutcome::Continue;
}

}  // namespace bd
