// SPDX-License-Identifier: MIT
#include "planner/bulldozer/pipeline_state.h"

#include "planner/bulldozer/stages.h"

namespace bd {

PipelineState::PipelineState(const Problem& p, const StopCondition& s, GridDijkstra& d)
    : problem(p), stop(s), dijkstra(d), timer(result, s) {}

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

StageOutcome PipelineState::stopped(const char* stage) {
  result.stoppedIn = stage;
  return finish(stop.reason() == StopCondition::Reason::Cancelled ? PlanStatus::Cancelled
                                                                  : PlanStatus::Timeout,
                stop.reason() == StopCondition::Reason::Cancelled ? "cancelled by the user"
                                                                  : "the time limit was reached");
}

void runStages(std::span<const Stage> stages, PipelineState& state, PipelineObserver* observer) {
  for (const Stage& stage : stages) {
    const StageOutcome outcome = stage.run(state);
    if (observer)
      observer->stageDone(stage.name, state);
    if (outcome == StageOutcome::Finished)
      return;
  }
}

}  // namespace bd
