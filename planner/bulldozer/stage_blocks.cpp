// SPDX-License-Identifier: MIT
#include "planner/bulldozer/stages.h"

namespace bd {

// The blocks' parts and connections depend only on the map: built once, valued per goal.
StageOutcome blocksStage(PipelineState& s) {
  BulldozerArtifacts& a = *s.artifacts;
  bool reused = false;
  const BlockGrid& topology =
      s.cache->blockTopology(s.settings.blockSize, s.settings.connectivity, &reused);
  a.blocks = topology.withBlockValues(s.blockValues);
  s.result.diagnostics["blocks_cached"] = reused ? 1 : 0;
  a.startBlock = a.blocks.nodeAt(s.problem.start);
  a.goalBlock = a.blocks.nodeAt(s.problem.goal);
  s.result.diagnostics["blocks"] = a.blocks.count();
  s.result.diagnostics["block_nodes"] = a.blocks.nodeCount();
  if (s.stop.shouldStop())
    return s.stopped();
  return StageOutcome::Continue;
}

}  // namespace bd
