// SPDX-License-Identifier: MIT
#include <cstdint>
#include <vector>

#include "planner/optimizers/optimizer.h"
#include "planner/bulldozer/block_search_region.h"
#include "planner/bulldozer/stages.h"

namespace bd {

// A point of lowest potential inside every block between the start's and the goal's (and the
// last one reached when the descent is stuck: the fallback's detour goes on from there).
StageOutcome optimisationStage(PipelineState& s) {
  const BulldozerArtifacts& a = *s.artifacts;
  const std::vector<int>& descent = a.corridor.empty() ? a.descent : a.corridor;
  auto optimizer = makeOptimizer(s.settings.optimizer);
  Random rng(s.settings.seed);
  const OptimizerSettings optimizerSettings{s.settings.population, s.settings.iterations, 0};
  const GoalField& field = a.field;
  const Objective objective = [&field](Point2 p) { return field.sample(p); };
  int evaluations = 0;
  int regionFallbacks = 0;
  std::vector<std::uint8_t> reached;
  Point2 previous = s.problem.start;
  for (std::size_t k = 1; k + 1 < descent.size() || (s.stuck && k < descent.size()); ++k) {
    if (s.stop.shouldStop())
      return s.stopped();
    const int node = descent[k];
    bool fallback = false;
    const SearchRegion region = blockSearchRegion(s, node, previous, reached, &fallback);
    regionFallbacks += fallback ? 1 : 0;
    BlockSearch* search = nullptr;
    if (s.record) {
      search = &s.record->searches.emplace_back();
      search->node = node;
      search->rect = a.blocks.rect(node);
    }
    const OptimizerResult best = optimizer->minimise(objective, region, optimizerSettings, rng,
                                                     search ? &search->history : nullptr);
    evaluations += best.evaluations;
    if (search) {
      search->found = best.found;
      search->chosen = best.best;
      search->value = best.value;
    }
    if (best.found) {
      s.result.keyPoints.push_back(best.best);
      previous = best.best;
    }
  }
  s.result.diagnostics["region_fallbacks"] = regionFallbacks;
  s.result.diagnostics["evaluations"] = evaluations;
  if (s.stop.shouldStop())
    return s.stopped();
  return StageOutcome::Continue;
}

}  // namespace bd
