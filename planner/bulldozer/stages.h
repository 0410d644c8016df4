// SPDX-License-Identifier: MIT
// The Bulldozer pipeline as named stages over one PipelineState, in the order they run (the
// names are Result::timings' phases and the progress bar's). Each stage is a function in the file
// named after it (stage_<name>.cpp).
#pragma once

#include <span>

#include "planner/bulldozer/pipeline_state.h"

namespace bd {

// Robot-radius inflation (cached per map), the endpoints' checks, the start's free component.
StageOutcome inflateStage(PipelineState& s);
// The potential field's block means for the goal (the repulsive part cached per map).
StageOutcome fieldStage(PipelineState& s);
// The block graph (topology cached per map), valued with the field's block means.
StageOutcome blocksStage(PipelineState& s);
// The backfill of the local-minimum blocks.
StageOutcome fillStage(PipelineState& s);
// The steepest descent through the filled blocks; LocalMinimum when stuck without the fallback.
StageOutcome descentStage(PipelineState& s);
// The point of lowest potential inside every block of the descent (Result::keyPoints).
StageOutcome optimisationStage(PipelineState& s);
// The points joined; a blocked segment gets the shortest Dijkstra detour.
StageOutcome detoursStage(PipelineState& s);
// Waypoints whose neighbours see each other dropped; the run's Success.
StageOutcome shortcutsStage(PipelineState& s);

struct Stage {
  const char* name;
  StageOutcome (*run)(PipelineState&);
};

// The planner's run, in order (also Result::timings' order and the progress bar's "k of 8").
// clang-format off
inline constexpr Stage kBulldozerStages[] = {
    {"inflate", inflateStage},
    {"field", fieldStage},
    {"blocks", blocksStage},
    {"fill", fillStage},
    {"descent", descentStage},
    {"optimisation", optimisationStage},
    {"detours", detoursStage},
    {"shortcuts", shortcutsStage},
};
// clang-format on

// Runs the state's stages in order until one ends the run (or all ran). It times each one under
// its name (Result::timings), reports "k of n done" through the stop condition, and after each
// one hands the state to `observer` (optional); the stages themselves only do their work.
void runStages(PipelineState& state, PipelineObserver* observer = nullptr);

}  // namespace bd
