// SPDX-License-Identifier: MIT
#include "planner/bulldozer/bulldoze.h"

#include "planner/bulldozer/map_cache.h"
#include "planner/bulldozer/stages.h"

namespace bd {

namespace {
// clang-format off
constexpr Stage kBulldozeStages[] = {
    {"field", fieldStage}, {"blocks", blocksStage}, {"fill", fillStage}};
// clang-format on
}  // namespace

Result bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                const FillOptions& fill, const FieldParameters& field, PipelineObserver* observer) {
  // The planner's field, blocks and fill stages over a fresh cache (nothing inflated: the map as
  // it is).
  const Problem problem{std::make_shared<const OccupancyGrid>(map), goal, goal, {}};
  MapCache cache(problem.map, 0.0, field);
  GridDijkstra unused;
  const StopCondition never = StopCondition::never();
  PipelineState state(problem, never, unused, kBulldozeStages);
  state.settings.blockSize = blockSize;
  state.settings.connectivity = connectivity;
  state.settings.field = field;
  state.fillOptions = fill;
  state.cache = &cache;
  runStages(state, observer);
  state.result.status = PlanStatus::Success;
  state.result.artifacts = std::move(state.artifacts);
  return std::move(state.result);
}

}  // namespace bd
