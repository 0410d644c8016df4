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
// Not in the paper: the descent's corridor against the shortest chain on the block graph; the
// shorter one when the descent's is longer by more than kCorridorMargin (artifacts->corridor).
// Not in --stages paper's list; does nothing with --corridor false.
StageOutcome corridorStage(PipelineState& s);
inline constexpr double kCorridorMargin = 0.03;
// When the descent's chain is longer by at most this, the path is built through both corridors and
// the shorter kept (the taut stage does it; the cost is the optimisation, detours, shortcuts and
// taut path once more on those queries), unless both corridors are one homotopy class with the
// taut path built (corridor_homotopy.h; diagnostic corridor_retry_skipped).
inline constexpr double kCorridorRetryMargin = 0.10;
// The point of lowest potential inside every block of the corridor (the descent's, unless the
// corridor stage chose another; Result::keyPoints).
StageOutcome optimisationStage(PipelineState& s);
// The points joined; a blocked segment gets the shortest Dijkstra detour.
StageOutcome detoursStage(PipelineState& s);
// Waypoints whose neighbours see each other dropped; the run's Success when the taut stage is off.
StageOutcome shortcutsStage(PipelineState& s);
// Not in the paper: the path pulled taut in its corridor (planner/paths/taut_path.h); the run's
// Success. Not in --stages paper's list; with --taut false the run ends with the shortcuts.
StageOutcome tautStage(PipelineState& s);
// The run's Success after the last stage that ran: the clearance reported, the artifacts kept.
StageOutcome succeed(PipelineState& s);

struct Stage {
  const char* name;
  StageOutcome (*run)(PipelineState&);
};

// The planner's run, in order (also Result::timings' order and the progress bar's "k of 10").
// clang-format off
inline constexpr Stage kBulldozerStages[] = {
    {"inflate", inflateStage},
    {"field", fieldStage},
    {"blocks", blocksStage},
    {"fill", fillStage},
    {"descent", descentStage},
    {"corridor", corridorStage},
    {"optimisation", optimisationStage},
    {"detours", detoursStage},
    {"shortcuts", shortcutsStage},
    {"taut", tautStage},
};
// --stages paper: exactly the paper's construction ("k of 8"); the run ends with the shortcuts.
inline constexpr Stage kPaperStages[] = {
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
