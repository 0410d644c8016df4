// SPDX-License-Identifier: MIT
#include <string>
#include <utility>
#include <vector>

#include "planner/bulldozer/corridor_homotopy.h"
#include "planner/bulldozer/stages.h"
#include "planner/paths/taut_path.h"

namespace bd {
namespace {

// The path pulled taut (the diagnostics and the record say by how much).
StageOutcome pull(PipelineState& s) {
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
  return StageOutcome::Continue;
}

// The corridor stage's choice undone when it did not pay: the path built again through `other`
// (the descent's blocks when empty; optimisation, detours, shortcuts, taut) and the shorter of the
// two kept, with its own record. `name`: the diagnostics' prefix. Continue whichever is kept;
// Finished only when stopped.
StageOutcome retryThrough(PipelineState& s, std::vector<int> other, const std::string& name) {
  BulldozerArtifacts& a = *s.artifacts;
  Result switched = s.result;
  std::optional<ConstructionRecord> switchedRecord;
  if (s.record) {
    switchedRecord = *s.record;
    ConstructionRecord fresh;
    fresh.descent = s.record->descent;  // the descent is the same; what was built after it is not
    *s.record = std::move(fresh);
  }
  std::vector<int> corridor = std::move(a.corridor);
  a.corridor = std::move(other);
  s.result.path.clear();
  s.result.segmentKinds.clear();
  s.result.keyPoints.clear();
  auto keepSwitched = [&] {
    s.result = std::move(switched);
    if (s.record)
      *s.record = std::move(*switchedRecord);
    a.corridor = std::move(corridor);
  };
  for (StageOutcome (*stage)(PipelineState&) : {optimisationStage, detoursStage, shortcutsStage}) {
    if (stage(s) == StageOutcome::Continue)
      continue;
    if (s.stop.shouldStop())
      return StageOutcome::Finished;
    keepSwitched();  // the other corridor failed (no detour found): the switched path stands
    s.result.diagnostics[name + "_undone"] = 0;
    return StageOutcome::Continue;
  }
  if (pull(s) == StageOutcome::Finished)
    return StageOutcome::Finished;
  const double otherPx = pathLength(s.result.path);
  const double switchedPx = pathLength(switched.path);
  const bool undo = otherPx < switchedPx - 1e-9;
  if (!undo)
    keepSwitched();
  s.result.diagnostics[name + "_undone"] = undo ? 1 : 0;
  s.result.diagnostics[name == "corridor" ? "corridor_retry_descent_px" : name + "_retry_other_px"] =
      otherPx;
  s.result.diagnostics[name + "_retry_switched_px"] = switchedPx;
  return StageOutcome::Continue;
}

// Whether building the path through the descent's blocks can be left out: without a clearance cost
// the taut path is the shortest of its homotopy class, and when both corridors are one class with
// it (corridor_homotopy.h) the descent's corridor pulls taut onto the same path.
bool retryCannotPay(PipelineState& s) {
  if (s.cost->active())  // moves refused for the clearance: not the shortest of the class
    return false;
  const BulldozerArtifacts& a = *s.artifacts;
  return oneHomotopyClass(a.blocks, s.map(), a.corridor, a.descent, s.result.path,
                          s.cache->corridorBuffers().homotopy);
}

}  // namespace

// Not in the paper (issue #25): the shortcuts only delete waypoints, so a path bent round a
// waypoint the optimiser put beyond an obstacle stays bent. Pulled taut it touches the corners
// it goes round and is straight between them, in the corridor the descent chose.
StageOutcome tautStage(PipelineState& s) {
  if (pull(s) == StageOutcome::Finished)
    return StageOutcome::Finished;
  if (!s.retryCorridor.empty() &&
      retryThrough(s, s.retryCorridor, "corridor_comfort") == StageOutcome::Finished)
    return StageOutcome::Finished;
  if (s.retryDescent) {
    const bool skip = retryCannotPay(s);
    s.result.diagnostics["corridor_retry_skipped"] = skip ? 1 : 0;
    if (!skip && retryThrough(s, {}, "corridor") == StageOutcome::Finished)
      return StageOutcome::Finished;
  }
  return succeed(s);
}

}  // namespace bd
