// SPDX-License-Identifier: MIT
#include "planner/paths/taut_path.h"
#include "planner/bulldozer/stages.h"

namespace bd {

// Not in the paper (issue #25): the shortcuts only delete waypoints, so a path bent round a
// waypoint the optimiser put beyond an obstacle stays bent. Pulled taut it touches the corners
// it goes round and is straight between them, in the corridor the descent chose.
StageOutcome tautStage(PipelineState& s) {
  Result& result = s.result;
  if (s.record) {
    s.record->taut.ran = true;
    s.record->taut.before = result.path;
  }
  const bool comfort = s.cost->active();
  const TautCorners corners{&s.cache->corners(),
                            comfort ? &s.cache->comfortCorners(s.cost->wantPx()) : nullptr};
  const TautStats stats = pullTaut(s.map(), result.path, &result.segmentKinds, s.stop,
                                   comfort ? s.cost : nullptr, corners);
  if (s.stop.shouldStop())
    return s.stopped();
  result.diagnostics["taut_moves"] = stats.moves;
  result.diagnostics["taut_rejected"] = stats.rejected;
  result.diagnostics["taut_gained_px"] = stats.lengthBefore - stats.lengthAfter;
  if (s.record) {
    TautRecord& t = s.record->taut;
    t.after = result.path;
    t.moves = stats.moves;
    t.lengthBefore = stats.lengthBefore;
    t.lengthAfter = stats.lengthAfter;
  }
  return succeed(s);
}

}  // namespace bd
