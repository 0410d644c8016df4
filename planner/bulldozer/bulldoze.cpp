// SPDX-License-Identifier: MIT
#include "planner/bulldozer/bulldoze.h"

#include "planner/bulldozer/map_cache.h"
#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

double msOf(const Result& result, const char* stage) {
  for (const PhaseTiming& t : result.timings)
    if (t.phase == stage)
      return t.ms;
  return 0.0;
}

}  // namespace

Bulldozed bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                   const FillOptions& fill, const FieldParameters& field,
                   PipelineObserver* observer) {
  // The planner's field, blocks and fill stages over a fresh cache (nothing inflated: the map as
  // it is).
  const Problem problem{std::make_shared<const OccupancyGrid>(map), goal, goal, {}};
  MapCache cache(problem.map, 0.0, field);
  GridDijkstra unused;
  const StopCondition never = StopCondition::never();
  PipelineState state(problem, never, unused);
  state.settings.blockSize = blockSize;
  state.settings.connectivity = connectivity;
  state.settings.field = field;
  state.fillOptions = fill;
  state.cache = &cache;
  static constexpr Stage kStages[] = {
      {"field", fieldStage}, {"blocks", blocksStage}, {"fill", fillStage}};
  runStages(kStages, state, observer);

  Bulldozed out;
  out.field = std::move(state.artifacts->field);
  out.blocks = std::move(state.artifacts->blocks);
  out.goalNode = state.artifacts->goalBlock;
  out.fill = std::move(state.artifacts->fill);
  out.fieldMs = msOf(state.result, "field");
  out.blocksMs = msOf(state.result, "blocks");
  out.fillMs = msOf(state.result, "fill");
  return out;
}

}  // namespace bd
