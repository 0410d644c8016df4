// SPDX-License-Identifier: MIT
#include <string>
#include <vector>

#include "planner/blocks/block_descent.h"
#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

// Every step of `descent` with the neighbours the rule compared (for teaching).
template <class Enterable>
std::vector<DescentStep> descentSteps(const BlockGrid& blocks, const std::vector<double>& values,
                                      const std::vector<int>& descent, bool stuck,
                                      Enterable&& enterable) {
  std::vector<DescentStep> steps;
  const std::size_t count = stuck ? descent.size() : descent.size() - 1;
  for (std::size_t k = 0; k < count; ++k) {
    DescentStep step;
    step.from = descent[k];
    step.fromValue = values[step.from - 1];
    step.to = k + 1 < descent.size() ? descent[k + 1] : 0;
    for (int n : blocks.neighbours(step.from))
      step.neighbours.push_back({n, values[n - 1], enterable(n)});
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace

// To the lowest connected neighbour, strictly downhill, until the goal's block.
StageOutcome descentStage(PipelineState& s) {
  BulldozerArtifacts& a = *s.artifacts;
  const BlockGrid& blocks = a.blocks;
  const FreeComponents& components = s.cache->components();
  // Whether a node holds pixels of the start's free component (the only nodes worth entering).
  // Free connectivity: every node a step reaches does (its connections are free steps). Geometric:
  // found lazily for the blocks the descent looks at: -1 unknown, 0 no, 1 yes.
  std::vector<signed char> holds(static_cast<std::size_t>(blocks.nodeCount()), -1);
  auto holdsComponent = [&](int id) {
    if (blocks.connectivity() == Connectivity::Free)
      return true;
    signed char& h = holds[id - 1];
    if (h < 0) {
      h = 0;
      const auto r = blocks.rect(id);
      for (int y = r.y0; y < r.y1 && !h; ++y)
        for (int x = r.x0; x < r.x1 && !h; ++x)
          h = components.labels()(x, y) == s.component ? 1 : 0;
    }
    return h == 1;
  };
  auto enterable = [&](int id) { return blocks.passable(id) && holdsComponent(id); };

  a.descent = steepestDescent(
      a.startBlock, a.goalBlock, a.fill.values,
      [&](int id) -> const std::vector<int>& { return blocks.neighbours(id); }, enterable,
      [&] { return s.stop.shouldStop(); });
  if (s.stop.shouldStop())
    return s.stopped();
  s.stuck = a.descent.back() != a.goalBlock;
  s.result.diagnostics["descent_blocks"] = static_cast<double>(a.descent.size());
  if (s.record)
    s.record->descent = descentSteps(blocks, a.fill.values, a.descent, s.stuck, enterable);
  if (s.stuck && !s.settings.fallback) {
    const auto r = blocks.rect(a.descent.back());
    s.result.trap = Point2{(r.x0 + r.x1) / 2.0, (r.y0 + r.y1) / 2.0};
    std::string why = "the block descent is stuck in block " +
                      std::to_string(blocks.blockOf(a.descent.back())) +
                      ": no connected neighbour is lower";
    if (const auto& c = a.fill.cycle)
      why += " (the literal ramp cycled at iteration " + std::to_string(c->iteration) +
             " on block " + std::to_string(blocks.blockOf(c->block)) + ")";
    s.keepArtifacts = true;
    return s.finish(PlanStatus::LocalMinimum, why);
  }
  return StageOutcome::Continue;
}

}  // namespace bd
