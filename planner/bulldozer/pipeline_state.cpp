// SPDX-License-Identifier: MIT
#include "planner/bulldozer/pipeline_state.h"

#include "planner/bulldozer/stages.h"

namespace bd {

PipelineState::PipelineState(const Problem& p, const StopCondition& s, GridDijkstra& d,
                             std::span<const Stage> st)
    : stages(st), problem(p), stop(s), dijkstra(d), timer(result, s, st) {}

StageOutcome PipelineState::finish(PlanStatus status, std::string message) {
  result.status = status;
  result.message = std::move(message);
  if (status != PlanStatus::Success) {  // nothing of a path: the GUI draws the key points too
    result.path.clear();
    result.segmentKinds.clear();
    result.keyPoints.clear();
  }
  timer.finish();
  return StageOutcome::Finished;
}

StageOutcome PipelineState::stopped() {
  result.stoppedIn = stage;
  return finish(stop.reason() == StopCondition::Reason::Cancelled ? PlanStatus::Cancelled
                                                                  : PlanStatus::Timeout,
                stop.reason() == StopCondition::Reason::Cancelled ? "cancelled by the user"
                                                                  : "the time limit was reached");
}

void runStages(PipelineState& state, PipelineObserver* observer) {
  for (std::size_t k = 0; k < state.stages.size(); ++k) {
    const Stage& stage = state.stages[k];
    state.stage = stage.name;
    const StageOutcome outcome = stage.run(state);
    state.timer.lap(k, state.result.stoppedIn.empty());  // a stopped stage is not done
    if (observer)
      observer->stageDone(stage.name, state);
    if (outcome == StageOutcome::Finished)
      break;
  }
  state.timer.finish();
}

}  // namespace bd
