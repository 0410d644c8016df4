// SPDX-License-Identifier: MIT
#include "planner/bulldozer/stages.h"

namespace bd {

StageOutcome fillStage(PipelineState& s) {
  BulldozerArtifacts& a = *s.artifacts;
  a.fill = fillBlocks(a.blocks, a.goalBlock, s.fillOptions, s.stop);
  if (a.fill.stopped)
    return s.stopped();
  s.result.diagnostics["fill_cycled"] = a.fill.cycle ? 1 : 0;
  s.result.diagnostics["fill_iterations"] = static_cast<double>(a.fill.trace.size());
  s.result.diagnostics["unreachable_blocks"] = static_cast<double>(a.fill.unreachable.size());
  return StageOutcome::Continue;
}

}  // namespace bd
